// Runs page: the stored runs with filters, sort and cursor pagination
// (GET /api/runs); open, tag, delete, download CSV, select several to compare.
import * as api from '../api.js';
import { toCsv, downloadBlob } from '../csv.js';
import { fillSelect } from '../form.js';
import { fmt } from '../plots.js';
import { clearErrors, formatTime, html, runItae, showError } from '../ui.js';

const TEMPLATE = `
<section class="page page-runs">
  <h2>Stored runs</h2>
  <form class="filters" novalidate>
    <label>Scenario <select name="scenario" id="runs-scenario"></select></label>
    <label>Controller <select name="controller" id="runs-controller"></select></label>
    <label>Tag <input name="tag" id="runs-tag" type="text" autocomplete="off"></label>
    <label>Created from <input name="created_after" id="runs-from" type="date"></label>
    <label>to <input name="created_before" id="runs-to" type="date"></label>
    <label>Sort <select name="sort" id="runs-sort">
      <option value="-created">newest first</option>
      <option value="created">oldest first</option>
      <option value="itae_sum">ITAE sum, best first</option>
      <option value="-itae_sum">ITAE sum, worst first</option>
    </select></label>
    <label>Per page <select name="limit" id="runs-limit"><option>10</option><option selected>25</option><option>50</option><option>100</option></select></label>
    <label>Parameter columns <input name="cols" id="runs-cols" type="text" autocomplete="off" placeholder="e.g. omega_11, kp_1"></label>
    <button type="submit">Apply</button>
  </form>
  <div class="runs-actions">
    <button type="button" id="runs-compare" disabled>Compare selected</button>
    <button type="button" id="runs-export">Export this page as CSV</button>
    <span class="selection-note" aria-live="polite"></span>
  </div>
  <div class="table-wrap"><table class="runs">
    <caption class="sr-only">Stored runs</caption>
    <thead><tr></tr></thead>
    <tbody></tbody>
  </table></div>
  <nav class="pager" aria-label="Pages of runs">
    <button type="button" id="runs-prev" disabled>← Previous</button>
    <span class="page-no"></span>
    <button type="button" id="runs-next" disabled>Next →</button>
  </nav>
</section>`;

// Columns: [key, heading, server sort key or null]. Parameter columns are added after "sat".
const COLUMNS = [
  ['select', '<span class="sr-only">Select</span>', null], ['id', 'Run', 'id'], ['created', 'Created', 'created'],
  ['scenario', 'Scenario', null], ['controller', 'Controller', null], ['label', 'Label', null], ['tags', 'Tags', null],
  ['itae_x', 'ITAE x', 'itae_x'], ['itae_y', 'ITAE y', 'itae_y'], ['itae_psi', 'ITAE ψ', 'itae_psi'], ['itae_sum', 'ITAE sum', 'itae_sum'],
  ['effort', 'Effort ∫|τ| dt', null], ['sat', 'Saturated', null],
];

/** Sum over the axes of the control energy (the effort the objective can weigh). @param {import('../api.js').Run} run */
function effort(run) {
  const e = run.metrics?.control_energy;
  return Array.isArray(e) ? e[0] + e[1] + e[2] : undefined;
}

/** The largest fraction of time any axis spent saturated. */
/** @param {import('../api.js').Run} run */
function saturation(run) {
  return Math.max(...run.metrics.saturated_fraction);
}

/** @param {import('../api.js').Run} run */
function itaeSum(run) {
  return run.itae_sum;
}

/** A date input's day as an ISO instant (start of that day, or of the next day for "to"). */
function dayBound(value, end) {
  if (!value) return '';
  const d = new Date(`${value}T00:00:00`);
  if (end) d.setDate(d.getDate() + 1);
  return d.toISOString();
}

export function mount(main, query) {
  const page = html(TEMPLATE);
  main.replaceChildren(page);
  const form = page.querySelector('form');
  const tbody = page.querySelector('tbody');
  const selected = new Set((query.get('select') || '').split(',').filter(Boolean));
  const cursors = [''];  // cursor of each page seen, for "Previous"
  let pageIndex = 0;
  let shown = [];
  let nextCursor = null;

  function filters() {
    return {
      scenario: form.scenario.value,
      controller: form.controller.value,
      tag: form.tag.value.trim(),
      created_after: dayBound(form.created_after.value, false),
      created_before: dayBound(form.created_before.value, true),
      sort: form.sort.value,
      limit: form.limit.value,
    };
  }

  function updateSelection() {
    const n = selected.size;
    page.querySelector('#runs-compare').disabled = n < 2;
    page.querySelector('.selection-note').textContent = n ? `${n} selected: ${[...selected].join(', ')}` : '';
  }

  function paramColumns() {
    return form.cols.value.split(',').map((c) => c.trim()).filter(Boolean);
  }

  /** Header cells; those the server can sort by are buttons (click again to reverse). */
  function header() {
    const sort = form.sort.value;
    const tr = page.querySelector('table.runs thead tr');
    tr.replaceChildren();
    for (const [key, heading, sortKey] of COLUMNS) {
      const th = document.createElement('th');
      th.scope = 'col';
      th.dataset.col = key;
      if (sortKey) {
        const b = document.createElement('button');
        b.type = 'button';
        b.className = 'sort';
        b.innerHTML = heading;
        const dir = sort === sortKey ? 'ascending' : sort === `-${sortKey}` ? 'descending' : null;
        if (dir) { th.setAttribute('aria-sort', dir); b.append(dir === 'ascending' ? ' ▲' : ' ▼'); }
        b.addEventListener('click', () => {
          setSort(sort === sortKey ? `-${sortKey}` : sortKey);
          apply();
        });
        th.appendChild(b);
      } else {
        th.innerHTML = heading;
      }
      tr.appendChild(th);
    }
    for (const name of paramColumns()) {
      const th = document.createElement('th');
      th.scope = 'col';
      th.dataset.col = `param:${name}`;
      th.textContent = name;
      tr.appendChild(th);
    }
    tr.insertAdjacentHTML('beforeend', '<th scope="col">Actions</th>');
  }

  /** Sort keys from a header are offered in the select too (it holds the common ones). */
  function setSort(value) {
    if (![...form.sort.options].some((o) => o.value === value)) {
      const o = document.createElement('option');
      o.value = value;
      o.textContent = value.startsWith('-') ? `${value.slice(1)}, descending` : `${value}, ascending`;
      form.sort.appendChild(o);
    }
    form.sort.value = value;
  }

  /** @param {import('../api.js').Run} run */
  function row(run) {
    const tr = html(`<tr>
      <td><input type="checkbox" class="select"></td><td class="id"><a></a></td><td class="created"></td>
      <td class="scenario"></td><td class="controller"></td><td class="label"></td><td class="tags"></td>
      <td class="num"></td><td class="num"></td><td class="num"></td><td class="num sum"></td>
      <td class="num effort"></td><td class="num sat"></td>
      <td class="row-actions">
        <button type="button" data-act="tag">Tag</button>
        <a data-act="csv">CSV</a>
        <button type="button" data-act="delete" class="danger">Delete</button>
      </td></tr>`);
    tr.dataset.run = run.id;
    const box = tr.querySelector('.select');
    box.checked = selected.has(String(run.id));
    box.setAttribute('aria-label', `select run ${run.id}`);
    box.addEventListener('change', () => {
      if (box.checked) selected.add(String(run.id)); else selected.delete(String(run.id));
      updateSelection();
    });
    const link = tr.querySelector('.id a');
    link.href = `#/run?run=${encodeURIComponent(run.id)}`;
    link.textContent = run.id;
    tr.querySelector('.created').textContent = formatTime(run.created_at);
    tr.querySelector('.scenario').textContent = run.scenario;
    tr.querySelector('.controller').textContent = run.controller;
    tr.querySelector('.label').textContent = run.label || '';
    tr.querySelector('.tags').textContent = (run.tags || []).join(', ');
    if (run.metrics?.diverged) tr.classList.add('diverged');
    const itae = runItae(run) || [];
    const cells = tr.querySelectorAll('td.num');
    [itae[0], itae[1], itae[2], itaeSum(run)].forEach((v, i) => { cells[i].textContent = fmt(v); cells[i].dataset.value = String(v); });
    const e = effort(run);
    tr.querySelector('.effort').textContent = fmt(e);
    const sat = saturation(run);
    tr.querySelector('.sat').textContent = sat === undefined ? '–' : `${fmt(100 * sat)} %`;
    const actions = tr.querySelector('.row-actions');
    for (const name of paramColumns()) {
      const td = document.createElement('td');
      td.className = 'num param';
      td.dataset.param = name;
      const v = run.params?.[name];
      td.textContent = v === undefined ? '–' : fmt(v);
      actions.before(td);
    }
    const csv = tr.querySelector('[data-act=csv]');
    csv.href = `/api/runs/${encodeURIComponent(run.id)}.csv`;
    csv.setAttribute('download', `run-${run.id}.csv`);
    tr.querySelector('[data-act=tag]').addEventListener('click', () => editTags(tr, run));
    tr.querySelector('[data-act=delete]').addEventListener('click', async () => {
      if (!confirm(`Delete run ${run.id} and its series?`)) return;
      try {
        await api.deleteRun(run.id);
        selected.delete(String(run.id));
        updateSelection();
        await load();
      } catch (e) { showError(e, `delete run ${run.id}`); }
    });
    return tr;
  }

  /** Filters, sort and columns in the address, so a view can be reloaded or shared. */
  function saveToUrl() {
    const q = new URLSearchParams();
    for (const [k, v] of [['scenario', form.scenario.value], ['controller', form.controller.value], ['tag', form.tag.value.trim()],
      ['from', form.created_after.value], ['to', form.created_before.value], ['sort', form.sort.value === '-created' ? '' : form.sort.value],
      ['limit', form.limit.value === '25' ? '' : form.limit.value], ['cols', paramColumns().join(',')],
      ['select', [...selected].join(',')]]) {
      if (v) q.set(k, v);
    }
    const s = q.toString();
    history.replaceState(null, '', `#/runs${s ? `?${s}` : ''}`);
  }

  function apply() {
    cursors.length = 1;
    pageIndex = 0;
    saveToUrl();
    header();
    load();
  }

  function editTags(tr, run) {
    const cell = tr.querySelector('.tags');
    const editor = html(`<form class="tag-editor"><input type="text" aria-label="tags, comma separated">
      <button type="submit">Save</button><button type="button" data-act="cancel">Cancel</button></form>`);
    const input = editor.querySelector('input');
    input.value = (run.tags || []).join(', ');
    cell.replaceChildren(editor);
    input.focus();
    editor.querySelector('[data-act=cancel]').addEventListener('click', () => { cell.textContent = (run.tags || []).join(', '); });
    editor.addEventListener('submit', async (ev) => {
      ev.preventDefault();
      const tags = input.value.split(',').map((s) => s.trim()).filter(Boolean);
      try {
        const updated = await api.setRunTags(run.id, tags);
        run.tags = updated.tags;
        cell.textContent = run.tags.join(', ');
      } catch (e) { showError(e, `tag run ${run.id}`); }
    });
  }

  async function load() {
    clearErrors();
    try {
      const answer = await api.listRuns({ ...filters(), cursor: cursors[pageIndex] });
      shown = api.items(answer);
      nextCursor = answer.next_cursor || null;
      tbody.replaceChildren(...shown.map(row));
      if (!shown.length) tbody.innerHTML = `<tr><td colspan="${COLUMNS.length + paramColumns().length + 1}" class="empty">No runs match.</td></tr>`;
      page.querySelector('#runs-prev').disabled = pageIndex === 0;
      page.querySelector('#runs-next').disabled = !nextCursor;
      page.querySelector('.page-no').textContent = `page ${pageIndex + 1}`;
    } catch (e) { showError(e, 'runs'); }
  }

  form.addEventListener('submit', (ev) => {
    ev.preventDefault();
    apply();
  });
  page.querySelector('#runs-next').addEventListener('click', () => {
    cursors[pageIndex + 1] = nextCursor;
    pageIndex += 1;
    load();
  });
  page.querySelector('#runs-prev').addEventListener('click', () => { pageIndex = Math.max(0, pageIndex - 1); load(); });
  page.querySelector('#runs-compare').addEventListener('click', () => { location.hash = `#/compare?runs=${[...selected].join(',')}`; });
  page.querySelector('#runs-export').addEventListener('click', () => {
    const cols = paramColumns();
    const head = ['id', 'created_at', 'scenario', 'controller', 'label', 'tags', 'itae_x', 'itae_y', 'itae_psi', 'itae_sum', 'effort', 'saturated_fraction_max', ...cols];
    const rows = shown.map((r) => {
      const v = runItae(r) || [];
      return [r.id, r.created_at, r.scenario, r.controller, r.label, (r.tags || []).join(' '), v[0], v[1], v[2], itaeSum(r), effort(r), saturation(r),
        ...cols.map((c) => r.params?.[c])];
    });
    downloadBlob(new Blob([toCsv(head, rows)], { type: 'text/csv' }), 'runs.csv');
  });

  (async () => {
    try {
      const [scenarios, controllers] = await Promise.all([api.scenarios(), api.controllers()]);
      fillSelect(form.scenario, [{ value: '', label: 'any' }, ...scenarios.map((s) => ({ value: s.name }))], query.get('scenario') || '');
      fillSelect(form.controller, [{ value: '', label: 'any' }, ...controllers.map((c) => ({ value: c.name }))], query.get('controller') || '');
    } catch (e) { showError(e, 'catalog'); }
    form.tag.value = query.get('tag') || '';
    form.created_after.value = query.get('from') || '';
    form.created_before.value = query.get('to') || '';
    if (query.get('sort')) setSort(query.get('sort'));
    if (query.get('limit')) form.limit.value = query.get('limit');
    form.cols.value = query.get('cols') || '';
    updateSelection();
    header();
    await load();
  })();
  return null;
}
