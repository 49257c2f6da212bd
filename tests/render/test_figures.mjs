// Render tests without a browser (node's test runner): every figure of each kind of output folder is a valid
// PNG and SVG of sensible size, and a plotted series equals the time series it was drawn from.
//   node --test test_figures.mjs   with LGSIM_RENDER_OUT set to the fixture's folder (make_outputs.sh)
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';

const OUT = process.env.LGSIM_RENDER_OUT;
assert.ok(OUT, 'LGSIM_RENDER_OUT is not set');

const RUN = ['mu_slip', 'speeds', 'slip', 'brake_torque', 'gear_loads'];
const EXPECTED = {
  run_reduced: RUN,
  run_multibody: [...RUN, 'struts_pitch'],
  compare: ['paper_mixed_runway', 'ice_to_dry'].flatMap((s) => ['speed', 'slip', 'brake_torque'].map((f) => `compare_${s}_${f}`)),
  tune: ['convergence'],
  tune_algorithms: ['algorithms'],
};

function checkPng(file) {
  const b = fs.readFileSync(file);
  assert.ok(b.subarray(0, 8).equals(Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a])), `${file}: PNG signature`);
  assert.equal(b.toString('latin1', 12, 16), 'IHDR', `${file}: IHDR first`);
  assert.equal(b.readUInt32BE(16), 960, `${file}: width`);
  assert.equal(b.readUInt32BE(20), 520, `${file}: height`);
  assert.equal(b.toString('latin1', b.length - 8, b.length - 4), 'IEND', `${file}: IEND last`);
  assert.ok(b.length > 15000 && b.length < 1500000, `${file}: ${b.length} bytes`);
}

function checkSvg(file) {
  const s = fs.readFileSync(file, 'utf8');
  assert.match(s, /<svg[^>]*viewBox="0 0 960 520"/, `${file}: svg root with the figure's view box`);
  assert.equal((s.match(/<svg\b/g) || []).length, (s.match(/<\/svg>/g) || []).length, `${file}: closed`);
  assert.ok(s.trimEnd().endsWith('</svg>'), `${file}: ends with </svg>`);
  const paths = (s.match(/<path\b/g) || []).length;
  assert.ok(paths >= 5, `${file}: ${paths} paths`);
  assert.ok(s.length > 8000 && s.length < 3e6, `${file}: ${s.length} bytes`);
  assert.doesNotMatch(s, /(src|href)="https?:/, `${file}: no external reference`);
}

for (const [folder, names] of Object.entries(EXPECTED)) {
  test(`figures of ${folder}`, () => {
    for (const n of names) {
      checkPng(path.join(OUT, folder, `${n}.png`));
      checkSvg(path.join(OUT, folder, `${n}.svg`));
    }
    assert.ok(fs.statSync(path.join(OUT, folder, 'report.html')).size > 50000, 'report.html written');
  });
}

test('compare folder holds each run', () => {
  for (const s of ['paper_mixed_runway', 'ice_to_dry'])
    for (const c of ['adrc', 'pbm', 'oracle']) {
      const d = path.join(OUT, 'compare', `${s}__${c}`);
      const summary = JSON.parse(fs.readFileSync(path.join(d, 'summary.json'), 'utf8'));
      assert.equal(summary.scenario, s);
      assert.equal(summary.controller, c);
      assert.ok(fs.statSync(path.join(d, 'timeseries.csv')).size > 10000);
    }
});

function readCsv(file) {
  const lines = fs.readFileSync(file, 'utf8').trim().split('\n');
  const header = lines[0].split(',');
  const rows = lines.slice(1).map((l) => l.split(','));
  const col = (name) => { const j = header.indexOf(name); assert.ok(j >= 0, name); return rows.map((r) => Number(r[j])); };
  return { col, n: rows.length };
}

// gnuplot's `set table` output: one block per curve, "x y type" lines.
function readTable(file) {
  const curves = [];
  let cur = null;
  for (const line of fs.readFileSync(file, 'utf8').split('\n')) {
    if (/^# Curve \d+ of/.test(line)) { cur = []; curves.push(cur); continue; }
    if (!cur || line.startsWith('#') || !line.trim()) continue;
    const [x, y] = line.trim().split(/\s+/).map(Number);
    cur.push([x, y]);
  }
  return curves;
}

test('the speed figure plots v and omega r of timeseries.csv', () => {
  const dir = path.join(OUT, 'run_multibody');
  const ts = readCsv(path.join(dir, 'timeseries.csv'));
  const r = JSON.parse(fs.readFileSync(path.join(dir, 'drawing.json'), 'utf8')).wheel_radius_main_m;
  const [v, wr] = readTable(path.join(OUT, 'tables', 'speeds.tab'));
  const t = ts.col('t_s'), vs = ts.col('v_mps'), w = ts.col('wheel_omega_radps');
  assert.equal(v.length, ts.n, 'one plotted point per row (v)');
  assert.equal(wr.length, ts.n, 'one plotted point per row (omega r)');
  const close = (a, b) => Math.abs(a - b) <= 1e-5 * Math.max(1, Math.abs(b));
  for (let i = 0; i < ts.n; ++i) {
    assert.ok(close(v[i][0], t[i]) && close(v[i][1], vs[i]), `row ${i}: v ${v[i]} vs ${t[i]}, ${vs[i]}`);
    assert.ok(close(wr[i][0], t[i]) && close(wr[i][1], w[i] * r), `row ${i}: omega r ${wr[i]} vs ${w[i] * r}`);
  }
  // and omega r is not v: the plotted wheel speed shows the slip
  const gap = Math.max(...v.map((p, i) => p[1] - wr[i][1]));
  assert.ok(gap > 1.0, `largest v - omega r ${gap} m/s`);
});
