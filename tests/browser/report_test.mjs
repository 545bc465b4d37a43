// Opens a crosscheck report (index.html, from disk, no network) in Debian's headless Chromium
// and checks what a person would: no console errors, every image loaded, engine/reference swap
// on hover and on the S key, the name and status filters. Saves a screenshot.
// Usage: node report_test.mjs REPORT_DIR SCREENSHOT.png
import { chromium } from 'playwright-core';
import path from 'node:path';

const [reportDir, screenshot] = process.argv.slice(2);
if (!reportDir || !screenshot) {
  console.error('usage: node report_test.mjs REPORT_DIR SCREENSHOT.png');
  process.exit(2);
}
const url = 'file://' + path.resolve(reportDir, 'index.html');

let passed = 0, failed = 0;
function check(name, ok, detail = '') {
  if (ok) { passed++; console.log(`ok   ${name}`); }
  else { failed++; console.log(`FAIL ${name} ${detail}`); }
}

const browser = await chromium.launch({
  executablePath: '/usr/bin/chromium',
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
         '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
try {
  const page = await browser.newPage({ viewport: { width: 1600, height: 1000 } });
  const errors = [];
  page.on('console', m => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', e => errors.push(String(e)));
  page.on('request', r => { if (!r.url().startsWith('file:') && !r.url().startsWith('data:')) errors.push('network request: ' + r.url()); });
  await page.goto(url, { waitUntil: 'load' });

  const rows = await page.locator('#results tbody tr').count();
  check('report has rows', rows > 0, `(${rows})`);

  const images = await page.$$eval('img', imgs => imgs.map(i => ({ ok: i.complete && i.naturalWidth > 0, alt: i.alt })));
  const broken = images.filter(i => !i.ok).map(i => i.alt);
  check('every image loaded', images.length > 0 && broken.length === 0, broken.join(', '));

  // Hover swap: the engine image shows the reference while the mouse is over it.
  const first = page.locator('img.swap').first();
  const before = await first.getAttribute('src');
  const other = await first.getAttribute('data-other');
  // (Engine and reference may encode to the same 8-bit PNG when they agree: compare the
  // attributes, and the class the swap sets.)
  const swapped = async () => (await first.getAttribute('src')) === other &&
      (await first.getAttribute('data-other')) === before &&
      (await first.getAttribute('class')).includes('swapped');
  const restored = async () => (await first.getAttribute('src')) === before &&
      !(await first.getAttribute('class')).includes('swapped');
  await first.hover();
  check('hover swaps engine and reference', await swapped());
  await page.mouse.move(0, 0);
  check('leaving restores the engine image', await restored());

  // Key swap: holding S swaps every image, releasing restores.
  await page.keyboard.down('s');
  check('S key swaps', await swapped());
  await page.keyboard.up('s');
  check('releasing S restores', await restored());

  // Name filter.
  const name = await page.locator('#results tbody tr').first().getAttribute('data-name');
  await page.fill('#filter', name);
  const visible = await page.$$eval('#results tbody tr', rs => rs.filter(r => r.style.display !== 'none').map(r => r.dataset.name));
  check('name filter keeps the matching rows only', visible.length >= 1 && visible.every(n => n.includes(name)), JSON.stringify(visible));
  await page.fill('#filter', '');

  // Status filter: "failures" shows exactly the failing rows.
  const failing = await page.$$eval('#results tbody tr', rs => rs.filter(r => r.dataset.group === 'fail').length);
  await page.selectOption('#status', 'fail');
  const shown = await page.$$eval('#results tbody tr', rs => rs.filter(r => r.style.display !== 'none').length);
  check('status filter shows the failures', shown === failing, `(${shown} shown, ${failing} failing)`);
  await page.selectOption('#status', 'all');

  // Failures come first.
  const groups = await page.$$eval('#results tbody tr', rs => rs.map(r => r.dataset.group));
  const order = { fail: 0, warn: 1, pass: 2 };
  check('failures first', groups.every((g, i) => i === 0 || order[groups[i - 1]] <= order[g]));

  // The speed-against-accuracy section: the latest bench's figures, or one line saying how to
  // make them (its charts are images, checked above).
  const bench = await page.$$eval('#bench-provenance, #bench-missing', ps => ps.length);
  check('bench section present', bench === 1, `(${bench} of #bench-provenance, #bench-missing)`);

  await page.screenshot({ path: screenshot, fullPage: false });
  check('no console errors', errors.length === 0, errors.join(' | '));
} finally {
  await browser.close();
}
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
