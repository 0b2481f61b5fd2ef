// Parallel coordinates of a tuning job on a canvas: one vertical axis per
// searched parameter (log where the job searches it in log) and one for the
// objective, one polyline per evaluation coloured by its objective. Drag along
// an axis to brush a range (several axes combine); a click on an axis clears
// its brush. `onBrush(indices)` receives the evaluations inside every brush.
import { fmt } from '../plots.js';
import { normaliser, viridis } from './colormap.js';

const TOP = 28;
const BOTTOM = 28;
const SIDE = 48;

export class ParallelCoordinates {
  /** axes: [{name, log}] (the objective last), evaluations: [{objective, params}]. */
  constructor(parent, { axes, onBrush }) {
    this.axes = axes;
    this.onBrush = onBrush;
    this.brushes = new Map();  // axis index -> [t0, t1] in [0, 1], 1 = top
    this.evaluations = [];
    this.el = document.createElement('figure');
    this.el.className = 'plot parallel';
    this.el.dataset.plot = 'parallel';
    this.el.innerHTML = '<figcaption>Parallel coordinates (drag along an axis to filter; click it to clear)</figcaption><canvas></canvas><p class="plot-readout"></p>';
    parent.appendChild(this.el);
    this.canvas = this.el.querySelector('canvas');
    this.readout = this.el.querySelector('.plot-readout');
    this.canvas.addEventListener('mousedown', (e) => this.startBrush(e));
    this.resizer = new ResizeObserver(() => this.draw());
    this.resizer.observe(this.el);
  }

  value(e, a) { return a.objective ? e.objective : e.params[a.name]; }

  update(evaluations) {
    this.evaluations = evaluations;
    this.scales = this.axes.map((a) => normaliser(evaluations.map((e) => this.value(e, a)), a.log));
    this.draw();
  }

  axisX(i, width) {
    return this.axes.length === 1 ? width / 2 : SIDE + (i * (width - 2 * SIDE)) / (this.axes.length - 1);
  }

  /** Indices of the evaluations inside every brush. */
  selected() {
    const out = [];
    this.evaluations.forEach((e, k) => {
      for (const [i, [t0, t1]] of this.brushes) {
        const t = this.scales[i].map(this.value(e, this.axes[i]));
        if (!(t >= t0 && t <= t1)) return;
      }
      out.push(k);
    });
    return out;
  }

  draw() {
    const width = Math.max(280, this.el.clientWidth - 16);
    const height = 320;
    const dpr = devicePixelRatio;
    this.canvas.width = width * dpr;
    this.canvas.height = height * dpr;
    this.canvas.style.width = `${width}px`;
    this.canvas.style.height = `${height}px`;
    const ctx = this.canvas.getContext('2d');
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, width, height);
    if (!this.scales) return;
    const h = height - TOP - BOTTOM;
    const y = (t) => TOP + (1 - t) * h;
    const inside = new Set(this.selected());
    const objScale = this.scales[this.axes.length - 1];
    const line = (e) => {
      ctx.beginPath();
      this.axes.forEach((a, i) => {
        const t = this.scales[i].map(this.value(e, a));
        const py = y(Number.isFinite(t) ? t : 0);
        if (i === 0) ctx.moveTo(this.axisX(i, width), py); else ctx.lineTo(this.axisX(i, width), py);
      });
      ctx.stroke();
    };
    ctx.lineWidth = 1;
    ctx.strokeStyle = 'rgba(180,180,180,0.35)';
    this.evaluations.forEach((e, k) => { if (!inside.has(k)) line(e); });
    // Worst first, so the best lines end on top.
    const order = [...inside].sort((a, b) => this.evaluations[b].objective - this.evaluations[a].objective);
    for (const k of order) {
      ctx.strokeStyle = viridis(objScale.map(this.evaluations[k].objective));
      line(this.evaluations[k]);
    }
    ctx.fillStyle = '#1b1f23';
    ctx.font = '11px sans-serif';
    ctx.textAlign = 'center';
    this.axes.forEach((a, i) => {
      const x = this.axisX(i, width);
      ctx.strokeStyle = '#333';
      ctx.beginPath(); ctx.moveTo(x, TOP); ctx.lineTo(x, TOP + h); ctx.stroke();
      ctx.fillText(a.name + (a.log ? ' (log)' : ''), x, 14);
      ctx.fillText(fmt(this.scales[i].hi), x, TOP - 4 > 16 ? TOP - 4 : 24);
      ctx.fillText(fmt(this.scales[i].lo), x, height - 10);
      const b = this.brushes.get(i);
      if (b) {
        ctx.fillStyle = 'rgba(11,92,173,0.25)';
        ctx.fillRect(x - 7, y(b[1]), 14, y(b[0]) - y(b[1]));
        ctx.fillStyle = '#1b1f23';
      }
    });
    this.el.dataset.selected = String(inside.size);
    this.el.dataset.total = String(this.evaluations.length);
    this.readout.textContent = `${inside.size} of ${this.evaluations.length} evaluations in the brushed ranges`;
  }

  startBrush(e) {
    const rect = this.canvas.getBoundingClientRect();
    const width = rect.width;
    const px = e.clientX - rect.left;
    let axis = -1;
    this.axes.forEach((a, i) => { if (Math.abs(this.axisX(i, width) - px) < 14) axis = i; });
    if (axis < 0) return;
    e.preventDefault();
    const h = rect.height - TOP - BOTTOM;
    const t = (clientY) => Math.min(1, Math.max(0, 1 - (clientY - rect.top - TOP) / h));
    const t0 = t(e.clientY);
    let moved = false;
    const move = (m) => {
      const t1 = t(m.clientY);
      if (Math.abs(t1 - t0) < 0.01) return;
      moved = true;
      this.brushes.set(axis, [Math.min(t0, t1), Math.max(t0, t1)]);
      this.draw();
    };
    const up = () => {
      document.removeEventListener('mousemove', move);
      document.removeEventListener('mouseup', up);
      if (!moved) this.brushes.delete(axis);
      this.draw();
      this.onBrush?.(this.selected());
    };
    document.addEventListener('mousemove', move);
    document.addEventListener('mouseup', up);
  }

  destroy() {
    this.resizer.disconnect();
    this.el.remove();
  }
}
