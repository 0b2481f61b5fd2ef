// Compare page: several controllers on one scenario (POST /api/compare) or
// stored runs (#/compare?runs=1,2,3), overlaid on the same figures, with the
// ITAE table in the paper's form and, for the paper's cases, its numbers.
import * as api from '../api.js';
import { fillSelect } from '../form.js';
import { effortTable, itaeTable, paperGapNote } from '../itae.js';
import { loadSeries, markDrawn, renderFigures } from '../runview.js';
import { busy, clearErrors, html, runItae, scrollable, showError } from '../ui.js';

const TEMPLATE = `
<section class="page page-compare">
  <h2>Compare controllers</h2>
  <form class="compare-form" novalidate>
    <label>Scenario <select id="compare-scenario"></select></label>
    <fieldset class="checks"><legend>Controllers (each with its defaults)</legend><div class="controller-checks"></div></fieldset>
    <div class="actions"><button type="submit" class="primary" id="compare-submit">Compare</button>
      <span class="form-note" aria-live="polite"></span></div>
  </form>
  <div class="compare-result"></div>
</section>`;


export function mount(main, query) {
  const page = html(TEMPLATE);
  main.replaceChildren(page);
  const scenarioSel = page.querySelector('#compare-scenario');
  const checks = page.querySelector('.controller-checks');
  const result = page.querySelector('.compare-result');
  const note = page.querySelector('.form-note');
  let plots = [];
  let alive = true;

  function clear() {
    for (const p of plots) p.destroy();
    plots = [];
    result.replaceChildren();
  }

  /** The stored runs' scenario and controllers shown in the form, so it says what is plotted. @param {import('../api.js').Run[]} runs */
  function reflectInForm(runs) {
    const names = new Set(runs.map((r) => r.scenario));
    if (names.size === 1 && [...scenarioSel.options].some((o) => o.value === runs[0].scenario)) scenarioSel.value = runs[0].scenario;
    const used = new Set(runs.map((r) => r.controller));
    for (const box of checks.querySelectorAll('input')) box.checked = used.has(box.value);
  }

  async function showRuns(ids, scroll = false) {
    clear();
    const runs = await Promise.all(ids.map((id) => api.getRun(id)));
    const names = runs.map((r) => r.scenario);
    const sameScenario = names.every((n) => n === names[0]);
    // "controller · scenario", and the run id when a pair repeats.
    const label = (r) => {
      const base = `${r.controller} · ${r.scenario}`;
      const dup = runs.filter((x) => x.controller === r.controller && x.scenario === r.scenario).length > 1;
      return dup ? `${base} #${r.id}` : base;
    };
    reflectInForm(runs);
    const [scenario, ...series] = await Promise.all([runs[0].scenario_spec, ...runs.map((r) => loadSeries(r))]);
    if (!alive) return;
    const head = html('<div class="run-head"><h3></h3><p class="run-links"></p></div>');
    head.querySelector('h3').textContent = sameScenario
      ? `${runs.length} runs on ${names[0]}`
      : `${runs.length} runs on different scenarios (limits drawn are those of ${names[0]})`;
    const links = head.querySelector('.run-links');
    links.append('Runs: ');
    runs.forEach((r, i) => {
      const a = document.createElement('a');
      a.href = `#/run?run=${encodeURIComponent(r.id)}`;
      a.textContent = `#${r.id} ${label(r)}`;
      a.dataset.run = r.id;
      if (i) links.append(', ');
      links.append(a);
    });
    result.appendChild(head);
    const rows = runs.map((r) => ({ label: label(r), controller: r.controller, itae: runItae(r), runId: r.id, diverged: Boolean(r.metrics?.diverged), metrics: r.metrics }));
    const tables = html('<div class="tables"></div>');
    tables.appendChild(scrollable(itaeTable(rows, sameScenario ? names[0] : 'mixed scenarios')));
    tables.appendChild(scrollable(effortTable(rows)));
    result.appendChild(tables);
    const gap = sameScenario && paperGapNote(rows, names[0]);
    if (gap) result.appendChild(gap);
    const figures = html('<div class="figures"></div>');
    result.appendChild(figures);
    const entries = runs.map((run, i) => ({ run, series: series[i], label: label(run) }));
    const view = renderFigures(figures, entries, scenario);
    plots = view.plots;
    if (scroll) result.scrollIntoView({ block: 'start' });
    await view.drawn;
    if (alive) markDrawn('compare-drawn');
  }

  page.querySelector('form').addEventListener('submit', async (ev) => {
    ev.preventDefault();
    clearErrors();
    const controllers = [...checks.querySelectorAll('input:checked')].map((c) => c.value);
    if (controllers.length < 2) { note.textContent = 'Pick at least two controllers.'; return; }
    note.textContent = '';
    await busy(page.querySelector('#compare-submit'), 'Comparing…', async () => {
      try {
        const answer = await api.compare({ scenario: scenarioSel.value, controllers });
        const ids = answer.run_ids;
        history.replaceState(null, '', `#/compare?runs=${ids.join(',')}`);
        await showRuns(ids, true);
      } catch (e) { showError(e, 'compare'); }
    });
  });

  (async () => {
    try {
      const [scenarios, controllers] = await Promise.all([api.scenarios(), api.controllers()]);
      fillSelect(scenarioSel, scenarios.map((s) => ({ value: s.name, title: s.description })), query.get('scenario') || 'paper-case1');
      const wanted = query.get('controllers')?.split(',');
      for (const c of controllers) {
        const on = wanted ? wanted.includes(c.name) : c.name !== 'open_loop';
        const label = html(`<label class="check"><input type="checkbox" value=""> <span></span></label>`);
        label.querySelector('input').value = c.name;
        label.querySelector('input').checked = on;
        label.querySelector('span').textContent = c.name;
        label.title = c.summary || '';
        checks.appendChild(label);
      }
      if (query.get('runs')) await showRuns(query.get('runs').split(',').filter(Boolean));
    } catch (e) { showError(e, 'compare'); }
  })();

  return () => { alive = false; clear(); };
}
