// Browser test of the Scenarios page: Debian's chromium through playwright-core
// against a `vesseltune serve` started here (tests/web/harness.mjs).
//
//   node tests/web/scenarios.test.mjs VESSELTUNE_BINARY WEB_DIR OUTPUT_DIR
//
// The editor is generated from GET /api/schemas/scenario.json: a scenario is
// edited there, its preview (POST /api/scenarios/preview) follows the edits,
// it is saved, listed, and used in a run.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';

import { startHarness } from './harness.mjs';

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

/** Waits for the next preview answer after `action` and gives its request body and answer. */
async function previewAfter(action) {
  const [response] = await Promise.all([
    page.waitForResponse((r) => r.url().endsWith('/api/scenarios/preview') && r.request().method() === 'POST', { timeout: 20000 }),
    action(),
  ]);
  return { sent: JSON.parse(response.request().postData()), status: response.status(), answer: await response.json() };
}

const field = (p) => `.schema-slot [data-path="${p}"] input`;

/** Pixels of `canvas` within `tol` of the colour (r, g, b). */
async function colouredPixels(selector, [r, g, b], tol = 40) {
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

test('Scenarios page: every built-in opened in the editor gives back exactly the server\'s scenario', async () => {
  const names = (await h.api('GET', '/api/scenarios')).json.items.filter((s) => s.builtin).map((s) => s.name);
  assert.ok(names.length >= 6, `the built-ins (${names})`);
  for (const name of names) {
    // A fresh document each time (a new hash alone would keep the page).
    await page.goto('about:blank');
    const { sent, status } = await previewAfter(() => page.goto(`${h.origin}/#/scenarios?name=${name}`));
    assert.equal(status, 200, name);
    const served = (await h.api('GET', `/api/scenarios/${name}`)).json;
    // The copy's own name aside, the form loses, rounds or adds nothing.
    assert.equal(sent.scenario.name, `${name}-copy`);
    const { name: _a, ...edited } = sent.scenario;
    const { name: _b, builtin: _c, modified: _d, derived_from: _e, ...expected } = served;
    assert.deepEqual(edited, expected, name);
  }
});

test('Scenarios page: the editor follows the schema, the preview follows the edits, save lists it, use in run runs it', async () => {
  await page.goto('about:blank');
  const first = await previewAfter(() => page.goto(`${h.origin}/#/scenarios?name=calm`));
  assert.equal(first.status, 200, JSON.stringify(first.answer));
  await page.waitForSelector('.scenario-preview[data-previews] [data-plot=preview-path] canvas');
  // A built-in is opened as a copy under a free name.
  assert.equal(await page.inputValue(field('name')), 'calm-copy');
  assert.equal(await page.getAttribute('tr[data-scenario=calm]', 'data-builtin'), '1');
  // The schema's units and bounds reach the fields (x-unit, minimum/maximum).
  const schema = (await h.api('GET', '/api/schemas/scenario.json')).json;
  assert.equal(schema.title, 'Scenario');
  assert.equal(await page.textContent('.schema-slot [data-path="T"] .unit'), 's');
  assert.equal(await page.textContent('.schema-slot [data-path="vessel.m11"] .unit'), 'kg');
  // The path plot drew the reference (#222).
  assert.ok(await colouredPixels('[data-plot=preview-path] canvas', [0x22, 0x22, 0x22]) > 100, 'the reference path is drawn');
  for (const id of ['preview-b1', 'preview-b2', 'preview-b3']) assert.ok(await page.$(`[data-plot=${id}] canvas`), `${id} plot`);

  // Another kind of reference: the editor shows that kind's fields and the preview follows.
  const kind = await previewAfter(() => page.selectOption('.schema-slot select[data-choice="reference"]', { label: 'line' }));
  assert.equal(kind.sent.scenario.reference.kind, 'line');
  await page.waitForSelector(field('reference.speed'));
  assert.equal(await page.$(field('reference.radius')), null, 'a line has no radius');
  await page.fill(field('T'), '60');
  const line = await previewAfter(async () => {
    await page.fill(field('reference.speed'), '0.5');
    await page.fill(field('reference.x0'), '1');
    await page.fill(field('reference.psi0'), '0');
  });
  assert.equal(line.status, 200, JSON.stringify(line.answer));
  assert.equal(line.sent.scenario.reference.speed, 0.5);
  assert.equal(line.answer.reference.kind, 'line');
  const xd = line.answer.reference.x_d;
  assert.ok(Math.abs(xd[xd.length - 1] - (1 + 0.5 * 60)) < 1e-6, `the line ends at x0 + speed T (${xd[xd.length - 1]})`);
  await page.waitForFunction(() => /line reference, T = 60 s/.test(document.querySelector('.preview-status').textContent));

  // A value outside the schema's bounds is marked while typing and no preview is asked for.
  await page.fill(field('vessel.m11'), '-1');
  await page.waitForSelector('.schema-slot .field.invalid[data-path="vessel.m11"]');
  await page.waitForFunction(() => /Fix the marked fields/.test(document.querySelector('.preview-status').textContent));
  // What only the server knows (its step budget) comes back as a 422 beside the field.
  const budget = await previewAfter(async () => {
    await page.fill(field('vessel.m11'), '25.8');
    await page.fill(field('T'), '100000');
  });
  assert.equal(budget.status, 422);
  assert.equal(budget.answer.error.field, 'scenario.T');
  await page.waitForFunction(() => document.querySelector('.schema-slot [data-path="T"] .field-error').textContent.length > 0);
  await previewAfter(() => page.fill(field('T'), '60'));
  await h.shot('scenarios-editor');

  // Save under a new name: listed as stored, served back with what was typed.
  await page.fill(field('name'), 'my-line');
  assert.equal(await page.isDisabled('#scen-run'), true, 'unsaved: use in run waits for the save');
  await page.click('#scen-save');
  await page.waitForFunction(() => /Stored as my-line/.test(document.querySelector('.scenario-editor .form-note').textContent));
  await page.waitForSelector('tr[data-scenario="my-line"][data-builtin="0"]');
  const stored = await h.api('GET', '/api/scenarios/my-line');
  assert.equal(stored.status, 200);
  assert.equal(stored.json.reference.kind, 'line');
  assert.equal(stored.json.reference.speed, 0.5);
  assert.equal(stored.json.T, 60);
  assert.equal(stored.json.vessel.m11, 25.8);

  // Use in run: the Run page opens with it picked, and a run on it is stored under its name.
  await page.click('#scen-run');
  await page.waitForFunction(() => location.hash === '#/run?scenario=my-line');
  await page.waitForFunction(() => document.querySelector('#run-scenario')?.value === 'my-line');
  await page.waitForSelector('.params-grid .field input');
  // Run pressed while pid's form is still loading (its schema held back 800 ms)
  // waits for that form: the fields on screen are the previous controller's.
  const slowSchema = async (route) => { await new Promise((res) => setTimeout(res, 800)); await route.continue(); };
  await page.route('**/api/controllers/pid', slowSchema);
  await page.selectOption('#run-controller', 'pid');
  await page.click('#run-submit');
  await page.waitForFunction(() => /^#\/run\?run=\d+/.test(location.hash), null, { timeout: 60000 });
  await page.unroute('**/api/controllers/pid', slowSchema);
  const runId = await page.evaluate(() => Number(new URLSearchParams(location.hash.split('?')[1]).get('run')));
  const run = await h.api('GET', `/api/runs/${runId}`);
  assert.equal(run.json.scenario, 'my-line');
  assert.equal(run.json.controller, 'pid');
  assert.ok('kp_1' in run.json.params, 'the run has pid\'s parameters');
  assert.equal(run.json.scenario_spec.reference.kind, 'line');
  // Use in tuning and compare pick it too.
  await page.goto(`${h.origin}/#/scenarios?name=my-line`);
  await page.waitForSelector('#scen-tune:not([disabled])');
  await page.click('#scen-tune');
  await page.waitForSelector('.scenario-checks input[value="my-line"]:checked');
  await page.goto(`${h.origin}/#/scenarios?name=my-line`);
  await page.waitForSelector('#scen-compare:not([disabled])');
  await page.click('#scen-compare');
  await page.waitForFunction(() => document.querySelector('#compare-scenario')?.value === 'my-line');
});

test('Scenarios page: waypoints as editable rows, replace a stored scenario, delete it', async () => {
  await page.goto('about:blank');
  await previewAfter(() => page.goto(`${h.origin}/#/scenarios?name=my-line`));
  await page.waitForSelector('#scen-delete:not([hidden])');
  const rows = '.schema-slot [data-path="reference.waypoints"] .sf-row';
  await previewAfter(() => page.selectOption('.schema-slot select[data-choice="reference"]', { label: 'waypoints' }));
  const n0 = await page.locator(rows).count();
  assert.ok(n0 >= 1, `a waypoint path starts with its minimum of rows (${n0})`);
  await page.click('.schema-slot [data-path="reference.waypoints"] > .sf-add');
  assert.equal(await page.locator(rows).count(), n0 + 1);
  const last = n0;  // index of the new row
  await page.fill(field('reference.speed'), '0.5');
  const wp = await previewAfter(async () => {
    await page.fill(field(`reference.waypoints[${last}].x`), '12');
    await page.fill(field(`reference.waypoints[${last}].y`), '9');
  });
  assert.equal(wp.status, 200, JSON.stringify(wp.answer));
  assert.equal(wp.sent.scenario.reference.waypoints.length, n0 + 1);
  assert.deepEqual(wp.answer.reference.waypoints[last], [12, 9]);
  // The path plot draws the waypoints too (dashed, #ff7f0e).
  await page.waitForSelector('[data-plot=preview-path] canvas');
  assert.ok(await colouredPixels('[data-plot=preview-path] canvas', [0xff, 0x7f, 0x0e]) > 20, 'the waypoints are drawn');
  // Remove a row again: the rows renumber.
  await previewAfter(() => page.click(`${rows}:nth-child(1) .sf-remove`));
  assert.equal(await page.locator(rows).count(), n0);
  await h.shot('scenarios-waypoints');

  // Saving under the same name replaces it (PUT).
  await page.click('#scen-save');
  await page.waitForFunction(() => /Saved my-line/.test(document.querySelector('.scenario-editor .form-note').textContent));
  const stored = await h.api('GET', '/api/scenarios/my-line');
  assert.equal(stored.json.reference.kind, 'waypoints');
  assert.equal(stored.json.reference.waypoints.length, n0);
  // A built-in has no delete; the stored one goes (after the confirmation, accepted here).
  await page.click('#scen-delete');
  await page.waitForFunction(() => !document.querySelector('tr[data-scenario="my-line"]'));
  assert.equal((await h.api('GET', '/api/scenarios/my-line')).status, 404);
});

test('No console errors beyond the 422 the test provoked', () => {
  const unexpected = h.consoleErrors.filter((e) => !/status of 422/.test(e.text));
  assert.deepEqual(unexpected, []);
});
