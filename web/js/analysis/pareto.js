// A multi-objective job's Pareto front as a scatter of two chosen objectives
// (SVG: each point a focusable circle; a click or Enter opens it as a run with
// its parameters). Points not on the front of the two shown objectives (a
// front of three seen from the side) are drawn hollow.
import { fillSelect } from '../form.js';
import { fmt } from '../plots.js';
import { html } from '../ui.js';

const NS = 'http://www.w3.org/2000/svg';

function el(tag, attrs = {}, text) {
  const e = document.createElementNS(NS, tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  if (text !== undefined) e.textContent = text;
  return e;
}

/** Indices of the points no other point beats on both `a` and `b` (minimised). */
function front2(points, a, b) {
  return new Set(points.map((_, i) => i).filter((i) => !points.some((q, j) => j !== i
    && q.objectives[a] <= points[i].objectives[a] && q.objectives[b] <= points[i].objectives[b]
    && (q.objectives[a] < points[i].objectives[a] || q.objectives[b] < points[i].objectives[b]))));
}

/**
 * @param {HTMLElement} parent
 * @param {{points: {params: Record<string, number>, objectives: number[], index?: number}[], names: string[],
 *   onOpen: (point: any, i: number, el: Element) => void}} spec
 */
export function paretoSection(parent, { points, names, onOpen }) {
  const sec = html(`<section class="pareto"><h4>Pareto front</h4>
    <p class="hint"></p>
    <div class="pickers"><label>x <select class="pareto-x"></select></label><label>y <select class="pareto-y"></select></label></div>
    <div class="pareto-plot"></div></section>`);
  sec.querySelector('.hint').textContent = `${points.length} non-dominated points over ${names.length} objectives (all minimised). `
    + 'Pick two objectives; a click (or Enter) on a point runs its parameters.';
  const sx = sec.querySelector('.pareto-x');
  const sy = sec.querySelector('.pareto-y');
  const options = names.map((n, i) => ({ value: String(i), label: n }));
  fillSelect(sx, options, '0');
  fillSelect(sy, options, names.length > 1 ? '1' : '0');
  const slot = sec.querySelector('.pareto-plot');

  function draw() {
    const a = Number(sx.value), b = Number(sy.value);
    const W = 520, H = 360, left = 64, right = 16, top = 16, bottom = 44;
    const xs = points.map((p) => p.objectives[a]).filter(Number.isFinite);
    const ys = points.map((p) => p.objectives[b]).filter(Number.isFinite);
    const svg = el('svg', { viewBox: `0 0 ${W} ${H}`, width: W, height: H, role: 'group', 'aria-label': `Pareto front: ${names[a]} against ${names[b]}` });
    svg.dataset.x = names[a];
    svg.dataset.y = names[b];
    slot.replaceChildren(svg);
    if (!xs.length || !ys.length) return;
    const range = (v) => { let lo = Math.min(...v), hi = Math.max(...v); if (hi === lo) { lo -= Math.abs(lo) * 0.1 || 1; hi += Math.abs(hi) * 0.1 || 1; } const pad = (hi - lo) * 0.06; return [lo - pad, hi + pad]; };
    const [x0, x1] = range(xs), [y0, y1] = range(ys);
    const px = (v) => left + (W - left - right) * (v - x0) / (x1 - x0);
    const py = (v) => top + (H - top - bottom) * (1 - (v - y0) / (y1 - y0));
    for (let k = 0; k <= 4; k++) {
      const vx = x0 + (x1 - x0) * k / 4, vy = y0 + (y1 - y0) * k / 4;
      svg.appendChild(el('line', { x1: px(vx), x2: px(vx), y1: top, y2: H - bottom, stroke: '#eef0f3' }));
      svg.appendChild(el('line', { x1: left, x2: W - right, y1: py(vy), y2: py(vy), stroke: '#eef0f3' }));
      svg.appendChild(el('text', { x: px(vx), y: H - bottom + 14, 'text-anchor': 'middle', 'font-size': 10 }, fmt(vx)));
      svg.appendChild(el('text', { x: left - 6, y: py(vy) + 4, 'text-anchor': 'end', 'font-size': 10 }, fmt(vy)));
    }
    svg.appendChild(el('text', { x: (left + W - right) / 2, y: H - 8, 'text-anchor': 'middle', 'font-size': 12 }, names[a]));
    svg.appendChild(el('text', { x: 14, y: (top + H - bottom) / 2, 'text-anchor': 'middle', 'font-size': 12, transform: `rotate(-90 14 ${(top + H - bottom) / 2})` }, names[b]));
    const onFront = front2(points, a, b);
    // The front of the two shown objectives as a staircase line, sorted by x.
    const stairs = [...onFront].map((i) => points[i]).sort((p, q) => p.objectives[a] - q.objectives[a]);
    if (stairs.length > 1) {
      let d = `M${px(stairs[0].objectives[a])},${py(stairs[0].objectives[b])}`;
      for (let k = 1; k < stairs.length; k++) d += `H${px(stairs[k].objectives[a])}V${py(stairs[k].objectives[b])}`;
      svg.appendChild(el('path', { d, fill: 'none', stroke: '#9bb7d4', 'stroke-dasharray': '4 3' }));
    }
    points.forEach((p, i) => {
      if (!Number.isFinite(p.objectives[a]) || !Number.isFinite(p.objectives[b])) return;
      const c = el('circle', {
        cx: px(p.objectives[a]), cy: py(p.objectives[b]), r: 6, tabindex: 0, role: 'button',
        fill: onFront.has(i) ? '#1f77b4' : '#fff', stroke: '#1f77b4', 'stroke-width': 2, class: 'pareto-point',
      });
      c.dataset.point = String(i);
      const objectives = names.map((n, k) => `${n} ${fmt(p.objectives[k])}`).join(', ');
      const params = Object.entries(p.params || {}).map(([k, v]) => `${k} = ${fmt(v)}`).join(', ');
      c.setAttribute('aria-label', `point ${i + 1}: ${objectives}. Run it.`);
      c.appendChild(el('title', {}, `${objectives}\n${params}\n(click to run)`));
      c.addEventListener('click', () => onOpen(p, i, c));
      c.addEventListener('keydown', (e) => { if (e.key === 'Enter' || e.key === ' ') { e.preventDefault(); onOpen(p, i, c); } });
      svg.appendChild(c);
    });
  }
  sx.addEventListener('change', draw);
  sy.addEventListener('change', draw);
  draw();
  parent.appendChild(sec);
  return sec;
}
