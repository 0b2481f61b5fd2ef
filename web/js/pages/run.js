// Run page: scenario and controller pickers, a parameter form generated from
// the controller's schema, Run, then the figures and the metrics table.
// #/run?run=ID opens a stored run; #/run?controller=..&scenario=..&params={..}
// pre-fills the form (the tuning page's "apply best" uses it).
import * as api from '../api.js';
import { FieldSet, fillSelect, numberField, schemaFields } from '../form.js';
import { itaeTable, metricsTable, paperGapNote } from '../itae.js';
import { fmt } from '../plots.js';
import { DEFAULT_MAX_POINTS, loadSeries, markDrawn, renderFigures } from '../runview.js';
import { busy, clearErrors, formatTime, html, runItae, scrollable, showError } from '../ui.js';

const TEMPLATE = `
<section class="page page-run">
  <h2>Run a simulation</h2>
  <form class="run-form" novalidate>
    <div class="pickers">
      <label>Scenario <select name="scenario" id="run-scenario"></select></label>
      <label>Controller <select name="controller" id="run-controller"></select></label>
    </div>
    <p class="hint controller-summary"></p>
    <fieldset class="overrides"><legend>Scenario overrides (empty = the scenario's value)</legend>
      <div class="grid overrides-grid"></div>
      <label class="tags">Tags (comma separated) <input name="tags" id="run-tags" type="text" autocomplete="off"></label>
    </fieldset>
    <fieldset class="params"><legend>Controller parameters <button type="button" class="link" data-act="defaults">reset to defaults</button></legend>
      <div class="params-grid"></div>
    </fieldset>
    <div class="actions">
      <button type="submit" class="primary" id="run-submit">Run</button>
      <label class="inline">Plot resolution
        <select name="max_points" id="run-max-points">
          <option value="${DEFAULT_MAX_POINTS}">≈${DEFAULT_MAX_POINTS} points per channel (min/max)</option>
          <option value="0">every sample</option>
        </select></label>
      <span class="form-note" aria-live="polite"></span>
    </div>
  </form>
  <div class="run-result"></div>
</section>`;

/** The run's identity: scenario, controller, tags, creation time, engine version, parameters, divergence. @param {import('../api.js').Run} run @param {import('../api.js').Scenario} scenario */
function runHead(run, scenario) {
  const head = html(`<div class="run-head"><h3></h3>
    <p class="diverged-flag" hidden></p>
    <dl class="run-facts"></dl>
    <details class="run-params"><summary>Parameters</summary><div class="table-wrap"><table class="params-used">
      <thead><tr><th scope="col">parameter</th><th scope="col">value</th></tr></thead><tbody></tbody></table></div></details>
    <p class="links"><a class="csv">Download CSV</a> · <a class="compare">Compare with others</a> · <a class="json" target="_blank">JSON</a></p></div>`);
  head.querySelector('h3').textContent = `Run ${run.id}: ${run.controller} on ${run.scenario}`;
  const facts = head.querySelector('.run-facts');
  const fact = (key, label, value) => {
    if (value === undefined || value === null || value === '') return;
    const dt = document.createElement('dt');
    const dd = document.createElement('dd');
    dt.textContent = label;
    dd.textContent = value;
    dd.dataset.fact = key;
    facts.append(dt, dd);
  };
  fact('scenario', 'scenario', `${run.scenario}${scenario?.T ? ` (T = ${scenario.T} s, h = ${scenario.h} s)` : ''}`);
  fact('controller', 'controller', run.controller);
  fact('tags', 'tags', (run.tags || []).join(', ') || '(none)');
  fact('label', 'label', run.label);
  fact('created', 'created', formatTime(run.created_at));
  fact('version', 'engine version', run.engine_version);
  fact('samples', 'samples', run.samples);
  if (run.metrics?.diverged) {
    const flag = head.querySelector('.diverged-flag');
    flag.hidden = false;
    flag.textContent = `This run diverged at t = ${fmt(run.metrics.diverged_at)} s: its metrics cover the time before, and it is never marked best.`;
  }
  head.querySelector('.params-used tbody').replaceChildren(...Object.entries(run.params || {}).map(([k, v]) => {
    const tr = html('<tr><th scope="row"></th><td class="num"></td></tr>');
    tr.dataset.param = k;
    tr.querySelector('th').textContent = k;
    tr.querySelector('td').textContent = fmt(v);
    return tr;
  }));
  head.querySelector('.csv').href = `/api/runs/${encodeURIComponent(run.id)}.csv`;
  head.querySelector('.csv').setAttribute('download', `run-${run.id}.csv`);
  head.querySelector('.json').href = `/api/runs/${encodeURIComponent(run.id)}`;
  head.querySelector('.compare').href = `#/runs?select=${encodeURIComponent(run.id)}`;
  return head;
}

export function mount(main, query) {
  const page = html(TEMPLATE);
  main.replaceChildren(page);
  const form = page.querySelector('form');
  const scenarioSel = page.querySelector('#run-scenario');
  const controllerSel = page.querySelector('#run-controller');
  const note = page.querySelector('.form-note');
  const result = page.querySelector('.run-result');
  const maxPointsSel = page.querySelector('#run-max-points');
  let params = new FieldSet();
  let plots = [];
  let alive = true;

  const overrides = new FieldSet();
  const overridesGrid = page.querySelector('.overrides-grid');
  for (const o of [
    { name: 'T', label: 'T horizon', unit: 's', min: 0, doc: 'simulated time' },
    { name: 'h', label: 'h step', unit: 's', min: 0, doc: 'controller sample = plant step' },
    { name: 'record_every', label: 'record every', unit: 'samples', min: 1, step: 1, doc: 'keep every k-th sample in the stored record (1 = all)' },
  ]) {
    const f = numberField({ ...o, required: false });
    overridesGrid.appendChild(f.wrap);
    overrides.add(f, `overrides.${o.name}`, `scenario.${o.name}`);
  }

  async function showScenarioPlaceholders() {
    try {
      const s = await api.scenario(scenarioSel.value);
      overrides.fields.get('T').input.placeholder = s.T;
      overrides.fields.get('h').input.placeholder = s.h;
      overrides.fields.get('record_every').input.placeholder = 1;
    } catch (e) { showError(e, 'scenario'); }
  }

  // The form of the chosen controller, once its schema has loaded. A Run
  // pressed meanwhile waits for it: the fields on screen are still the
  // previous controller's, and their values would be sent for the new one.
  let schemaLoad = Promise.resolve();
  function showSchema(values) {
    const name = controllerSel.value;
    schemaLoad = (async () => {
      const info = await api.controller(name);
      if (controllerSel.value !== name) return;  // a later choice loads its own form
      page.querySelector('.controller-summary').textContent = info.summary || '';
      params = schemaFields(page.querySelector('.params-grid'), info, values);
    })();
    return schemaLoad;
  }
  async function schemaLoaded() {
    for (let seen; seen !== schemaLoad;) {
      seen = schemaLoad;
      await seen.catch(() => {});  // its error is shown where it was started
    }
  }

  function clearResult() {
    for (const p of plots) p.destroy();
    plots = [];
    result.replaceChildren();
  }

  /**
   * Shows a run; `scroll` brings the result into view (after Run, below a long form).
   * @param {import('../api.js').Run} run @param {boolean} [scroll]
   */
  async function showRun(run, scroll = false) {
    clearResult();
    const scenarioName = run.scenario;
    const maxPoints = Number(maxPointsSel.value);
    const [series, scenario] = await Promise.all([
      loadSeries(run, maxPoints),
      run.scenario_spec ?? api.scenario(run.scenario),  // POST /api/runs answers without it
    ]);
    if (!alive) return;
    result.appendChild(runHead(run, scenario));
    const diverged = Boolean(run.metrics?.diverged);
    const tables = html('<div class="tables"></div>');
    const rows = [{ label: run.controller, controller: run.controller, itae: runItae(run), runId: run.id, diverged, metrics: run.metrics }];
    tables.appendChild(scrollable(itaeTable(rows, scenarioName)));
    if (run.metrics) tables.appendChild(scrollable(metricsTable(run.metrics)));
    result.appendChild(tables);
    const gap = paperGapNote(rows, scenarioName);
    if (gap) tables.after(gap);
    const figures = html('<div class="figures"></div>');
    result.appendChild(figures);
    const view = renderFigures(figures, [{ run, series, label: run.controller }], scenario, { maxPoints });
    plots = view.plots;
    // After Run, below a long form: the result into view once it has its height.
    if (scroll) result.scrollIntoView({ block: 'start' });
    await view.drawn;
    if (alive) markDrawn();
  }

  /** A stored run: its series are fetched while the catalog loads (time to first plot). */
  async function openStored(id, catalog) {
    try {
      const run = await api.getRun(id);
      const plotted = showRun(run);
      await catalog;
      scenarioSel.value = run.scenario;
      controllerSel.value = run.controller;
      await Promise.all([showSchema(run.params || {}), plotted]);
    } catch (e) {
      showError(e, `run ${id}`);
      await catalog;
      await showSchema({});
    }
  }

  form.addEventListener('submit', async (ev) => {
    ev.preventDefault();
    await schemaLoaded();
    clearErrors();
    const p = params.read();
    const o = overrides.read();
    if (!p.ok || !o.ok) {
      note.textContent = 'Fix the marked fields first.';
      (params.firstInvalid() || overrides.firstInvalid())?.input.focus();
      return;
    }
    note.textContent = '';
    /** @type {import('../api.js').RunRequest} */
    const body = { scenario: scenarioSel.value, controller: controllerSel.value, params: p.values };
    /** @type {import('../api.js').Schemas['ScenarioInput']} */
    const ov = {};
    if (o.values.T !== undefined) ov.T = o.values.T;
    if (o.values.h !== undefined) ov.h = o.values.h;
    if (Object.keys(ov).length) body.overrides = ov;
    if (o.values.record_every !== undefined) body.record_every = o.values.record_every;
    const tags = page.querySelector('#run-tags').value.split(',').map((s) => s.trim()).filter(Boolean);
    if (tags.length) body.tags = tags;
    await busy(page.querySelector('#run-submit'), 'Running…', async () => {
      try {
        const run = await api.createRun(body);
        history.replaceState(null, '', `#/run?run=${encodeURIComponent(run.id)}`);
        note.textContent = `Stored as run ${run.id}.`;
        await showRun(run, true);
      } catch (e) {
        const shown = params.showServerError(e.field, e.message) || overrides.showServerError(e.field, e.message);
        if (!shown && e.field === 'scenario') scenarioSel.focus();
        note.textContent = shown ? 'The server rejected a field: see the message beside it.' : '';
        showError(e, 'run');
      }
    });
  });

  page.querySelector('[data-act=defaults]').addEventListener('click', () => showSchema({}).catch((e) => showError(e)));
  controllerSel.addEventListener('change', () => showSchema({}).catch((e) => showError(e)));
  scenarioSel.addEventListener('change', showScenarioPlaceholders);

  if (query.get('points') === 'all') maxPointsSel.value = '0';
  const catalog = (async () => {
    const [scenarios, controllers] = await Promise.all([api.scenarios(), api.controllers()]);
    fillSelect(scenarioSel, scenarios.map((s) => ({ value: s.name, title: s.description })), query.get('scenario') || 'paper-case1');
    const names = controllers.map((c) => c.name);
    fillSelect(controllerSel, controllers.map((c) => ({ value: c.name, title: c.summary })),
      query.get('controller') || (names.includes('tlc') ? 'tlc' : names[0]));
    await showScenarioPlaceholders();
  })();
  catalog.catch((e) => showError(e, 'loading the catalog'));
  if (query.get('run')) {
    openStored(query.get('run'), catalog);
  } else {
    catalog.then(() => {
      let values = {};
      if (query.get('params')) {
        try { values = JSON.parse(query.get('params')); } catch { showError(new Error('the params in the address are not JSON')); }
      }
      return showSchema(values);
    }).catch((e) => showError(e, 'controller schema'));
  }

  return () => { alive = false; clearResult(); };
}
