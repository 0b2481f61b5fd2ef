// The ITAE table in the form of the paper's Tables 3 and 4 (eq. 65, per axis
// x, y, psi), with each value's ratio to the best of its column, and for the
// paper's cases the paper's own numbers beside ours. Also the full metrics table.
import { fmt } from './plots.js';

/** Paper Table 3 (case 1) and Table 4 (case 2), [x, y, psi], by our controller names. */
export const PAPER_ITAE = {
  'paper-case1': {
    table: 'Table 3',
    rows: { tlc: [2.991, 2.643, 0.102], backstepping: [44.77, 53.32, 2.427], adsmc: [44.6, 76.49, 4.369], pid: [59.92, 81.02, 3.574] },
  },
  'paper-case2': {
    table: 'Table 4',
    rows: { tlc: [3.428, 7.493, 1.141], backstepping: [451.4, 533.6, 24.62], adsmc: [88.36, 162, 16.87], pid: [600.4, 812.6, 34.93] },
  },
};
const PAPER_NAMES = { tlc: 'proposed', backstepping: 'backstepping with integrator', adsmc: 'adaptive SMC', pid: 'PID' };
const AXES = ['x', 'y', 'ψ'];

/** Per axis, the smallest value over the rows that did not diverge (a diverged run is never "best"). */
function columnBest(rows, get) {
  const ok = rows.filter((r) => !r.diverged);
  return [0, 1, 2].map((a) => Math.min(...ok.map(get).filter(Boolean).map((v) => v[a]).filter(Number.isFinite)));
}

function valueCell(v, best, diverged = false) {
  const td = document.createElement('td');
  td.className = 'num';
  if (v === undefined || v === null) { td.textContent = '–'; return td; }
  td.dataset.value = String(v);
  const ratio = !diverged && best > 0 && Number.isFinite(v) ? v / best : NaN;
  td.innerHTML = `<span class="v"></span> <span class="ratio"></span>`;
  td.querySelector('.v').textContent = fmt(v);
  const r = td.querySelector('.ratio');
  if (Number.isFinite(ratio)) {
    r.textContent = ratio === 1 ? 'best' : `×${ratio.toPrecision(3)}`;
    r.title = `best of the column is ${(100 / ratio).toPrecision(3)} % of this value`;
    if (ratio === 1) td.classList.add('best');
  }
  return td;
}

/**
 * rows: [{label, controller, itae: [x, y, psi], runId, diverged}]. For the
 * paper's cases adds the paper's value and its ratio to the paper's best
 * beside ours. A diverged row is flagged and takes no part in "best".
 */
export function itaeTable(rows, scenarioName) {
  const paper = PAPER_ITAE[scenarioName];
  const table = document.createElement('table');
  table.className = 'itae';
  const caption = document.createElement('caption');
  caption.textContent = `ITAE = ∫ t |η_d − η| dt per axis (eq. 65) on ${scenarioName}, ratio to the best of each column`
    + (paper ? `; paper: ${paper.table}` : '');
  table.appendChild(caption);
  const head = ['Controller', ...AXES.map((a) => `ITAE ${a}`)];
  if (paper) head.push(...AXES.map((a) => `paper ITAE ${a}`));
  table.insertAdjacentHTML('beforeend', `<thead><tr>${head.map((h) => `<th scope="col">${h}</th>`).join('')}</tr></thead>`);
  const body = document.createElement('tbody');
  const ours = columnBest(rows, (r) => r.itae);
  const paperRows = paper ? rows.map((r) => paper.rows[r.controller]) : [];
  const paperBest = paper ? columnBest(Object.values(paper.rows).map((v) => ({ v })), (r) => r.v) : null;
  rows.forEach((r, i) => {
    const tr = document.createElement('tr');
    tr.dataset.controller = r.controller;
    if (r.runId !== undefined) tr.dataset.run = r.runId;
    const th = document.createElement('th');
    th.scope = 'row';
    if (r.runId !== undefined) {
      const a = document.createElement('a');
      a.href = `#/run?run=${encodeURIComponent(r.runId)}`;
      a.textContent = r.label;
      th.appendChild(a);
    } else {
      th.textContent = r.label;
    }
    if (r.diverged) {
      tr.classList.add('diverged');
      th.insertAdjacentHTML('beforeend', ' <span class="flag">diverged</span>');
    }
    if (paper && PAPER_NAMES[r.controller]) th.title = `paper: ${PAPER_NAMES[r.controller]}`;
    tr.appendChild(th);
    for (let a = 0; a < 3; a++) tr.appendChild(valueCell(r.itae?.[a], ours[a], r.diverged));
    if (paper) {
      for (let a = 0; a < 3; a++) {
        const td = valueCell(paperRows[i]?.[a], paperBest[a]);
        td.classList.add('paper');
        tr.appendChild(td);
      }
    }
    body.appendChild(tr);
  });
  table.appendChild(body);
  return table;
}

/**
 * The line that explains the gap to the paper's Table 3/4 beside our numbers:
 * the measured reason, our ITAE against the filtered reference eta_d* (itae_vs_filtered) beside the
 * ITAE against eta_d, for the tlc rows.
 * rows: [{controller, itae, metrics}]. null when the scenario is not the paper's.
 */
export function paperGapNote(rows, scenarioName) {
  if (!PAPER_ITAE[scenarioName]) return null;
  const p = document.createElement('p');
  p.className = 'gap-note';
  const tlc = rows.find((r) => r.controller === 'tlc' && r.metrics?.itae_vs_filtered);
  let text = 'Our ITAE is measured against the true reference η_d (eq. 65). ';
  if (tlc) {
    text += `Most of the gap to the paper is the NTD filter's lag on the ramping reference: against the filtered reference η_d* the same tlc run has ITAE ${tlc.metrics.itae_vs_filtered.map(fmt).join(' / ')} (itae_vs_filtered) instead of ${tlc.itae.map(fmt).join(' / ')}. `;
  } else {
    text += 'The paper does not say which reference its tables use; the filtered reference η_d* (itae_vs_filtered, in each run\'s metrics) explains most of the gap. ';
  }
  // The convention that fits the paper best, measured by `vesseltune reproduce --variant`.
  text += 'The paper\'s tables are matched best by an ITAE against η_d* with the heading starting on the reference (vesseltune reproduce --variant list). ';
  p.textContent = text;
  const a = document.createElement('a');
  a.href = 'vendor/docs/reproduction.md';
  a.textContent = 'docs/reproduction.md';
  a.target = '_blank';
  p.append('See ', a, '.');
  return p;
}

/** @type {Array<[string, string, (v: number) => string]>} */
const EFFORT_ROWS = [
  ['control_energy', 'control energy ∫|τ| dt', (v) => fmt(v)],
  ['saturated_fraction', 'time saturated', (v) => `${fmt(100 * v)} %`],
];

/** Control effort and saturation per axis beside the ITAE: rows [{label, metrics, runId}]. */
export function effortTable(rows) {
  const table = document.createElement('table');
  table.className = 'effort';
  const head = ['Controller', ...EFFORT_ROWS.flatMap(([, label]) => ['τ1', 'τ2', 'τ3'].map((a) => `${label} ${a}`))];
  table.innerHTML = `<caption>Control effort and saturation (surge, sway, yaw)</caption><thead><tr>${head.map((h) => `<th scope="col">${h}</th>`).join('')}</tr></thead>`;
  const body = document.createElement('tbody');
  for (const r of rows) {
    const tr = document.createElement('tr');
    if (r.runId !== undefined) tr.dataset.run = r.runId;
    const th = document.createElement('th');
    th.scope = 'row';
    th.textContent = r.label;
    tr.appendChild(th);
    for (const [key, , show] of EFFORT_ROWS) {
      for (let a = 0; a < 3; a++) {
        const td = document.createElement('td');
        td.className = 'num';
        td.dataset.metric = key;
        const v = r.metrics?.[key]?.[a];
        td.textContent = v === undefined ? '–' : show(v);
        if (v !== undefined) td.dataset.value = String(v);
        tr.appendChild(td);
      }
    }
    body.appendChild(tr);
  }
  table.appendChild(body);
  return table;
}

const METRIC_ROWS = [
  ['itae', 'ITAE vs η_d (eq. 65)'],
  ['itae_vs_filtered', 'ITAE vs η_d* (filtered reference)'],
  ['iae', 'IAE ∫|e| dt'],
  ['ise', 'ISE ∫e² dt'],
  ['max_error_after_settle', 'max |e| after settling'],
  ['control_energy', 'control energy ∫|τ| dt'],
  ['total_variation', 'total variation of τ'],
  ['saturated_fraction', 'fraction of time saturated'],
];

/** Every per-axis metric of one run, plus the scalars. */
export function metricsTable(metrics) {
  const table = document.createElement('table');
  table.className = 'metrics';
  table.innerHTML = '<caption>Metrics (axes x, y, ψ; for τ: surge, sway, yaw)</caption>'
    + '<thead><tr><th scope="col">Metric</th><th scope="col">x / τ1</th><th scope="col">y / τ2</th><th scope="col">ψ / τ3</th></tr></thead>';
  const body = document.createElement('tbody');
  for (const [key, label] of METRIC_ROWS) {
    const v = metrics[key];
    if (!Array.isArray(v)) continue;
    const tr = document.createElement('tr');
    tr.dataset.metric = key;
    tr.innerHTML = `<th scope="row"></th>${v.map(() => '<td class="num"></td>').join('')}`;
    tr.querySelector('th').textContent = label;
    tr.querySelectorAll('td').forEach((td, i) => { td.textContent = fmt(v[i]); td.dataset.value = String(v[i]); });
    body.appendChild(tr);
  }
  const scalars = [['itae_sum', 'ITAE sum'], ['settle_time', 'settling window starts (s)'], ['steps', 'steps'], ['wall_ms', 'wall time (ms)']];
  for (const [key, label] of scalars) {
    if (metrics[key] === undefined) continue;
    const tr = document.createElement('tr');
    tr.dataset.metric = key;
    tr.innerHTML = '<th scope="row"></th><td class="num" colspan="3"></td>';
    tr.querySelector('th').textContent = label;
    tr.querySelector('td').textContent = fmt(metrics[key]);
    body.appendChild(tr);
  }
  if (metrics.diverged) {
    body.insertAdjacentHTML('beforeend', `<tr class="diverged"><th scope="row">diverged</th><td colspan="3">at t = ${fmt(metrics.diverged_at)} s</td></tr>`);
  }
  table.appendChild(body);
  return table;
}
