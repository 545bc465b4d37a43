// Opens a crosscheck report (index.html, from disk, no network) in Debian's headless Chromium
// and checks what a person would: no console errors, every image loaded, engine/reference swap
// on hover and on the S key, the name and status filters, zoom. Then, at 1366x768 and at
// 1920x1080 as the page opens: no horizontal overflow (zoomed or not); the first failing row
// with metrics (the first row when none has) has its cause and metrics inside the viewport and
// before its images, and its images inside the window's width; its heat map's scale label reads
// the row's largest difference, over a map of more than a flat colour. Saves a screenshot at
// each size.
// With --cause TEXT, a row whose cause contains TEXT must have its cause and metrics inside the
// viewport too (a report with a term broken on purpose names that term and light unscrolled).
// Usage: node report_test.mjs REPORT_DIR SCREENSHOT_PREFIX [--cause TEXT]  (writes PREFIX-WxH.png)
import { check, finish, launch } from './checks.mjs';
import path from 'node:path';

const [reportDir, screenshotPrefix, option, expectedCause] = process.argv.slice(2);
if (!reportDir || !screenshotPrefix || (option !== undefined && (option !== '--cause' || !expectedCause))) {
  console.error('usage: node report_test.mjs REPORT_DIR SCREENSHOT_PREFIX [--cause TEXT]');
  process.exit(2);
}
const url = 'file://' + path.resolve(reportDir, 'index.html');
const sizes = [{ width: 1366, height: 768 }, { width: 1920, height: 1080 }];

const browser = await launch();

// Opens the report in a fresh page at `viewport`, collecting console errors and network requests.
async function open(viewport, errors) {
  const page = await browser.newPage({ viewport });
  page.on('console', m => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', e => errors.push(String(e)));
  page.on('request', r => { if (!r.url().startsWith('file:') && !r.url().startsWith('data:')) errors.push('network request: ' + r.url()); });
  await page.goto(url, { waitUntil: 'load' });
  return page;
}

// The page is no wider than the window.
const overflow = page => page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);

async function behaviour(page) {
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

  // Zoom shows the images at 4x their pixels, wrapping rather than widening the page.
  const width = () => first.evaluate(i => i.getBoundingClientRect().width);
  const unzoomed = await width();
  await page.check('#zoom');
  const zoomed = await width();
  check('zoom enlarges the images', zoomed > unzoomed, `(${unzoomed} -> ${zoomed} px)`);
  check('zoomed, no horizontal overflow', (await overflow(page)) <= 0, `(${await overflow(page)} px)`);
  await page.uncheck('#zoom');

  // The speed-against-accuracy section: the latest bench's figures, or one line saying how to
  // make them (its charts are images, checked above).
  const bench = await page.$$eval('#bench-provenance, #bench-missing', ps => ps.length);
  check('bench section present', bench === 1, `(${bench} of #bench-provenance, #bench-missing)`);
  // A bench that records its choices: one row per scene in the cheapest-setting table, and a
  // table naming the numbered points beside every chart.
  if (await page.locator('#bench-cheapest').count()) {
    const choices = await page.locator('#bench-cheapest tbody tr').count();
    const figures = await page.locator('figure.chart-and-points').count();
    const tables = await page.locator('figure.chart-and-points table.bench-points').count();
    check('bench: a cheapest setting per scene, a points table per chart', choices > 0 && figures === choices && tables === figures, `(${choices} scenes, ${figures} charts, ${tables} tables)`);
  }
}

// What a person sees at `size` before touching anything.
async function layout(page, size) {
  const at = `at ${size.width}x${size.height}`;
  check(`${at}: no horizontal overflow`, (await overflow(page)) <= 0, `(${await overflow(page)} px)`);

  // (A failing row without metrics, such as a missing reference, leaves this to the next.)
  const hasFailing = (await page.locator('#results tbody tr[data-group="fail"]:has(.metrics)').count()) > 0;
  if (!hasFailing) console.log(`note ${at}: no failing row with metrics; checking the first row`);
  const row = page.locator(hasFailing ? '#results tbody tr[data-group="fail"]:has(.metrics)' : '#results tbody tr').first();
  const box = async sel => (await row.locator(sel).count()) ? row.locator(sel).first().boundingBox() : null;
  const inside = b => b && b.x >= 0 && b.y >= 0 && b.x + b.width <= size.width && b.y + b.height <= size.height;
  const show = b => b ? `(${Math.round(b.x)}, ${Math.round(b.y)}) ${Math.round(b.width)}x${Math.round(b.height)}` : 'missing';

  const cause = await box('.cause');
  const causeText = (await row.locator('.cause').count()) ? (await row.locator('.cause').innerText()).trim() : '';
  check(`${at}: the cause is in the viewport`, inside(cause) && causeText.length > 0, `${show(cause)} "${causeText}"`);
  if (hasFailing) console.log(`     cause: ${causeText}`);
  const metrics = await box('.metrics');
  check(`${at}: the metrics are in the viewport`, inside(metrics), show(metrics));
  if (expectedCause) {
    const named = page.locator('#results tbody tr').filter({ has: page.locator('.cause', { hasText: expectedCause }) }).first();
    const found = (await named.count()) > 0;
    const [c, m] = found ? [await named.locator('.cause').boundingBox(), await named.locator('.metrics').boundingBox()] : [null, null];
    check(`${at}: the row whose cause names "${expectedCause}" shows it and its metrics in the viewport`, inside(c) && inside(m), `cause ${show(c)}, metrics ${show(m)}`);
  }

  // Reading order: the verdict and its cause come before the images, to their left or above.
  const image = await box('img.im');
  check(`${at}: the cause comes before the images`, cause && image && (cause.x + cause.width <= image.x || cause.y + cause.height <= image.y), `cause ${show(cause)}, image ${show(image)}`);
  const images = await row.locator('img.im').evaluateAll(is => is.map(i => i.getBoundingClientRect().right));
  check(`${at}: the row's images fit the window's width`, images.length > 0 && images.every(r => r <= size.width), JSON.stringify(images));

  // The heat map's scale reads the row's largest difference (3 significant digits), or, for a
  // row with every difference under the fail threshold, a value above it.
  const group = hasFailing ? '[data-group="fail"]' : '';
  const mapRow = page.locator(`#results tbody tr${group}:has(.scale-max)`).first();
  if ((await mapRow.count()) === 0) {
    console.log(`note ${at}: no heat map to check`);
    return;
  }
  const label = Number((await mapRow.locator('.scale-max').innerText()).trim());
  const max = Number(await mapRow.getAttribute('data-max-error'));
  const reads = hasFailing ? Math.abs(label - max) <= 5e-3 * max : label >= max * (1 - 5e-3);
  check(`${at}: the heat map's scale label reads the row's maximum`, reads, `(label ${label}, row max ${max})`);
  if (!hasFailing) return;
  // More than a flat colour: of the map's pixels, drawn to a canvas, those not of its most
  // common colour (the background, no difference) show no one colour in the majority, as a
  // saturated map does.
  const colours = await mapRow.locator('img[alt^="difference"]').evaluate(img => {
    const c = document.createElement('canvas');
    c.width = img.naturalWidth; c.height = img.naturalHeight;
    const g = c.getContext('2d');
    g.drawImage(img, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    const count = new Map();
    for (let i = 0; i < d.length; i += 4) {
      const k = (d[i] << 16) | (d[i + 1] << 8) | d[i + 2];
      count.set(k, (count.get(k) || 0) + 1);
    }
    const n = [...count.values()].sort((a, b) => b - a);
    const rest = n.slice(1).reduce((a, b) => a + b, 0);
    return { colours: n.length, top: rest ? (n[1] || 0) / rest : 1 };
  });
  check(`${at}: the failing heat map is not a flat colour`, colours.colours >= 16 && colours.top < 0.5,
        `(${colours.colours} colours; the most common after the background covers ${(100 * colours.top).toFixed(0)} % of the rest)`);
}

try {
  const errors = [];
  for (const [i, size] of sizes.entries()) {
    const page = await open(size, errors);
    await layout(page, size);
    await page.screenshot({ path: `${screenshotPrefix}-${size.width}x${size.height}.png`, fullPage: false });
    if (i === 0) await behaviour(page);
    await page.close();
  }
  check('no console errors', errors.length === 0, errors.join(' | '));
} finally {
  await browser.close();
}
finish();
