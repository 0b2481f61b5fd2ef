// A tuning job's ensembles: per axis (x, y, psi) and for the cost, the
// distribution over the ensemble's samples of the best and of the baseline,
// with the held-out ensemble's beside them, as box plots (SVG) and a table.
// The result gives min, median, p90 and max per distribution, so a box is
// drawn from the median to p90 with the whisker from min to max (no quartiles
// exist to draw a classic box).
import { fmt } from '../plots.js';
import { html, scrollable } from '../ui.js';

const NS = 'http://www.w3.org/2000/svg';
const SERIES = [
  { key: 'best', label: 'best', short: 'best', color: '#1f77b4' },
  { key: 'baseline', label: 'baseline (defaults)', short: 'baseline', color: '#7f7f7f' },
  { key: 'held_best', label: 'best, held-out', short: 'best|held-out', color: '#2ca02c' },
  { key: 'held_baseline', label: 'baseline, held-out', short: 'baseline|held-out', color: '#bcbd22' },
];

function el(tag, attrs = {}, text) {
  const e = document.createElementNS(NS, tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  if (text !== undefined) e.textContent = text;
  return e;
}

/** The four distributions of one ensemble by series key (held-out ones when present). */
function distributions(ens) {
  return {
    best: ens.best,
    baseline: ens.baseline,
    held_best: ens.held_out?.best,
    held_baseline: ens.held_out?.baseline,
  };
}

/** The spread {min, median, p90, max} of `d` for `what` ('x', 'y', 'psi' or 'cost'). */
function spread(d, what) {
  if (!d) return null;
  return what === 'cost' ? d.cost : d.axes?.find((a) => a.axis === what);
}

/**
 * One box-plot chart: a box per series for `what`.
 * @param {any} ens @param {string} what @param {string} title
 */
function boxChart(ens, what, title) {
  const dists = distributions(ens);
  const shown = SERIES.filter((s) => spread(dists[s.key], what));
  const values = shown.flatMap((s) => { const p = spread(dists[s.key], what); return [p.min, p.max]; }).filter(Number.isFinite);
  const W = 260, H = 210, left = 56, right = 8, top = 24, bottom = 46;
  const svg = el('svg', { viewBox: `0 0 ${W} ${H}`, width: W, height: H, role: 'img', class: 'boxplot' });
  svg.dataset.what = what;
  svg.appendChild(el('title', {}, `${title}: min, median, p90, max over the ensemble`));
  svg.appendChild(el('text', { x: W / 2, y: 15, 'text-anchor': 'middle', 'font-size': 12, 'font-weight': 600 }, title));
  if (!values.length) return svg;
  let lo = Math.min(...values), hi = Math.max(...values);
  // Decades apart (a diverged sample's penalty beside good ones): a log axis.
  const log = lo > 0 && hi / lo > 50;
  if (hi === lo) { lo -= Math.abs(lo) * 0.1 || 1; hi += Math.abs(hi) * 0.1 || 1; }
  const f = log ? Math.log10 : (v) => v;
  const y = (v) => top + (H - top - bottom) * (1 - (f(v) - f(lo)) / (f(hi) - f(lo)));
  for (const v of [lo, log ? 10 ** ((f(lo) + f(hi)) / 2) : (lo + hi) / 2, hi]) {
    svg.appendChild(el('line', { x1: left - 4, x2: W - right, y1: y(v), y2: y(v), stroke: '#e3e6ea' }));
    svg.appendChild(el('text', { x: left - 6, y: y(v) + 4, 'text-anchor': 'end', 'font-size': 10 }, fmt(v)));
  }
  if (log) svg.appendChild(el('text', { x: 4, y: H - 4, 'font-size': 9, fill: '#5a6470' }, 'log axis'));
  const slot = (W - left - right) / shown.length;
  shown.forEach((s, i) => {
    const p = spread(dists[s.key], what);
    const cx = left + slot * (i + 0.5);
    const g = el('g', { class: 'box', 'data-series': s.key });
    g.appendChild(el('title', {}, `${s.label}: min ${fmt(p.min)}, median ${fmt(p.median)}, p90 ${fmt(p.p90)}, max ${fmt(p.max)}`));
    g.appendChild(el('line', { x1: cx, x2: cx, y1: y(p.min), y2: y(p.max), stroke: s.color, 'stroke-width': 1.5 }));
    for (const v of [p.min, p.max]) g.appendChild(el('line', { x1: cx - 6, x2: cx + 6, y1: y(v), y2: y(v), stroke: s.color, 'stroke-width': 1.5 }));
    const y0 = y(p.p90), y1 = y(p.median);
    g.appendChild(el('rect', { x: cx - 12, y: Math.min(y0, y1), width: 24, height: Math.max(2, Math.abs(y1 - y0)), fill: s.color, 'fill-opacity': 0.35, stroke: s.color }));
    g.appendChild(el('line', { x1: cx - 12, x2: cx + 12, y1, y2: y1, stroke: s.color, 'stroke-width': 3 }));
    const label = el('text', { x: cx, y: H - bottom + 14, 'text-anchor': 'middle', 'font-size': 9 });
    const [first, second] = s.short.split('|');
    label.appendChild(el('tspan', { x: cx, dy: 0 }, first));
    if (second) label.appendChild(el('tspan', { x: cx, dy: 11 }, second));
    g.appendChild(label);
    svg.appendChild(g);
  });
  return svg;
}

/** The numbers behind the boxes: per series, median / p90 / max of each axis and the cost. @param {any} ens */
function table(ens) {
  const dists = distributions(ens);
  const t = html(`<table class="ensemble-table"><caption>Over the samples: median / p90 / max (and min)</caption>
    <thead><tr><th scope="col"></th><th scope="col">x</th><th scope="col">y</th><th scope="col">ψ</th><th scope="col">cost</th>
    <th scope="col">aggregate</th><th scope="col">worst sample</th><th scope="col">diverged</th></tr></thead><tbody></tbody></table>`);
  t.querySelector('tbody').replaceChildren(...SERIES.filter((s) => dists[s.key]).map((s) => {
    const d = dists[s.key];
    const tr = html('<tr><th scope="row"></th><td class="num"></td><td class="num"></td><td class="num"></td><td class="num"></td><td class="num agg"></td><td class="num worst"></td><td class="num"></td></tr>');
    tr.dataset.series = s.key;
    tr.querySelector('th').textContent = s.label;
    const cells = tr.querySelectorAll('td');
    ['x', 'y', 'psi', 'cost'].forEach((w, i) => {
      const p = spread(d, w);
      cells[i].textContent = p ? `${fmt(p.median)} / ${fmt(p.p90)} / ${fmt(p.max)}` : '–';
      if (p) { cells[i].title = `min ${fmt(p.min)}`; cells[i].dataset.max = String(p.max); cells[i].dataset.median = String(p.median); }
    });
    cells[4].textContent = fmt(d.aggregate);
    cells[5].textContent = `#${d.worst_index}`;
    cells[6].textContent = String(d.diverged ?? 0);
    return tr;
  }));
  return t;
}

/**
 * The section for one ensemble of a job's result: facts, box plots per axis
 * and for the cost, the table, and the worst samples as buttons that run them.
 * @param {any} ens an entry of result.ensembles
 * @param {(what: {index: number, heldOut: boolean, which: 'best' | 'baseline'}, button: HTMLButtonElement) => void} onRunSample
 */
export function ensembleSection(ens, onRunSample) {
  const base = typeof ens.base === 'string' ? ens.base : ens.base?.name ?? '';
  const sec = html(`<section class="ensemble"><h4></h4><p class="hint ensemble-facts"></p>
    <div class="ensemble-plots"></div><div class="ensemble-table-slot"></div><p class="actions worst-links"></p></section>`);
  sec.dataset.ensemble = String(ens.index);
  sec.querySelector('h4').textContent = `Ensemble ${ens.index}: ${ens.samples} samples of ${base} (${ens.metric})`;
  sec.querySelector('.ensemble-facts').textContent = `Seed ${ens.seed}; held-out seed ${ens.held_out_seed}${ens.held_out ? ' (evaluated: the green boxes)' : ' (not evaluated)'}. `
    + 'Each box: median to p90, whisker min to max over the samples.';
  const plots = sec.querySelector('.ensemble-plots');
  for (const [what, title] of [['x', 'ITAE x'], ['y', 'ITAE y'], ['psi', 'ITAE ψ'], ['cost', 'cost per sample']]) {
    plots.appendChild(boxChart(ens, what, title));
  }
  sec.querySelector('.ensemble-table-slot').appendChild(scrollable(table(ens)));
  const links = sec.querySelector('.worst-links');
  /** @type {[string, any, boolean, 'best' | 'baseline'][]} */
  const worst = [
    ['Run the best on its worst sample', ens.best, false, 'best'],
    ['Run the baseline on its worst sample', ens.baseline, false, 'baseline'],
    ['Run the best on its worst held-out sample', ens.held_out?.best, true, 'best'],
  ];
  for (const [label, d, heldOut, which] of worst) {
    if (!d || !Number.isInteger(d.worst_index)) continue;
    const b = document.createElement('button');
    b.type = 'button';
    b.className = 'run-worst';
    b.dataset.which = which;
    b.dataset.heldOut = heldOut ? '1' : '0';
    b.dataset.index = String(d.worst_index);
    b.textContent = `${label} (#${d.worst_index})`;
    b.addEventListener('click', () => onRunSample({ index: d.worst_index, heldOut, which }, b));
    links.appendChild(b);
  }
  return sec;
}
