// Scenarios page: the list (built-in and stored), an editor generated from the
// scenario JSON Schema (GET /api/schemas/scenario.json, web/js/schemaform.js),
// the preview of the reference path and of the true disturbance per axis
// (POST /api/scenarios/preview) redrawn while typing, save (POST, or PUT for a
// stored scenario kept under its name), delete, and "use in run / compare /
// tuning", which opens those pages with the scenario picked.
// #/scenarios?name=X opens X in the editor (a built-in as a copy to save under a new name).
import * as api from '../api.js';
import { PALETTE, REFERENCE_COLOR, TimePlot, XYPlot } from '../plots.js';
import { SchemaForm } from '../schemaform.js';
import { busy, clearErrors, html, showError } from '../ui.js';

const PREVIEW_POINTS = 2000;
const PREVIEW_DELAY_MS = 250;
// The editor edits complete scenarios: a base and the server's notes are not fields of the form.
const NOT_EDITED = ['base', 'modified', 'derived_from'];

const TEMPLATE = `
<section class="page page-scenarios">
  <h2>Scenarios</h2>
  <details class="scenario-list" open><summary>Built-in and stored scenarios</summary>
    <div class="table-wrap"><table class="scenarios-table">
      <thead><tr><th scope="col">Name</th><th scope="col">Kind</th><th scope="col">Vessel</th><th scope="col">Reference</th>
      <th scope="col">T</th><th scope="col">Description</th><th scope="col">Actions</th></tr></thead><tbody></tbody></table></div>
  </details>
  <section class="scenario-editor">
    <h3 class="editor-title">Editor</h3>
    <p class="hint editor-hint"></p>
    <form class="scenario-form" novalidate>
      <div class="schema-slot"></div>
      <div class="actions">
        <button type="submit" class="primary" id="scen-save">Save</button>
        <button type="button" class="danger" id="scen-delete" hidden>Delete</button>
        <button type="button" id="scen-run" disabled>Use in run</button>
        <button type="button" id="scen-compare" disabled>Use in compare</button>
        <button type="button" id="scen-tune" disabled>Use in tuning</button>
        <span class="form-note" aria-live="polite"></span>
      </div>
    </form>
    <section class="scenario-preview" aria-live="off"><h3>Preview (reference and true disturbance, before running)</h3>
      <p class="hint preview-status"></p>
      <div class="figures preview-plots"><div class="preview-path"></div><div class="preview-disturbance"></div></div>
    </section>
  </section>
</section>`;

/** @param {any} s */
const isBuiltin = (s) => Boolean(s?.builtin);

export function mount(main, query) {
  const page = html(TEMPLATE);
  main.replaceChildren(page);
  const slot = page.querySelector('.schema-slot');
  const note = page.querySelector('.form-note');
  const status = page.querySelector('.preview-status');
  const previewBox = page.querySelector('.scenario-preview');
  let alive = true;
  let schema = null;
  /** @type {SchemaForm | null} */
  let form = null;
  let list = [];
  /** The stored scenario the editor holds under its own name (PUT on save), or null (POST). */
  let stored = null;
  /** The saved name the "use in" buttons pass on, or null while the editor holds unsaved changes. */
  let saved = null;
  let timer = 0;
  let asked = 0;      // preview requests sent
  let answered = 0;   // the newest one shown
  const plots = { path: null, axes: [], current: null };

  function destroyPlots() {
    plots.path?.destroy();
    for (const p of plots.axes) p.destroy();
    plots.current?.destroy();
    plots.path = null;
    plots.axes = [];
    plots.current = null;
    page.querySelector('.preview-path').replaceChildren();
    page.querySelector('.preview-disturbance').replaceChildren();
  }

  function setSaved(name) {
    saved = name;
    for (const id of ['#scen-run', '#scen-compare', '#scen-tune']) {
      const b = page.querySelector(id);
      b.disabled = !name;
      b.title = name ? `open that page with ${name} picked` : 'save the scenario first: runs, comparisons and tunings take it by name';
    }
    page.querySelector('#scen-delete').hidden = !stored;
  }

  // ---------- the list ----------
  async function loadList() {
    list = await api.scenarios();
    if (!alive) return;
    const tbody = page.querySelector('.scenarios-table tbody');
    tbody.replaceChildren(...list.map((s) => {
      const any = /** @type {any} */ (s);
      const tr = html(`<tr><th scope="row"></th><td class="kind"></td><td></td><td></td><td class="num"></td><td class="desc"></td>
        <td class="row-actions"><button type="button" class="link" data-act="edit"></button>
        <a data-act="run">run</a> <a data-act="compare">compare</a> <a data-act="tune">tune</a></td></tr>`);
      tr.dataset.scenario = s.name;
      tr.dataset.builtin = isBuiltin(any) ? '1' : '0';
      tr.querySelector('th').textContent = s.name;
      tr.querySelector('.kind').textContent = isBuiltin(any) ? 'built-in' : (any.modified ? 'stored (modified)' : 'stored');
      const cells = tr.querySelectorAll('td');
      cells[1].textContent = typeof s.vessel === 'string' ? s.vessel : s.vessel?.name ?? '';
      cells[2].textContent = s.reference?.kind ?? '';
      cells[3].textContent = s.T;
      cells[4].textContent = s.description || '';
      const edit = tr.querySelector('[data-act=edit]');
      edit.textContent = isBuiltin(any) ? 'copy' : 'edit';
      edit.title = isBuiltin(any) ? 'built-ins are read-only: edit a copy' : 'edit this stored scenario';
      edit.addEventListener('click', () => openScenario(s.name));
      const n = encodeURIComponent(s.name);
      tr.querySelector('[data-act=run]').href = `#/run?scenario=${n}`;
      tr.querySelector('[data-act=compare]').href = `#/compare?scenario=${n}`;
      tr.querySelector('[data-act=tune]').href = `#/tuning?scenario=${n}`;
      return tr;
    }));
  }

  // ---------- the editor ----------
  /** A name for a copy that no scenario has yet. */
  function freeName(base) {
    const names = new Set(list.map((s) => s.name));
    for (let i = 1; ; i++) {
      const n = `${base}-copy${i > 1 ? i : ''}`;
      if (!names.has(n)) return n;
    }
  }

  /** The editor on `value`; `storedName` when it is a stored scenario kept under its name. */
  function edit(value, storedName, hint) {
    stored = storedName;
    form = new SchemaForm(slot, schema, value, { omit: NOT_EDITED, onChange: changed });
    page.querySelector('.editor-title').textContent = storedName ? `Editing ${storedName}` : `New scenario ${value.name ?? ''}`;
    page.querySelector('.editor-hint').textContent = hint;
    setSaved(storedName);
    note.textContent = '';
    schedulePreview(0);
  }

  async function openScenario(name) {
    clearErrors();
    try {
      const s = /** @type {any} */ (await api.scenario(name));
      if (!alive) return;
      const value = { ...s };
      for (const k of [...NOT_EDITED, 'builtin']) delete value[k];
      if (isBuiltin(s)) {
        value.name = freeName(name);
        edit(value, null, `A copy of the built-in ${name} (built-ins are read-only): change it, then save it under its own name.`);
      } else {
        edit(value, name, `The stored scenario ${name}: saving replaces it (runs keep the scenario as they ran).`);
      }
      history.replaceState(null, '', `#/scenarios?name=${encodeURIComponent(name)}`);
    } catch (e) { showError(e, `scenario ${name}`); }
  }

  function changed() {
    setSaved(null);
    schedulePreview(PREVIEW_DELAY_MS);
  }

  // ---------- the preview ----------
  function schedulePreview(delay) {
    clearTimeout(timer);
    timer = setTimeout(preview, delay);
  }

  async function preview() {
    if (!form) return;
    const { value, ok } = form.read();
    if (!ok) { status.textContent = 'Fix the marked fields to see the preview.'; return; }
    const n = ++asked;
    status.textContent = 'Updating the preview…';
    try {
      const p = await api.previewScenario({ scenario: value, points: PREVIEW_POINTS });
      if (!alive || n < answered) return;
      answered = n;
      form.clearErrors();
      draw(p);
      status.textContent = `${p.name}: ${p.reference.kind} reference, T = ${p.T} s, ${p.points} samples (of ${Math.round(p.T / p.h) + 1} steps).`;
      previewBox.dataset.previews = String(n);
      previewBox.dataset.name = p.name;
    } catch (e) {
      if (!alive || n < answered) return;
      answered = n;
      const shown = form.showServerError(e.field, e.message);
      status.textContent = `No preview: ${e.describe ? e.describe() : e.message}${shown ? ' (see the marked field)' : ''}`;
      previewBox.dataset.error = e.field || e.code || 'error';
    }
  }

  /** @param {import('../api.js').ScenarioPreview} p */
  function draw(p) {
    const t = Float64Array.from(p.t);
    const xd = Float64Array.from(p.reference.x_d);
    const yd = Float64Array.from(p.reference.y_d);
    const corners = p.reference.waypoints;
    const wx = Float64Array.from([xd[0], ...corners.map((w) => w[0])]);
    const wy = Float64Array.from([yd[0], ...corners.map((w) => w[1])]);
    const axes = [['b1', 'surge', 'N'], ['b2', 'sway', 'N'], ['b3', 'yaw', 'N m']];
    const current = p.disturbance.current;
    // Rebuilt when the set of lines changes (waypoints or a current appear or go); else new data.
    const shape = `${corners.length > 0}|${Boolean(current)}`;
    if (plots.path && plots.shape === shape) {
      plots.path.update(corners.length ? [[xd, yd], [wx, wy]] : [[xd, yd]]);
      axes.forEach(([key], i) => plots.axes[i].update(t, [Float64Array.from(p.disturbance[key])]));
      if (current) plots.current.update(t, [Float64Array.from(current.u_c), Float64Array.from(current.v_c)]);
    } else {
      destroyPlots();
      plots.shape = shape;
      /** @type {any[]} */
      const paths = [{ label: 'reference (x_d, y_d)', x: xd, y: yd, color: REFERENCE_COLOR, width: 2 }];
      if (corners.length) paths.push({ label: 'waypoints', x: wx, y: wy, color: PALETTE[3], dash: [5, 4] });
      plots.path = new XYPlot(page.querySelector('.preview-path'), {
        id: 'preview-path', title: 'Reference path in the x-y plane', xLabel: 'x (m)', yLabel: 'y (m)', paths,
      });
      plots.axes = axes.map(([key, name, unit], i) => new TimePlot(page.querySelector('.preview-disturbance'), {
        id: `preview-${key}`, title: `True disturbance ${key} (${name}, ${unit})`, yLabel: `${key} (${unit})`, t,
        lines: [{ label: key, values: Float64Array.from(p.disturbance[key]), color: PALETTE[i] }],
      }));
      if (current) {
        plots.current = new TimePlot(page.querySelector('.preview-disturbance'), {
          id: 'preview-current', title: `Current ${current.speed} m/s in the body frame on the reference`, yLabel: 'm/s', t,
          lines: [{ label: 'u_c', values: Float64Array.from(current.u_c), color: PALETTE[4] },
            { label: 'v_c', values: Float64Array.from(current.v_c), color: PALETTE[5] }],
        });
      }
    }
    for (const pl of [plots.path, ...plots.axes, plots.current]) if (pl) pl.stem = `scenario-${p.name}-${pl.slug()}`;
  }

  // ---------- actions ----------
  page.querySelector('form').addEventListener('submit', async (ev) => {
    ev.preventDefault();
    clearErrors();
    const { value, ok } = form.read();
    if (!ok) { note.textContent = 'Fix the marked fields first.'; return; }
    await busy(page.querySelector('#scen-save'), 'Saving…', async () => {
      try {
        const replacing = stored && value.name === stored;
        const answer = replacing ? await api.updateScenario(stored, value) : await api.createScenario(value);
        const name = answer?.name ?? value.name;
        note.textContent = replacing ? `Saved ${name}.` : `Stored as ${name}.`;
        stored = name;
        page.querySelector('.editor-title').textContent = `Editing ${name}`;
        setSaved(name);
        history.replaceState(null, '', `#/scenarios?name=${encodeURIComponent(name)}`);
        await loadList();
      } catch (e) {
        form.showServerError(e.field, e.message);
        note.textContent = e.status === 409 ? 'A scenario of that name exists: choose another name.' : '';
        showError(e, 'save scenario');
      }
    });
  });

  page.querySelector('#scen-delete').addEventListener('click', async (ev) => {
    if (!stored || !confirm(`Delete the stored scenario ${stored}? Runs that used it keep their copy.`)) return;
    const name = stored;
    await busy(ev.currentTarget, 'Deleting…', async () => {
      try {
        await api.deleteScenario(name);
        note.textContent = `Deleted ${name}.`;
        await loadList();
        openScenario(list[0]?.name ?? 'paper-case1');
      } catch (e) { showError(e, 'delete scenario'); }
    });
  });

  const use = (target) => () => { if (saved) location.hash = `#/${target}?scenario=${encodeURIComponent(saved)}`; };
  page.querySelector('#scen-run').addEventListener('click', use('run'));
  page.querySelector('#scen-compare').addEventListener('click', use('compare'));
  page.querySelector('#scen-tune').addEventListener('click', use('tuning'));

  (async () => {
    try {
      [schema] = await Promise.all([api.scenarioSchema(), loadList()]);
      if (!alive) return;
      await openScenario(query.get('name') || list[0]?.name || 'paper-case1');
    } catch (e) { showError(e, 'scenarios'); }
  })();

  return () => { alive = false; clearTimeout(timer); destroyPlots(); };
}
