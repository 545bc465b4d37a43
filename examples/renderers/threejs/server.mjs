// The three.js render server: one headless Chromium (Debian's, driven by playwright-core) with
// one page that holds three.js, behind an HTTP server on the loopback interface. Each POST
// /render renders one scene and answers with its EXR; the adapter client (client.mjs) is the
// renderer command, and talks to it.
//
// Why a server: crosscheck runs a renderer under test confined, with the repository hidden and
// only the executables its command names visible (docs/testing-your-renderer.md, what the
// renderer sees). three.js, playwright-core and this adapter's page live in the repository, so
// the confined program cannot load them; a program outside the confinement can, and the
// confined client reaches it through the loopback network, which is not confined. It also keeps
// one Chromium launch for the whole suite (a launch costs about a second; a scene's render less).
//
// Requests are served one at a time, in order.
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { unsupported } from './support.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const threeDir = path.join(here, 'node_modules', 'three');

// Debian's Chromium, as tests/browser/report_test.mjs launches it. WebGL 2 without a GPU is
// ANGLE on SwiftShader, which Chromium enables for WebGL only when asked
// (--enable-unsafe-swiftshader).
const kChromiumArgs = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
  '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'];

const kTypes = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript' };

// `keep`, when given, is a folder where each rendered image is also written as NAME.exr, NAME
// the scene file's name without .json (the canonical scenes keep their names; attribution's
// variants have their own), for bound.mjs.
export async function startServer({ port = 0, log = () => {}, keep = null } = {}) {
  if (keep) fs.mkdirSync(keep, { recursive: true });
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: kChromiumArgs });
  const page = await browser.newPage();
  const pageErrors = [];
  page.on('pageerror', e => pageErrors.push(String(e)));
  page.on('console', m => { if (m.type() === 'error') pageErrors.push(m.text()); });

  const server = http.createServer((req, res) => handle(req, res).catch(e => {
    res.writeHead(500, { 'content-type': 'application/json' });
    res.end(JSON.stringify({ status: 1, error: String(e && e.stack || e) }));
  }));
  let queue = Promise.resolve();
  let info = null;

  async function render(body) {
    const scene = JSON.parse(body.scene);
    const files = {};
    for (const [k, v] of Object.entries(body.files || {})) files[k] = Buffer.from(v, 'base64');
    const reason = unsupported(scene, files);
    if (reason) return { status: 3, reason };
    const N = scene.image.supersampling || 1;
    const side = Math.max(scene.image.width, scene.image.height) * N;
    if (side > Math.min(info.maxTextureSize, info.maxRenderbufferSize)) {
      return { status: 3, reason: `a render of ${side} pixels a side (supersampling ${N}) exceeds this WebGL's largest render target (${info.maxTextureSize})` };
    }
    pageErrors.length = 0;
    const t0 = Date.now();
    const out = await page.evaluate(([s, f]) => window.crosscheckRender(s, f),
      [scene, Object.fromEntries(Object.entries(body.files || {}))]);
    log(`rendered ${scene.image.width}x${scene.image.height} in ${Date.now() - t0} ms (${JSON.stringify(out.ms)})`);
    if (keep && typeof body.name === 'string') {
      fs.writeFileSync(path.join(keep, path.basename(body.name).replace(/\.json$/, '') + '.exr'), Buffer.from(out.exr, 'base64'));
    }
    return { status: 0, exr: out.exr, messages: pageErrors.slice() };
  }

  async function handle(req, res) {
    const url = new URL(req.url, 'http://localhost');
    if (req.method === 'POST' && url.pathname === '/render') {
      const chunks = [];
      for await (const c of req) chunks.push(c);
      const body = JSON.parse(Buffer.concat(chunks).toString('utf8'));
      const job = queue.then(() => render(body));
      queue = job.catch(() => {});
      let answer;
      try { answer = await job; } catch (e) { answer = { status: 1, error: String(e && e.message || e), messages: pageErrors.slice() }; }
      res.writeHead(200, { 'content-type': 'application/json' });
      res.end(JSON.stringify(answer));
      return;
    }
    // Static files: the page and three.js' own modules.
    let file = null;
    if (url.pathname === '/page.html' || url.pathname === '/page.js') file = path.join(here, url.pathname);
    else if (url.pathname.startsWith('/three/')) {
      file = path.join(threeDir, path.normalize(url.pathname.slice('/three/'.length)));
      if (!file.startsWith(threeDir + path.sep)) file = null;
    }
    if (req.method !== 'GET' || !file || !fs.existsSync(file)) {
      res.writeHead(404);
      res.end();
      return;
    }
    res.writeHead(200, { 'content-type': kTypes[path.extname(file)] || 'application/octet-stream' });
    res.end(fs.readFileSync(file));
  }

  await new Promise(resolve => server.listen(port, '127.0.0.1', resolve));
  const actual = server.address().port;
  await page.goto(`http://127.0.0.1:${actual}/page.html`);
  await page.waitForFunction(() => window.crosscheckReady === true, null, { timeout: 60000 });
  info = await page.evaluate(() => window.crosscheckInfo());
  if (!info.colorBufferFloat) throw new Error(`WebGL has no EXT_color_buffer_float (${info.renderer})`);
  return {
    port: actual,
    info,
    async close() {
      await new Promise(resolve => server.close(resolve));
      await browser.close();
    },
  };
}
