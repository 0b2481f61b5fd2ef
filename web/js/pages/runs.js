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
    <button type="submit">Apply</button>
  </form>
  <div class="runs-actions">
    <button type="button" id="runs-compare" disabled>Compare selected</button>
    <button type="button" id="runs-export">Export this page as CSV</button>
    <span class="selection-note" aria-live="polite"></span>
  </div>
  <div class="table-wrap"><table class="runs">
    <caption class="sr-only">Stored runs</caption>
    <thead><tr>
      <th scope="col"><span class="sr-only">Select</span></th><th scope="col">Run</th><th scope="col">Created</th>
      <th scope="col">Scenario</th><th scope="col">Controller</th><th scope="col">Tags</th>
      <th scope="col">ITAE x</th><th scope="col">ITAE y</th><th scope="col">ITAE ψ</th><th scope="col">ITAE sum</th>
      <th scope="col">Actions</th></tr></thead>
    <tbody></tbody>
  </table></div>
  <nav class="pager" aria-label="Pages of runs">
    <button type="button" id="runs-prev" disabled>← Previous</button>
    <span class="page-no"></span>
    <button type="button" id="runs-next" disabled>Next →</button>
  </nav>
</section>`;

function itaeSum(run) {
  const s = run.metrics?.itae_sum ?? run.itae_sum;
  if (s !== undefined) return s;
  const v = runItae(run);
  return v ? v[0] + v[1] + v[2] : undefined;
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

  function row(run) {
    const tr = html(`<tr>
      <td><input type="checkbox" class="select"></td><td class="id"><a></a></td><td class="created"></td>
      <td class="scenario"></td><td class="controller"></td><td class="tags"></td>
      <td class="num"></td><td class="num"></td><td class="num"></td><td class="num sum"></td>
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
    tr.querySelector('.tags').textContent = (run.tags || []).join(', ');
    const itae = runItae(run) || [];
    const cells = tr.querySelectorAll('td.num');
    [itae[0], itae[1], itae[2], itaeSum(run)].forEach((v, i) => { cells[i].textContent = fmt(v); });
    const csv = tr.querySelector('[data-act=csv]');
    csv.href = `/api/runs/${encodeURIComponent(run.id)}.csv`;
    csv.setAttribute('download', `run-${run.id}.csv`);
    tr.querySelector('[data-act=tag]').addEventListener('click', () => editTags(tr, run));
    tr.querySelector('[data-act=delete]').addEventListener('click', async () => {
      if (!confirm(`Delete run ${run.id} and its series?`)) return;
      try {
        await api.del(`/api/runs/${encodeURIComponent(run.id)}`);
        selected.delete(String(run.id));
        updateSelection();
        await load();
      } catch (e) { showError(e, `delete run ${run.id}`); }
    });
    return tr;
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
        const updated = await api.patch(`/api/runs/${encodeURIComponent(run.id)}`, { tags });
        run.tags = updated?.tags ?? tags;
        cell.textContent = run.tags.join(', ');
      } catch (e) { showError(e, `tag run ${run.id}`); }
    });
  }

  async function load() {
    clearErrors();
    try {
      const answer = await api.get(api.withQuery('/api/runs', { ...filters(), cursor: cursors[pageIndex] }));
      shown = api.items(answer);
      nextCursor = answer.next_cursor || null;
      tbody.replaceChildren(...shown.map(row));
      if (!shown.length) tbody.innerHTML = '<tr><td colspan="11" class="empty">No runs match.</td></tr>';
      page.querySelector('#runs-prev').disabled = pageIndex === 0;
      page.querySelector('#runs-next').disabled = !nextCursor;
      page.querySelector('.page-no').textContent = `page ${pageIndex + 1}`;
    } catch (e) { showError(e, 'runs'); }
  }

  form.addEventListener('submit', (ev) => {
    ev.preventDefault();
    cursors.length = 1;
    pageIndex = 0;
    load();
  });
  page.querySelector('#runs-next').addEventListener('click', () => {
    cursors[pageIndex + 1] = nextCursor;
    pageIndex += 1;
    load();
  });
  page.querySelector('#runs-prev').addEventListener('click', () => { pageIndex = Math.max(0, pageIndex - 1); load(); });
  page.querySelector('#runs-compare').addEventListener('click', () => { location.hash = `#/compare?runs=${[...selected].join(',')}`; });
  page.querySelector('#runs-export').addEventListener('click', () => {
    const header = ['id', 'created_at', 'scenario', 'controller', 'tags', 'itae_x', 'itae_y', 'itae_psi', 'itae_sum'];
    const rows = shown.map((r) => {
      const v = runItae(r) || [];
      return [r.id, r.created_at, r.scenario, r.controller, (r.tags || []).join(' '), v[0], v[1], v[2], itaeSum(r)];
    });
    downloadBlob(new Blob([toCsv(header, rows)], { type: 'text/csv' }), 'runs.csv');
  });

  (async () => {
    try {
      const [scenarios, controllers] = await Promise.all([api.scenarios(), api.controllers()]);
      fillSelect(form.scenario, [{ value: '', label: 'any' }, ...scenarios.map((s) => ({ value: s.name }))], query.get('scenario') || '');
      fillSelect(form.controller, [{ value: '', label: 'any' }, ...controllers.map((c) => ({ value: c.name }))], query.get('controller') || '');
    } catch (e) { showError(e, 'catalog'); }
    updateSelection();
    await load();
  })();
  return null;
}
