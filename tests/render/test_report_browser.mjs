// The reports in headless Chromium (Debian's /usr/bin/chromium, driven by playwright-core from the build
// tree's npm install): no console error, no network request, the charts and the side view drew, the time
// slider changes the side view, play moves it; a screenshot of each report is kept as a test artifact.
//   node --test test_report_browser.mjs
// with LGSIM_RENDER_OUT (the fixture's folder), LGSIM_WEB_MODULES (build/web/node_modules) and
// LGSIM_ARTIFACTS (where the screenshots go). Exits 77 (skipped) when chromium is absent.
import { test, after, before } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { createRequire } from 'node:module';
import { pathToFileURL } from 'node:url';

const CHROMIUM = process.env.LGSIM_CHROMIUM || '/usr/bin/chromium';
if (!fs.existsSync(CHROMIUM)) {
  console.log(`SKIP: ${CHROMIUM} not found (scripts/install_deps.sh installs Debian's chromium)`);
  process.exit(77);
}
const OUT = process.env.LGSIM_RENDER_OUT;
const ARTIFACTS = process.env.LGSIM_ARTIFACTS;
const require = createRequire(path.join(process.env.LGSIM_WEB_MODULES, 'x.js'));
const { chromium } = require('playwright-core');

let context;
let profile;
before(async () => {
  profile = fs.mkdtempSync(path.join(os.tmpdir(), 'lgsim-chromium-'));  // a new, empty profile
  context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM,
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync'],
    viewport: { width: 1280, height: 900 },
    offline: true,
  });
});
after(async () => {
  if (context) await context.close();
  fs.rmSync(profile, { recursive: true, force: true });
});

// Opens a report; collects console errors, page errors and every request other than the page itself.
async function open(folder) {
  const url = pathToFileURL(path.join(OUT, folder, 'report.html')).href;
  const page = await context.newPage();
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console ${m.type()}: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.on('request', (r) => { if (r.url() !== url) problems.push(`request: ${r.url()}`); });
  page.on('requestfailed', (r) => { if (r.url() !== url) problems.push(`request failed: ${r.url()}`); });
  await page.goto(url, { waitUntil: 'load' });
  await page.waitForFunction(() => window.lgsimReport !== undefined, null, { timeout: 10000 });
  return { page, problems };
}

// Pixels of a canvas that differ from its most common colour (a blank canvas has none).
const inkOf = (page, selector) => page.$$eval(selector, (canvases) => canvases.map((c) => {
  const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  const counts = new Map();
  for (let i = 0; i < d.length; i += 16) {
    const k = (d[i] << 24) | (d[i + 1] << 16) | (d[i + 2] << 8) | d[i + 3];
    counts.set(k, (counts.get(k) || 0) + 1);
  }
  const top = Math.max(...counts.values());
  return { ink: d.length / 16 - top, colours: counts.size };
}));

async function checkCharts(page, minCharts) {
  const n = await page.evaluate(() => window.lgsimReport.charts());
  assert.ok(n >= minCharts, `${n} charts, expected at least ${minCharts}`);
  const plots = await inkOf(page, '.uplot canvas');
  assert.ok(plots.length >= minCharts, `${plots.length} chart canvases`);
  for (const p of plots) assert.ok(p.ink > 500 && p.colours > 3, `a blank chart: ${JSON.stringify(p)}`);
}

async function checkFigures(page, expected) {
  const figs = await page.$$eval('figure.fig svg', (svgs) => svgs.map((s) => ({
    paths: s.querySelectorAll('path').length, w: s.getBoundingClientRect().width })));
  assert.equal(figs.length, expected, 'inlined SVG figures');
  for (const f of figs) assert.ok(f.paths >= 5 && f.w > 300, `figure ${JSON.stringify(f)}`);
}

async function checkSideView(page) {
  const [before] = await inkOf(page, '#sideview');
  assert.ok(before.ink > 5000 && before.colours > 8, `side view drew: ${JSON.stringify(before)}`);
  const a = await page.evaluate(() => document.getElementById('sideview').toDataURL());
  const readout = () => page.evaluate(() => document.getElementById('time-label').textContent);
  const t0 = await readout();
  // move the slider to the middle, as a user would (input event)
  await page.$eval('#time-slider', (s) => { s.value = String(Number(s.max) / 2); s.dispatchEvent(new Event('input')); });
  const b = await page.evaluate(() => document.getElementById('sideview').toDataURL());
  assert.notEqual(a, b, 'the side view changed with the slider');
  assert.notEqual(await readout(), t0, 'the time label changed with the slider');
  // play for a moment: the slider moves by itself
  const v0 = Number(await page.$eval('#time-slider', (s) => s.value));
  await page.click('#play');
  await page.waitForTimeout(600);
  await page.click('#play');
  const v1 = Number(await page.$eval('#time-slider', (s) => s.value));
  assert.ok(v1 > v0, `play advanced the slider (${v0} -> ${v1})`);
}

async function shoot(page, name) {
  fs.mkdirSync(ARTIFACTS, { recursive: true });
  await page.$eval('#time-slider', (s) => { s.value = String(Number(s.max) * 0.3); s.dispatchEvent(new Event('input')); });
  await page.screenshot({ path: path.join(ARTIFACTS, `report_${name}.png`), fullPage: false });
}

for (const [folder, figures, charts] of [['run_reduced', 5, 4], ['run_multibody', 6, 5]]) {
  test(`report of ${folder}`, async () => {
    const { page, problems } = await open(folder);
    await checkCharts(page, charts);
    await checkFigures(page, figures);
    await checkSideView(page);
    await page.evaluate(() => document.getElementById('sideview-section').scrollIntoView());
    await shoot(page, folder);
    assert.deepEqual(problems, []);
    await page.close();
  });
}

test('report of a compare folder: controllers overlaid, scenario switch', async () => {
  const { page, problems } = await open('compare');
  await checkCharts(page, 4);
  const series = await page.$$eval('.uplot', (u) => u.map((x) => x.querySelectorAll('.u-legend .u-series').length));
  for (const s of series) assert.equal(s, 1 + 3, 'time and three controllers in each overlay');
  await checkFigures(page, 6);
  await checkSideView(page);
  await page.selectOption('#scenario-select', '1');
  await checkCharts(page, 4);
  await page.selectOption('#controller-select', { label: 'pbm' });
  await checkSideView(page);
  await shoot(page, 'compare');
  assert.deepEqual(problems, []);
  await page.close();
});

for (const folder of ['tune', 'tune_algorithms']) {
  test(`report of ${folder}`, async () => {
    const { page, problems } = await open(folder);
    await checkCharts(page, 1);
    await checkFigures(page, 1);
    assert.equal(await page.$eval('#sideview-section', (s) => getComputedStyle(s).display), 'none');
    await page.screenshot({ path: path.join(ARTIFACTS, `report_${folder}.png`) });
    assert.deepEqual(problems, []);
    await page.close();
  });
}
