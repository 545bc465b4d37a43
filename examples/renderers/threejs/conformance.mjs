// Runs the canonical suite with three.js as the renderer under test: starts the render server
// (server.mjs: one Chromium for the whole run), runs `crosscheck report --renderer-command
// 'client.mjs PORT {scene} {out}'` with the given report options, prints its output, the run's
// counts from results.json and its wall time, and stops the server. three.js' images are kept
// in OUT/images (for bound.mjs).
//
//   node examples/renderers/threejs/conformance.mjs build/bin/crosscheck --out build/conformance/threejs \
//       [more report options]
//
// Exits 0 when the report ran and wrote its results.json, whatever its rows say (its exit status
// 1 for failing rows included: a renderer under test differs where its model does, and the
// conformance table, not this run, judges that); otherwise with the report's status, or 1.
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { startServer } from './server.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const [crosscheck, ...reportArgs] = process.argv.slice(2);
const outIndex = reportArgs.indexOf('--out');
if (!crosscheck || outIndex < 0 || !reportArgs[outIndex + 1]) {
  console.error('usage: node conformance.mjs CROSSCHECK --out DIR [report options]');
  process.exit(2);
}
const out = path.resolve(reportArgs[outIndex + 1]);

fs.rmSync(path.join(out, 'results.json'), { force: true });
fs.rmSync(path.join(out, 'images'), { recursive: true, force: true });
const started = Date.now();
const server = await startServer({ keep: path.join(out, 'images') });
console.log(`three.js r${server.info.three} on ${server.info.renderer}, render server on 127.0.0.1:${server.port} (${Date.now() - started} ms to start)`);
// The client is named by its absolute path: the one file of the repository the confined
// renderer command can see (docs/testing-your-renderer.md).
const command = `${path.join(here, 'client.mjs')} ${server.port} {scene} {out}`;
const status = await new Promise(resolve => {
  const child = spawn(crosscheck, ['report', '--renderer-command', command, ...reportArgs], { stdio: 'inherit' });
  child.on('exit', (code, signal) => resolve(signal ? 128 : code));
  child.on('error', e => { console.error(`cannot run ${crosscheck}: ${e.message}`); resolve(1); });
});
await server.close();

const results = path.join(out, 'results.json');
if (!fs.existsSync(results)) {
  console.error(`conformance: the report wrote no ${results} (exit status ${status})`);
  process.exit(status || 1);
}
const rows = JSON.parse(fs.readFileSync(results, 'utf8'));
const list = rows.entries || [];
const counts = {};
for (const r of list) counts[r.status] = (counts[r.status] || 0) + 1;
console.log(`conformance: ${list.length} comparisons (${Object.entries(counts).map(([k, v]) => `${v} ${k}`).join(', ')}) in ${((Date.now() - started) / 1000).toFixed(1)} s, report exit status ${status}`);
process.exit(status === 0 || status === 1 ? 0 : status);
