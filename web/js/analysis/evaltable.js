// The evaluations of a tuning job as a table: index, objective, every searched
// parameter, feasible, stage. Sort by any column (click its header, again to
// reverse), filter by stage, feasibility and an objective ceiling (and by the
// parallel-coordinates brush), export what is shown as CSV; a click on a row
// (or Enter on it) opens that point as a run.
import { downloadBlob, toCsv } from '../csv.js';
import { fmt } from '../plots.js';

const PAGE = 200;  // rows drawn at once; the rest behind "show more"

export class EvaluationTable {
  constructor(parent, { names, onOpen, fileStem }) {
    this.names = names;
    this.onOpen = onOpen;
    this.fileStem = fileStem;
    this.sort = { key: 'index', dir: 1 };
    this.brushed = null;
    this.limit = PAGE;
    this.evaluations = [];
    this.el = document.createElement('section');
    this.el.className = 'eval-table';
    this.el.innerHTML = `<div class="filters">
        <label>Stage <select class="f-stage"><option value="">any</option></select></label>
        <label class="check"><input type="checkbox" class="f-feasible"> feasible only</label>
        <label>Objective at most <input type="number" class="f-max" step="any" inputmode="decimal"></label>
        <button type="button" class="csv">Export shown as CSV</button>
        <span class="count" aria-live="polite"></span>
      </div>
      <div class="table-wrap"><table class="evaluations"><thead><tr></tr></thead><tbody></tbody></table></div>
      <button type="button" class="more" hidden>Show more</button>`;
    parent.appendChild(this.el);
    for (const sel of ['.f-stage', '.f-feasible', '.f-max']) this.el.querySelector(sel).addEventListener('input', () => this.render());
    this.el.querySelector('.csv').addEventListener('click', () => this.exportCsv());
    this.el.querySelector('.more').addEventListener('click', () => { this.limit += PAGE; this.render(); });
    this.header();
  }

  columns() {
    return [['index', '#'], ['objective', 'objective'], ...this.names.map((n) => [`p:${n}`, n]), ['feasible', 'feasible'], ['stage', 'stage']];
  }

  cell(e, key) {
    if (key.startsWith('p:')) return e.params[key.slice(2)];
    return e[key];
  }

  header() {
    const tr = this.el.querySelector('thead tr');
    tr.replaceChildren(...this.columns().map(([key, label]) => {
      const th = document.createElement('th');
      th.scope = 'col';
      th.dataset.col = key;
      const b = document.createElement('button');
      b.type = 'button';
      b.className = 'sort';
      b.textContent = label + (this.sort.key === key ? (this.sort.dir > 0 ? ' ▲' : ' ▼') : '');
      if (this.sort.key === key) th.setAttribute('aria-sort', this.sort.dir > 0 ? 'ascending' : 'descending');
      b.addEventListener('click', () => {
        this.sort = { key, dir: this.sort.key === key ? -this.sort.dir : 1 };
        this.header();
        this.render();
      });
      th.appendChild(b);
      return th;
    }));
  }

  update(evaluations) {
    this.evaluations = evaluations;
    const stages = [...new Set(evaluations.map((e) => e.stage).filter(Boolean))];
    const sel = this.el.querySelector('.f-stage');
    if (sel.options.length !== stages.length + 1) {
      const keep = sel.value;
      sel.replaceChildren(new Option('any', ''), ...stages.map((s) => new Option(s, s)));
      sel.value = stages.includes(keep) ? keep : '';
    }
    this.render();
  }

  /** Restricts the rows to these evaluation positions (the brush), or all for null. */
  setBrushed(indices) {
    this.brushed = indices ? new Set(indices) : null;
    this.render();
  }

  shown() {
    const stage = this.el.querySelector('.f-stage').value;
    const feasible = this.el.querySelector('.f-feasible').checked;
    const maxRaw = this.el.querySelector('.f-max').value;
    const max = maxRaw === '' ? Infinity : Number(maxRaw);
    const rows = this.evaluations.filter((e, k) => (!this.brushed || this.brushed.has(k))
      && (!stage || e.stage === stage) && (!feasible || e.feasible !== false) && e.objective <= max);
    const { key, dir } = this.sort;
    const v = (e) => this.cell(e, key);
    return rows.sort((a, b) => {
      const x = v(a); const y = v(b);
      if (typeof x === 'string' || typeof y === 'string') return dir * String(x ?? '').localeCompare(String(y ?? ''));
      return dir * ((x ?? Infinity) - (y ?? Infinity));
    });
  }

  render() {
    const rows = this.shown();
    const tbody = this.el.querySelector('tbody');
    const cols = this.columns();
    tbody.replaceChildren(...rows.slice(0, this.limit).map((e) => {
      const tr = document.createElement('tr');
      tr.dataset.index = e.index;
      tr.tabIndex = 0;
      tr.title = 'open this point as a run';
      for (const [key] of cols) {
        const td = document.createElement('td');
        const v = this.cell(e, key);
        if (typeof v === 'number') { td.className = 'num'; td.textContent = key === 'index' ? String(v) : fmt(v); td.dataset.value = String(v); }
        else td.textContent = v === undefined ? '–' : String(v);
        tr.appendChild(td);
      }
      if (e.feasible === false) tr.classList.add('infeasible');
      tr.addEventListener('click', () => this.onOpen(e));
      tr.addEventListener('keydown', (k) => { if (k.key === 'Enter') this.onOpen(e); });
      return tr;
    }));
    this.el.querySelector('.more').hidden = rows.length <= this.limit;
    this.el.querySelector('.count').textContent = `${rows.length} of ${this.evaluations.length} evaluations`;
    this.el.dataset.shown = String(rows.length);
  }

  exportCsv() {
    const cols = this.columns();
    const rows = this.shown().map((e) => cols.map(([key]) => this.cell(e, key)));
    downloadBlob(new Blob([toCsv(cols.map(([key, label]) => (key.startsWith('p:') ? key.slice(2) : label)), rows)], { type: 'text/csv' }),
      `${this.fileStem}-evaluations.csv`);
  }

  destroy() { this.el.remove(); }
}
