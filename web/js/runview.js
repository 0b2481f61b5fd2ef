// The paper's figures for one run or several overlaid: trajectory in the x-y
// plane (Fig. 4), x, y, psi against their references (Fig. 5), tau with the
// saturation limits (Fig. 6), disturbance estimate vs true (Fig. 7) and
// unmodeled-dynamics estimate vs true (Fig. 8) for tlc, and the tracking errors.
import * as api from './api.js';
import { colorsFor } from './colors.js';
import { PALETTE, REFERENCE_COLOR, TimePlot, XYPlot, allDrawn } from './plots.js';

const AXIS = ['x', 'y', 'psi'];
const AXIS_LABEL = { x: 'x (m)', y: 'y (m)', psi: 'ψ (rad)' };
const AXIS_UNIT = { x: 'm', y: 'm', psi: 'rad' };
const TAU_LABEL = ['τ1 surge (N)', 'τ2 sway (N)', 'τ3 yaw (N·m)'];
const BASE = ['x', 'y', 'psi', 'x_d', 'y_d', 'psi_d', 'tau1', 'tau2', 'tau3', 'tau_o1', 'tau_o2', 'tau_o3'];
const ESTIMATES = ['d1', 'd2', 'd3', 'd_hat1', 'd_hat2', 'd_hat3', 'xi1', 'xi2', 'xi3', 'xi_hat1', 'xi_hat2', 'xi_hat3'];

/** Points per channel the dashboard asks for by default (server-side min/max decimation). */
export const DEFAULT_MAX_POINTS = 1000;

/** @param {import('./api.js').Run} run */
function hasEstimator(run) { return run.controller === 'tlc'; }

/** @param {import('./api.js').Run} run */
function channelsOf(run) { return hasEstimator(run) ? BASE.concat(ESTIMATES) : BASE; }

/** Fetches what the figures of `run` need. maxPoints 0 = every sample; `window` {min, max} in s. @param {import('./api.js').Run} run @param {number} [maxPoints] @param {{min: number, max: number}} [window] */
export async function loadSeries(run, maxPoints = DEFAULT_MAX_POINTS, window) {
  return api.series(run.id, channelsOf(run), maxPoints, window);
}

/** The sorted union of several time bases (one array when they are the same). */
function unionTimes(bases) {
  const first = bases[0];
  if (bases.every((t) => t === first || (t.length === first.length && t[0] === first[0] && t[t.length - 1] === first[t.length - 1]
    && t[t.length >> 1] === first[first.length >> 1]))) return first;
  const all = new Float64Array(bases.reduce((n, t) => n + t.length, 0));
  let k = 0;
  for (const t of bases) { all.set(t, k); k += t.length; }
  all.sort();
  let n = 0;
  for (let i = 0; i < all.length; i++) if (i === 0 || all[i] !== all[n - 1]) all[n++] = all[i];
  return all.subarray(0, n);
}

/** A channel {t, v} on `base`: exact where base holds its own samples, linear in between. */
function onBase(c, base) {
  if (c.t === base || c.t.length === base.length) return c.v;
  const { t, v } = c;
  const out = new Float64Array(base.length);
  let j = 0;
  for (let i = 0; i < base.length; i++) {
    const x = base[i];
    while (j < t.length - 2 && t[j + 1] <= x) j++;
    if (x <= t[0]) out[i] = v[0];
    else if (x >= t[t.length - 1]) out[i] = v[t.length - 1];
    else out[i] = v[j] + ((x - t[j]) / (t[j + 1] - t[j])) * (v[j + 1] - v[j]);
  }
  return out;
}

/** Channels (from one or several runs) on one common time base for a plot. */
function align(channels) {
  const base = unionTimes(channels.map((c) => c.t));
  return { base, values: channels.map((c) => onBase(c, base)) };
}

/** e = eta_d - eta with psi wrapped to (-pi, pi], as the metrics define it. */
function trackingError(s, axis, abs = false) {
  const { base, values: [d, v] } = align([s[`${axis}_d`], s[axis]]);
  const e = new Float64Array(base.length);
  for (let i = 0; i < base.length; i++) {
    let x = d[i] - v[i];
    if (axis === 'psi') {
      x = Math.atan2(Math.sin(x), Math.cos(x));
      if (x === -Math.PI) x = Math.PI;
    }
    e[i] = abs ? Math.abs(x) : x;
  }
  return { t: base, v: e };
}

/**
 * A time plot whose lines come from `build(seriesList)` -> [{label, channel:
 * {t, v}, color, ...}], aligned on one base. `zoom(window)` resolves with the
 * series of every entry for a time window (full resolution there), or the
 * stored ones for null; the plot is then redrawn from them.
 */
function timePlot(grid, { build, seriesList, zoom, ...rest }) {
  const lines = build(seriesList);
  const { base, values } = align(lines.map((l) => l.channel));
  let generation = 0;
  const onZoom = zoom && (async (win) => {
    const mine = ++generation;
    try {
      const fresh = build(await zoom(win));
      if (mine !== generation || plot.destroyed) return;
      const aligned = align(fresh.map((l) => l.channel));
      plot.update(aligned.base, aligned.values, { keepScale: true });
      plot.card.dataset.zoomed = win ? `${win.min}:${win.max}` : '';
    } catch (e) { plot.card.dataset.zoomError = e.message; }
  });
  const plot = new TimePlot(grid, { ...rest, onZoom, t: base, lines: lines.map((l, i) => ({ ...l, values: values[i] })) });
  return plot;
}

function section(parent, title, id) {
  const s = document.createElement('section');
  s.className = 'figure-group';
  s.dataset.figure = id;
  s.innerHTML = '<h3></h3><div class="plot-grid"></div>';
  s.querySelector('h3').textContent = title;
  parent.appendChild(s);
  return s.querySelector('.plot-grid');
}

/**
 * Draws the figures into `parent`. entries: [{run, series, label, color}];
 * scenario: the scenario object of the first run (its tau limits are drawn).
 * Each colour is the controller's (colors.js) unless the entry gives one.
 * Zooming a time plot fetches the visible window at full resolution (min/max
 * per window); maxPoints is the resolution asked for (0 = every sample).
 * Returns {plots, drawn} where drawn resolves when every plot has drawn.
 */
export function renderFigures(parent, entries, scenario, { maxPoints = DEFAULT_MAX_POINTS } = {}) {
  const plots = [];
  const single = entries.length === 1;
  const colors = colorsFor(entries.map((e) => e.run.controller));
  const color = (e, i) => e.color || colors[i];
  const stored = entries.map((e) => e.series);
  // One fetch per window for every plot that asks for it at once (several plots zoom in sync).
  const windows = new Map();
  const zoom = maxPoints === 0 ? null : (win) => {
    if (!win) return Promise.resolve(stored);
    const key = `${win.min}:${win.max}`;
    if (!windows.has(key)) {
      windows.clear();
      windows.set(key, Promise.all(entries.map((e) => loadSeries(e.run, maxPoints, win))));
    }
    return windows.get(key);
  };
  const stem = (plotId) => (single ? `run-${entries[0].run.id}-${plotId}` : `runs-${entries.map((e) => e.run.id).join('-')}-${plotId}`);
  const add = (plot) => { plot.stem = stem(plot.card.dataset.plot); plots.push(plot); return plot; };
  const ref = entries[0].series;
  const refLine = (list, name, label) => ({ label, channel: list[0][name], color: REFERENCE_COLOR, dash: [6, 4] });

  const traj = section(parent, 'Trajectory in the x-y plane (paper Figs. 4, 9)', 'trajectory');
  const xy = (s, xName, yName) => {
    const { values: [x, y] } = align([s[xName], s[yName]]);
    return { x, y };
  };
  add(new XYPlot(traj, {
    id: 'trajectory',
    title: 'Trajectory',
    xLabel: 'x (m)',
    yLabel: 'y (m)',
    paths: [
      { label: 'reference η_d', ...xy(ref, 'x_d', 'y_d'), color: REFERENCE_COLOR, dash: [6, 4] },
      ...entries.map((e, i) => ({ label: e.label, ...xy(e.series, 'x', 'y'), color: color(e, i) })),
    ],
  }));

  const track = section(parent, 'Position and heading against the reference (Figs. 5, 10)', 'tracking');
  for (const a of AXIS) {
    add(timePlot(track, {
      id: `track-${a}`,
      title: `${a === 'psi' ? 'ψ' : a} and its reference`,
      yLabel: AXIS_LABEL[a],
      seriesList: stored,
      zoom,
      build: (list) => [
        refLine(list, `${a}_d`, `${a}_d reference`),
        ...entries.map((e, i) => ({ label: single ? a : `${a} ${e.label}`, channel: list[i][a], color: color(e, i) })),
      ],
    }));
  }

  const tau = section(parent, 'Control forces with the saturation limits (Figs. 6, 11)', 'tau');
  for (let k = 0; k < 3; k++) {
    const limits = scenario ? [
      { label: 'τ max', value: scenario.tau_max[k] },
      { label: 'τ min', value: scenario.tau_min[k] },
    ] : [];
    add(timePlot(tau, {
      id: `tau${k + 1}`,
      title: `τ${k + 1}`,
      yLabel: TAU_LABEL[k],
      limits,
      seriesList: stored,
      zoom,
      build: (list) => {
        const lines = entries.map((e, i) => ({ label: single ? `τ${k + 1} applied` : `τ${k + 1} ${e.label}`, channel: list[i][`tau${k + 1}`], color: color(e, i) }));
        // Commanded tau starts hidden (its first-sample spike would flatten the applied
        // one, which is what the paper plots); its legend entry shows it.
        if (single) lines.push({ label: `τ${k + 1} commanded`, channel: list[0][`tau_o${k + 1}`], color: PALETTE[7], dash: [2, 3], width: 1, show: false });
        return lines;
      },
    }));
  }

  const estimated = entries.map((e, i) => ({ e, i })).filter(({ e }) => hasEstimator(e.run) && e.series.d_hat1);
  if (estimated.length) {
    const dist = section(parent, 'Disturbance M⁻¹b: estimate against true (Figs. 7, 12)', 'disturbance');
    const unmod = section(parent, 'Unmodeled dynamics θF₁: estimate against true (Figs. 8, 13)', 'unmodeled');
    for (let k = 1; k <= 3; k++) {
      for (const [grid, trueKey, hatKey, name, unit] of [
        [dist, `d${k}`, `d_hat${k}`, `d${k}`, k === 3 ? 'rad/s²' : 'm/s²'],
        [unmod, `xi${k}`, `xi_hat${k}`, `ξ${k}`, k === 3 ? 'rad/s²' : 'm/s²'],
      ]) {
        add(timePlot(grid, {
          id: hatKey,
          title: `${name}: estimate vs true`,
          yLabel: `${name} (${unit})`,
          seriesList: stored,
          zoom,
          build: (list) => estimated.flatMap(({ e, i }) => {
            const sfx = estimated.length > 1 ? ` ${e.label}` : '';
            return [
              { label: `${name} true${sfx}`, channel: list[i][trueKey], color: REFERENCE_COLOR, dash: [6, 4] },
              { label: `${name} estimate${sfx}`, channel: list[i][hatKey], color: color(e, i) },
            ];
          }),
        }));
      }
    }
  }

  const errs = section(parent, 'Tracking errors e = η_d − η (ψ wrapped)', 'errors');
  const toggle = document.createElement('label');
  toggle.className = 'check log-toggle';
  toggle.innerHTML = '<input type="checkbox" class="log-errors"> log |e|';
  errs.before(toggle);
  const settle = entries[0].run.metrics?.settle_time;
  const end = ref.x?.t[ref.x.t.length - 1];
  const marks = Number.isFinite(settle) && Number.isFinite(end) && settle < end
    ? [{ from: settle, to: end, label: `settling window (t ≥ ${settle} s)` }] : [];
  const errorPlots = (abs) => AXIS.map((a) => {
    const sym = a === 'psi' ? 'ψ' : a;
    return add(timePlot(errs, {
      id: `error-${a}`,
      title: abs ? `|e_${sym}|` : `e_${sym}`,
      yLabel: abs ? `|e_${sym}| (${AXIS_UNIT[a]})` : `e_${sym} (${AXIS_UNIT[a]})`,
      logY: abs,
      marks,
      seriesList: stored,
      zoom,
      build: (list) => entries.map((e, i) => {
        const err = trackingError(list[i], a, abs);
        // |e| is exactly 0 at a few samples (the start): log scale cannot show 0.
        if (abs) for (let j = 0; j < err.v.length; j++) if (!(err.v[j] > 0)) err.v[j] = NaN;
        return { label: single ? `e_${sym}` : `e_${sym} ${e.label}`, channel: err, color: color(e, i) };
      }),
    }));
  });
  let shownErrors = errorPlots(false);
  toggle.querySelector('input').addEventListener('change', (ev) => {
    for (const p of shownErrors) { p.destroy(); plots.splice(plots.indexOf(p), 1); }
    shownErrors = errorPlots(ev.target.checked);
  });
  return { plots, drawn: allDrawn(plots) };
}
/** Marks the moment every plot of a page has drawn (read by the browser test and bench/dashboard_figures.mjs). */
export function markDrawn(name = 'plots-drawn') {
  performance.mark(name);
  document.body.dataset.plotsDrawn = String(performance.now());
}
