// Browser test of the tuning job view's ensemble and Pareto sections: Debian's
// chromium through playwright-core against a `vesseltune serve` started here
// (tests/web/harness.mjs).
//
//   node tests/web/tuning_job_view.test.mjs VESSELTUNE_BINARY WEB_DIR OUTPUT_DIR
//
// A job with an ensemble shows box plots whose numbers are the API's and runs
// its worst sample; a Pareto job shows the front and a click on a point runs
// that point.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';

import { startHarness, waitForJob } from './harness.mjs';

const [binary, webDir, outDir] = process.argv.slice(2);
let h;
let page;

before(async () => {
  h = await startHarness({ binary, webDir, outDir });
  page = h.page;
});

after(async () => {
  await h?.close();
});

test('Tuning job view: an ensemble job shows box plots of the API numbers and runs the worst sample', async () => {
  const spec = {
    controller: 'pid',
    scenarios: [{ ensemble: { base: { base: 'calm', T: 20 }, samples: 4, seed: 3, vary: { 'vessel.m11': { rel_uniform: 0.2 } } } }],
    parameters: [{ name: 'kp_1', min: 1, max: 2000, scale: 'log' }, { name: 'kd_1', min: 1, max: 2000, scale: 'log' }],
    algorithm: 'LN_BOBYQA', max_evals: 6, seed: 1, label: 'ensemble view',
  };
  const created = await h.api('POST', '/api/tunings', spec);
  assert.equal(created.status, 202, created.text);
  const job = await waitForJob(h, created.json.id);
  assert.equal(job.status, 'done', JSON.stringify(job).slice(0, 500));
  const ens = job.result.ensembles[0];
  assert.ok(ens, 'the result has the ensemble');
  await page.goto(`${h.origin}/#/tuning?job=${job.id}`);
  await page.waitForSelector('.an-ensembles .ensemble[data-ensemble="0"] svg.boxplot');
  assert.equal(await page.locator('.ensemble[data-ensemble="0"] svg.boxplot').count(), 4, 'x, y, psi and the cost');
  const series = await page.$$eval('.ensemble[data-ensemble="0"] svg.boxplot[data-what=x] g.box', (gs) => gs.map((g) => g.dataset.series));
  assert.deepEqual(series.slice(0, 2), ['best', 'baseline']);
  assert.ok(ens.held_out, 'a job that ran to its end has the held-out ensemble');
  assert.deepEqual(series.slice(2), ['held_best', 'held_baseline'], 'the held-out ensemble beside');
  // The table holds the API's numbers.
  const cell = await page.$eval('.ensemble-table tr[data-series=best] td', (td) => ({ max: Number(td.dataset.max), median: Number(td.dataset.median) }));
  assert.equal(cell.max, ens.best.axes[0].max);
  assert.equal(cell.median, ens.best.axes[0].median);
  assert.equal(await page.textContent('.ensemble-table tr[data-series=best] td.worst'), `#${ens.best.worst_index}`);
  await h.shot('tuning-ensemble');

  // The worst sample of the best, run with the best's parameters.
  const sample = await h.api('GET', `/api/tunings/${job.id}/ensembles/0/samples/${ens.best.worst_index}`);
  assert.equal(sample.status, 200, sample.text);
  await page.click('.ensemble[data-ensemble="0"] button.run-worst[data-which=best][data-held-out="0"]');
  await page.waitForFunction(() => /^#\/run\?run=\d+/.test(location.hash), null, { timeout: 60000 });
  const runId = await page.evaluate(() => Number(new URLSearchParams(location.hash.split('?')[1]).get('run')));
  const run = (await h.api('GET', `/api/runs/${runId}`)).json;
  assert.equal(run.scenario_spec.vessel.m11, sample.json.vessel.m11, 'the run is on that sample');
  assert.equal(run.params.kp_1, job.best.params.kp_1, 'with the best parameters');
});

test('Tuning job view: a Pareto job shows the front and a click on a point runs it', async () => {
  const spec = {
    controller: 'pid',
    scenarios: [{ base: 'calm', T: 20 }],
    parameters: [{ name: 'kp_1', min: 1, max: 2000, scale: 'log' }, { name: 'kd_1', min: 1, max: 2000, scale: 'log' }],
    objectives: [{ metric: 'itae' }, { metric: 'effort' }],
    algorithm: 'pagmo:nsga2', max_evals: 16, seed: 2, label: 'pareto view',
  };
  const created = await h.api('POST', '/api/tunings', spec);
  assert.equal(created.status, 202, created.text);
  const job = await waitForJob(h, created.json.id);
  assert.equal(job.status, 'done', JSON.stringify(job).slice(0, 500));
  const front = job.result.pareto;
  assert.ok(front.length >= 1, 'the result has a front');
  await page.goto(`${h.origin}/#/tuning?job=${job.id}`);
  await page.waitForSelector('.pareto svg circle.pareto-point');
  assert.equal(await page.locator('.pareto circle.pareto-point').count(), front.length);
  assert.equal(await page.getAttribute('.pareto svg', 'data-x'), 'itae');
  assert.equal(await page.getAttribute('.pareto svg', 'data-y'), 'effort');
  await h.shot('tuning-pareto');
  await page.click('.pareto circle.pareto-point[data-point="0"]');
  await page.waitForFunction(() => /^#\/run\?run=\d+/.test(location.hash), null, { timeout: 60000 });
  const runId = await page.evaluate(() => Number(new URLSearchParams(location.hash.split('?')[1]).get('run')));
  const run = (await h.api('GET', `/api/runs/${runId}`)).json;
  assert.equal(run.params.kp_1, front[0].params.kp_1);
  assert.equal(run.params.kd_1, front[0].params.kd_1);
});

test('No console errors', () => {
  assert.deepEqual(h.consoleErrors, []);
});
