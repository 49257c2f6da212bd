// lgsim report: the page's behaviour, inlined into report.html by render/report.cpp.
// Reads the data block (#lgsim-data), draws the summary table, the zoomable time plots (uPlot) and the
// animated side view (canvas) of a run. window.lgsimReport is the hook the browser test uses.
(function () {
  'use strict';
  const D = JSON.parse(document.getElementById('lgsim-data').textContent);
  const el = (tag, attrs, text) => {
    const e = document.createElement(tag);
    for (const k in attrs || {}) e.setAttribute(k, attrs[k]);
    if (text !== undefined) e.textContent = text;
    return e;
  };
  const PALETTE = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#8c564b', '#e377c2', '#17becf', '#7f7f7f'];
  const RUNWAY_COLOURS = { dry: '#6b6b6b', wet: '#3b78c9', ice: '#b9e3f5', custom: '#b08f4f' };

  // ---- summary tables --------------------------------------------------------------------------------
  function fmt(v) {
    if (v === null || v === undefined) return 'n/a';
    if (typeof v === 'number') return Number.isInteger(v) ? String(v) : (Math.abs(v) >= 1e4 || Math.abs(v) < 1e-3 && v !== 0 ? v.toExponential(3) : v.toPrecision(4));
    if (typeof v === 'boolean') return v ? 'yes' : 'no';
    if (Array.isArray(v)) return v.map(fmt).join(', ');
    if (typeof v === 'object') return Object.keys(v).map((k) => k + ' ' + fmt(v[k])).join(', ');
    return String(v);
  }
  function keyValueTable(obj, skip) {
    const t = el('table', { class: 'summary' });
    for (const k of Object.keys(obj)) {
      if (skip && skip.includes(k)) continue;
      const tr = el('tr');
      tr.appendChild(el('th', {}, k));
      tr.appendChild(el('td', { class: typeof obj[k] === 'number' ? 'num' : '' }, fmt(obj[k])));
      t.appendChild(tr);
    }
    return t;
  }
  function csvTable(tab) {
    const t = el('table', { class: 'summary' });
    const hr = el('tr');
    for (const h of tab.header) hr.appendChild(el('th', {}, h));
    t.appendChild(hr);
    for (const row of tab.rows) {
      const tr = el('tr');
      row.forEach((c, j) => tr.appendChild(el('td', { class: j >= 2 ? 'num' : '' }, c)));
      t.appendChild(tr);
    }
    return t;
  }

  // ---- time plots (uPlot) ----------------------------------------------------------------------------
  const charts = [];
  function chart(parent, title, xs, series, yLabel, yRange, yDistr) {
    const box = el('div', { class: 'chart' });
    parent.appendChild(box);
    if (typeof uPlot === 'undefined') {
      box.appendChild(el('p', { class: 'note' }, title + ': the chart library was not bundled at build time.'));
      return null;
    }
    const opts = {
      title: title,
      width: Math.max(480, Math.min(1150, parent.clientWidth || 1100)),
      height: 260,
      scales: { x: { time: false }, y: yRange ? { range: yRange } : (yDistr ? { distr: yDistr } : { auto: true }) },
      series: [{ label: 't [s]' }].concat(series.map((s, i) => ({
        label: s.label, stroke: s.color || PALETTE[i % PALETTE.length], width: s.width || 1.5, dash: s.dash,
        fill: s.fill, spanGaps: false,
      }))),
      axes: [{ label: xs.label || 't [s]' }, { label: yLabel }],
      cursor: { sync: { key: 'lgsim-' + (xs.syncKey || 't') } },
      legend: { live: true },
    };
    const u = new uPlot(opts, [xs.values].concat(series.map((s) => s.values)), box);
    charts.push(u);
    return u;
  }
  const col = (run, name) => run.cols[name];
  const has = (run, name) => Array.isArray(run.cols[name]);
  const scaled = (a, k) => a.map((v) => (v === null ? null : v * k));

  function runCharts(parent, run) {
    const t = { values: col(run, 't_s') };
    const r = run.drawing.wheel_radius_main_m;
    chart(parent, 'Aircraft speed and braked-wheel speed (omega r)', t, [
      { label: 'aircraft v [m/s]', values: col(run, 'v_mps'), color: '#1b1b1b', width: 2 },
      { label: 'wheel omega r [m/s]', values: scaled(col(run, 'wheel_omega_radps'), r), color: '#e7298a' },
    ], 'm/s');
    const n = t.values.length;
    chart(parent, 'Braked-wheel slip (band 0.08-0.12 dashed)', t, [
      { label: 'slip', values: col(run, 'slip'), color: '#1f77b4' },
      { label: 'band low', values: new Array(n).fill(0.08), color: '#2ca02c', dash: [6, 4], width: 1 },
      { label: 'band high', values: new Array(n).fill(0.12), color: '#2ca02c', dash: [6, 4], width: 1 },
    ], 'slip [-]', [0, 0.5]);
    chart(parent, 'Brake pressure and torque', t, [
      { label: 'command [MPa]', values: scaled(col(run, 'command_pressure_Pa'), 1e-6), color: '#999999' },
      { label: 'actuator [MPa]', values: scaled(col(run, 'brake_pressure_Pa'), 1e-6), color: '#d62728', width: 2 },
      { label: 'torque [kN m]', values: scaled(col(run, 'brake_torque_Nm'), 1e-3), color: '#ff7f0e' },
    ], 'MPa, kN m');
    chart(parent, 'Vertical gear loads', t, [
      { label: 'main, per wheel [kN]', values: scaled(col(run, 'Fz_main_N'), 1e-3), color: '#1b9e77', width: 2 },
      { label: 'nose [kN]', values: scaled(col(run, 'Fz_nose_N'), 1e-3), color: '#7570b3', width: 2 },
    ], 'kN');
    if (has(run, 'strut_stroke_main_m')) {
      chart(parent, 'Strut strokes and pitch (multibody)', t, [
        { label: 'main stroke [mm]', values: scaled(col(run, 'strut_stroke_main_m'), 1e3), color: '#1b9e77' },
        { label: 'nose stroke [mm]', values: scaled(col(run, 'strut_stroke_nose_m'), 1e3), color: '#7570b3' },
        { label: 'pitch [deg x 100]', values: scaled(col(run, 'pitch_deg'), 100), color: '#e6ab02' },
      ], 'mm, deg x 100');
    }
  }

  // Runs of one scenario on one time axis (uPlot.join pads the shorter ones with nulls).
  function overlay(parent, runs, title, yLabel, valueOf, yRange) {
    if (typeof uPlot === 'undefined') return chart(parent, title, { values: [] }, [], yLabel);
    const joined = uPlot.join(runs.map((r) => [col(r, 't_s'), valueOf(r)]));
    const series = runs.map((r, i) => ({ label: r.label, values: joined[i + 1], color: PALETTE[i % PALETTE.length] }));
    return chart(parent, title, { values: joined[0] }, series, yLabel, yRange);
  }

  function compareCharts(parent, runs) {
    overlay(parent, runs, 'Aircraft speed', 'v [m/s]', (r) => col(r, 'v_mps'));
    overlay(parent, runs, 'Braked-wheel slip', 'slip [-]', (r) => col(r, 'slip'), [0, 0.5]);
    overlay(parent, runs, 'Brake torque', 'kN m', (r) => scaled(col(r, 'brake_torque_Nm'), 1e-3));
    overlay(parent, runs, 'Nose-gear load', 'kN', (r) => scaled(col(r, 'Fz_nose_N'), 1e-3));
  }

  function tuneCharts(parent) {
    const tab = (t) => {
      const cols = {};
      t.header.forEach((h, j) => { cols[h] = t.rows.map((r) => Number(r[j])); });
      return cols;
    };
    if (D.convergence) {
      const c = tab(D.convergence);
      chart(parent, 'PSO convergence', { values: c.iteration, label: 'iteration', syncKey: 'it' }, [
        { label: 'swarm mean', values: c.mean, color: '#999999', dash: [5, 4] },
        { label: 'swarm best', values: c.best, color: '#66a61e' },
        { label: 'global best', values: c.global_best, color: '#1b1b1b', width: 2.5 },
      ], 'fitness', null, 3);
    }
    if (D.algorithms) {
      const c = tab(D.algorithms);
      chart(parent, 'Standard and improved PSO over seeds (mean, +-1 std dashed)', { values: c.iteration, label: 'iteration', syncKey: 'it' }, [
        { label: 'standard mean', values: c.standard_mean, color: '#d95f02', width: 2.5 },
        { label: 'standard +std', values: c.standard_mean.map((m, i) => m + c.standard_std[i]), color: '#d95f02', dash: [4, 4], width: 1 },
        { label: 'standard -std', values: c.standard_mean.map((m, i) => m - c.standard_std[i]), color: '#d95f02', dash: [4, 4], width: 1 },
        { label: 'improved mean', values: c.improved_mean, color: '#1f78b4', width: 2.5 },
        { label: 'improved +std', values: c.improved_mean.map((m, i) => m + c.improved_std[i]), color: '#1f78b4', dash: [4, 4], width: 1 },
        { label: 'improved -std', values: c.improved_mean.map((m, i) => m - c.improved_std[i]), color: '#1f78b4', dash: [4, 4], width: 1 },
      ], 'fitness', null, 3);
    }
  }

  // ---- the side view ---------------------------------------------------------------------------------
  // World: X along the runway [m] (the aircraft moves to +X), Y up from the runway [m]. Body frame: forward,
  // up, rotated by the pitch (nose-up positive) about the CG. Each strut slides along the body's vertical
  // axis (as in the multibody model); a rigid gear (reduced model) keeps a fixed leg and no pitch.
  class SideView {
    constructor(canvas, run) {
      this.canvas = canvas;
      this.ctx = canvas.getContext('2d');
      this.setRun(run);
    }
    setRun(run) {
      this.run = run;
      const d = run.drawing;
      this.d = d;
      this.n = col(run, 't_s').length;
      this.multibody = has(run, 'strut_stroke_main_m') && has(run, 'pitch_deg') && has(run, 'cg_height_m');
      // Leg lengths (CG to wheel centre along the body's vertical at zero stroke) from the last sample, when
      // the aircraft rolls slowly on its wheels: wheel centre height = r there.
      const last = this.n - 1;
      const legLength = (bx, r, strokeCol) => {
        if (!this.multibody) return d.cg_height_m - r;
        const th = this.value('pitch_deg', last) * Math.PI / 180;
        const h = this.value('cg_height_m', last);
        return this.value(strokeCol, last) + (h + bx * Math.sin(th) - r) / Math.cos(th);
      };
      this.legs = [
        { name: 'main', bx: -d.main_gear_aft_m, r: d.wheel_radius_main_m, stroke: 'strut_stroke_main_m',
          smax: d.stroke_max_main_m, load: 'Fz_main_N' },
        { name: 'nose', bx: d.nose_gear_ahead_m, r: d.wheel_radius_nose_m, stroke: 'strut_stroke_nose_m',
          smax: d.stroke_max_nose_m, load: 'Fz_nose_N' },
      ];
      for (const g of this.legs) g.L = legLength(g.bx, g.r, g.stroke);
      this.frames = 0;
    }
    value(name, f) {
      const a = this.run.cols[name];
      if (!a) return 0;
      const i = Math.max(0, Math.min(this.n - 1, Math.floor(f)));
      const j = Math.min(this.n - 1, i + 1);
      const w = Math.max(0, Math.min(1, f - i));
      const ai = a[i] === null ? 0 : a[i], aj = a[j] === null ? ai : a[j];
      return ai + (aj - ai) * w;
    }
    runwayAt(f) {
      const a = this.run.cols.runway;
      return a ? a[Math.max(0, Math.min(this.n - 1, Math.round(f)))] : 'dry';
    }
    draw(f) {
      const c = this.ctx, W = this.canvas.width, H = this.canvas.height, d = this.d;
      const scale = W / 15.0;            // pixels per metre: 15 m of runway in view
      const x = this.value('x_m', f);
      const groundY = H - 60;
      const X = (wx) => W * 0.5 + (wx - x) * scale;
      const Y = (wy) => groundY - wy * scale;
      const th = this.multibody ? this.value('pitch_deg', f) * Math.PI / 180 : 0;
      const hcg = this.multibody ? this.value('cg_height_m', f) : d.cg_height_m;
      const body = (bx, by) => [x + bx * Math.cos(th) - by * Math.sin(th), hcg + bx * Math.sin(th) + by * Math.cos(th)];
      c.clearRect(0, 0, W, H);
      // sky
      c.fillStyle = '#eef4fb';
      c.fillRect(0, 0, W, groundY);
      // runway, coloured by condition: by distance from the segments, by time from the `runway` column
      const x0 = x - 9, x1 = x + 9;
      const segs = d.runway_segments || [];
      if (!d.runway_by_time && segs.length) {
        for (let i = 0; i < segs.length; ++i) {
          const a = Math.max(segs[i].from, x0), b = Math.min(i + 1 < segs.length ? segs[i + 1].from : 1e9, x1);
          if (b <= a) continue;
          c.fillStyle = RUNWAY_COLOURS[segs[i].condition] || RUNWAY_COLOURS.custom;
          c.fillRect(X(a), groundY, (b - a) * scale + 1, 26);
        }
      } else {
        c.fillStyle = RUNWAY_COLOURS[this.runwayAt(f)] || RUNWAY_COLOURS.custom;
        c.fillRect(0, groundY, W, 26);
      }
      c.fillStyle = '#d8d2c4';
      c.fillRect(0, groundY + 26, W, H - groundY - 26);
      // distance marks every 2 m, labelled every 10 m: the runway moves under the aircraft
      c.strokeStyle = '#ffffff';
      c.lineWidth = 3;
      c.fillStyle = '#333';
      c.font = '12px DejaVu Sans, sans-serif';
      for (let m = Math.ceil(x0 / 2) * 2; m <= x1; m += 2) {
        c.beginPath(); c.moveTo(X(m), groundY + 12); c.lineTo(X(m) + 0.8 * scale, groundY + 12); c.stroke();
        if (m % 10 === 0) c.fillText(m + ' m', X(m), groundY + 44);
      }
      // fuselage (body frame outline, metres)
      const outline = [[-6.8, 0.0], [-6.8, 2.1], [-6.0, 2.1], [-4.8, 0.75], [2.0, 0.8], [4.6, 0.55], [6.6, 0.05],
        [4.6, -0.35], [2.0, -0.45], [-4.5, -0.45], [-6.8, 0.0]];
      c.beginPath();
      outline.forEach((p, i) => { const [wx, wy] = body(p[0], p[1]); if (i) c.lineTo(X(wx), Y(wy)); else c.moveTo(X(wx), Y(wy)); });
      c.closePath();
      c.fillStyle = '#c9ced6'; c.fill();
      c.strokeStyle = '#4a4f57'; c.lineWidth = 2; c.stroke();
      // canopy
      c.beginPath();
      [[2.2, 0.8], [3.2, 1.25], [4.3, 0.65]].forEach((p, i) => { const [wx, wy] = body(p[0], p[1]); if (i) c.lineTo(X(wx), Y(wy)); else c.moveTo(X(wx), Y(wy)); });
      c.closePath(); c.fillStyle = '#7fa7c9'; c.fill();
      // CG mark
      const [cgx, cgy] = body(0, 0);
      c.beginPath(); c.arc(X(cgx), Y(cgy), 6, 0, 2 * Math.PI); c.fillStyle = '#222'; c.fill();
      // gear legs, wheels, loads
      const angleMain = has(this.run, 'wheel_angle_rad') ? this.value('wheel_angle_rad', f) : 0;
      for (const g of this.legs) {
        const s = this.multibody ? this.value(g.stroke, f) : 0;
        const [tx, ty] = body(g.bx, -0.2);                        // strut top, inside the fuselage
        const sleeveEnd = -(g.L - g.smax - 0.08);                 // the outer cylinder's lower end (body y)
        const [sx, sy] = body(g.bx, sleeveEnd);
        const [wx, wy] = body(g.bx, -(g.L - s));                  // wheel centre
        c.lineCap = 'round';
        c.strokeStyle = '#b8bcc2'; c.lineWidth = 7;               // piston (slides into the sleeve)
        c.beginPath(); c.moveTo(X(wx), Y(wy)); c.lineTo(X(sx), Y(sy)); c.stroke();
        c.strokeStyle = '#3d4148'; c.lineWidth = 13;              // sleeve
        c.beginPath(); c.moveTo(X(tx), Y(ty)); c.lineTo(X(sx), Y(sy)); c.stroke();
        // wheel: tyre, hub, spokes turned by the wheel's angle (main: integral of omega; nose: rolling x / r)
        const phi = g.name === 'main' ? angleMain : x / g.r;
        const R = g.r * scale;
        c.beginPath(); c.arc(X(wx), Y(wy), R, 0, 2 * Math.PI); c.fillStyle = '#222'; c.fill();
        c.beginPath(); c.arc(X(wx), Y(wy), R * 0.62, 0, 2 * Math.PI); c.fillStyle = '#9aa0a8'; c.fill();
        c.strokeStyle = '#f2f2f2'; c.lineWidth = 3;
        for (let k = 0; k < 3; ++k) {
          const a = phi + k * 2 * Math.PI / 3;                     // canvas y points down: +angle turns clockwise
          c.beginPath(); c.moveTo(X(wx), Y(wy)); c.lineTo(X(wx) + R * 0.6 * Math.cos(a), Y(wy) + R * 0.6 * Math.sin(a)); c.stroke();
        }
        c.beginPath(); c.arc(X(wx) + R * 0.82 * Math.cos(phi), Y(wy) + R * 0.82 * Math.sin(phi), 4, 0, 2 * Math.PI);
        c.fillStyle = '#ffcc00'; c.fill();                         // the mark on the tyre
        if (g.name === 'main') {
          // where the mark would be if the wheel rolled freely (angle x / r): the gap between the two is the slip
          const free = x / g.r;
          c.strokeStyle = 'rgba(0, 160, 0, 0.9)'; c.lineWidth = 2;
          c.beginPath(); c.moveTo(X(wx), Y(wy)); c.lineTo(X(wx) + R * 0.95 * Math.cos(free), Y(wy) + R * 0.95 * Math.sin(free)); c.stroke();
        }
        // vertical load as an arrow up from the contact point, 1 m per 50 kN
        const F = this.value(g.load, f);
        const len = Math.max(0, F) / 50e3 * scale;
        const ax = X(wx), ay = groundY;
        c.strokeStyle = 'rgba(214, 39, 40, 0.9)'; c.fillStyle = 'rgba(214, 39, 40, 0.9)'; c.lineWidth = 4;
        c.beginPath(); c.moveTo(ax + 18, ay); c.lineTo(ax + 18, ay - len); c.stroke();
        c.beginPath(); c.moveTo(ax + 18, ay - len - 12); c.lineTo(ax + 11, ay - len + 2); c.lineTo(ax + 25, ay - len + 2); c.closePath(); c.fill();
        c.fillStyle = '#8b0000'; c.font = 'bold 13px DejaVu Sans, sans-serif';
        c.fillText((g.name === 'main' ? 'main/wheel ' : 'nose ') + (F / 1e3).toFixed(1) + ' kN', ax + 28, ay - len - 2);
        if (this.multibody) {
          c.fillStyle = '#333'; c.font = '12px DejaVu Sans, sans-serif';
          c.textAlign = 'right';
          c.fillText(g.name + ' stroke ' + (s * 1e3).toFixed(0) + ' mm', X(tx) - 12, Y(ty) + 34);
          c.textAlign = 'left';
        }
      }
      // readout
      const v = this.value('v_mps', f), slip = this.value('slip', f);
      const wr = this.value('wheel_omega_radps', f) * d.wheel_radius_main_m;
      c.fillStyle = '#111'; c.font = '14px DejaVu Sans, sans-serif';
      const lines = ['t ' + this.value('t_s', f).toFixed(2) + ' s    x ' + x.toFixed(1) + ' m    runway ' + this.runwayAt(f),
        'v ' + v.toFixed(2) + ' m/s    omega r ' + wr.toFixed(2) + ' m/s    slip ' + slip.toFixed(3),
        'brake ' + (this.value('brake_pressure_Pa', f) / 1e6).toFixed(2) + ' MPa    ' + (this.multibody ? 'pitch ' + this.value('pitch_deg', f).toFixed(2) + ' deg' : 'rigid gear (reduced model)')];
      c.fillStyle = 'rgba(255, 255, 255, 0.85)';
      c.fillRect(8, 6, 470, 62);
      c.fillStyle = '#111';
      lines.forEach((s2, i) => c.fillText(s2, 14, 22 + 18 * i));
      c.font = '12px DejaVu Sans, sans-serif'; c.fillStyle = '#555';
      c.fillText('yellow: mark on the tyre; green: where it would be rolling freely; red: vertical loads', 14, H - 8);
      this.frames += 1;
    }
  }

  // ---- page assembly -------------------------------------------------------------------------------
  const summaryBox = document.getElementById('summary-table');
  const chartsBox = document.getElementById('charts');
  const controlsBox = document.getElementById('sideview-controls');
  const slider = document.getElementById('time-slider');
  const label = document.getElementById('time-label');
  const playButton = document.getElementById('play');
  const speedSelect = document.getElementById('play-speed');
  let view = null, playing = false, lastStamp = null;

  function setFrame(f) {
    if (!view) return;
    slider.value = String(f);
    view.draw(f);
    label.textContent = 't = ' + view.value('t_s', f).toFixed(2) + ' s';
  }
  function startView(run) {
    const canvas = document.getElementById('sideview');
    if (!view) view = new SideView(canvas, run); else view.setRun(run);
    slider.max = String(view.n - 1);
    const ts = run.drawing.runway_by_time ? 'runway switched by time' : 'runway laid out by distance';
    document.getElementById('sideview-note').textContent = (view.multibody
      ? 'Multibody model: fuselage pitch, strut strokes and CG height from the time series; '
      : 'Reduced model: rigid gear, no pitch; ') + ts + '. Main wheel turned by the integral of wheel_omega_radps; nose wheel rolling freely (x / r).';
    setFrame(0);
  }
  function tick(stamp) {
    if (!playing || !view) return;
    if (lastStamp !== null) {
      const t = col(view.run, 't_s');
      const dtSample = t.length > 1 ? (t[t.length - 1] - t[0]) / (t.length - 1) : 0.01;
      let f = Number(slider.value) + (stamp - lastStamp) / 1000 * Number(speedSelect.value) / dtSample;
      if (f >= view.n - 1) { f = view.n - 1; playing = false; playButton.textContent = 'Play'; }
      setFrame(f);
    }
    lastStamp = stamp;
    if (playing) requestAnimationFrame(tick);
  }
  playButton.addEventListener('click', () => {
    if (!view) return;
    playing = !playing;
    playButton.textContent = playing ? 'Pause' : 'Play';
    if (playing) {
      if (Number(slider.value) >= view.n - 1) setFrame(0);
      lastStamp = null;
      requestAnimationFrame(tick);
    }
  });
  slider.addEventListener('input', () => setFrame(Number(slider.value)));

  if (D.kind === 'run') {
    const run = D.runs[0];
    const s = Object.assign({}, run.summary);
    summaryBox.appendChild(keyValueTable(s, []));
    runCharts(chartsBox, run);
    startView(run);
  } else if (D.kind === 'compare') {
    summaryBox.appendChild(csvTable(D.table));
    const groupSel = el('select', { id: 'scenario-select' });
    const runSel = el('select', { id: 'controller-select' });
    D.groups.forEach((g, i) => groupSel.appendChild(el('option', { value: String(i) }, g.scenario)));
    controlsBox.append('scenario ', groupSel, '  controller ', runSel);
    const showGroup = () => {
      const g = D.groups[Number(groupSel.value)];
      runSel.innerHTML = '';
      g.runs.forEach((ri) => runSel.appendChild(el('option', { value: String(ri) }, D.runs[ri].label)));
      for (const u of charts.splice(0)) u.destroy();
      chartsBox.innerHTML = '';
      chartsBox.appendChild(el('p', { class: 'note' }, 'Scenario ' + g.scenario + ': every controller overlaid.'));
      compareCharts(chartsBox, g.runs.map((ri) => D.runs[ri]));
      if (g.runs.length) startView(D.runs[g.runs[0]]);
    };
    groupSel.addEventListener('change', showGroup);
    runSel.addEventListener('change', () => startView(D.runs[Number(runSel.value)]));
    if (D.groups.length) showGroup();
  } else {
    if (D.summary) summaryBox.appendChild(keyValueTable(D.summary, []));
    document.getElementById('sideview-section').style.display = 'none';
    tuneCharts(chartsBox);
  }

  window.lgsimReport = {
    kind: D.kind,
    charts: () => charts.length,
    frames: () => (view ? view.frames : 0),
    setFrame: setFrame,
    frameCount: () => (view ? view.n : 0),
  };
})();
