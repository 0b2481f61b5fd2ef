// Plots on uPlot: time plots (shared cursor, drag-box zoom, wheel zoom,
// shift-drag pan, keyboard zoom/pan, legend toggles, live cursor read-out) and
// an x-y plot for trajectories (uPlot mode 2 with a polyline path, because
// uPlot's own line paths assume x increasing). Each plot has CSV and PNG export
// of exactly what it plots.
// uPlot's minified build is a classic script (index.html loads it first, deferred,
// so it has run before any module): it defines the global `uPlot`.
const { uPlot } = window;
import { downloadBlob, toCsv } from './csv.js';

export const PALETTE = ['#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b', '#e377c2', '#17becf', '#7f7f7f', '#bcbd22'];
const REFERENCE_COLOR = '#222';
const LIMIT_COLOR = '#8a8a8a';
const SYNC_KEY = 'vesseltune-time';

// Widths measured in this task, by grid: the plots of one grid share their
// column width (the grids use auto-fill, so the first card already has its
// final width), and reading it once per grid instead of once per plot avoids
// a forced layout after every plot's DOM writes.
let widthCache = new Map();

/** Width available for a plot card `el` (at least 280 px for narrow windows). */
function widthOf(el) {
  const key = el.parentElement;
  if (key && widthCache.has(key)) return widthCache.get(key);
  const w = Math.max(280, Math.floor(el.clientWidth || 600) - 4);
  if (key) {
    if (!widthCache.size) queueMicrotask(() => { widthCache = new Map(); });
    widthCache.set(key, w);
  }
  return w;
}

function fmt(v) {
  if (v == null || !Number.isFinite(v)) return '–';
  const a = Math.abs(v);
  if (a !== 0 && (a < 1e-3 || a >= 1e5)) return v.toExponential(3);
  const t = v.toPrecision(5);
  return t.includes('.') && !t.includes('e') ? t.replace(/\.?0+$/, '') : t;
}

/** Zooms every scale of `u` by `factor` around the data point (cx, cy) (null: centre). */
function zoomAround(u, factor, cx, cy) {
  const scales = u.mode === 2 ? ['x', 'y'] : ['x', ...Object.keys(u.scales).filter((k) => k !== 'x')];
  u.batch(() => {
    for (const key of scales) {
      const s = u.scales[key];
      if (s.min == null || s.max == null) continue;
      const c = key === 'x' ? (cx ?? (s.min + s.max) / 2) : (cy ?? (s.min + s.max) / 2);
      // A time plot zooms in time only: its y axis rescales to the visible data.
      if (u.mode !== 2 && key !== 'x') continue;
      u.setScale(key, { min: c - (c - s.min) * factor, max: c + (s.max - c) * factor });
    }
  });
}

/** Moves the view by a fraction of its span (dx, dy in view widths/heights). */
function panBy(u, dx, dy) {
  u.batch(() => {
    const sx = u.scales.x;
    const wx = sx.max - sx.min;
    u.setScale('x', { min: sx.min + dx * wx, max: sx.max + dx * wx });
    if (u.mode === 2 && dy) {
      const sy = u.scales.y;
      const wy = sy.max - sy.min;
      u.setScale('y', { min: sy.min + dy * wy, max: sy.max + dy * wy });
    }
  });
}

/** Wheel zoom and shift+drag pan on the plotting area. */
function navigationPlugin() {
  return {
    hooks: {
      ready: (u) => {
        const over = u.over;
        over.addEventListener('wheel', (e) => {
          e.preventDefault();
          const rect = over.getBoundingClientRect();
          const cx = u.posToVal(e.clientX - rect.left, 'x');
          const cy = u.mode === 2 ? u.posToVal(e.clientY - rect.top, 'y') : null;
          zoomAround(u, e.deltaY < 0 ? 0.8 : 1.25, cx, cy);
        }, { passive: false });
        over.addEventListener('mousedown', (e) => {
          if (!e.shiftKey || e.button !== 0) return;
          e.preventDefault();
          e.stopPropagation();
          const x0 = e.clientX;
          const y0 = e.clientY;
          const sx = { min: u.scales.x.min, max: u.scales.x.max };
          const sy = u.scales.y ? { min: u.scales.y.min, max: u.scales.y.max } : null;
          const move = (m) => {
            const dx = ((m.clientX - x0) / u.bbox.width) * devicePixelRatio * (sx.max - sx.min);
            u.batch(() => {
              u.setScale('x', { min: sx.min - dx, max: sx.max - dx });
              if (u.mode === 2 && sy) {
                const dy = ((m.clientY - y0) / u.bbox.height) * devicePixelRatio * (sy.max - sy.min);
                u.setScale('y', { min: sy.min + dy, max: sy.max + dy });
              }
            });
          };
          const up = () => {
            document.removeEventListener('mousemove', move);
            document.removeEventListener('mouseup', up);
          };
          document.addEventListener('mousemove', move);
          document.addEventListener('mouseup', up);
        }, true);
      },
    },
  };
}

/** Legend entries reachable with Tab and toggled with Enter or Space (uPlot's own toggle is a click). */
function legendKeysPlugin() {
  const entries = (u) => [...u.root.querySelectorAll('.u-legend .u-series')].slice(u.mode === 2 ? 0 : 1);
  return {
    hooks: {
      ready: (u) => {
        entries(u).forEach((row) => {
          const th = row.querySelector('th');
          th.tabIndex = 0;
          th.setAttribute('role', 'button');
          th.setAttribute('aria-pressed', 'true');
          th.title = 'show or hide this line (click, Enter or Space)';
          th.addEventListener('keydown', (e) => {
            if (e.key !== 'Enter' && e.key !== ' ') return;
            e.preventDefault();
            th.dispatchEvent(new MouseEvent('click', { button: 0, bubbles: true }));
          });
        });
      },
      setSeries: (u) => {
        entries(u).forEach((row, k) => row.querySelector('th').setAttribute('aria-pressed', String(u.series[k + 1].show)));
      },
    },
  };
}

/** A polyline through the points in their order, thinned to one point per pixel. */
function polylinePath(u, seriesIdx) {
  const [xs, ys] = u.data[seriesIdx];
  const path = new Path2D();
  let lastX = NaN;
  let lastY = NaN;
  let pen = false;
  for (let i = 0; i < xs.length; i++) {
    const x = xs[i];
    const y = ys[i];
    if (!Number.isFinite(x) || !Number.isFinite(y)) { pen = false; continue; }
    const px = u.valToPos(x, 'x', true);
    const py = u.valToPos(y, 'y', true);
    if (!pen) { path.moveTo(px, py); pen = true; } else if (Math.abs(px - lastX) + Math.abs(py - lastY) < 1 && i < xs.length - 1) continue;
    else path.lineTo(px, py);
    lastX = px;
    lastY = py;
  }
  return { stroke: path, fill: null, clip: null, band: null, gaps: null, flags: 0 };
}

/**
 * Home ranges of an x-y plot. `equal`: the same span on both axes (the plot is
 * near square), so a circle looks round; else each axis fits its data. A log
 * axis is padded in log10 and keeps to positive values.
 */
function homeRanges(seriesList, equal, logX = false, logY = false) {
  let x0 = Infinity; let x1 = -Infinity; let y0 = Infinity; let y1 = -Infinity;
  const fx = logX ? Math.log10 : (v) => v;
  const fy = logY ? Math.log10 : (v) => v;
  for (const s of seriesList) {
    for (let i = 0; i < s.x.length; i++) {
      const x = fx(s.x[i]); const y = fy(s.y[i]);
      if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
      if (x < x0) x0 = x; if (x > x1) x1 = x; if (y < y0) y0 = y; if (y > y1) y1 = y;
    }
  }
  if (!Number.isFinite(x0)) return { x: logX ? [0.1, 10] : [-1, 1], y: logY ? [0.1, 10] : [-1, 1] };
  const pad = (lo, hi, span, log) => {
    const c = (lo + hi) / 2;
    // All points at one value (a parameter the search has not moved yet): show ±10 % around it.
    const w = span > Math.abs(c) * 1e-9 ? span * 1.08 : (log ? 0.2 : (Math.abs(c) * 0.2 || 1));
    const r = [c - w / 2, c + w / 2];
    return log ? r.map((v) => 10 ** v) : r;
  };
  if (equal) {
    const span = Math.max(x1 - x0, y1 - y0);
    return { x: pad(x0, x1, span, logX), y: pad(y0, y1, span, logY) };
  }
  return { x: pad(x0, x1, x1 - x0, logX), y: pad(y0, y1, y1 - y0, logY) };
}

/**
 * A plot card: title, toolbar (reset, CSV, PNG), the chart, a read-out line.
 * Subclasses fill `this.u` (the uPlot) and `this.csv()`.
 */
class PlotCard {
  constructor(parent, title, id) {
    /** @type {any} the uPlot instance, made by the subclass */
    this.u = null;
    /** @type {any} */
    this.zoomTimer = undefined;
    /** @type {string | undefined} a file name stem the page sets */
    this.stem = undefined;
    this.title = title;
    this.card = document.createElement('figure');
    this.card.className = 'plot';
    if (id) this.card.dataset.plot = id;
    this.card.innerHTML = `<figcaption><span class="plot-title"></span>
      <span class="plot-tools">
        <button type="button" data-act="reset" title="Reset zoom (0)">Reset</button>
        <button type="button" data-act="csv" title="Download the plotted data as CSV">CSV</button>
        <button type="button" data-act="png" title="Download the plot as PNG">PNG</button>
      </span></figcaption>
      <div class="plot-body" tabindex="0" role="img"></div>
      <div class="plot-readout" aria-live="off"></div>`;
    this.card.querySelector('.plot-title').textContent = title;
    this.body = this.card.querySelector('.plot-body');
    this.body.setAttribute('aria-label', `${title}. Keys: + and - zoom, arrows pan, 0 resets.`);
    this.readout = this.card.querySelector('.plot-readout');
    parent.appendChild(this.card);
    this.card.querySelector('[data-act=reset]').addEventListener('click', () => this.resetZoom());
    this.card.querySelector('[data-act=csv]').addEventListener('click', () => this.exportCsv());
    this.card.querySelector('[data-act=png]').addEventListener('click', () => this.exportPng());
    this.body.addEventListener('keydown', (e) => this.onKey(e));
    this.drawn = new Promise((resolve) => { this.resolveDrawn = resolve; });
    this.resizer = new ResizeObserver(() => this.fit());
    this.resizer.observe(this.card);
  }

  // What each kind of plot provides (TimePlot, XYPlot).
  /** @returns {void} */ resetZoom() {}
  /** @param {number} w @returns {number} */ height(w) { return w; }
  /** @returns {string} */ csv() { return ''; }
  /** @returns {any[]} */ lineSpecs() { return []; }
  /** @param {number} k scale @param {boolean} still @returns {any} */ options(k, still) { return {}; }

  slug() { return this.title.toLowerCase().replace(/[^a-z0-9]+/g, '-').replace(/^-|-$/g, ''); }

  onKey(e) {
    const u = this.u;
    if (!u) return;
    const keys = {
      '+': () => zoomAround(u, 0.8), '=': () => zoomAround(u, 0.8), '-': () => zoomAround(u, 1.25),
      ArrowLeft: () => panBy(u, -0.1, 0), ArrowRight: () => panBy(u, 0.1, 0),
      ArrowUp: () => panBy(u, 0, 0.1), ArrowDown: () => panBy(u, 0, -0.1), 0: () => this.resetZoom(),
    };
    if (keys[e.key]) { e.preventDefault(); keys[e.key](); }
  }

  fit() {
    if (!this.u) return;
    const w = Math.max(280, Math.floor(this.card.clientWidth || 600) - 4);
    if (Math.abs(w - this.u.width) > 2) this.u.setSize({ width: w, height: this.height(w) });
  }

  /** File name stem: `run-<id>-<plot>` when the page names it, else the title. */
  fileStem() { return this.stem || this.slug(); }

  exportCsv() {
    downloadBlob(new Blob([this.csv()], { type: 'text/csv' }), `${this.fileStem()}.csv`);
  }

  /** The chart at 2x resolution on white, with its title and legend, so the PNG reads on its own. */
  async exportPng() {
    const canvas = await this.pngCanvas();
    canvas.toBlob((blob) => downloadBlob(blob, `${this.fileStem()}.png`), 'image/png');
  }

  /**
   * A copy of the chart drawn by a second uPlot at twice the size, fonts and
   * line widths (so 2x pixels whatever the screen), below the title, above a
   * legend of the shown lines.
   */
  async pngCanvas() {
    const k = 2 / devicePixelRatio;
    const holder = document.createElement('div');
    holder.style.cssText = 'position:absolute;left:-100000px;top:0';
    document.body.appendChild(holder);
    const copy = new uPlot(this.options(k, true), this.u.data, holder);
    copy.batch(() => {
      for (const key of Object.keys(this.u.scales)) {
        const sc = this.u.scales[key];
        if (sc.min != null && sc.max != null) copy.setScale(key, { min: sc.min, max: sc.max });
      }
      this.u.series.forEach((se, i) => { if (i > 0 && !se.show) copy.setSeries(i, { show: false }); });
    });
    await new Promise((resolve) => requestAnimationFrame(resolve));
    const src = copy.ctx.canvas;
    const s = 2;  // output pixels per CSS pixel
    const shown = this.legendEntries();
    const perRow = Math.max(1, Math.floor(src.width / (220 * s)));
    const legendH = Math.ceil(shown.length / perRow) * 20 * s + 8 * s;
    const pad = 28 * s;
    const out = document.createElement('canvas');
    out.width = src.width;
    out.height = src.height + pad + legendH;
    const ctx = out.getContext('2d');
    ctx.fillStyle = '#fff';
    ctx.fillRect(0, 0, out.width, out.height);
    ctx.fillStyle = '#000';
    ctx.font = `${14 * s}px sans-serif`;
    ctx.fillText(this.title, 8 * s, 19 * s);
    ctx.drawImage(src, 0, pad);
    ctx.font = `${12 * s}px sans-serif`;
    shown.forEach((e, i) => {
      const x = 8 * s + (i % perRow) * 220 * s;
      const y = src.height + pad + 4 * s + Math.floor(i / perRow) * 20 * s;
      ctx.strokeStyle = e.color;
      ctx.lineWidth = 3 * s;
      ctx.setLineDash((e.dash || []).map((d) => d * s));
      ctx.beginPath();
      ctx.moveTo(x, y + 8 * s);
      ctx.lineTo(x + 24 * s, y + 8 * s);
      ctx.stroke();
      ctx.setLineDash([]);
      ctx.fillStyle = '#000';
      ctx.fillText(e.label, x + 30 * s, y + 12 * s);
    });
    copy.destroy();
    holder.remove();
    out.dataset.legend = shown.map((e) => e.label).join('|');
    return out;
  }

  /** [{label, color, dash}] of the lines currently shown. */
  legendEntries() {
    return this.lineSpecs().filter((l, i) => this.u.series[i + 1].show);
  }

  destroy() {
    this.destroyed = true;
    clearTimeout(this.zoomTimer);
    this.resizer.disconnect();
    this.u?.destroy();
    this.card.remove();
  }
}

/**
 * Ticks of a log axis over [min, max]: 1-2-5 per decade when it spans
 * decades, else about five ticks evenly spaced in log, at two significant
 * digits. (uPlot's own log splits assume a range snapped to powers of ten and
 * loop without end on a range such as [74.9, 156.2].)
 */
export function logTicks(min, max) {
  if (!(min > 0) || !(max > min)) return [];
  const out = [];
  if (max / min >= 10) {
    for (let e = Math.floor(Math.log10(min)); e <= Math.ceil(Math.log10(max)) && out.length < 60; e++) {
      for (const m of max / min > 1e4 ? [1] : [1, 2, 5]) {
        const v = m * 10 ** e;
        if (v >= min && v <= max) out.push(v);
      }
    }
    return out;
  }
  const a = Math.log10(min); const b = Math.log10(max);
  for (let i = 0; i <= 4; i++) {
    const v = Number((10 ** (a + ((b - a) * (i + 0.5)) / 5)).toPrecision(2));
    if (v >= min && v <= max && !out.includes(v)) out.push(v);
  }
  return out;
}

/** Axis options at scale k (k = 2 for the exported PNG); `log` gives it logTicks. */
function axisOpts(label, k, labelSize, size, values, log = false) {
  const a = { label, labelSize: labelSize * k, size: size * k, font: `${12 * k}px sans-serif`, labelFont: `bold ${12 * k}px sans-serif`, gap: 5 * k, ticks: { size: 10 * k } };
  if (values) a.values = values;
  if (log) a.splits = (u, i, min, max) => logTicks(min, max);
  return a;
}

/** Shades each mark {from, to, label} (e.g. the settling window) behind the lines. */
function marksPlugin(marks) {
  return {
    hooks: {
      drawClear: (u) => {
        const { ctx } = u;
        const { top, height } = u.bbox;
        for (const m of marks) {
          const x0 = Math.max(u.bbox.left, u.valToPos(m.from, 'x', true));
          const x1 = Math.min(u.bbox.left + u.bbox.width, u.valToPos(m.to, 'x', true));
          if (!(x1 > x0)) continue;
          ctx.save();
          ctx.fillStyle = '#fff3d6';  // opaque: the PNG copy and the pixel test see the same colour
          ctx.fillRect(x0, top, x1 - x0, height);
          ctx.fillStyle = '#7a5a00';
          ctx.font = `${11 * devicePixelRatio}px sans-serif`;
          ctx.fillText(m.label, x0 + 4 * devicePixelRatio, top + 12 * devicePixelRatio);
          ctx.restore();
        }
      },
    },
  };
}

/**
 * x(t) plot: `t` the time base, `lines` [{label, values, color, dash, width}].
 * `limits` [{label, value}] draws horizontal saturation lines; `marks`
 * [{from, to, label}] shades time intervals; `onZoom(min, max)` is called
 * (debounced) after the visible time window changed, `null` after a reset.
 */
export class TimePlot extends PlotCard {
  /**
   * @param {HTMLElement} parent
   * @param {{id?: string, title?: string, xLabel?: string, yLabel?: string, t: ArrayLike<number>, lines: any[],
   *   limits?: any[], marks?: any[], logY?: boolean, onZoom?: (win: {min: number, max: number}) => any}} spec
   */
  constructor(parent, { id, title, xLabel = 't (s)', yLabel, t, lines, limits = [], marks = [], logY = false, onZoom }) {
    super(parent, title, id);
    this.t = t;
    this.home = [t[0], t[t.length - 1]];
    this.xLabel = xLabel;
    this.yLabel = yLabel;
    this.logY = logY;
    this.marks = marks;
    this.onZoom = onZoom;
    this.lines = lines.concat(limits.map((l) => ({
      label: l.label, values: new Float64Array(t.length).fill(l.value), color: LIMIT_COLOR, dash: [3, 3], width: 1.5, limit: l.value,
    })));
    this.u = new uPlot(this.options(1, false), [t, ...this.lines.map((l) => l.values)], this.body);
    this.card.querySelector('.plot-readout').remove();
    this.card.dataset.points = String(t.length);
  }

  lineSpecs() { return this.lines; }

  /** uPlot options at scale k; `still` (the PNG copy) has no cursor, sync or hooks into this card. */
  options(k, still) {
    const w = still ? this.u.width * k : widthOf(this.card);
    const zoomed = () => {
      if (!this.onZoom) return;
      clearTimeout(this.zoomTimer);
      this.zoomTimer = setTimeout(() => {
        const { min, max } = this.u.scales.x;
        const home = min <= this.home[0] && max >= this.home[1];
        const key = home ? 'home' : `${min}:${max}`;
        if (key === (this.zoomKey ?? 'home')) return;
        this.zoomKey = key;
        this.onZoom(home ? null : { min, max });
      }, 120);
    };
    return {
      width: w,
      height: still ? this.u.height * k : this.height(w),
      cursor: still ? { show: false } : { sync: { key: SYNC_KEY, setSeries: false }, drag: { x: true, y: false } },
      // logY: objectives spanning decades (a diverged candidate's penalty beside good ones).
      scales: { x: { time: false }, ...(this.logY ? { y: { distr: 3 } } : {}) },
      axes: [
        axisOpts(this.xLabel, k, 16, 36),
        axisOpts(this.yLabel, k, 18, 62, (u, ticks) => ticks.map(fmt), this.logY),
      ],
      series: [
        { label: this.xLabel, value: (u, v) => fmt(v) },
        ...this.lines.map((l) => ({
          label: l.label, stroke: l.color, width: (l.width ?? 1.5) * k, dash: l.dash?.map((d) => d * k), show: l.show ?? true,
          paths: l.pointsOnly ? () => null : undefined,
          points: l.pointsOnly ? { show: true, size: 5 * k, fill: l.color } : { show: false },
          value: (u, v) => fmt(v),
        })),
      ],
      legend: { show: !still, live: true },
      plugins: still ? [marksPlugin(this.marks)] : [navigationPlugin(), legendKeysPlugin(), marksPlugin(this.marks)],
      hooks: still ? {} : { draw: [() => this.resolveDrawn()], setScale: [(u, key) => { if (key === 'x') zoomed(); }] },
    };
  }

  height(w) { return Math.round(Math.min(260, Math.max(180, w * 0.32))); }

  resetZoom() { this.u.setScale('x', { min: this.home[0], max: this.home[1] }); }

  /** New data for the same lines (live plots): `t` and one array per line (limits are refilled). */
  update(t, values, { keepScale = false } = {}) {
    this.t = t;
    if (!keepScale) this.home = [t[0], t[t.length - 1]];
    values.forEach((v, i) => { this.lines[i].values = v; });
    for (const l of this.lines) if (l.limit !== undefined) l.values = new Float64Array(t.length).fill(l.limit);
    const x = keepScale ? { min: this.u.scales.x.min, max: this.u.scales.x.max } : null;
    this.u.setData([t, ...this.lines.map((l) => l.values)], !keepScale);
    if (x) this.u.setScale('x', x);
    this.card.dataset.points = String(t.length);
  }

  /** The shown lines over the visible time window, as the user sees them. */
  csv() {
    const { min, max } = this.u.scales.x;
    const shown = this.lines.filter((l, i) => this.u.series[i + 1].show);
    const header = [this.u.series[0].label, ...shown.map((l) => l.label)];
    const rows = [];
    for (let i = 0; i < this.t.length; i++) {
      if (this.t[i] < min || this.t[i] > max) continue;
      rows.push([this.t[i], ...shown.map((l) => l.values[i])]);
    }
    return toCsv(header, rows);
  }
}

/**
 * x-y plot: `paths` [{label, x, y, color, dash}], equal scale on both axes for
 * trajectories; `points` draws dots (scatter); `logX`/`logY` put an axis on a
 * log scale (a parameter the schema searches in log).
 */
export class XYPlot extends PlotCard {
  constructor(parent, { id, title, xLabel, yLabel, paths, points = false, equal = !points, logX = false, logY = false }) {
    super(parent, title, id);
    this.paths = paths;
    this.points = points;
    this.equal = equal && !logX && !logY;
    this.logX = logX;
    this.logY = logY;
    this.xLabel = xLabel;
    this.yLabel = yLabel;
    this.home = homeRanges(paths, this.equal, logX, logY);
    this.u = new uPlot(this.options(1, false), [null, ...paths.map((p) => [p.x, p.y])], this.body);
    this.u.setScale('x', { min: this.home.x[0], max: this.home.x[1] });
    this.u.setScale('y', { min: this.home.y[0], max: this.home.y[1] });
  }

  lineSpecs() { return this.paths; }

  options(k, still) {
    const w = still ? this.u.width * k : widthOf(this.card);
    return {
      mode: 2,
      width: w,
      height: still ? this.u.height * k : this.height(w),
      cursor: still ? { show: false } : { drag: { x: true, y: true, uni: 20 }, points: { show: false }, dataIdx: () => null },
      scales: {
        x: { time: false, auto: false, range: (u, lo, hi) => (still ? [lo, hi] : this.home.x), ...(this.logX ? { distr: 3 } : {}) },
        y: { auto: false, range: (u, lo, hi) => (still ? [lo, hi] : this.home.y), ...(this.logY ? { distr: 3 } : {}) },
      },
      axes: [
        axisOpts(this.xLabel, k, 16, 36, (u, ticks) => ticks.map(fmt), this.logX),
        axisOpts(this.yLabel, k, 18, 62, (u, ticks) => ticks.map(fmt), this.logY),
      ],
      series: [
        {},
        ...this.paths.map((p) => ({
          label: p.label, stroke: p.color, fill: p.fill, width: (p.width ?? 1.5) * k, dash: p.dash?.map((d) => d * k),
          facets: [{ scale: 'x', auto: false }, { scale: 'y', auto: false }],
          paths: this.points ? scatterPath((p.radius ?? 3) * k) : polylinePath,
          points: { show: false },
        })),
      ],
      legend: { show: !still, live: false },
      plugins: still ? [] : [navigationPlugin(), legendKeysPlugin()],
      hooks: still ? {} : {
        draw: [() => this.resolveDrawn()],
        setCursor: [(u) => this.showCursor(u)],
      },
    };
  }

  height(w) { return this.equal ? Math.round(Math.min(w, 600)) : Math.round(Math.min(420, Math.max(240, w * 0.7))); }

  /** New points for the same paths (live plots). */
  update(xy) {
    xy.forEach(([x, y], i) => { this.paths[i].x = x; this.paths[i].y = y; });
    this.u.setData([null, ...xy], false);
    this.resetZoom();
  }

  showCursor(u) {
    const { left, top } = u.cursor;
    if (left == null || left < 0) { this.readout.textContent = ''; return; }
    this.readout.textContent = `cursor: ${u.axes[0].label} = ${fmt(u.posToVal(left, 'x'))}, ${u.axes[1].label} = ${fmt(u.posToVal(top, 'y'))}`;
  }

  resetZoom() {
    this.home = homeRanges(this.paths, this.equal, this.logX, this.logY);
    this.u.batch(() => {
      this.u.setScale('x', { min: this.home.x[0], max: this.home.x[1] });
      this.u.setScale('y', { min: this.home.y[0], max: this.home.y[1] });
    });
  }

  /** One row per point: index, then x and y of every path (blank where shorter). */
  csv() {
    const header = ['i', ...this.paths.flatMap((p) => [`${p.label} x`, `${p.label} y`])];
    const n = Math.max(...this.paths.map((p) => p.x.length));
    const rows = [];
    for (let i = 0; i < n; i++) rows.push([i, ...this.paths.flatMap((p) => [p.x[i], p.y[i]])]);
    return toCsv(header, rows);
  }
}

/** Points (for the tuning scatter), drawn as small circles. */
function scatterPath(radius) {
  return (u, seriesIdx) => {
    const [xs, ys] = u.data[seriesIdx];
    const path = new Path2D();
    const r = radius * devicePixelRatio;
    for (let i = 0; i < xs.length; i++) {
      if (!Number.isFinite(xs[i]) || !Number.isFinite(ys[i])) continue;
      const px = u.valToPos(xs[i], 'x', true);
      const py = u.valToPos(ys[i], 'y', true);
      path.moveTo(px + r, py);
      path.arc(px, py, r, 0, 2 * Math.PI);
    }
    return { stroke: path, fill: path, clip: null, band: null, gaps: null, flags: 0 };
  };
}

/** Resolves when every plot has drawn once. */
export function allDrawn(plots) {
  return Promise.all(plots.map((p) => p.drawn));
}

export { REFERENCE_COLOR, fmt };
