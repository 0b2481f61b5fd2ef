// Contour of the objective over two chosen parameters: a 48 x 48 grid over
// their searched ranges (log10 where the job searches in log), each cell
// coloured by a Gaussian-kernel weighted mean of log10(objective) of the
// evaluations (Nadaraya-Watson smoothing, bandwidth 0.08 of each axis), with
// the evaluations drawn on top. It shows where the good region lies, not a
// model the tuner used.
import { fmt } from '../plots.js';
import { viridis } from './colormap.js';

const GRID = 48;
const BANDWIDTH = 0.08;
const MARGIN = { left: 56, right: 12, top: 8, bottom: 36 };

function axisMap(values, log) {
  const f = log ? (v) => Math.log10(v) : (v) => v;
  const xs = values.map(f).filter(Number.isFinite);
  const lo = Math.min(...xs);
  const hi = Math.max(...xs);
  const span = hi > lo ? hi - lo : 1;
  return { t: (v) => (f(v) - lo) / span, lo, hi, label: (t) => fmt(log ? 10 ** (lo + t * span) : lo + t * span) };
}

/** Draws into a new figure in `parent`; returns {el, destroy}. */
export function contourPlot(parent, { evaluations, x, y }) {
  const el = document.createElement('figure');
  el.className = 'plot contour';
  el.dataset.plot = 'contour';
  el.innerHTML = '<figcaption></figcaption><canvas></canvas><p class="plot-readout"></p>';
  el.querySelector('figcaption').textContent = `log10 objective over ${x.name} and ${y.name} (kernel-smoothed)`;
  parent.appendChild(el);
  const used = evaluations.filter((e) => e.objective > 0 && Number.isFinite(e.params[x.name]) && Number.isFinite(e.params[y.name]));
  const mx = axisMap(used.map((e) => e.params[x.name]), x.log);
  const my = axisMap(used.map((e) => e.params[y.name]), y.log);
  const pts = used.map((e) => [mx.t(e.params[x.name]), my.t(e.params[y.name]), Math.log10(e.objective)]);
  const grid = new Float64Array(GRID * GRID);
  let lo = Infinity; let hi = -Infinity;
  for (let j = 0; j < GRID; j++) {
    for (let i = 0; i < GRID; i++) {
      const cx = (i + 0.5) / GRID; const cy = (j + 0.5) / GRID;
      let w = 0; let s = 0;
      for (const [px, py, z] of pts) {
        const d2 = ((px - cx) ** 2 + (py - cy) ** 2) / (BANDWIDTH * BANDWIDTH);
        const k = Math.exp(-0.5 * d2);
        w += k; s += k * z;
      }
      const v = w > 1e-12 ? s / w : NaN;
      grid[j * GRID + i] = v;
      if (Number.isFinite(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
    }
  }
  const canvas = el.querySelector('canvas');
  const draw = () => {
    const width = Math.max(280, el.clientWidth - 16);
    const height = Math.min(360, width);
    const dpr = devicePixelRatio;
    canvas.width = width * dpr; canvas.height = height * dpr;
    canvas.style.width = `${width}px`; canvas.style.height = `${height}px`;
    const ctx = canvas.getContext('2d');
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.fillStyle = '#fff';
    ctx.fillRect(0, 0, width, height);
    const pw = width - MARGIN.left - MARGIN.right;
    const ph = height - MARGIN.top - MARGIN.bottom;
    const span = hi > lo ? hi - lo : 1;
    for (let j = 0; j < GRID; j++) {
      for (let i = 0; i < GRID; i++) {
        ctx.fillStyle = viridis((grid[j * GRID + i] - lo) / span);
        ctx.fillRect(MARGIN.left + (i * pw) / GRID, MARGIN.top + ((GRID - 1 - j) * ph) / GRID, pw / GRID + 0.5, ph / GRID + 0.5);
      }
    }
    ctx.fillStyle = '#000';
    for (const [px, py] of pts) {
      ctx.beginPath();
      ctx.arc(MARGIN.left + px * pw, MARGIN.top + (1 - py) * ph, 2.5, 0, 2 * Math.PI);
      ctx.fill();
    }
    ctx.font = '11px sans-serif';
    ctx.textAlign = 'center';
    for (const t of [0, 0.5, 1]) {
      ctx.fillText(mx.label(t), MARGIN.left + t * pw, height - 20);
      ctx.save();
      ctx.textAlign = 'right';
      ctx.fillText(my.label(t), MARGIN.left - 4, MARGIN.top + (1 - t) * ph + 4);
      ctx.restore();
    }
    ctx.fillText(`${x.name}${x.log ? ' (log)' : ''}`, MARGIN.left + pw / 2, height - 4);
    ctx.save();
    ctx.translate(12, MARGIN.top + ph / 2);
    ctx.rotate(-Math.PI / 2);
    ctx.fillText(`${y.name}${y.log ? ' (log)' : ''}`, 0, 0);
    ctx.restore();
  };
  draw();
  el.dataset.points = String(pts.length);
  el.querySelector('.plot-readout').textContent = Number.isFinite(lo)
    ? `colour: log10 objective from ${fmt(lo)} (dark) to ${fmt(hi)} (yellow); dots: the ${pts.length} evaluations`
    : 'not enough evaluations with a positive objective';
  const resizer = new ResizeObserver(draw);
  resizer.observe(el);
  return { el, destroy: () => { resizer.disconnect(); el.remove(); } };
}
