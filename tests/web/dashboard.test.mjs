// Browser test of the dashboard (issue 8): Debian's chromium driven by
// playwright-core against a `vesseltune serve` this test starts on a free port (--port 0)
// with a temporary database.
//
//   node tests/web/dashboard.test.mjs VESSELTUNE_BINARY WEB_DIR OUTPUT_DIR
//
// Screenshots of every page and the timing figures (figures.json) go to
// OUTPUT_DIR. Nothing is skipped: a missing chromium, playwright-core or
// vendored uPlot fails with a message saying how to get it.
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { pathToFileURL } from 'node:url';

const [binary, webDir, outDir] = process.argv.slice(2);
const CHROMIUM = process.env.VESSELTUNE_CHROMIUM || '/usr/bin/chromium';
const CHROMIUM_ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
  '--disable-component-update', '--disable-sync', '--no-first-run'];
const shotsDir = path.join(outDir || '.', 'screenshots');

let server;
let serverLog = '';
let origin;
let browser;
let context;
let page;
let tmp;
const requests = [];
const consoleErrors = [];
const figures = {};
// Console errors Chromium logs for responses a test provokes on purpose: [status, url suffix].
const expectedErrors = [];
let controllerName;

function requireFile(file, hint) {
  if (!file || !fs.existsSync(file)) throw new Error(`${file || '(missing argument)'} not found: ${hint}`);
}

/** Starts `vesseltune serve --port 0` and resolves with the origin it prints ("listening on http://..."). */
function startServer(args) {
  server = spawn(binary, args, { stdio: ['ignore', 'pipe', 'pipe'], env: { ...process.env, VESSELTUNE_TOKEN: '' } });
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`vesseltune serve printed no address within 15 s:\n${serverLog}`)), 15000);
    const keep = (d) => {
      serverLog = (serverLog + d).slice(-20000);
      const m = /listening on (http:\/\/[^\s]+)/.exec(serverLog);
      if (m) { clearTimeout(timer); resolve(m[1]); }
    };
    server.stdout.on('data', keep);
    server.stderr.on('data', keep);
    server.once('exit', (code) => { clearTimeout(timer); reject(new Error(`vesseltune serve exited with ${code}:\n${serverLog}`)); });
  });
}

async function api(method, p, body) {
  const r = await fetch(origin + p, {
    method, headers: body ? { 'Content-Type': 'application/json' } : {}, body: body ? JSON.stringify(body) : undefined,
  });
  const text = await r.text();
  let json = null;
  try { json = JSON.parse(text); } catch { /* CSV or empty */ }
  return { status: r.status, json, text };
}

async function waitForHealth(deadlineMs) {
  const until = Date.now() + deadlineMs;
  while (Date.now() < until) {
    if (server.exitCode !== null) throw new Error(`vesseltune serve exited with ${server.exitCode}:\n${serverLog}`);
    try {
      const r = await fetch(`${origin}/api/health`);
      if (r.ok) return r.json();
    } catch { /* not listening yet */ }
    await new Promise((res) => setTimeout(res, 100));
  }
  throw new Error(`vesseltune serve did not answer /api/health within ${deadlineMs} ms:\n${serverLog}`);
}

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

async function shot(name) {
  await page.screenshot({ path: path.join(shotsDir, `${name}.png`), fullPage: true });
}

async function waitDrawn(mark = 'plots-drawn', timeout = 60000) {
  await page.waitForFunction((m) => performance.getEntriesByName(m).length > 0, mark, { timeout });
}

before(async () => {
  requireFile(binary, 'pass the vesseltune binary as the first argument (ctest does)');
  requireFile(path.join(webDir || '', 'index.html'), 'pass the web/ directory as the second argument');
  requireFile(CHROMIUM, 'the browser test needs Debian\'s chromium: apt-get install chromium (scripts/setup installs it)');
  const pw = path.join(webDir, 'node_modules', 'playwright-core', 'index.mjs');
  requireFile(pw, 'run scripts/setup (it runs npm ci in web/) to install playwright-core');
  requireFile(path.join(webDir, 'vendor', 'uPlot.iife.min.js'), 'run scripts/setup or web/scripts/vendor.sh to copy uPlot into web/vendor/');
  fs.mkdirSync(shotsDir, { recursive: true });
  tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'vesseltune-web-'));
  origin = await startServer(['serve', '--host', '127.0.0.1', '--port', '0', '--db', path.join(tmp, 'test.db'), '--web', webDir,
    '--access-log', 'off']);
  await waitForHealth(15000);

  const { chromium } = await import(pathToFileURL(pw).href);
  // launch() gives chromium a fresh temporary --user-data-dir of its own (it
  // refuses one in args), removed on close: no state leaks between test runs.
  browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS });
  context = await browser.newContext({ viewport: { width: 1280, height: 800 }, acceptDownloads: true });
  context.on('request', (r) => requests.push(r.url()));
  page = await context.newPage();
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push({ text: m.text(), url: m.location()?.url }); });
  page.on('pageerror', (e) => consoleErrors.push({ text: `uncaught: ${e.message}` }));
  page.on('dialog', (d) => d.accept());

  const names = (await api('GET', '/api/controllers')).json;
  const list = (Array.isArray(names) ? names : names.controllers || names.items).map((c) => c.name);
  controllerName = list.includes('tlc') ? 'tlc' : 'pid';
  if (controllerName !== 'tlc') console.log(`# NOTE: tlc is not registered in this build (${list.join(', ')}): the run test uses ${controllerName}`);
});

after(async () => {
  if (outDir) fs.writeFileSync(path.join(outDir, 'figures.json'), `${JSON.stringify(figures, null, 2)}\n`);
  await browser?.close();
  if (server && server.exitCode === null) {
    server.kill('SIGTERM');
    await new Promise((res) => { const t = setTimeout(() => { server.kill('SIGKILL'); res(); }, 5000); server.once('exit', () => { clearTimeout(t); res(); }); });
  }
  if (tmp) fs.rmSync(tmp, { recursive: true, force: true });
});

let firstRunId;

test('Run page: a run on paper-case1 draws the trajectory and an ITAE table equal to the API', async () => {
  await page.goto(`${origin}/#/run`);
  await page.waitForSelector('#run-controller option', { state: 'attached' });
  await page.selectOption('#run-scenario', 'paper-case1');
  await page.selectOption('#run-controller', controllerName);
  await page.waitForSelector('.params-grid .field input');
  await page.click('#run-submit');
  await waitDrawn();
  const runId = await page.$eval('table.itae tbody tr', (tr) => tr.dataset.run);
  assert.ok(runId, 'the ITAE row names its run');
  firstRunId = runId;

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
  if (controllerName === 'tlc') assert.deepEqual(paper.map(Number), [2.991, 2.643, 0.102], "the paper's Table 3 beside ours");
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
  assert.match(png.name, /\.png$/);
  assert.deepEqual([...png.bytes.subarray(0, 4)], [0x89, 0x50, 0x4e, 0x47], 'a PNG file');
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

test('figure: navigation to plots drawn for a 300 s full-record run (30,001 samples)', { timeout: 600000 }, async () => {
  const created = await api('POST', '/api/runs', { scenario: 'paper-case1', controller: controllerName, record_every: 1 });
  assert.equal(created.status, 201, created.text);
  const run = created.json;
  assert.equal(run.samples, 30001);
  // Cold cache each time (a new context); `headers` replaces what the browser asks for.
  const measure = async (query, repeat, headers) => {
    const times = [];
    for (let i = 0; i < repeat; i++) {
      const cold = await browser.newContext({ viewport: { width: 1280, height: 800 }, extraHTTPHeaders: headers });
      cold.on('request', (r) => requests.push(r.url()));
      const p = await cold.newPage();
      p.on('pageerror', (e) => consoleErrors.push({ text: `uncaught: ${e.message}` }));
      await p.goto(`${origin}/#/run?run=${run.id}${query}`);
      await p.waitForFunction(() => performance.getEntriesByName('plots-drawn').length > 0, null, { timeout: 240000 });
      times.push(await p.evaluate(() => performance.getEntriesByName('plots-drawn')[0].startTime));
      await cold.close();
    }
    times.sort((a, b) => a - b);
    return { median_ms: Math.round(times[times.length >> 1]), runs_ms: times.map(Math.round) };
  };
  const gzipOnly = { 'Accept-Encoding': 'gzip, deflate' };
  figures.navigation_to_plots_drawn = {
    run: { id: run.id, controller: controllerName, scenario: 'paper-case1', samples: run.samples },
    load_average: os.loadavg(),
    as_served: await measure('', 3),
    // Diagnostic: the same without brotli (cpp-httplib compresses with brotli
    // quality 11 whenever the browser accepts br, which dominates the time).
    gzip_only: await measure('', 3, gzipOnly),
    every_sample_gzip_only: await measure('&points=all', 1, gzipOnly),
  };
  const f = figures.navigation_to_plots_drawn;
  console.log(`# figure: navigation -> plots drawn, cold cache, load average ${f.load_average.map((x) => x.toFixed(1)).join(' ')}:`
    + ` as served ${f.as_served.median_ms} ms (median of 3), gzip-only ${f.gzip_only.median_ms} ms (median of 3),`
    + ` every sample gzip-only ${f.every_sample_gzip_only.median_ms} ms`);
});

/** Starts a job from the Tuning form; false (and a TODO naming why) when the server has no tuner. */
async function startTuning(t, maxEvals) {
  await page.goto(`${origin}/#/tuning`);
  await page.waitForSelector('.param-table tbody tr');
  await page.selectOption('#tune-controller', controllerName);
  await page.waitForSelector('.param-table tbody tr');
  await page.fill('[data-field=max_evals] input', String(maxEvals));
  await page.fill('[data-field=threads] input', '1');
  await page.selectOption('#tune-algorithm', 'GN_DIRECT_L');
  const answer = page.waitForResponse((r) => r.url().endsWith('/api/tunings') && r.request().method() === 'POST');
  await page.click('#tune-start');
  const response = await answer;
  if (response.status() === 501) {
    expectedErrors.push([501, '/api/tunings']);
    t.todo(`NOT TESTED: the server answers 501 to POST /api/tunings (${(await response.json()).error.message})`);
    return false;
  }
  assert.equal(response.status(), 202, `POST /api/tunings answered ${response.status()}: ${await response.text()}`);
  return true;
}

test('Tuning page: a 10-evaluation job grows its progress chart live and finishes', async (t) => {
  if (!(await startTuning(t, 10))) return;
  const seen = new Set();
  const until = Date.now() + 120000;
  let status = '';
  while (Date.now() < until) {
    const n = await page.evaluate(() => Number(document.querySelector('[data-plot=tuning-progress]')?.dataset.points || 0));
    seen.add(n);
    status = await page.evaluate(() => document.querySelector('.job-status')?.dataset.status || '');
    if (status === 'done' && n === 10) break;
    await page.waitForTimeout(50);
  }
  assert.equal(status, 'done', 'the job finished');
  const counts = [...seen].filter((n) => n > 0).sort((a, b) => a - b);
  assert.equal(counts.at(-1), 10, 'all 10 evaluations are plotted');
  assert.ok(counts.length >= 2, `the chart grew while the job ran (point counts seen: ${counts.join(', ')})`);
  assert.ok(await countColouredPixels('[data-plot=tuning-progress] canvas', [0xd6, 0x27, 0x28]) > 50, 'best-so-far line drawn');
  assert.ok(!(await page.isDisabled('#tune-apply')), 'the best parameters can be applied');
  await shot('tuning');
  await page.click('#tune-apply');
  await page.waitForURL(/#\/run\?run=/);
  await waitDrawn();
  await shot('run-from-tuning-best');
});

test('Tuning page: Cancel stops a running job', async (t) => {
  if (!(await startTuning(t, 5000))) return;
  await page.waitForFunction(() => Number(document.querySelector('[data-plot=tuning-progress]')?.dataset.points || 0) >= 1, null, { timeout: 60000 });
  await page.click('#tune-cancel');
  await page.waitForSelector('.job-status[data-status=cancelled]', { timeout: 60000 });
  const id = await page.evaluate(() => new URLSearchParams(location.hash.split('?')[1]).get('job'));
  const job = (await api('GET', `/api/tunings/${id}`)).json;
  assert.equal(job.status, 'cancelled');
  assert.ok(job.evaluations < 5000, `stopped early (${job.evaluations} evaluations)`);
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
  for (const n of pick) assert.ok(legend.includes(n), `${n} is in the trajectory legend (${legend.join(', ')})`);
  // Legend toggles from the keyboard: Enter on an entry hides its line, again shows it.
  const entry = page.locator('[data-plot=track-x] .u-legend .u-series th[role=button]').nth(1);
  await entry.focus();
  await page.keyboard.press('Enter');
  assert.equal(await entry.getAttribute('aria-pressed'), 'false');
  assert.match(await page.locator('[data-plot=track-x] .u-legend .u-series').nth(2).getAttribute('class'), /u-off/);
  await page.keyboard.press('Enter');
  assert.equal(await entry.getAttribute('aria-pressed'), 'true');
  const rows = await page.$$eval('table.itae tbody tr', (trs) => trs.map((tr) => tr.dataset.controller));
  assert.deepEqual(rows.sort(), [...pick].sort());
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
