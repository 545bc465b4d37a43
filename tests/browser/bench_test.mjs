// Opens a bench page (index.html of `crosscheck bench`, from disk, no network) in Debian's
// headless Chromium and checks what a reader needs of it: no console errors, the table of each
// scene's cheapest setting within its tolerance, and for every chart its table naming each
// numbered point, with the stated setting and (when the scene has one) the cheapest marked, the
// tolerance's line in the chart's key, and no horizontal overflow at 1366x768. Saves a screenshot.
// Usage: node bench_test.mjs BENCH_DIR SCREENSHOT_PREFIX  (writes PREFIX-1366x768.png)
import { check, finish, launch } from './checks.mjs';
import path from 'node:path';

const [benchDir, screenshotPrefix] = process.argv.slice(2);
if (!benchDir || !screenshotPrefix) {
  console.error('usage: node bench_test.mjs BENCH_DIR SCREENSHOT_PREFIX');
  process.exit(2);
}
const url = 'file://' + path.resolve(benchDir, 'index.html');

const browser = await launch();
const size = { width: 1366, height: 768 };
const page = await browser.newPage({ viewport: size });
const errors = [];
page.on('console', m => { if (m.type() === 'error') errors.push(m.text()); });
page.on('pageerror', e => errors.push(String(e)));
page.on('request', r => { if (!r.url().startsWith('file:') && !r.url().startsWith('data:')) errors.push('network request: ' + r.url()); });
await page.goto(url, { waitUntil: 'load' });

const choices = await page.locator('#bench-cheapest tbody tr').count();
check('the cheapest-setting table has a row per scene', choices > 0, `(${choices})`);
const charts = page.locator('.chart-and-points');
const n = await charts.count();
check('one chart and points table per scene', n === choices, `(${n} charts, ${choices} scenes)`);
for (let i = 0; i < n; i++) {
  const c = charts.nth(i);
  const scene = await c.locator('table.bench-points').getAttribute('data-scene');
  const rows = await c.locator('table.bench-points tbody tr').count();
  const numbers = await c.locator('table.bench-points tbody tr td:first-child').allInnerTexts();
  check(`${scene}: its points are numbered 1..${rows}`, rows > 0 && numbers.every((t, k) => t === String(k + 1)), numbers.join(','));
  const svgText = await c.locator('svg').first().evaluate(s => s.textContent);
  // gnuplot writes each point's number as a text element: every row's number is in the chart.
  const labels = await c.locator('svg text').allTextContents();
  const missing = numbers.filter(t => !labels.some(l => l.trim() === t));
  check(`${scene}: every numbered point is labelled in the chart`, missing.length === 0, missing.join(','));
  const stated = await c.locator('table.bench-points tbody tr:has-text("(stated)")').count();
  check(`${scene}: the stated setting is one row`, stated === 1, `(${stated})`);
  const verdict = await page.locator('#bench-cheapest tbody tr').nth(i).getAttribute('data-verdict');
  const cheapest = await c.locator('table.bench-points tbody tr.cheapest').count();
  const expectCheapest = verdict === 'none within' || verdict === 'no tolerance' ? 0 : 1;
  check(`${scene}: the cheapest within the tolerance is marked (${verdict})`, cheapest === expectCheapest, `(${cheapest})`);
  if (verdict !== 'no tolerance') {
    check(`${scene}: the tolerance is drawn`, svgText.includes('tolerance ('), '');
  }
  if (cheapest) check(`${scene}: the cheapest is in the chart's key`, svgText.includes('cheapest within'));
}
const overflow = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
check('no horizontal overflow at 1366x768', overflow <= 0, `(${overflow} px)`);
await page.screenshot({ path: `${screenshotPrefix}-${size.width}x${size.height}.png`, fullPage: true });
check('no console errors or network requests', errors.length === 0, errors.join('; '));
await browser.close();
finish();
