// Tuning page: start a job (POST /api/tunings) from a form, follow it live over
// Server-Sent Events (GET /api/tunings/{id}/events): objective per evaluation
// and best so far, parameters vs objective, the current best; cancel, resume,
// and apply the best parameters to a new run in one click.
import * as api from '../api.js';
import { fillSelect, numberField, FieldSet } from '../form.js';
import { PALETTE, TimePlot, XYPlot, fmt } from '../plots.js';
import { busy, clearErrors, formatTime, html, showError } from '../ui.js';

const ALGORITHMS = ['auto', 'GN_DIRECT_L', 'GN_CRS2_LM', 'GN_ISRES', 'GN_ESCH', 'LN_BOBYQA', 'LN_NELDERMEAD', 'LN_SBPLX', 'LN_COBYLA'];
const FINAL = new Set(['done', 'failed', 'cancelled', 'interrupted']);

const TEMPLATE = `
<section class="page page-tuning">
  <h2>Auto-tuning</h2>
  <details class="jobs" open><summary>Jobs</summary><div class="table-wrap"><table class="jobs-table">
    <thead><tr><th scope="col">Job</th><th scope="col">Created</th><th scope="col">Controller</th><th scope="col">Status</th>
    <th scope="col">Evaluations</th><th scope="col">Best objective</th></tr></thead><tbody></tbody></table></div></details>
  <form class="tune-form" novalidate>
    <div class="pickers">
      <label>Controller <select id="tune-controller"></select></label>
      <label>Algorithm <select id="tune-algorithm"></select></label>
      <label class="check"><input type="checkbox" id="tune-refine" checked> local refinement</label>
    </div>
    <fieldset class="checks"><legend>Scenarios</legend><div class="scenario-checks"></div></fieldset>
    <fieldset><legend>Objective</legend><div class="grid objective-grid">
      <label>Metric <select id="tune-metric"><option>itae</option><option>itae_vs_filtered</option><option>iae</option><option>ise</option></select></label>
      <label>Across scenarios <select id="tune-aggregate"><option value="sum">sum</option><option value="max">worst case</option></select></label>
    </div></fieldset>
    <fieldset><legend>Budget</legend><div class="grid budget-grid"></div></fieldset>
    <fieldset class="tune-params"><legend>Parameters to tune (bounds from the schema)</legend>
      <div class="table-wrap"><table class="param-table"><thead><tr><th scope="col">Tune</th><th scope="col">Parameter</th>
      <th scope="col">min</th><th scope="col">max</th><th scope="col">scale</th><th scope="col">unit</th></tr></thead><tbody></tbody></table></div>
    </fieldset>
    <div class="actions"><button type="submit" class="primary" id="tune-start">Start tuning</button>
      <span class="form-note" aria-live="polite"></span></div>
  </form>
  <section class="job" hidden>
    <h3 class="job-title"></h3>
    <p class="job-status" aria-live="polite"></p>
    <div class="actions">
      <button type="button" id="tune-cancel">Cancel</button>
      <button type="button" id="tune-resume" hidden>Resume</button>
      <button type="button" id="tune-apply" class="primary" disabled>Apply best to a new run</button>
    </div>
    <div class="job-plots">
      <div class="progress-slot"></div>
      <div class="scatter-slot"><label>Parameter <select id="tune-scatter-param"></select></label></div>
    </div>
    <div class="table-wrap"><table class="best"><caption>Current best parameters</caption><tbody></tbody></table></div>
  </section>
</section>`;

/** The fields of an SSE or evaluation record, whatever their exact names. */
function evaluationOf(e) {
  return {
    index: e.index ?? e.evaluation ?? e.n ?? e.i,
    objective: e.objective ?? e.value ?? e.f,
    params: e.params ?? e.parameters ?? e.x ?? {},
  };
}

export function mount(main, query) {
  const page = html(TEMPLATE);
  main.replaceChildren(page);
  const form = page.querySelector('form');
  const controllerSel = page.querySelector('#tune-controller');
  const note = page.querySelector('.form-note');
  const jobBox = page.querySelector('.job');
  const budget = new FieldSet();
  const budgetGrid = page.querySelector('.budget-grid');
  for (const o of [
    { name: 'max_evals', label: 'evaluations', value: 100, min: 1, max: 100000, step: 1, doc: 'evaluation budget' },
    { name: 'max_seconds', label: 'time limit', value: '', min: 0, unit: 's', doc: 'wall-clock limit (empty: none)', required: false },
    { name: 'seed', label: 'seed', value: 1, min: 0, step: 1, doc: 'seed of the stochastic algorithms (reproducible)' },
    { name: 'threads', label: 'threads', value: 2, min: 1, max: 64, step: 1, doc: 'parallel evaluations' },
    { name: 'weight_x', label: 'weight x', value: 1, min: 0, doc: 'weight of the x axis in the objective' },
    { name: 'weight_y', label: 'weight y', value: 1, min: 0, doc: 'weight of the y axis' },
    { name: 'weight_psi', label: 'weight ψ', value: 1, min: 0, doc: 'weight of the heading axis' },
    { name: 'effort_weight', label: 'effort weight', value: 0, min: 0, doc: 'penalty on control energy' },
    { name: 'saturation_weight', label: 'saturation weight', value: 0, min: 0, doc: 'penalty on the fraction of time saturated' },
  ]) {
    const f = numberField({ required: true, ...o });
    budgetGrid.appendChild(f.wrap);
    budget.add(f, o.name.startsWith('weight') ? `objective.weights` : `objective.${o.name}`);
  }
  let paramRows = [];
  let source = null;
  let progress = null;
  let scatter = null;
  let job = null;
  let evaluations = [];
  let alive = true;
  let redraw = 0;

  function paramTable(info) {
    const tbody = page.querySelector('.param-table tbody');
    tbody.replaceChildren();
    paramRows = [];
    for (const p of info.params || []) {
      if (!p.tunable) continue;
      const tr = html(`<tr><td><input type="checkbox" class="tune" checked></td><th scope="row"></th>
        <td class="min"></td><td class="max"></td>
        <td><select class="scale"><option>linear</option><option>log</option></select></td><td class="unit-col"></td></tr>`);
      tr.dataset.param = p.name;
      tr.querySelector('th').textContent = p.name;
      tr.querySelector('th').title = p.doc || '';
      tr.querySelector('.tune').setAttribute('aria-label', `tune ${p.name}`);
      const min = numberField({ name: `${p.name}.min`, label: `${p.name} min`, value: p.min, min: p.min, max: p.max });
      const max = numberField({ name: `${p.name}.max`, label: `${p.name} max`, value: p.max, min: p.min, max: p.max });
      for (const f of [min, max]) f.wrap.querySelector('label').classList.add('sr-only');
      tr.querySelector('.min').appendChild(min.wrap);
      tr.querySelector('.max').appendChild(max.wrap);
      tr.querySelector('.scale').value = p.scale === 'log' ? 'log' : 'linear';
      tr.querySelector('.scale').setAttribute('aria-label', `${p.name} scale`);
      tr.querySelector('.unit-col').textContent = p.unit || '';
      tbody.appendChild(tr);
      paramRows.push({ name: p.name, tr, min, max });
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
      parameters.push({ name: r.name, min: lo, max: hi, scale: r.tr.querySelector('.scale').value });
    }
    const scenarios = [...page.querySelectorAll('.scenario-checks input:checked')].map((c) => c.value);
    if (!scenarios.length) { note.textContent = 'Pick at least one scenario.'; ok = false; }
    if (!parameters.length) { note.textContent = 'Pick at least one parameter to tune.'; ok = false; }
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
    return s;
  }

  function showServerError(e) {
    const f = e.field || '';
    const m = /^parameters\[(\d+)\]\.(min|max)$/.exec(f);
    if (m) {
      const chosen = paramRows.filter((r) => r.tr.querySelector('.tune').checked);
      chosen[Number(m[1])]?.[m[2]].setError(e.message);
      return;
    }
    budget.showServerError(f, e.message);
  }

  function renderPlots() {
    redraw = 0;
    const xs = Float64Array.from(evaluations, (_, i) => i + 1);
    const obj = Float64Array.from(evaluations, (e) => e.objective);
    const best = new Float64Array(obj.length);
    let b = Infinity;
    obj.forEach((v, i) => { if (Number.isFinite(v) && v < b) b = v; best[i] = b; });
    if (!progress) {
      progress = new TimePlot(page.querySelector('.progress-slot'), {
        id: 'tuning-progress',
        title: 'Objective per evaluation and best so far',
        xLabel: 'evaluation',
        yLabel: 'objective',
        t: xs,
        logY: obj.every((v) => v > 0),
        lines: [
          { label: 'objective', values: obj, color: PALETTE[0], pointsOnly: true },
          { label: 'best so far', values: best, color: PALETTE[1], width: 2 },
        ],
      });
      progress.card.dataset.points = String(xs.length);
    } else {
      progress.update(xs, [obj, best]);
    }
    const sel = page.querySelector('#tune-scatter-param');
    const names = Object.keys(evaluations[0]?.params || {});
    if (names.length && sel.options.length !== names.length) fillSelect(sel, names.map((n) => ({ value: n })), sel.value || names[0]);
    const pname = sel.value;
    if (pname) {
      const px = Float64Array.from(evaluations, (e) => e.params[pname]);
      if (!scatter || scatter.param !== pname) {
        scatter?.destroy();
        scatter = new XYPlot(page.querySelector('.scatter-slot'), {
          id: 'tuning-scatter', title: `${pname} against the objective`, xLabel: pname, yLabel: 'objective',
          paths: [{ label: 'evaluations', x: px, y: obj, color: PALETTE[0], fill: PALETTE[0] }], points: true,
        });
        scatter.param = pname;
      } else {
        scatter.update([[px, obj]]);
      }
    }
  }

  function scheduleRender() {
    if (!redraw) redraw = requestAnimationFrame(renderPlots);
  }

  function showJob(j) {
    job = { ...job, ...j };
    const st = job.status;
    const done = Math.max(job.evaluations ?? 0, evaluations.length);
    const total = job.budget ?? job.spec?.max_evals ?? '?';
    const bestObj = job.best?.objective;
    page.querySelector('.job-title').textContent = `Job ${job.id}: ${job.spec?.controller ?? ''}`;
    const status = page.querySelector('.job-status');
    status.textContent = `status: ${st} · evaluations ${done} / ${total}`
      + (bestObj !== undefined ? ` · best objective ${fmt(bestObj)}` : '')
      + (job.elapsed_s !== undefined ? ` · ${fmt(job.elapsed_s)} s` : '')
      + (job.error ? ` · error: ${job.error}` : '');
    status.dataset.status = st;
    page.querySelector('#tune-cancel').hidden = FINAL.has(st);
    page.querySelector('#tune-resume').hidden = st !== 'interrupted';
    const bestParams = job.best?.params;
    page.querySelector('#tune-apply').disabled = !bestParams;
    const tbody = page.querySelector('.best tbody');
    tbody.replaceChildren(...Object.entries(bestParams || {}).map(([k, v]) => {
      const tr = html('<tr><th scope="row"></th><td class="num"></td></tr>');
      tr.querySelector('th').textContent = k;
      tr.querySelector('td').textContent = fmt(v);
      return tr;
    }));
    if (FINAL.has(st)) { source?.close(); source = null; }
  }

  function addEvaluation(data) {
    const e = evaluationOf(data);
    if (e.index !== undefined && evaluations.some((x) => x.index === e.index)) return;
    evaluations.push(e);
    evaluations.sort((a, b) => (a.index ?? 0) - (b.index ?? 0));
    scheduleRender();
  }

  async function backfill(id) {
    let cursor = '';
    for (let guard = 0; guard < 1000; guard++) {
      const answer = await api.get(api.withQuery(`/api/tunings/${encodeURIComponent(id)}/evaluations`, { cursor, limit: 500 }));
      for (const e of api.items(answer)) addEvaluation(e);
      cursor = answer.next_cursor || '';
      if (!cursor) break;
    }
  }

  async function follow(id) {
    source?.close();
    progress?.destroy(); progress = null;
    scatter?.destroy(); scatter = null;
    evaluations = [];
    job = { id };
    jobBox.hidden = false;
    try {
      showJob(await api.get(`/api/tunings/${encodeURIComponent(id)}`));
      await backfill(id);
    } catch (e) { showError(e, `job ${id}`); return; }
    if (!alive || FINAL.has(job.status)) { loadJobs(); return; }
    source = new EventSource(`/api/tunings/${encodeURIComponent(id)}/events`);
    const onEvaluation = (ev) => {
      const data = JSON.parse(ev.data);
      addEvaluation(data.evaluation || data);
      // The best so far comes with the event when the server sends it, else from our own list.
      const own = evaluations.reduce((b, e) => (Number.isFinite(e.objective) && (!b || e.objective < b.objective) ? e : b), null);
      showJob({
        best: own && { objective: own.objective, params: own.params },
        evaluations: data.progress?.done ?? evaluations.length,
        ...(data.progress?.budget ? { budget: data.progress.budget } : {}),
      });
    };
    const onState = async (ev) => {
      const data = JSON.parse(ev.data);
      const status = data.state ?? data.status;
      showJob({ status, ...(data.error ? { error: data.error } : {}) });
      if (FINAL.has(status)) {
        try { showJob(await api.get(`/api/tunings/${encodeURIComponent(id)}`)); await backfill(id); } catch (e) { showError(e); }
        loadJobs();
      }
    };
    source.addEventListener('evaluation', onEvaluation);
    source.addEventListener('state', onState);
    source.addEventListener('error', async () => {
      // The server closes the stream when the job ends; anything else retries on its own.
      if (source && source.readyState === EventSource.CLOSED) {
        try { showJob(await api.get(`/api/tunings/${encodeURIComponent(id)}`)); } catch (e) { showError(e); }
      }
    });
  }

  async function loadJobs() {
    try {
      const jobs = api.items(await api.get(api.withQuery('/api/tunings', { limit: 20 })));
      const tbody = page.querySelector('.jobs-table tbody');
      tbody.replaceChildren(...jobs.map((j) => {
        const tr = html('<tr><td><a></a></td><td></td><td></td><td></td><td class="num"></td><td class="num"></td></tr>');
        const a = tr.querySelector('a');
        a.href = `#/tuning?job=${encodeURIComponent(j.id)}`;
        a.textContent = j.id;
        const cells = tr.querySelectorAll('td');
        cells[1].textContent = formatTime(j.created_at);
        cells[2].textContent = j.spec?.controller ?? '';
        cells[3].textContent = j.status;
        cells[4].textContent = j.evaluations;
        cells[5].textContent = fmt(j.best?.objective);
        return tr;
      }));
      if (!jobs.length) tbody.innerHTML = '<tr><td colspan="6" class="empty">No tuning jobs yet.</td></tr>';
    } catch (e) { showError(e, 'tuning jobs'); }
  }

  form.addEventListener('submit', async (ev) => {
    ev.preventDefault();
    clearErrors();
    note.textContent = '';
    const s = spec();
    if (!s) { if (!note.textContent) note.textContent = 'Fix the marked fields first.'; return; }
    await busy(page.querySelector('#tune-start'), 'Starting…', async () => {
      try {
        const answer = await api.post('/api/tunings', s);
        history.replaceState(null, '', `#/tuning?job=${encodeURIComponent(answer.id)}`);
        await follow(answer.id);
        loadJobs();
      } catch (e) { showServerError(e); showError(e, 'start tuning'); }
    });
  });

  page.querySelector('#tune-cancel').addEventListener('click', async () => {
    try { showJob(await api.post(`/api/tunings/${encodeURIComponent(job.id)}/cancel`, {}) || {}); } catch (e) { showError(e, 'cancel'); }
  });
  page.querySelector('#tune-resume').addEventListener('click', async () => {
    try { await api.post(`/api/tunings/${encodeURIComponent(job.id)}/resume`, {}); await follow(job.id); } catch (e) { showError(e, 'resume'); }
  });
  page.querySelector('#tune-apply').addEventListener('click', async (ev) => {
    const params = job.best?.params;
    const first = job.spec?.scenarios?.[0] ?? 'paper-case1';
    await busy(ev.currentTarget, 'Running…', async () => {
      try {
        const run = await api.post('/api/runs', {
          scenario: first, controller: job.spec?.controller, params, tags: [`tuning-${job.id}`],
        });
        location.hash = `#/run?run=${encodeURIComponent(run.id)}`;
      } catch (e) { showError(e, 'apply best'); }
    });
  });
  page.querySelector('#tune-scatter-param').addEventListener('change', () => scheduleRender());
  controllerSel.addEventListener('change', async () => {
    try { paramTable(await api.controller(controllerSel.value)); } catch (e) { showError(e); }
  });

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
      paramTable(await api.controller(controllerSel.value));
    } catch (e) { showError(e, 'tuning'); }
    loadJobs();
    if (query.get('job')) follow(query.get('job'));
  })();

  return () => {
    alive = false;
    source?.close();
    if (redraw) cancelAnimationFrame(redraw);
    progress?.destroy();
    scatter?.destroy();
  };
}
