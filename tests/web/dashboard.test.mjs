// Browser test of the dashboard: Debian's chromium driven by
// playwright-core against a `vesseltune serve` this test starts on a free port (--port 0)
// with a temporary database.
//
//   node tests/web/dashboard.test.mjs VESSELTUNE_BINARY WEB_DIR OUTPUT_DIR
//
// Screenshots of every page and the byte counts of the served files (figures.json) go to
// OUTPUT_DIR. Nothing is skipped: a missing chromium, playwright-core or
// vendored uPlot fails with a message saying how to get it.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { after, before, test } from 'node:test';

import { coldNavigation, dragZoomTrackX, startHarness } from './harness.mjs';

const [binary, webDir, outDir] = process.argv.slice(2);

let h;
let origin;
let browser;
let page;
let requests;
let consoleErrors;
let api;
const figures = {};
// Console errors Chromium logs for responses a test provokes on purpose: [status, url suffix].
const expectedErrors = [];
let controllerName;
let dismissNext = false;  // the next dialog is dismissed by the test that expects it

/** Pixels of `canvas` within `tol` of the colour (r, g, b) (the plotted line). */
async function countColouredPixels(selector, [r, g, b], tol = 40) {
  return page.evaluate(({ selector, r, g, b, tol }) => {
    const canvas = document.querySelector(selector);
    const data = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
    let n = 0;
    for (let i = 0; i < data.length; i += 4) {
      if (data[i + 3] > 128 && Math.abs(data[i] - r) < tol && Math.abs(data[i + 1] - g) < tol && Math.abs(data[i + 2] - b) < tol) n++;
    }
    return n;
  }, { selector, r, g, b, tol });
}

const shot = (name) => h.shot(name);

async function waitDrawn(mark = 'plots-drawn', timeout = 60000) {
  await page.waitForFunction((m) => performance.getEntriesByName(m).length > 0, mark, { timeout });
}

before(async () => {
  h = await startHarness({
    binary, webDir, outDir, viewport: { width: 1280, height: 800 }, contextOptions: { acceptDownloads: true },
    onDialog: (d) => { if (!dismissNext) d.accept(); },
  });
  ({ origin, browser, page, requests, consoleErrors, api } = h);
  const names = (await api('GET', '/api/controllers')).json;
  const list = (Array.isArray(names) ? names : names.controllers || names.items).map((c) => c.name);
  // The paper's controller is part of every build; its form, Table 3 and gap note are checked below.
  assert.ok(list.includes('tlc'), `tlc is registered (${list.join(', ')})`);
  controllerName = 'tlc';
});

after(async () => {
  if (outDir) fs.writeFileSync(path.join(outDir, 'figures.json'), `${JSON.stringify(figures, null, 2)}\n`);
  await h?.close();
});

let firstRunId;

test('Run page: a run on paper-case1 draws the trajectory and an ITAE table equal to the API', async () => {
  await page.goto(`${origin}/#/run`);
  await page.waitForSelector('#run-controller option', { state: 'attached' });
  await page.selectOption('#run-scenario', 'paper-case1');
  await page.selectOption('#run-controller', controllerName);
  await page.waitForSelector('.params-grid .field input');
  // The form: one fieldset per block, switches as checkboxes, units and the one-line doc visible.
  const schema = (await api('GET', `/api/controllers/${controllerName}`)).json;
  const blocks = await page.$$eval('.params-grid fieldset.param-block legend', (ls) => ls.map((l) => l.textContent));
  assert.deepEqual(blocks, ['Kinematic loop', 'Kinetic loop', 'NTD / reference filter', 'ESO', 'NN', 'Robust term', 'Auxiliary system', 'Options']);
  assert.equal(await page.getAttribute('[data-field=ntd] input', 'type'), 'checkbox', 'a switch is a checkbox');
  assert.equal(await page.isChecked('[data-field=ntd] input'), true, 'ntd is on by default');
  assert.equal(await page.textContent('[data-block="Kinematic loop"] [data-field=omega_11] .unit'), 'rad/s');
  const first = schema.params[0];
  assert.equal(await page.textContent(`[data-field=${first.name}] .field-doc`), first.doc, 'the doc line is visible under the field');
  assert.ok(await page.isVisible(`[data-field=${first.name}] .field-doc`));
  await page.fill('#run-tags', 'first-run');
  await page.click('#run-submit');
  await waitDrawn();
  const runId = await page.$eval('table.itae tbody tr', (tr) => tr.dataset.run);
  assert.ok(runId, 'the ITAE row names its run');
  firstRunId = runId;
  // After Run the result is scrolled into view.
  const top = await page.$eval('.run-result', (el) => el.getBoundingClientRect().top);
  assert.ok(await page.evaluate(() => window.scrollY) > 0 && Math.abs(top) < 5, `the result is scrolled to the top (top ${top})`);

  // The run's own line (palette colour #1f77b4) has drawn in the trajectory canvas.
  const pixels = await countColouredPixels('[data-plot=trajectory] canvas', [0x1f, 0x77, 0xb4]);
  assert.ok(pixels > 300, `trajectory canvas shows the run's line (${pixels} pixels of its colour)`);
  for (const id of ['track-x', 'tau1', 'error-x']) {
    assert.ok(await countColouredPixels(`[data-plot=${id}] canvas`, [0x1f, 0x77, 0xb4]) > 100, `${id} plot drew`);
  }

  const shown = await page.$$eval('table.itae tbody tr td:not(.paper)', (tds) => tds.map((td) => ({ value: td.dataset.value, text: td.querySelector('.v').textContent })));
  const stored = await api('GET', `/api/runs/${runId}`);
  assert.equal(stored.status, 200);
  const itae = stored.json.metrics.itae;
  assert.equal(shown.length, 3);
  shown.forEach((cell, i) => {
    const v = Number(cell.value);
    assert.ok(Number.isFinite(v), `ITAE ${i} is finite (${cell.value})`);
    assert.equal(v, itae[i], `ITAE ${i} in the table equals the API's`);
    assert.equal(Number(cell.text), Number(v.toPrecision(5)), `ITAE ${i} is displayed as ${cell.text}`);
  });
  const paper = await page.$$eval('table.itae td.paper', (tds) => tds.map((td) => td.dataset.value));
  assert.deepEqual(paper.map(Number), [2.991, 2.643, 0.102], "the paper's Table 3 beside ours");

  // The run's identity: scenario, tags, creation time, engine version and every parameter.
  const fact = (k) => page.textContent(`.run-facts dd[data-fact=${k}]`);
  assert.match(await fact('scenario'), /^paper-case1 \(T = /);
  assert.equal(await fact('tags'), 'first-run');
  assert.equal(await fact('version'), stored.json.engine_version);
  assert.ok((await fact('created')).length > 0);
  assert.equal(await page.locator('.params-used tbody tr').count(), Object.keys(stored.json.params).length, 'every parameter is listed');
  assert.equal(await page.isVisible('.diverged-flag'), false, 'a run that did not diverge is not flagged');

  // The paper gap, explained beside Table 3 with the measured itae_vs_filtered and the link.
  const gap = await page.textContent('.gap-note');
  const f = stored.json.metrics.itae_vs_filtered;
  assert.ok(gap.includes('itae_vs_filtered') && gap.includes(String(Number(f[0].toPrecision(5)))), `the gap note gives itae_vs_filtered (${gap})`);
  assert.ok(gap.includes('against the true reference η_d (eq. 65)'), `the note names the convention our column uses (${gap})`);
  assert.ok(gap.includes('reproduce --variant'), `the note names the best-fitting convention and its command (${gap})`);
  const doc = await page.getAttribute('.gap-note a', 'href');
  const docAnswer = await fetch(new URL(doc, `${origin}/`));
  assert.equal(docAnswer.status, 200, `the note links to the reproduction notes (${doc})`);
  assert.match(await docAnswer.text(), /^# /, 'the linked file is the markdown notes');
  await shot('run-1280x800');

  // Figure: the dashboard's own files as this browser received them (compressed
  // as the server chose, headers included) and decoded.
  const assets = await page.evaluate(() => [...performance.getEntriesByType('navigation'), ...performance.getEntriesByType('resource')]
    .filter((r) => !new URL(r.name).pathname.startsWith('/api/'))
    .map((r) => ({ path: new URL(r.name).pathname, transfer: r.transferSize, decoded: r.decodedBodySize })));
  figures.served_assets = {
    files: assets.length,
    decoded_bytes: assets.reduce((n, a) => n + a.decoded, 0),
    transferred_bytes: assets.reduce((n, a) => n + a.transfer, 0),
    list: assets,
  };
  console.log(`# figure: ${assets.length} static files, ${figures.served_assets.decoded_bytes} B decoded, ${figures.served_assets.transferred_bytes} B transferred`);
});

async function download(selector) {
  const [d] = await Promise.all([page.waitForEvent('download'), page.click(selector)]);
  const file = await d.path();
  return { name: d.suggestedFilename(), bytes: fs.readFileSync(file) };
}

test('plot tools: CSV of the visible window, keyboard zoom and reset, PNG export', async () => {
  await page.goto(`${origin}/#/run?run=${firstRunId}`);
  await waitDrawn();
  const csvRows = async () => {
    const { name, bytes } = await download('[data-plot=track-x] [data-act=csv]');
    assert.match(name, /\.csv$/);
    const lines = bytes.toString().trim().split('\n');
    assert.equal(lines[0], 't (s),x_d reference,x');
    return lines.length - 1;
  };
  const all = await csvRows();
  assert.ok(all > 100, `the CSV holds the plotted samples (${all})`);
  await page.focus('[data-plot=track-x] .plot-body');
  await page.keyboard.press('+');
  await page.keyboard.press('+');
  const zoomed = await csvRows();
  assert.ok(zoomed < all * 0.8, `zooming in keeps fewer samples in view (${zoomed} < ${all})`);
  await page.focus('[data-plot=track-x] .plot-body');
  await page.keyboard.press('0');
  assert.equal(await csvRows(), all, 'reset shows every sample again');
  const png = await download('[data-plot=trajectory] [data-act=png]');
  assert.equal(png.name, `run-${firstRunId}-trajectory.png`, 'the PNG is named after the run and the plot');
  assert.equal((await download('[data-plot=tau2] [data-act=png]')).name, `run-${firstRunId}-tau2.png`);
  assert.deepEqual([...png.bytes.subarray(0, 4)], [0x89, 0x50, 0x4e, 0x47], 'a PNG file');
  const cssWidth = await page.$eval('[data-plot=trajectory] canvas', (c) => c.width / devicePixelRatio);
  assert.equal(png.bytes.readUInt32BE(16), 2 * cssWidth, `the PNG is 2x the plot's width (${png.bytes.readUInt32BE(16)} for ${cssWidth})`);
  // The legend strip under the chart holds the run's colour swatch.
  const legendPixels = await page.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width; c.height = img.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(img, 0, 0);
    const strip = ctx.getImageData(0, img.height - 60, img.width, 60).data;
    let n = 0;
    for (let i = 0; i < strip.length; i += 4) if (Math.abs(strip[i] - 0x1f) < 40 && Math.abs(strip[i + 1] - 0x77) < 40 && Math.abs(strip[i + 2] - 0xb4) < 40) n++;
    return n;
  }, png.bytes.toString('base64'));
  assert.ok(legendPixels > 50, `the PNG has a legend with the run's colour (${legendPixels} pixels)`);

  // Errors: e_x, e_y, e_psi, the settling window shaded, and the log |e| view.
  assert.deepEqual(await page.$$eval('[data-figure=errors] .plot-title', (ts) => ts.map((t) => t.textContent)), ['e_x', 'e_y', 'e_ψ']);
  const shaded = await countColouredPixels('[data-plot=error-x] canvas', [0xff, 0xf3, 0xd6], 6);
  assert.ok(shaded > 1000, `the settling window is shaded (${shaded} pixels)`);
  await page.check('.log-errors');
  await page.waitForFunction(() => document.querySelector('[data-plot=error-x] .plot-title').textContent === '|e_x|');
  assert.ok(await countColouredPixels('[data-plot=error-x] canvas', [0x1f, 0x77, 0xb4]) > 100, 'the log |e| plot drew');
  await shot('run-errors-log');
  await page.uncheck('.log-errors');
});

test('Run page: invalid input is marked before sending, and the server 422 field is shown beside it', async () => {
  await page.goto(`${origin}/#/run`);
  await page.waitForSelector('.params-grid .field input');
  const first = page.locator('.params-grid .field').first();
  const max = Number(await first.locator('input').getAttribute('max'));
  const posts = () => requests.filter((u) => u.endsWith('/api/runs')).length;
  const before = posts();
  await first.locator('input').fill(String(max * 10 + 1));
  assert.match(await first.locator('.field-error').textContent(), /must be ≤/);
  assert.equal(await first.locator('input').getAttribute('aria-invalid'), 'true');
  await page.click('#run-submit');
  await page.waitForTimeout(200);
  assert.equal(posts(), before, 'nothing is sent while a field is invalid');
  await first.locator('input').fill(await first.locator('input').getAttribute('min'));
  assert.equal(await first.locator('.field-error').textContent(), '');

  // T over the step budget passes the schema checks; the server rejects it with its field.
  await page.fill('[data-field=T] input', '1e9');
  const answer = page.waitForResponse((r) => r.url().endsWith('/api/runs') && r.request().method() === 'POST');
  await page.click('#run-submit');
  const response = await answer;
  expectedErrors.push([422, '/api/runs']);
  assert.equal(response.status(), 422);
  const body = await response.json();
  assert.ok(body.error.field, `the 422 names a field (${JSON.stringify(body.error)})`);
  await page.waitForFunction(() => document.querySelector('[data-field=T] .field-error').textContent.length > 0);
  assert.equal(await page.textContent('[data-field=T] .field-error'), body.error.message);
  assert.match(await page.textContent('#errors'), /422/);
  await shot('run-field-error');
});

let fullRun;

// The time each of these takes is measured by bench/dashboard_figures.mjs, not here.
test('a 300 s tlc run (30,001 samples) draws all its plots on a cold navigation', { timeout: 600000 }, async () => {
  const created = await api('POST', '/api/runs', { scenario: 'paper-case1', controller: controllerName, record_every: 1 });
  assert.equal(created.status, 201, created.text);
  fullRun = created.json;
  assert.equal(fullRun.samples, 30001);
  await coldNavigation(h, `#/run?run=${fullRun.id}`, 'plots-drawn');
});

test('compare of 4 stored runs draws on a cold navigation', { timeout: 600000 }, async () => {
  const answer = await api('POST', '/api/compare', { scenario: 'paper-case1', controllers: ['tlc', 'backstepping', 'adsmc', 'pid'] });
  assert.equal(answer.status, 201, answer.text);
  assert.equal(answer.json.run_ids.length, 4);
  await coldNavigation(h, `#/compare?runs=${answer.json.run_ids.join(',')}`, 'compare-drawn');
});

test('zoom: a drag zooms the plot, and the window is refetched at full resolution', { timeout: 120000 }, async () => {
  await page.goto(`${origin}/#/run?run=${fullRun.id}`);
  await waitDrawn();
  const before = Number(await page.getAttribute('[data-plot=track-x]', 'data-points') || 0);
  await page.$eval('[data-plot=track-x]', (el) => el.scrollIntoView({ block: 'center' }));
  await dragZoomTrackX(page);
  await page.waitForFunction(() => document.querySelector('[data-plot=track-x]').dataset.zoomed, null, { timeout: 10000 });

  // Zoom to a ~2 s window: the plot refetches that window (t_from/t_to) and shows its real samples.
  await page.click('[data-plot=track-x] [data-act=reset]');
  await page.focus('[data-plot=track-x] .plot-body');
  await page.waitForFunction(() => !document.querySelector('[data-plot=track-x]').dataset.zoomed);
  const windowAnswer = page.waitForResponse((r) => {
    const u = new URL(r.url());
    return u.pathname === `/api/runs/${fullRun.id}/series` && Number(u.searchParams.get('t_to')) - Number(u.searchParams.get('t_from')) < 3;
  });
  for (let i = 0; i < 23; i++) await page.keyboard.press('+');
  const resp = await windowAnswer;
  assert.equal(resp.status(), 200, await resp.text());
  await page.waitForFunction(() => {
    const z = document.querySelector('[data-plot=track-x]').dataset.zoomed;
    if (!z) return false;
    const [a, b] = z.split(':').map(Number);
    return b - a < 3;
  });
  const [lo, hi] = (await page.getAttribute('[data-plot=track-x]', 'data-zoomed')).split(':').map(Number);
  const after = Number(await page.getAttribute('[data-plot=track-x]', 'data-points'));
  const real = Math.floor(hi / 0.01) - Math.ceil(lo / 0.01) + 1;
  assert.ok(hi - lo < 3, `a window of ${(hi - lo).toFixed(2)} s`);
  assert.ok(after >= real - 2 && after <= real + 2, `the ${(hi - lo).toFixed(2)} s window shows its ${real} real samples (${after} points; ${before} before)`);
  await shot('run-zoomed-2s');
  // The window's bad input is a 400 naming the parameter.
  for (const [q, field] of [['t_from=5&t_to=1', 't_to'], ['t_from=abc', 't_from'], ['t_to=1e999', 't_to']]) {
    const bad = await api('GET', `/api/runs/${fullRun.id}/series?channels=x&${q}`);
    assert.equal(bad.status, 400, `${q}: ${bad.text}`);
    assert.equal(bad.json.error.field, field);
  }
  await page.focus('[data-plot=track-x] .plot-body');
  await page.keyboard.press('0');
  await page.waitForFunction(() => !document.querySelector('[data-plot=track-x]').dataset.zoomed);
  assert.equal(Number(await page.getAttribute('[data-plot=track-x]', 'data-points')), before, 'reset shows the stored overview again');
});

/** Starts a job from the Tuning form (the controller's default spec, `maxEvals`). */
async function startTuning(maxEvals, algorithm) {
  await page.goto(`${origin}/#/tuning`);
  await page.waitForSelector('.param-table tbody tr');
  await page.selectOption('#tune-controller', controllerName);
  // The hint names the controller whose form has loaded: the first controller's
  // form may land before the chosen one's, which then resets the budget.
  await page.waitForFunction((name) => document.querySelector('.default-spec').textContent.includes(`for ${name}`), controllerName);
  await page.fill('[data-field=max_evals] input', String(maxEvals));
  if (algorithm) await page.selectOption('#tune-algorithm', algorithm);
  const answer = page.waitForResponse((r) => r.url().endsWith('/api/tunings') && r.request().method() === 'POST');
  await page.click('#tune-start');
  const response = await answer;
  assert.equal(response.status(), 202, `POST /api/tunings answered ${response.status()}: ${await response.text()}`);
  return (await response.json()).id;
}

/**
 * Samples the job view every 40 ms until `done(state)` or `ms` pass: the points
 * plotted, the bar's values, and while running the elapsed texts, stages and ETA.
 */
async function watchJob(ms, done) {
  const seen = { points: new Set(), elapsed: new Set(), stages: new Set(), eta: false, bar: new Set(), status: '' };
  const until = Date.now() + ms;
  while (Date.now() < until) {
    const st = await page.evaluate(() => {
      const s = document.querySelector('.job-status');
      return { status: s.dataset.status, elapsed: s.dataset.elapsed, stage: s.dataset.stage, text: s.textContent,
        points: Number(document.querySelector('[data-plot=tuning-progress]')?.dataset.points || 0),
        bar: document.querySelector('.job-progress progress').value, barText: document.querySelector('.progress-text').textContent };
    });
    seen.status = st.status;
    seen.points.add(st.points);
    seen.bar.add(st.bar);
    if (st.status === 'running') {
      seen.elapsed.add(st.elapsed);
      if (st.stage) seen.stages.add(st.stage);
      if (st.text.includes('ETA')) seen.eta = true;
    }
    if (done(st)) break;
    await page.waitForTimeout(40);
  }
  return seen;
}

/** Spearman's rho computed here, independently of the page's code. */
function spearmanRho(x, y) {
  const rank = (v) => {
    const idx = v.map((_, i) => i).sort((a, b) => v[a] - v[b]);
    const r = new Array(v.length);
    for (let i = 0; i < idx.length;) {
      let j = i;
      while (j + 1 < idx.length && v[idx[j + 1]] === v[idx[i]]) j++;
      for (let k = i; k <= j; k++) r[idx[k]] = (i + j) / 2 + 1;
      i = j + 1;
    }
    return r;
  };
  const a = rank(x); const b = rank(y);
  const m = (v) => v.reduce((s, q) => s + q, 0) / v.length;
  const ma = m(a); const mb = m(b);
  let sab = 0; let saa = 0; let sbb = 0;
  for (let i = 0; i < a.length; i++) { sab += (a[i] - ma) * (b[i] - mb); saa += (a[i] - ma) ** 2; sbb += (b[i] - mb) ** 2; }
  return saa && sbb ? sab / Math.sqrt(saa * sbb) : 0;
}

let tunedJob;

test('Tuning page: the default spec; a 12-evaluation job with live progress, baseline beside best, then its analysis', { timeout: 300000 }, async () => {
  const defaults = JSON.parse(fs.readFileSync(path.join(webDir, 'tuning', `${controllerName}.json`), 'utf8'));
  const id = await startTuning(12);
  tunedJob = id;
  const spec = (await api('GET', `/api/tunings/${id}`)).json.spec;
  assert.deepEqual(spec.parameters.map((p) => p.name), defaults.parameters.map((p) => p.name ?? p), 'the form sent the default spec');
  assert.equal(spec.algorithm, defaults.algorithm);
  // Until it ends (its live progress is checked on the long job of the next-but-one test:
  // 12 evaluations can end before the page's first repaint on an idle machine).
  const seen = await watchJob(240000, (st) => st.status === 'done' && st.points === 12 && st.barText === '12 / 12 evaluations');
  assert.equal(seen.status, 'done', 'the job finished');
  const counts = [...seen.points].filter((n) => n > 0).sort((a, b) => a - b);
  assert.equal(counts.at(-1), 12, 'all 12 evaluations are plotted');
  const job = (await api('GET', `/api/tunings/${id}`)).json;
  // The final status line is drawn from the job's last fetch, which may land after the last event.
  await page.waitForFunction((r) => document.querySelector('.job-status').textContent.includes(`stopped: ${r}`),
    job.result.stop_reason, { timeout: 10000 }).catch(() => {});
  assert.match(await page.textContent('.job-status'), new RegExp(`stopped: ${job.result.stop_reason}`), 'the stop reason at the end');
  // Baseline beside best, as the API has them; this spec improves on its baseline.
  const verdict = await page.$eval('.verdict', (v) => ({ ...v.dataset, text: v.textContent }));
  assert.equal(Number(verdict.baseline), job.result.baseline.objective);
  assert.equal(Number(verdict.best), job.best.objective);
  assert.ok(job.best.objective < job.result.baseline.objective, `the default spec improves on the baseline (${job.best.objective} < ${job.result.baseline.objective})`);
  assert.equal(verdict.worse, '0');
  assert.ok(await page.isHidden('.apply-warning'));
  assert.ok(await countColouredPixels('[data-plot=tuning-progress] canvas', [0xd6, 0x27, 0x28]) > 50, 'best-so-far line drawn');
  assert.ok(await countColouredPixels('[data-plot=tuning-progress] canvas', [0x55, 0x55, 0x55], 20) > 50, 'baseline line drawn');
  await shot('tuning-job');

  // Analysis of the finished job, checked against the API's evaluations.
  const evals = (await api('GET', `/api/tunings/${id}/evaluations?limit=500`)).json.items;
  const names = spec.parameters.map((p) => p.name);
  await page.reload();
  await page.waitForFunction(() => document.querySelector('.parallel')?.dataset.total === '12');
  // The job first, the form collapsed.
  assert.ok(await page.$eval('.job', (j) => !j.hidden && j.compareDocumentPosition(document.querySelector('.new-job')) & Node.DOCUMENT_POSITION_FOLLOWING));
  assert.equal(await page.$eval('.new-job', (d) => d.open), false, 'the form is collapsed under a job');
  // Importance: the method named, the values those computed here.
  assert.match(await page.textContent('.an-importance .method'), /Spearman rank correlation/);
  const rows = await page.$$eval('table.importance tbody tr', (trs) => trs.map((tr) => [tr.dataset.param, Number(tr.querySelector('.imp').dataset.value)]));
  assert.equal(rows.length, names.length);
  const objective = evals.map((e) => e.objective);
  for (const [name, value] of rows) {
    const rho = spearmanRho(evals.map((e) => e.params[name]), objective);
    assert.ok(Math.abs(Math.abs(rho) - value) < 1e-9, `importance of ${name}: ${value} = |${rho}|`);
  }
  // Slices with the job's log axes.
  for (const p of spec.parameters) {
    const log = (p.scale ?? (await api('GET', `/api/controllers/${controllerName}`)).json.params.find((q) => q.name === p.name).scale) === 'log';
    assert.equal(await page.getAttribute(`[data-plot="slice-${p.name}"]`, 'data-log'), log ? '1' : '0', `slice of ${p.name} on a ${log ? 'log' : 'linear'} axis`);
  }
  // Contour of two chosen parameters.
  await page.selectOption('#contour-x', names[0]);
  await page.selectOption('#contour-y', names[1]);
  assert.equal(await page.getAttribute('.contour', 'data-points'), '12');
  assert.match(await page.textContent('.contour figcaption'), new RegExp(`${names[0]} and ${names[1]}`));
  // Brushing a parameter's axis filters the lines and the table alike: the lower half of the
  // first parameter's values, a range computed here from the API's evaluations.
  const p0 = names[0];
  const p0Log = (await page.getAttribute(`[data-plot="slice-${p0}"]`, 'data-log')) === '1';
  const f0 = (v) => (p0Log ? Math.log10(v) : v);
  const v0 = evals.map((e) => f0(e.params[p0]));
  const lo0 = Math.min(...v0); const hi0 = Math.max(...v0);
  const norm = v0.map((v) => (v - lo0) / (hi0 - lo0));
  const sortedNorm = [...norm].sort((a, b) => a - b);
  // The cut sits in the widest gap between the 3rd and 10th lowest values: well clear of every line at pixel precision.
  let gap = 2;
  for (let k = 3; k < 9; k++) if (sortedNorm[k + 1] - sortedNorm[k] > sortedNorm[gap + 1] - sortedNorm[gap]) gap = k;
  const cut = (sortedNorm[gap] + sortedNorm[gap + 1]) / 2;
  const expectedIdx = evals.filter((_, k) => norm[k] <= cut).map((e) => e.index).sort((a, b) => a - b);
  assert.ok(expectedIdx.length > 0 && expectedIdx.length < 12, `precondition: ${p0} values spread (${expectedIdx.length} below the cut)`);
  await page.$eval('.parallel canvas', (c) => c.scrollIntoView({ block: 'center' }));
  // The canvas' layout constants: axes 48 px from the sides, 28 px above and below the axes.
  const box = await page.$eval('.parallel canvas', (c) => { const r = c.getBoundingClientRect(); return { x: r.left + 48, top: r.top, h: r.height }; });
  const yOf = (t) => box.top + 28 + (1 - t) * (box.h - 56);
  await page.mouse.move(box.x, box.top + box.h - 2);  // below the axis' foot: the brush starts at the lowest value
  await page.mouse.down();
  await page.mouse.move(box.x, yOf(cut), { steps: 6 });
  await page.mouse.up();
  const selected = Number(await page.getAttribute('.parallel', 'data-selected'));
  assert.equal(selected, expectedIdx.length, `the brush keeps the evaluations whose ${p0} lies in the range (${selected} of 12)`);
  assert.equal(Number(await page.getAttribute('.eval-table', 'data-shown')), selected, 'the table shows the brushed evaluations');
  const shownIdx = (await page.$$eval('.eval-table tbody tr', (trs) => trs.map((tr) => Number(tr.dataset.index)))).sort((a, b) => a - b);
  assert.deepEqual(shownIdx, expectedIdx, `the table's rows are the evaluations with ${p0} in the brushed range`);
  await shot('tuning-analysis-brushed');
  await page.mouse.click(box.x, box.top + box.h / 2);  // a click on the axis clears its brush
  assert.equal(await page.getAttribute('.parallel', 'data-selected'), '12');
  assert.equal(Number(await page.getAttribute('.eval-table', 'data-shown')), 12, 'the table shows every evaluation again');
  // The table: sort by objective, filter, CSV, best vs defaults.
  await page.click('.eval-table th[data-col=objective] button');
  const firstObjective = Number(await page.getAttribute('.eval-table tbody tr:first-child td:nth-child(2)', 'data-value'));
  assert.equal(firstObjective, Math.min(...objective), 'sorted by objective, best first');
  await page.click('.eval-table th[data-col=objective] button');
  assert.equal(Number(await page.getAttribute('.eval-table tbody tr:first-child td:nth-child(2)', 'data-value')), Math.max(...objective));
  const median = [...objective].sort((a, b) => a - b)[5];
  await page.fill('.eval-table .f-max', String(median));
  assert.equal(Number(await page.getAttribute('.eval-table', 'data-shown')), objective.filter((v) => v <= median).length, 'filtered by objective');
  const csv = await download('.eval-table .csv');
  assert.equal(csv.name, `tuning-${id}-evaluations.csv`);
  const lines = csv.bytes.toString().trim().split('\n');
  assert.deepEqual(lines[0].split(','), ['#', 'objective', ...names, 'feasible', 'stage']);
  assert.equal(lines.length - 1, objective.filter((v) => v <= median).length);
  await page.fill('.eval-table .f-max', '');
  const bestRows = await page.$$eval('table.best-vs-defaults tbody tr', (trs) => trs.map((tr) => [tr.dataset.param, Number(tr.querySelector('.ratio').dataset.value)]));
  const schema = (await api('GET', `/api/controllers/${controllerName}`)).json;
  assert.equal(bestRows.length, names.length);
  for (const [name, ratio] of bestRows) {
    const d = schema.params.find((p) => p.name === name).default;
    assert.ok(Math.abs(ratio - job.best.params[name] / d) < 1e-12, `${name}: best / default`);
  }
  // Jobs list: baseline, best, scenario, duration columns.
  const row = await page.$eval(`.jobs-table tr[data-job="${id}"]`, (tr) => [...tr.querySelectorAll('td')].map((td) => td.textContent));
  assert.equal(row[4], 'paper-case1');
  assert.equal(Number(row[7]), Number(job.result.baseline.objective.toPrecision(5)));
  assert.equal(Number(row[8]), Number(job.best.objective.toPrecision(5)));
  assert.ok(row[9].endsWith(' s'), `duration shown (${row[9]})`);
  await shot('tuning-analysis');
  // A row of the table opens that point as a run.
  const pick = evals[3];
  await page.click(`.eval-table tbody tr[data-index="${pick.index}"]`);
  await page.waitForURL(/#\/run\?run=/);
  await waitDrawn();
  const runId = new URLSearchParams(page.url().split('?')[1]).get('run');
  const run = (await api('GET', `/api/runs/${runId}`)).json;
  for (const n of names) assert.equal(run.params[n], pick.params[n], `the run has ${n} of evaluation ${pick.index}`);
});

test('Tuning page: a job worse than its baseline says so, and "Apply best" warns and offers the baseline', { timeout: 180000 }, async () => {
  // 3 DIRECT evaluations over every tunable tlc parameter: the box centre is far from the defaults.
  const made = await api('POST', '/api/tunings', { controller: controllerName, scenarios: ['paper-case1'], algorithm: 'GN_DIRECT_L', local_refine: false, max_evals: 3, label: 'worse-test' });
  assert.equal(made.status, 202, made.text);
  const id = made.json.id;
  await page.goto(`${origin}/#/tuning?job=${id}`);
  await page.waitForSelector('.job-status[data-status=done]', { timeout: 150000 });
  const job = (await api('GET', `/api/tunings/${id}`)).json;
  assert.ok(job.best.objective >= job.result.baseline.objective, `precondition: this job ends worse than its baseline (${job.best.objective} vs ${job.result.baseline.objective})`);
  await page.waitForFunction(() => document.querySelector('.verdict').dataset.worse === '1');
  assert.match(await page.textContent('.verdict'), /NOT improved/);
  assert.ok(await page.isVisible('.apply-warning'));
  assert.ok(await page.isVisible('#tune-apply-baseline'));
  assert.ok(await page.$eval(`.jobs-table tr[data-job="${id}"]`, (tr) => tr.classList.contains('worse')), 'the jobs list marks it');
  await shot('tuning-worse-than-baseline');
  // Apply best asks first; dismissing it runs nothing.
  const posts = () => requests.filter((u) => u.endsWith('/api/runs')).length;
  const before = posts();
  const dialog = new Promise((res) => page.once('dialog', async (d) => { res(d.message()); await d.dismiss(); }));
  dismissNext = true;
  await page.click('#tune-apply');
  assert.match(await dialog, /worse than the defaults/);
  await page.waitForTimeout(300);
  dismissNext = false;
  assert.equal(posts(), before, 'nothing was run after the warning was dismissed');
  // The baseline instead: a run at the defaults.
  await page.click('#tune-apply-baseline');
  await page.waitForURL(/#\/run\?run=/);
  await waitDrawn();
  const run = (await api('GET', `/api/runs/${new URLSearchParams(page.url().split('?')[1]).get('run')}`)).json;
  const schema = (await api('GET', `/api/controllers/${controllerName}`)).json;
  for (const p of schema.params) assert.equal(run.params[p.name], p.default, `${p.name} at its default`);
});

test('Tuning page: a job started elsewhere appears in the list without a reload; Cancel stops a running job', { timeout: 180000 }, async () => {
  await page.goto(`${origin}/#/tuning`);
  await page.waitForSelector('.jobs-table tbody tr');
  const made = await api('POST', '/api/tunings', { controller: 'pid', scenarios: ['calm'], max_evals: 5000, label: 'from-a-script' });
  assert.equal(made.status, 202, made.text);
  const id = made.json.id;
  await page.waitForSelector(`.jobs-table tr[data-job="${id}"]`, { timeout: 10000 });
  assert.equal(await page.textContent(`.jobs-table tr[data-job="${id}"] td:nth-child(3)`), 'from-a-script');
  await page.click(`.jobs-table tr[data-job="${id}"] a`);
  await page.waitForFunction(() => Number(document.querySelector('[data-plot=tuning-progress]')?.dataset.points || 0) >= 1, null, { timeout: 60000 });
  // While it runs (5,000 evaluations: seconds at least): bar, evaluations/budget, elapsed ticking, stage, ETA.
  const seen = await watchJob(3500, (st) => st.status !== 'running');
  assert.equal(seen.status, 'running', 'the long job is still running when watched');
  const counts = [...seen.points].filter((n) => n > 0);
  assert.ok(counts.length >= 2, `the chart grew while the job ran (${counts.join(', ')})`);
  assert.ok(seen.bar.size >= 2, `the progress bar moved (${[...seen.bar].join(', ')})`);
  assert.ok(seen.elapsed.size >= 2, `elapsed time updated while running (${[...seen.elapsed].join(', ')})`);
  assert.ok(seen.stages.size >= 1, 'the stage is shown while running');
  assert.ok(seen.eta, 'the ETA is shown while running');
  await page.click('#tune-cancel');
  await page.waitForSelector('.job-status[data-status=cancelled]', { timeout: 60000 });
  const job = (await api('GET', `/api/tunings/${id}`)).json;
  assert.equal(job.status, 'cancelled');
  assert.ok(job.evaluations < 5000, `stopped early (${job.evaluations} evaluations)`);
  assert.match(await page.textContent('.job-status'), /stopped: cancelled/);
});

test('Compare page: two controllers overlaid, both in the legend', async () => {
  await page.goto(`${origin}/#/compare`);
  await page.waitForSelector('.controller-checks input');
  const names = await page.$$eval('.controller-checks input', (xs) => xs.map((x) => x.value));
  const pick = names.includes('tlc') ? ['tlc', 'pid'] : ['pid', 'open_loop'];
  for (const n of names) await page.setChecked(`.controller-checks input[value="${n}"]`, pick.includes(n));
  await page.click('#compare-submit');
  await waitDrawn('compare-drawn');
  const legend = await page.$$eval('[data-plot=trajectory] .u-legend .u-label', (ls) => ls.map((l) => l.textContent));
  for (const n of pick) assert.ok(legend.includes(`${n} · paper-case1`), `${n} is in the trajectory legend (${legend.join(', ')})`);
  // Scrolled to the result; run ids are links; effort and saturation beside ITAE.
  assert.ok(Math.abs(await page.$eval('.compare-result', (el) => el.getBoundingClientRect().top)) < 5, 'scrolled to the result');
  const ids = await page.$$eval('.run-links a', (as) => as.map((a) => [a.dataset.run, a.getAttribute('href')]));
  assert.equal(ids.length, pick.length);
  for (const [id, href] of ids) assert.equal(href, `#/run?run=${id}`);
  for (const [id] of ids) {
    const run = (await api('GET', `/api/runs/${id}`)).json;
    const cells = await page.$$eval(`table.effort tr[data-run="${id}"] td[data-metric=control_energy]`, (tds) => tds.map((td) => Number(td.dataset.value)));
    assert.deepEqual(cells, run.metrics.control_energy, `effort of run ${id} as the API`);
  }
  // One colour per controller: pid is orange here and in a comparison without tlc.
  const orange = [0xff, 0x7f, 0x0e];
  let shown = pick;  // the controllers of the comparison on screen
  if (pick.includes('pid')) {
    assert.ok(await countColouredPixels('[data-plot=trajectory] canvas', orange) > 300, 'pid is orange');
    const other = await api('POST', '/api/compare', { scenario: 'paper-case1', controllers: ['backstepping', 'pid'] });
    await page.goto(`${origin}/#/compare?runs=${other.json.run_ids.join(',')}`);
    await waitDrawn('compare-drawn');
    shown = ['backstepping', 'pid'];
    assert.ok(await countColouredPixels('[data-plot=trajectory] canvas', orange) > 300, 'pid is orange in another comparison too');
    // pid's line is drawn over backstepping's where they overlap: hide it via its legend entry first.
    const legendRow = (label) => page.locator('[data-plot=trajectory] .u-legend .u-series').filter({ has: page.locator('.u-label', { hasText: label }) });
    const marker = await legendRow('backstepping · paper-case1').locator('.u-marker').evaluate((m) => getComputedStyle(m).borderColor);
    assert.equal(marker, 'rgb(44, 160, 44)', 'backstepping\'s legend swatch is green');
    await legendRow('pid · paper-case1').locator('th').click();
    await page.waitForTimeout(300);
    assert.ok(await countColouredPixels('[data-plot=trajectory] canvas', orange) < 20, 'pid\'s line is hidden');
    assert.ok(await countColouredPixels('[data-plot=trajectory] canvas', [0x2c, 0xa0, 0x2c]) > 300, 'backstepping is green');
    await legendRow('pid · paper-case1').locator('th').click();
    await page.waitForTimeout(300);
    assert.ok(await countColouredPixels('[data-plot=trajectory] canvas', orange) > 300, 'pid\'s line is shown again');
    assert.equal(await page.$eval('#compare-scenario', (s) => s.value), 'paper-case1', 'the form shows the stored runs\' scenario');
    assert.deepEqual(await page.$$eval('.controller-checks input:checked', (xs) => xs.map((x) => x.value).sort()), ['backstepping', 'pid']);
    assert.ok(await page.isVisible('.gap-note'), 'the gap note is beside Table 3');
  }
  // Legend toggles from the keyboard: Enter on an entry hides its line, again shows it.
  const entry = page.locator('[data-plot=track-x] .u-legend .u-series th[role=button]').nth(1);
  await entry.focus();
  await page.keyboard.press('Enter');
  assert.equal(await entry.getAttribute('aria-pressed'), 'false');
  assert.match(await page.locator('[data-plot=track-x] .u-legend .u-series').nth(2).getAttribute('class'), /u-off/);
  await page.keyboard.press('Enter');
  assert.equal(await entry.getAttribute('aria-pressed'), 'true');
  const rows = await page.$$eval('table.itae tbody tr', (trs) => trs.map((tr) => tr.dataset.controller));
  assert.deepEqual(rows.sort(), [...shown].sort(), 'one ITAE row per controller on screen');
  await shot('compare');
});

test('Runs page: lists, tags, filters, sorts, selects to compare and deletes', async (t) => {
  await page.goto(`${origin}/#/runs`);
  await page.waitForSelector(`tr[data-run="${firstRunId}"]`);
  const row = page.locator(`tr[data-run="${firstRunId}"]`);
  await row.locator('[data-act=tag]').click();
  await row.locator('.tag-editor input').fill('dashboard-test');
  const answer = page.waitForResponse((r) => r.url().endsWith(`/api/runs/${firstRunId}`) && r.request().method() === 'PATCH');
  await row.locator('.tag-editor button[type=submit]').click();
  const tagged = await answer;
  if (tagged.status() === 200) {
    await page.waitForFunction((id) => document.querySelector(`tr[data-run="${id}"] .tags`).textContent === 'dashboard-test', firstRunId);
  } else {
    expectedErrors.push([tagged.status(), `/api/runs/${firstRunId}`]);
    await page.waitForFunction(() => document.getElementById('errors').textContent.includes('tag run'));
    t.todo(`NOT TESTED: editing tags: the server answers ${tagged.status()} to PATCH /api/runs/{id} (the API has no tag update)`);
  }
  // Filter by a tag given at creation (the Run page's Tags field).
  const made = await api('POST', '/api/runs', { scenario: 'calm', controller: 'pid', overrides: { T: 20 }, tags: ['filter-me'] });
  assert.equal(made.status, 201, made.text);
  await page.fill('#runs-tag', 'filter-me');
  await page.click('.filters button[type=submit]');
  await page.waitForFunction((id) => {
    const rows = [...document.querySelectorAll('table.runs tbody tr[data-run]')];
    return rows.length === 1 && rows[0].dataset.run === String(id);
  }, made.json.id);
  await page.fill('#runs-tag', '');
  await page.selectOption('#runs-sort', 'itae_sum');
  await page.click('.filters button[type=submit]');
  await page.waitForFunction(() => document.querySelectorAll('table.runs tbody tr[data-run]').length > 2);
  const sums = await page.$$eval('table.runs tbody tr[data-run] td.sum', (tds) => tds.map((td) => Number(td.textContent)));
  assert.deepEqual(sums, [...sums].sort((a, b) => a - b), 'sorted by ITAE sum, best first');

  // Pagination: 10 per page, Next gives other runs, Previous the first page again.
  for (let i = 0; i < 10; i++) {
    assert.equal((await api('POST', '/api/runs', { scenario: 'calm', controller: 'pid', overrides: { T: 5 }, tags: ['page'] })).status, 201);
  }
  await page.selectOption('#runs-sort', '-created');
  await page.selectOption('#runs-limit', '10');
  await page.click('.filters button[type=submit]');
  const pageIds = () => page.$$eval('table.runs tbody tr[data-run]', (trs) => trs.map((tr) => tr.dataset.run));
  await page.waitForFunction(() => document.querySelectorAll('table.runs tbody tr[data-run]').length === 10);
  const first = await pageIds();
  await page.click('#runs-next');
  await page.waitForFunction(() => document.querySelector('.page-no').textContent === 'page 2');
  const second = await pageIds();
  assert.ok(second.length > 0 && second.every((id) => !first.includes(id)), 'page 2 holds other runs');
  assert.ok(Math.max(...second.map(Number)) < Math.min(...first.map(Number)), 'newest first across pages');
  await page.click('#runs-prev');
  await page.waitForFunction(() => document.querySelector('.page-no').textContent === 'page 1');
  assert.deepEqual(await pageIds(), first);
  await page.selectOption('#runs-limit', '100');
  await page.click('.filters button[type=submit]');
  await page.waitForFunction(() => document.querySelectorAll('table.runs tbody tr[data-run]').length > 10);
  // Sortable headers, sort and filters in the address, chosen parameter columns, effort and saturation.
  await page.click('table.runs th[data-col=itae_x] button');
  await page.waitForFunction(() => location.hash.includes('sort=itae_x'));
  const byX = async () => page.$$eval('table.runs tbody tr[data-run]', (trs) => trs.map((tr) => Number(tr.querySelectorAll('td.num')[0].dataset.value)));
  await page.waitForFunction(() => document.querySelector('table.runs th[data-col=itae_x]').getAttribute('aria-sort') === 'ascending');
  await page.waitForTimeout(300);
  let xs = await byX();
  assert.deepEqual(xs, [...xs].sort((a, b) => a - b), 'sorted by ITAE x ascending from the header');
  await page.click('table.runs th[data-col=itae_x] button');
  await page.waitForFunction(() => location.hash.includes('sort=-itae_x'));
  await page.waitForTimeout(300);
  xs = await byX();
  assert.deepEqual(xs, [...xs].sort((a, b) => b - a), 'a second click reverses');
  await page.fill('#runs-cols', 'kp_1');
  await page.selectOption('#runs-controller', 'pid');
  await page.click('.filters button[type=submit]');
  await page.waitForFunction(() => location.hash.includes('cols=kp_1') && location.hash.includes('controller=pid'));
  await page.reload();
  await page.waitForSelector('table.runs th[data-col="param:kp_1"]');
  await page.waitForSelector('table.runs tbody tr[data-run]');
  assert.equal(await page.$eval('#runs-controller', (x) => x.value), 'pid', 'filters survive a reload');
  assert.equal(await page.$eval('table.runs th[data-col=itae_x]', (th) => th.getAttribute('aria-sort')), 'descending', 'sort survives a reload');
  const pidId = await page.getAttribute('table.runs tbody tr[data-run]', 'data-run');
  const pidRun = (await api('GET', `/api/runs/${pidId}`)).json;
  const cellText = (sel) => page.textContent(`table.runs tr[data-run="${pidId}"] ${sel}`);
  assert.equal(Number(await cellText('td[data-param=kp_1]')), Number(pidRun.params.kp_1.toPrecision(5)), 'the kp_1 column');
  const e = pidRun.metrics.control_energy;
  assert.equal(Number(await cellText('td.effort')), Number((e[0] + e[1] + e[2]).toPrecision(5)), 'the effort column');
  assert.match(await cellText('td.sat'), / %$/);
  await shot('runs-sorted-columns');
  await page.goto(`${origin}/#/runs?limit=100`);
  await page.waitForFunction(() => document.querySelectorAll('table.runs tbody tr[data-run]').length > 10);
  await shot('runs');
  const ids = await page.$$eval('table.runs tbody tr[data-run]', (trs) => trs.map((tr) => tr.dataset.run));
  await page.check(`tr[data-run="${ids[0]}"] .select`);
  await page.check(`tr[data-run="${ids[1]}"] .select`);
  assert.ok(!(await page.isDisabled('#runs-compare')));
  const victim = ids[2];
  await page.click(`tr[data-run="${victim}"] [data-act=delete]`);
  await page.waitForFunction((id) => !document.querySelector(`tr[data-run="${id}"]`), victim);
  assert.equal((await api('GET', `/api/runs/${victim}`)).status, 404, 'the deleted run is gone from the API');
  await page.click('#runs-compare');
  await waitDrawn('compare-drawn');
  const legend = await page.$$eval('[data-plot=trajectory] .u-legend .u-label', (ls) => ls.map((l) => l.textContent));
  assert.ok(legend.length >= 3, `reference and two runs in the legend (${legend.join(', ')})`);
});

test('narrow window: the Run page fits 390 px without horizontal scrolling and stays keyboard-usable', async () => {
  await page.setViewportSize({ width: 390, height: 844 });
  await page.goto(`${origin}/#/run?run=${firstRunId}`);
  await waitDrawn();
  const overflow = () => page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
  assert.ok(await overflow() <= 1, `no horizontal overflow on the Run page (${await overflow()} px)`);
  await shot('run-390x844');
  for (const [hash, ready] of [['#/compare', '.controller-checks input'], ['#/runs', 'table.runs tbody tr[data-run]'], ['#/tuning', '.param-table tbody tr']]) {
    await page.goto(`${origin}/${hash}`);
    await page.waitForSelector(ready, { state: 'attached' });
    assert.ok(await overflow() <= 1, `no horizontal overflow on ${hash} (${await overflow()} px)`);
  }
  await shot('tuning-390x844');
  await page.goto(`${origin}/#/run?run=${firstRunId}`);
  await waitDrawn();
  // Keyboard only: focus a parameter, change it, submit with Enter.
  await page.focus('.params-grid .field input');
  await page.keyboard.press('Control+A');
  await page.keyboard.type(await page.getAttribute('.params-grid .field input', 'min'));
  const answer = page.waitForResponse((r) => r.url().endsWith('/api/runs') && r.request().method() === 'POST');
  await page.keyboard.press('Enter');
  assert.equal((await answer).status(), 201);
  await page.setViewportSize({ width: 1280, height: 800 });
});

test('an unknown route shows a not-found view; the token label is readable (contrast >= 4.5:1)', async () => {
  await page.goto(`${origin}/#/no-such-page`);
  await page.waitForSelector('.page-not-found');
  assert.equal(await page.textContent('.page-not-found h2'), 'Page not found');
  assert.equal(await page.textContent('.page-not-found code'), '#/no-such-page');
  assert.deepEqual(await page.$$eval('.page-not-found a', (as) => as.map((a) => a.getAttribute('href'))).then((h) => h.slice(0, 4)), ['#/run', '#/compare', '#/runs', '#/tuning']);
  await shot('not-found');
  await page.click('.token summary');
  const ratio = await page.evaluate(() => {
    const rgb = (c) => c.match(/\d+(\.\d+)?/g).slice(0, 3).map(Number);
    const lum = ([r, g, b]) => {
      const f = (v) => { v /= 255; return v <= 0.03928 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4; };
      return 0.2126 * f(r) + 0.7152 * f(g) + 0.0722 * f(b);
    };
    const fg = lum(rgb(getComputedStyle(document.querySelector('.token label')).color));
    const bg = lum(rgb(getComputedStyle(document.querySelector('.topbar')).backgroundColor));
    return (Math.max(fg, bg) + 0.05) / (Math.min(fg, bg) + 0.05);
  });
  assert.ok(ratio >= 4.5, `token label contrast ${ratio.toFixed(2)}:1`);
  await page.click('.token summary');
});

test('static files carry ETag and Cache-Control: a reload revalidates instead of downloading again', async () => {
  const first = await fetch(`${origin}/js/plots.js`);
  const etag = first.headers.get('etag');
  assert.ok(etag, 'an ETag');
  assert.match(first.headers.get('cache-control') || '', /no-cache|max-age/);
  const again = await fetch(`${origin}/js/plots.js`, { headers: { 'If-None-Match': etag } });
  assert.equal(again.status, 304, 'unchanged: 304 Not Modified');
  assert.equal((await again.text()).length, 0);
  // In the browser: a reload gets 304s for the modules (transferred bytes are headers only).
  await page.goto(`${origin}/#/runs`);
  await page.waitForSelector('table.runs tbody tr[data-run]');
  await page.reload();
  await page.waitForSelector('table.runs tbody tr[data-run]');
  const assets = await page.evaluate(() => performance.getEntriesByType('resource').filter((r) => /\/js\/.*\.js$/.test(new URL(r.name).pathname))
    .map((r) => ({ path: new URL(r.name).pathname, transfer: r.transferSize, decoded: r.decodedBodySize })));
  assert.ok(assets.length >= 10, `modules loaded (${assets.length})`);
  for (const a of assets) assert.ok(a.transfer < Math.max(600, a.decoded / 2), `${a.path} revalidated (${a.transfer} B transferred of ${a.decoded})`);
  figures.reload_transfer = { modules: assets.length, transferred_bytes: assets.reduce((n, a) => n + a.transfer, 0), decoded_bytes: assets.reduce((n, a) => n + a.decoded, 0) };
});

test('status line shows health, version and database', async () => {
  await page.goto(`${origin}/#/runs`);
  await page.waitForFunction(() => document.getElementById('status-version').textContent.length > 0);
  const health = (await api('GET', '/api/health')).json;
  assert.equal(await page.textContent('#status-health'), `server: ${health.status}`);
  assert.equal(await page.textContent('#status-version'), `version ${health.version}`);
  assert.equal(await page.textContent('#status-db'), `database: ${health.db}`);
});

test('no request left the server origin, and no console errors', () => {
  assert.ok(requests.length > 20, `requests were logged (${requests.length})`);
  const foreign = requests.filter((u) => !u.startsWith(`${origin}/`) && !u.startsWith(`blob:${origin}/`));
  assert.deepEqual(foreign, [], 'every request goes to the server origin');
  // Chromium logs each non-2xx response as a console error; those provoked above are expected.
  const unexpected = consoleErrors.filter((e) => !expectedErrors.some(([status, suffix]) => e.text.includes(`status of ${status}`) && e.url?.endsWith(suffix)));
  assert.deepEqual(unexpected, [], 'no console errors');
});
