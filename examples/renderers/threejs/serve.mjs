// Starts the three.js render server (server.mjs) and keeps it until interrupted, for runs that
// conformance.mjs does not make, such as one scene:
//
//   node examples/renderers/threejs/serve.mjs [--port P] [--keep DIR]
//   build/bin/crosscheck check scenes/lambert-point.json \
//       --renderer-command "$PWD/examples/renderers/threejs/client.mjs P {scene} {out}"
import { startServer } from './server.mjs';

const args = process.argv.slice(2);
const option = name => { const i = args.indexOf(name); return i >= 0 ? args[i + 1] : undefined; };
const server = await startServer({ port: Number(option('--port') || 0), keep: option('--keep') || null,
  log: m => console.log(m) });
console.log(`three.js r${server.info.three} on ${server.info.renderer}: listening on 127.0.0.1:${server.port}`);
const stop = async () => { await server.close(); process.exit(0); };
process.on('SIGINT', stop);
process.on('SIGTERM', stop);
