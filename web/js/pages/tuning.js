// Tuning page. The job (#/tuning?job=N) comes first: live progress (bar,
// evaluations/budget, elapsed, ETA, stage, stop reason) over Server-Sent
// Events, its baseline (the objective at the defaults) beside the best
// everywhere the best appears, and the analysis (history, parallel
// coordinates, parameter importance, slices, contour, evaluations table, best
// against defaults). Then the jobs list (refreshed live), then the form for a
// new job (collapsed while a job is shown), pre-filled with the controller's
// default spec (web/tuning/<controller>.json).
import * as api from '../api.js';
import { ParallelCoordinates } from '../analysis/parallel.js';
import { contourPlot } from '../analysis/contour.js';
import { EvaluationTable } from '../analysis/evaltable.js';
import { IMPORTANCE_METHOD, parameterImportance } from '../analysis/importance.js';
import { fillSelect, numberField, FieldSet } from '../form.js';
import { PALETTE, TimePlot, XYPlot, fmt } from '../plots.js';
import { busy, clearErrors, formatTime, html, scrollable, showError } from '../ui.js';

const ALGORITHMS = ['auto', 'GN_DIRECT_L', 'GN_CRS2_LM', 'GN_ISRES', 'GN_ESCH', 'LN_BOBYQA', 'LN_NELDERMEAD', 'LN_SBPLX', 'LN_COBYLA'];
const FINAL = new Set(['done', 'failed', 'cancelled', 'interrupted']);
const JOBS_REFRESH_MS = 3000;

const TEMPLATE = `
<section class="page page-tuning">
  <h2>Auto-tuning</h2>
  <section class="job" hidden>
    <h3 class="job-title"></h3>
    <div class="job-progress"><progress max="1" value="0"></progress> <span class="progress-text"></span></div>
    <p class="job-status" aria-live="polite"></p>
    <p class="verdict" aria-live="polite"></p>
    <div class="actions">
      <button type="button" id="tune-cancel">Cancel</button>
      <button type="button" id="tune-resume" hidden>Resume</button>
      <button type="button" id="tune-apply" class="primary" disabled>Apply best to a new run</button>
      <button type="button" id="tune-apply-baseline" hidden>Run the defaults (baseline) instead</button>
    </div>
    <p class="apply-warning" role="alert" hidden></p>
    <div class="analysis">
      <section class="an-history"><h4>History</h4><div class="progress-slot"></div></section>
      <section class="an-parallel"><h4>Parallel coordinates</h4><div class="parallel-slot"></div></section>
      <section class="an-importance"><h4>Parameter importance</h4><p class="method"></p><div class="importance-slot"></div></section>
      <section class="an-slices"><h4>Slices: each parameter against the objective</h4><div class="slices-slot job-plots"></div></section>
      <section class="an-contour"><h4>Contour of two parameters</h4>
        <div class="pickers"><label>x <select id="contour-x"></select></label><label>y <select id="contour-y"></select></label></div>
        <div class="contour-slot"></div></section>
      <section class="an-table"><h4>Evaluations</h4><div class="table-slot"></div></section>
      <section class="an-best"><h4>Best against the defaults</h4><div class="best-slot"></div></section>
      <div class="extra-slot"></div>
    </div>
  </section>
  <details class="jobs" open><summary>Jobs</summary><div class="table-wrap"><table class="jobs-table">
    <thead><tr><th scope="col">Job</th><th scope="col">Created</th><th scope="col">Label</th><th scope="col">Controller</th>
    <th scope="col">Scenarios</th><th scope="col">Status</th><th scope="col">Evaluations</th><th scope="col">Baseline</th>
    <th scope="col">Best</th><th scope="col">Duration</th></tr></thead><tbody></tbody></table></div></details>
  <details class="new-job"><summary>New tuning job</summary>
  <form class="tune-form" novalidate>
    <div class="pickers">
      <label>Controller <select id="tune-controller"></select></label>
      <label>Algorithm <select id="tune-algorithm"></select></label>
      <label class="check"><input type="checkbox" id="tune-refine" checked> local refinement</label>
      <label>Label <input type="text" id="tune-label" autocomplete="off"></label>
    </div>
    <p class="hint default-spec"></p>
    <fieldset class="checks"><legend>Scenarios</legend><div class="scenario-checks"></div><span class="field-error scenario-error" aria-live="polite"></span></fieldset>
    <fieldset><legend>Objective</legend><div class="grid objective-grid">
      <label>Metric <select id="tune-metric"><option>itae</option><option>itae_vs_filtered</option><option>iae</option><option>ise</option></select></label>
      <label>Across scenarios <select id="tune-aggregate"><option value="sum">sum</option><option value="max">worst case</option></select></label>
    </div></fieldset>
    <fieldset><legend>Budget</legend><div class="grid budget-grid"></div></fieldset>
    <fieldset class="tune-params"><legend>Parameters to tune (bounds within the schema's)</legend>
      <div class="table-wrap"><table class="param-table"><thead><tr><th scope="col">Tune</th><th scope="col">Parameter</th>
      <th scope="col">min</th><th scope="col">max</th><th scope="col">scale</th><th scope="col">unit</th></tr></thead><tbody></tbody></table></div>
      <span class="field-error params-error" aria-live="polite"></span>
    </fieldset>
    <div class="actions"><button type="submit" class="primary" id="tune-start">Start tuning</button>
      <span class="form-note" aria-live="polite"></span></div>
  </form>
  </details>
</section>`;

/**
 * The job the page shows, as far as known: what GET /api/tunings/{id} and the
 * event stream said, with "cancelling" (the cancel answer) until it ends.
 * @typedef {Omit<Partial<api.Job>, 'id' | 'status'> & {id: number | string,
 *   status?: api.Job['status'] | api.CancelAnswer['status'], fetchedAt?: number}} ShownJob
 */

/**
 * An evaluation from the evaluations listing (the tuner's record under
 * `metrics`) or an `evaluation` event (the record itself), in one shape.
 * @param {api.Evaluation | api.EvaluationEvent} e
 */
function evaluationOf(e) {
  const record = 'progress' in e ? e : e.metrics;
  return {
    index: e.index,
    objective: e.objective,
    params: e.params,
    stage: record.stage,
    feasible: record.feasible,
    diverged: record.diverged,
  };
}

/** The baseline objective of a job (its result holds it from the start of the run). @param {{result?: import('../api.js').Job['result']}} job */
export function baselineOf(job) {
  const b = job?.result?.baseline?.objective;
  return Number.isFinite(b) ? b : undefined;
}

/** @param {api.TuningSpec | undefined} spec */
function scenarioNames(spec) {
  return (spec?.scenarios || []).map((s) => {
    if (typeof s === 'string') return s;
    if ('ensemble' in s) return `ensemble of ${entryScenarioName(s.ensemble.base)}`;
    return s.name;
  });
}

/** A scenario entry's name: a built-in's name or the scenario object's. */
function entryScenarioName(s) {
  return typeof s === 'string' ? s : s.name;
}

/** A runnable scenario of a spec entry: an ensemble entry runs its base. */
function runnableScenario(entry) {
  return typeof entry !== 'string' && 'ensemble' in entry ? entry.ensemble.base : entry;
}

function duration(seconds) {
  if (!Number.isFinite(seconds)) return '';
  if (seconds < 60) return `${seconds.toFixed(1)} s`;
  const m = Math.floor(seconds / 60);
  return `${m} min ${Math.round(seconds - 60 * m)} s`;
}

/** The controller's default spec for the form (web/tuning/<name>.json), or null. */
async function defaultSpec(controller) {
  try {
    const r = await fetch(`tuning/${encodeURIComponent(controller)}.json`);
    return r.ok ? r.json() : null;
  } catch { return null; }
}

export function mount(main, query) {
  const page = html(TEMPLATE);
  main.replaceChildren(page);
  const form = page.querySelector('form');
  const controllerSel = page.querySelector('#tune-controller');
  const note = page.querySelector('.form-note');
  const jobBox = page.querySelector('.job');
  const newJob = page.querySelector('.new-job');
  newJob.open = !query.get('job');
  const budget = new FieldSet();
  const budgetGrid = page.querySelector('.budget-grid');
  for (const o of [
    { name: 'max_evals', label: 'evaluations', value: 100, min: 1, max: 100000, step: 1, doc: 'evaluation budget' },
    { name: 'max_seconds', label: 'time limit', value: '', min: 0, unit: 's', doc: 'wall-clock limit (empty: none)', required: false },
    { name: 'seed', label: 'seed', value: 1, min: 0, step: 1, doc: 'seed of the stochastic algorithms (reproducible)' },
    { name: 'threads', label: 'threads', value: 1, min: 1, max: 64, step: 1, doc: 'threads running the scenarios of one candidate' },
    { name: 'weight_x', label: 'weight x', value: 1, min: 0, doc: 'weight of the x axis in the objective' },
    { name: 'weight_y', label: 'weight y', value: 1, min: 0, doc: 'weight of the y axis' },
    { name: 'weight_psi', label: 'weight ψ', value: 1, min: 0, doc: 'weight of the heading axis' },
    { name: 'effort_weight', label: 'effort weight', value: 0, min: 0, doc: 'penalty on control energy' },
    { name: 'saturation_weight', label: 'saturation weight', value: 0, min: 0, doc: 'penalty on the fraction of time saturated' },
  ]) {
    const f = numberField({ required: true, ...o });
    budgetGrid.appendChild(f.wrap);
    budget.add(f, o.name.startsWith('weight') ? 'objective.weights' : `objective.${o.name}`, o.name);
  }
  let paramRows = [];
  let schema = null;           // the job's (or the form's) controller schema
  let source = null;
  /** @type {ShownJob} */
  let job = null;
  let evaluations = [];
  let alive = true;
  let redraw = 0;
  let jobsTimer = 0;
  let clock = 0;
  let views = {};              // analysis views of the shown job
  let stage = '';
  /** @type {api.Progress | null} the last progress of the event stream */
  let progress = null;
  let progressAt = 0;          // performance.now() when it came

  // ---------- form ----------
  /** @param {import('../api.js').Controller} info @param {any} spec the form's default spec (web/tuning/*.json) */
  function paramTable(info, spec) {
    const tbody = page.querySelector('.param-table tbody');
    tbody.replaceChildren();
    paramRows = [];
    const wanted = new Map((spec?.parameters || []).map((p) => (typeof p === 'string' ? [p, { name: p }] : [p.name, p])));
    for (const p of info.params || []) {
      if (!p.tunable) continue;
      const w = wanted.get(p.name);
      const tr = html(`<tr><td><input type="checkbox" class="tune"></td><th scope="row"></th>
        <td class="min"></td><td class="max"></td>
        <td><select class="scale"><option>linear</option><option>log</option></select></td><td class="unit-col"></td></tr>`);
      tr.dataset.param = p.name;
      tr.querySelector('.tune').checked = spec ? Boolean(w) : true;
      tr.querySelector('th').textContent = p.name;
      tr.querySelector('th').title = p.doc || '';
      tr.querySelector('.tune').setAttribute('aria-label', `tune ${p.name}`);
      const min = numberField({ name: `${p.name}.min`, label: `${p.name} min`, value: w?.min ?? p.min, min: p.min, max: p.max });
      const max = numberField({ name: `${p.name}.max`, label: `${p.name} max`, value: w?.max ?? p.max, min: p.min, max: p.max });
      for (const f of [min, max]) f.wrap.querySelector('label').classList.add('sr-only');
      tr.querySelector('.min').appendChild(min.wrap);
      tr.querySelector('.max').appendChild(max.wrap);
      tr.querySelector('.scale').value = (w?.scale ?? p.scale) === 'log' ? 'log' : 'linear';
      tr.querySelector('.scale').setAttribute('aria-label', `${p.name} scale`);
      tr.querySelector('.unit-col').textContent = p.unit || '';
      tbody.appendChild(tr);
      paramRows.push({ name: p.name, tr, min, max });
    }
  }

  /** The controller's schema and its default spec into the form. */
  async function loadControllerForm() {
    const name = controllerSel.value;
    const [info, spec] = await Promise.all([api.controller(name), defaultSpec(name)]);
    if (controllerSel.value !== name) return;
    paramTable(info, spec);
    const hint = page.querySelector('.default-spec');
    if (spec) {
      page.querySelector('#tune-algorithm').value = spec.algorithm ?? 'auto';
      page.querySelector('#tune-refine').checked = spec.local_refine ?? true;
      if (spec.max_evals) budget.fields.get('max_evals').input.value = spec.max_evals;
      hint.textContent = `Default spec for ${name} (web/tuning/${name}.json): ${paramRows.filter((r) => r.tr.querySelector('.tune').checked).length} parameters, ${spec.algorithm}; measured to improve on the defaults in this budget (docs/dashboard.md).`;
    } else {
      hint.textContent = `No default spec for ${name}: every tunable parameter is checked; a short budget may end worse than the defaults.`;
    }
  }

  function spec() {
    const b = budget.read();
    let ok = b.ok;
    const parameters = [];
    for (const r of paramRows) {
      if (!r.tr.querySelector('.tune').checked) continue;
      if (!r.min.check() || !r.max.check()) { ok = false; continue; }
      const lo = r.min.value();
      const hi = r.max.value();
      if (!(lo < hi)) { r.max.setError('must be > min'); ok = false; continue; }
      const scale = r.tr.querySelector('.scale').value;
      if (scale === 'log' && !(lo > 0)) { r.min.setError('must be > 0 on a log scale'); ok = false; continue; }
      parameters.push({ name: r.name, min: lo, max: hi, scale });
    }
    const scenarios = [...page.querySelectorAll('.scenario-checks input:checked')].map((c) => c.value);
    page.querySelector('.scenario-error').textContent = scenarios.length ? '' : 'Pick at least one scenario.';
    page.querySelector('.params-error').textContent = parameters.length || !ok ? '' : 'Pick at least one parameter to tune.';
    if (!scenarios.length || !parameters.length) ok = false;
    if (!ok) return null;
    const v = b.values;
    const s = {
      controller: controllerSel.value,
      scenarios,
      parameters,
      objective: {
        metric: page.querySelector('#tune-metric').value,
        weights: [v.weight_x, v.weight_y, v.weight_psi],
        aggregate: page.querySelector('#tune-aggregate').value,
        effort_weight: v.effort_weight,
        saturation_weight: v.saturation_weight,
      },
      algorithm: page.querySelector('#tune-algorithm').value,
      local_refine: page.querySelector('#tune-refine').checked,
      max_evals: v.max_evals,
      seed: v.seed,
      threads: v.threads,
    };
    if (v.max_seconds !== undefined) s.max_seconds = v.max_seconds;
    const label = page.querySelector('#tune-label').value.trim();
    if (label) s.label = label;
    return s;
  }

  function showServerError(e) {
    const f = e.field || '';
    const m = /^parameters\[(\d+)\]\.?(min|max)?/.exec(f);
    if (m) {
      const chosen = paramRows.filter((r) => r.tr.querySelector('.tune').checked);
      chosen[Number(m[1])]?.[m[2] || 'min'].setError(e.message);
      return;
    }
    if (f.startsWith('scenarios')) { page.querySelector('.scenario-error').textContent = e.message; return; }
    budget.showServerError(f, e.message);
  }

  // ---------- the job ----------
  function searchedNames() {
    const fromSpec = (job?.spec?.parameters || []).map((p) => (typeof p === 'string' ? p : p.name));
    const fromEvals = Object.keys(evaluations[0]?.params || {});
    return fromSpec.length ? fromSpec.filter((n) => !evaluations.length || n in evaluations[0].params) : fromEvals;
  }

  function isLog(name) {
    const p = (job?.spec?.parameters || []).find((x) => (typeof x === 'string' ? x : x.name) === name);
    const scale = typeof p === 'object' && p.scale ? p.scale : schema?.params?.find((x) => x.name === name)?.scale;
    return scale === 'log';
  }

  function clearViews() {
    for (const v of Object.values(views)) v?.destroy?.();
    views = {};
    for (const sel of ['.progress-slot', '.parallel-slot', '.importance-slot', '.slices-slot', '.contour-slot', '.table-slot', '.best-slot']) {
      page.querySelector(sel).replaceChildren();
    }
  }

  function bestOf(list) {
    return list.reduce((b, e) => (Number.isFinite(e.objective) && (!b || e.objective < b.objective) ? e : b), null);
  }

  function renderHistory() {
    const xs = Float64Array.from(evaluations, (_, i) => i + 1);
    const obj = Float64Array.from(evaluations, (e) => e.objective);
    const best = new Float64Array(obj.length);
    let b = Infinity;
    obj.forEach((v, i) => { if (Number.isFinite(v) && v < b) b = v; best[i] = b; });
    const base = baselineOf(job);
    const baseLine = new Float64Array(xs.length).fill(base ?? NaN);
    if (!views.history) {
      views.history = new TimePlot(page.querySelector('.progress-slot'), {
        id: 'tuning-progress',
        title: 'Objective per evaluation, best so far and the baseline (log scale)',
        xLabel: 'evaluation',
        yLabel: 'objective',
        t: xs,
        logY: true,
        lines: [
          { label: 'objective', values: obj, color: PALETTE[0], pointsOnly: true },
          { label: 'best so far', values: best, color: PALETTE[1], width: 2 },
          { label: 'baseline (defaults)', values: baseLine, color: '#555', dash: [6, 4], width: 1.5 },
        ],
      });
      views.history.stem = `tuning-${job.id}-history`;
      views.history.card.dataset.points = String(xs.length);
    } else {
      views.history.update(xs, [obj, best, baseLine]);
    }
  }

  function renderAnalysis() {
    const names = searchedNames();
    if (!names.length || !evaluations.length) return;
    // Parallel coordinates
    if (!views.parallel) {
      views.parallel = new ParallelCoordinates(page.querySelector('.parallel-slot'), {
        axes: [...names.map((n) => ({ name: n, log: isLog(n) })), { name: 'objective', log: evaluations.every((e) => e.objective > 0), objective: true }],
        onBrush: (idx) => views.table?.setBrushed(idx.length === evaluations.length ? null : idx),
      });
    }
    views.parallel.update(evaluations);
    // Importance
    const imp = parameterImportance(evaluations, names);
    page.querySelector('.an-importance .method').textContent = `Method: ${IMPORTANCE_METHOD} (${evaluations.filter((e) => Number.isFinite(e.objective) && e.feasible !== false).length} evaluations). ρ > 0: the objective grows with the parameter.`;
    const table = html('<table class="importance"><thead><tr><th scope="col">parameter</th><th scope="col">|ρ|</th><th scope="col">ρ</th><th scope="col"></th></tr></thead><tbody></tbody></table>');
    table.querySelector('tbody').replaceChildren(...imp.map((r) => {
      const tr = html('<tr><th scope="row"></th><td class="num imp"></td><td class="num rho"></td><td class="bar-cell"><span class="bar"></span></td></tr>');
      tr.dataset.param = r.name;
      tr.querySelector('th').textContent = r.name;
      tr.querySelector('.imp').textContent = r.importance.toFixed(3);
      tr.querySelector('.imp').dataset.value = String(r.importance);
      tr.querySelector('.rho').textContent = r.rho.toFixed(3);
      tr.querySelector('.bar').style.width = `${Math.round(120 * r.importance)}px`;
      return tr;
    }));
    page.querySelector('.importance-slot').replaceChildren(scrollable(table));
    // Slices (log x where the job searches in log)
    const obj = Float64Array.from(evaluations, (e) => e.objective);
    const logObj = evaluations.every((e) => e.objective > 0);
    views.slices ??= new Map();
    for (const n of names) {
      const px = Float64Array.from(evaluations, (e) => e.params[n]);
      const existing = views.slices.get(n);
      if (existing) { existing.update([[px, obj]]); continue; }
      const plot = new XYPlot(page.querySelector('.slices-slot'), {
        id: `slice-${n}`, title: `${n}${isLog(n) ? ' (log axis)' : ''}`, xLabel: n, yLabel: 'objective',
        paths: [{ label: 'evaluations', x: px, y: obj, color: PALETTE[0], fill: PALETTE[0] }], points: true, logX: isLog(n), logY: logObj,
      });
      plot.stem = `tuning-${job.id}-slice-${n}`;
      plot.card.dataset.log = isLog(n) ? '1' : '0';
      views.slices.set(n, plot);
    }
    // Contour
    const cx = page.querySelector('#contour-x');
    const cy = page.querySelector('#contour-y');
    if (cx.options.length !== names.length) {
      fillSelect(cx, names.map((n) => ({ value: n })), imp[0]?.name ?? names[0]);
      fillSelect(cy, names.map((n) => ({ value: n })), imp[1]?.name ?? names[1] ?? names[0]);
    }
    renderContour();
    // Evaluations table
    if (!views.table) {
      views.table = new EvaluationTable(page.querySelector('.table-slot'), {
        names, fileStem: `tuning-${job.id}`, onOpen: (e) => openPoint(e.params, `evaluation ${e.index}`),
      });
    }
    views.table.update(evaluations);
    renderBestVsDefaults(names);
  }

  function renderContour() {
    views.contour?.destroy();
    views.contour = null;
    const x = page.querySelector('#contour-x').value;
    const y = page.querySelector('#contour-y').value;
    if (!x || !y || x === y || evaluations.length < 3) return;
    views.contour = contourPlot(page.querySelector('.contour-slot'), { evaluations, x: { name: x, log: isLog(x) }, y: { name: y, log: isLog(y) } });
  }

  function renderBestVsDefaults(names) {
    const best = job?.best?.params ?? bestOf(evaluations)?.params;
    if (!best || !schema) return;
    const table = html(`<table class="best-vs-defaults"><caption>Each searched parameter at its default and at the best point</caption>
      <thead><tr><th scope="col">parameter</th><th scope="col">default</th><th scope="col">best</th><th scope="col">best / default</th></tr></thead><tbody></tbody></table>`);
    const fixed = job.spec?.fixed || {};
    table.querySelector('tbody').replaceChildren(...names.map((n) => {
      const d = fixed[n] ?? schema.params.find((p) => p.name === n)?.default;
      const v = best[n];
      const tr = html('<tr><th scope="row"></th><td class="num default"></td><td class="num bestv"></td><td class="num ratio"></td></tr>');
      tr.dataset.param = n;
      tr.querySelector('th').textContent = n;
      tr.querySelector('.default').textContent = fmt(d);
      tr.querySelector('.bestv').textContent = fmt(v);
      const r = d ? v / d : NaN;
      tr.querySelector('.ratio').textContent = Number.isFinite(r) ? `×${fmt(r)}` : '–';
      if (Number.isFinite(r)) tr.querySelector('.ratio').dataset.value = String(r);
      return tr;
    }));
    page.querySelector('.best-slot').replaceChildren(scrollable(table));
  }

  function renderAll() {
    redraw = 0;
    if (!job) return;
    renderHistory();
    renderAnalysis();
  }

  function scheduleRender() {
    if (!redraw) redraw = requestAnimationFrame(renderAll);
  }

  /** Elapsed (ticking while running), ETA, stage and, at the end, the stop reason. */
  function renderStatus() {
    if (!job) return;
    const st = job.status;
    const done = Math.max(job.evaluations ?? 0, evaluations.length, progress?.done ?? 0);
    const total = progress?.budget ?? job.spec?.max_evals;
    const bar = page.querySelector('.job-progress progress');
    bar.max = total || 1;
    bar.value = Math.min(done, total || done);
    page.querySelector('.progress-text').textContent = `${done} / ${total ?? '?'} evaluations`;
    let elapsed = job.elapsed_s;
    if (st === 'running' && progress) elapsed = progress.elapsed_seconds + (performance.now() - progressAt) / 1000;
    else if (st === 'running' && Number.isFinite(job.elapsed_s)) elapsed = job.elapsed_s + (performance.now() - job.fetchedAt) / 1000;
    const parts = [`status: ${st}`];
    if (stage || progress?.stage) parts.push(`stage: ${progress?.stage || stage}`);
    if (Number.isFinite(elapsed)) parts.push(`elapsed ${duration(elapsed)}`);
    if (st === 'running' && Number.isFinite(progress?.eta_seconds)) parts.push(`ETA ${duration(Math.max(0, progress.eta_seconds - (performance.now() - progressAt) / 1000))}`);
    const reason = job.result?.stop_reason;
    if (FINAL.has(st) && reason) parts.push(`stopped: ${reason}`);
    if (job.error) parts.push(`error: ${job.error}`);
    const status = page.querySelector('.job-status');
    status.textContent = parts.join(' · ');
    status.dataset.status = st;
    status.dataset.stage = progress?.stage || stage;
    status.dataset.elapsed = Number.isFinite(elapsed) ? elapsed.toFixed(2) : '';
  }

  /** Baseline beside best; the warning (and the baseline offered) when the best is worse. */
  function renderVerdict() {
    const base = baselineOf(job);
    const best = job.best?.objective ?? bestOf(evaluations)?.objective;
    const verdict = page.querySelector('.verdict');
    const warn = page.querySelector('.apply-warning');
    const worse = Number.isFinite(base) && Number.isFinite(best) && best >= base;
    verdict.dataset.baseline = Number.isFinite(base) ? String(base) : '';
    verdict.dataset.best = Number.isFinite(best) ? String(best) : '';
    verdict.dataset.worse = worse ? '1' : '0';
    verdict.classList.toggle('worse', worse);
    if (!Number.isFinite(base) && !Number.isFinite(best)) { verdict.textContent = ''; }
    else if (!Number.isFinite(base)) { verdict.textContent = `best ${fmt(best)} (baseline not evaluated yet)`; }
    else if (!Number.isFinite(best)) { verdict.textContent = `baseline (defaults) ${fmt(base)}; no evaluation yet`; }
    else if (worse) {
      verdict.textContent = `baseline (defaults) ${fmt(base)} → best ${fmt(best)}: the search has NOT improved on the defaults (${fmt(100 * (best / base - 1))} % worse).`;
    } else {
      verdict.textContent = `baseline (defaults) ${fmt(base)} → best ${fmt(best)}: ${fmt(100 * (1 - best / base))} % better.`;
    }
    warn.hidden = !worse;
    warn.textContent = worse ? 'Applying the best would run a controller worse than its defaults. Run the defaults instead, or apply anyway (you will be asked to confirm).' : '';
    const apply = page.querySelector('#tune-apply');
    apply.textContent = worse ? 'Apply best anyway (worse than baseline)' : 'Apply best to a new run';
    apply.classList.toggle('primary', !worse);
    page.querySelector('#tune-apply-baseline').hidden = !worse;
  }

  /** @param {Omit<ShownJob, 'id'>} j what is new about the job */
  function showJob(j) {
    job = { ...job, ...j };
    if (j.elapsed_s !== undefined) job.fetchedAt = performance.now();
    const st = job.status;
    page.querySelector('.job-title').textContent = `Job ${job.id}: ${job.spec?.controller ?? ''} on ${scenarioNames(job.spec).join(', ')}${job.label ? ` (${job.label})` : ''}`;
    page.querySelector('#tune-cancel').hidden = FINAL.has(st);
    page.querySelector('#tune-resume').hidden = st !== 'interrupted';
    page.querySelector('#tune-apply').disabled = !(job.best?.params ?? bestOf(evaluations)?.params);
    renderStatus();
    renderVerdict();
    if (FINAL.has(st)) { source?.close(); source = null; }
  }

  /** @param {api.Evaluation | api.EvaluationEvent} data */
  function addEvaluation(data) {
    const e = evaluationOf(data);
    if (e.index !== undefined && evaluations.some((x) => x.index === e.index)) return;
    evaluations.push(e);
    if (evaluations.length > 1 && evaluations[evaluations.length - 2].index > e.index) evaluations.sort((a, b) => a.index - b.index);
    scheduleRender();
  }

  async function backfill(id) {
    let cursor = '';
    for (let guard = 0; guard < 1000; guard++) {
      const answer = await api.listEvaluations(id, { cursor, limit: 500 });
      for (const e of api.items(answer)) addEvaluation(e);
      cursor = answer.next_cursor || '';
      if (!cursor) break;
    }
  }

  async function refreshJob(id) {
    showJob(await api.getTuning(id));
  }

  async function follow(id) {
    source?.close();
    clearViews();
    evaluations = [];
    job = { id };
    stage = '';
    progress = null;
    jobBox.hidden = false;
    try {
      await refreshJob(id);
      schema = job.spec?.controller ? await api.controller(job.spec.controller) : null;
      await backfill(id);
      showJob({});
      scheduleRender();
    } catch (e) { showError(e, `job ${id}`); return; }
    if (!alive || FINAL.has(job.status)) { loadJobs(); return; }
    source = api.tuningEvents(id);
    source.addEventListener('evaluation', (ev) => {
      const data = api.evaluationEvent(ev);
      addEvaluation(data);
      progress = data.progress;
      progressAt = performance.now();
      const own = bestOf(evaluations);
      showJob({ status: job.status === 'queued' ? 'running' : job.status, best: own && { ...job.best, objective: own.objective, params: own.params }, evaluations: data.progress.done });
    });
    source.addEventListener('baseline', (ev) => {
      const data = api.baselineEvent(ev);
      showJob({ result: { ...job.result, baseline: { ...job.result?.baseline, objective: data.objective } } });
      scheduleRender();
    });
    source.addEventListener('stage', (ev) => {
      stage = api.stageEvent(ev).stage;
      renderStatus();
    });
    source.addEventListener('state', async (ev) => {
      const data = api.stateEvent(ev);
      const status = data.state;
      showJob({ status, ...(data.error ? { error: data.error } : {}) });
      if (FINAL.has(status)) {
        try { await refreshJob(id); await backfill(id); scheduleRender(); } catch (e) { showError(e); }
        loadJobs();
      }
    });
    source.addEventListener('error', async () => {
      // The server closes the stream when the job ends; anything else retries on its own.
      if (source && source.readyState === EventSource.CLOSED) {
        try { await refreshJob(id); } catch (e) { showError(e); }
      }
    });
  }

  /** Runs `params` (plus the job's fixed values) on the job's first scenario and opens the run. */
  async function openPoint(params, what, button) {
    const first = runnableScenario(job.spec?.scenarios?.[0] ?? 'paper-case1');
    const work = async () => {
      try {
        const run = await api.createRun({
          scenario: first, controller: job.spec?.controller, params: { ...(job.spec?.fixed || {}), ...params },
          tags: [`tuning-${job.id}`], label: `tuning ${job.id} ${what}`,
        });
        location.hash = `#/run?run=${encodeURIComponent(run.id)}`;
      } catch (e) { showError(e, what); }
    };
    if (button) await busy(button, 'Running…', work); else await work();
  }

  // ---------- jobs list ----------
  async function loadJobs() {
    try {
      const jobs = api.items(await api.listTunings({ limit: 20 }));
      if (!alive) return;
      const tbody = page.querySelector('.jobs-table tbody');
      tbody.replaceChildren(...jobs.map((j) => {
        const tr = html('<tr><td><a></a></td><td></td><td></td><td></td><td></td><td></td><td class="num"></td><td class="num baseline"></td><td class="num best"></td><td class="num"></td></tr>');
        tr.dataset.job = j.id;
        const a = tr.querySelector('a');
        a.href = `#/tuning?job=${encodeURIComponent(j.id)}`;
        a.textContent = j.id;
        const cells = tr.querySelectorAll('td');
        cells[1].textContent = formatTime(j.created_at);
        cells[2].textContent = j.label || '';
        cells[3].textContent = j.spec.controller;
        cells[4].textContent = scenarioNames(j.spec).join(', ');
        cells[5].textContent = j.status;
        cells[6].textContent = `${j.evaluations} / ${j.spec.max_evals}`;
        const base = baselineOf(j);
        const best = j.best?.objective;
        cells[7].textContent = fmt(base);
        cells[8].textContent = fmt(best);
        if (Number.isFinite(base) && Number.isFinite(best) && best >= base) {
          tr.classList.add('worse');
          cells[8].textContent += ' (worse)';
        }
        cells[9].textContent = duration(j.elapsed_s);
        return tr;
      }));
      if (!jobs.length) tbody.innerHTML = '<tr><td colspan="10" class="empty">No tuning jobs yet.</td></tr>';
    } catch (e) { showError(e, 'tuning jobs'); }
  }

  // ---------- events ----------
  form.addEventListener('submit', async (ev) => {
    ev.preventDefault();
    clearErrors();
    note.textContent = '';
    const s = spec();
    if (!s) { note.textContent = 'Fix the marked fields first.'; return; }
    await busy(page.querySelector('#tune-start'), 'Starting…', async () => {
      try {
        const answer = await api.createTuning(s);
        history.replaceState(null, '', `#/tuning?job=${encodeURIComponent(answer.id)}`);
        newJob.open = false;
        follow(answer.id);
        jobBox.scrollIntoView({ block: 'start' });
        loadJobs();
      } catch (e) { showServerError(e); showError(e, 'start tuning'); }
    });
  });

  page.querySelector('#tune-cancel').addEventListener('click', async () => {
    try { showJob(await api.cancelTuning(job.id)); } catch (e) { showError(e, 'cancel'); }
  });
  page.querySelector('#tune-resume').addEventListener('click', async () => {
    try { await api.resumeTuning(job.id); await follow(job.id); } catch (e) { showError(e, 'resume'); }
  });
  page.querySelector('#tune-apply').addEventListener('click', async (ev) => {
    const params = job.best?.params ?? bestOf(evaluations)?.params;
    const base = baselineOf(job);
    const best = job.best?.objective ?? bestOf(evaluations)?.objective;
    if (Number.isFinite(base) && best >= base
      && !confirm(`The best found (${fmt(best)}) is worse than the defaults (${fmt(base)}). Apply it anyway?`)) return;
    await openPoint(params, 'best', ev.currentTarget);
  });
  page.querySelector('#tune-apply-baseline').addEventListener('click', (ev) => openPoint({}, 'baseline (defaults)', ev.currentTarget));
  page.querySelector('#contour-x').addEventListener('change', renderContour);
  page.querySelector('#contour-y').addEventListener('change', renderContour);
  controllerSel.addEventListener('change', () => loadControllerForm().catch((e) => showError(e)));

  (async () => {
    try {
      const [scenarios, controllers] = await Promise.all([api.scenarios(), api.controllers()]);
      const names = controllers.map((c) => c.name);
      fillSelect(controllerSel, controllers.filter((c) => c.name !== 'open_loop').map((c) => ({ value: c.name, title: c.summary })),
        query.get('controller') || (names.includes('tlc') ? 'tlc' : names[0]));
      fillSelect(page.querySelector('#tune-algorithm'), ALGORITHMS.map((a) => ({ value: a })), 'auto');
      const box = page.querySelector('.scenario-checks');
      for (const s of scenarios) {
        const label = html('<label class="check"><input type="checkbox"> <span></span></label>');
        label.querySelector('input').value = s.name;
        label.querySelector('input').checked = s.name === 'paper-case1';
        label.querySelector('span').textContent = s.name;
        label.title = s.description || '';
        box.appendChild(label);
      }
      await loadControllerForm();
    } catch (e) { showError(e, 'tuning'); }
    loadJobs();
    if (query.get('job')) follow(query.get('job'));
  })();
  // A job started elsewhere (a script, the nightly job) appears without a reload.
  jobsTimer = setInterval(() => { if (!document.hidden) loadJobs(); }, JOBS_REFRESH_MS);
  clock = setInterval(() => { if (job?.status === 'running') renderStatus(); }, 500);

  return () => {
    alive = false;
    source?.close();
    clearInterval(jobsTimer);
    clearInterval(clock);
    if (redraw) cancelAnimationFrame(redraw);
    clearViews();
  };
}
