#!/usr/bin/env node
// The three.js adapter's renderer command: `client.mjs PORT {scene} {out}`. It sends the scene
// and the mesh files it names to the render server (server.mjs, started by conformance.mjs or
// serve.mjs outside crosscheck's confinement) on 127.0.0.1:PORT, and writes the EXR it answers
// to {out}; a scene three.js cannot render exits 3 with the server's one-line reason.
//
// It uses Node's built-in modules only, and names no other file of the repository: crosscheck
// hides the repository from the renderer under test and leaves visible only the executables its
// command names (docs/testing-your-renderer.md, what the renderer sees), this file among them.
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';

const [port, scenePath, outPath] = process.argv.slice(2);
if (!port || !scenePath || !outPath) {
  process.stderr.write('usage: client.mjs PORT SCENE OUT.exr\n');
  process.exit(2);
}

let text;
const files = {};
try {
  text = fs.readFileSync(scenePath, 'utf8');
  const scene = JSON.parse(text);
  // Mesh files, relative to the scene's folder as the scene names them (crosscheck copies them
  // beside the scene).
  for (const o of scene.objects || []) {
    if (o.type === 'mesh' && typeof o.file === 'string') {
      files[o.file] = fs.readFileSync(path.resolve(path.dirname(scenePath), o.file)).toString('base64');
    }
  }
} catch (e) {
  process.stderr.write(`client.mjs: ${scenePath}: ${e.message}\n`);
  process.exit(1);
}

const body = JSON.stringify({ name: path.basename(scenePath), scene: text, files });
const answer = await new Promise((resolve, reject) => {
  const req = http.request({ host: '127.0.0.1', port: Number(port), path: '/render', method: 'POST',
    headers: { 'content-type': 'application/json', 'content-length': Buffer.byteLength(body) } }, res => {
    const chunks = [];
    res.on('data', c => chunks.push(c));
    res.on('end', () => {
      try { resolve(JSON.parse(Buffer.concat(chunks).toString('utf8'))); } catch (e) { reject(e); }
    });
  });
  req.on('error', e => reject(new Error(`the three.js render server on 127.0.0.1:${port} did not answer (${e.message}); start it with serve.mjs or conformance.mjs`)));
  req.end(body);
}).catch(e => { process.stderr.write(`${e.message}\n`); process.exit(1); });

for (const m of answer.messages || []) process.stderr.write(`page: ${m}\n`);
if (answer.status === 3) {
  process.stderr.write(`${answer.reason}\n`);
  process.exit(3);
}
if (answer.status !== 0) {
  process.stderr.write(`three.js render failed: ${answer.error}\n`);
  process.exit(1);
}
fs.writeFileSync(outPath, Buffer.from(answer.exr, 'base64'));
