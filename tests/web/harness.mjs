// What a browser test of the dashboard needs: `vesseltune serve --port 0` on
// loopback with a temporary database (the port it prints), Debian's chromium
// through playwright-core from web/node_modules (fails, never skips, when one
// is missing), a JSON client of the same server, and the tear-down.
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

export const CHROMIUM = process.env.VESSELTUNE_CHROMIUM || '/usr/bin/chromium';
export const CHROMIUM_ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
  '--disable-component-update', '--disable-sync', '--no-first-run'];

function requireFile(file, hint) {
  if (!file || !fs.existsSync(file)) throw new Error(`${file || '(missing argument)'} not found: ${hint}`);
}

/**
 * Starts the server and the browser. `h.api(method, path, body)` answers {status, json, text};
 * `h.consoleErrors` collects the page's console errors, `h.requests` every URL the browser
 * asked for; `onDialog` answers the page's dialogs (accepted by default); `h.close()` stops
 * everything.
 */
export async function startHarness({
  binary, webDir, outDir, viewport = { width: 1280, height: 900 }, contextOptions = {}, onDialog = (d) => d.accept(),
}) {
  requireFile(binary, 'pass the vesseltune binary as the first argument (ctest does)');
  requireFile(path.join(webDir || '', 'index.html'), 'pass the web/ directory as the second argument');
  requireFile(CHROMIUM, 'the browser test needs Debian\'s chromium: apt-get install chromium (scripts/setup installs it)');
  const pw = path.join(webDir, 'node_modules', 'playwright-core', 'index.mjs');
  requireFile(pw, 'run scripts/setup (it runs npm ci in web/) to install playwright-core');
  requireFile(path.join(webDir, 'vendor', 'uPlot.iife.min.js'), 'run scripts/setup or web/scripts/vendor.sh to copy uPlot into web/vendor/');
  const shotsDir = path.join(outDir || '.', 'screenshots');
  fs.mkdirSync(shotsDir, { recursive: true });
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'vesseltune-web-'));
  let log = '';
  const server = spawn(binary, ['serve', '--host', '127.0.0.1', '--port', '0', '--db', path.join(tmp, 'test.db'),
    '--web', webDir, '--access-log', 'off'], { stdio: ['ignore', 'pipe', 'pipe'], env: { ...process.env, VESSELTUNE_TOKEN: '' } });
  const origin = await new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`vesseltune serve printed no address within 15 s:\n${log}`)), 15000);
    const keep = (d) => {
      log = (log + d).slice(-20000);
      const m = /listening on (http:\/\/[^\s]+)/.exec(log);
      if (m) { clearTimeout(timer); resolve(m[1]); }
    };
    server.stdout.on('data', keep);
    server.stderr.on('data', keep);
    server.once('exit', (code) => { clearTimeout(timer); reject(new Error(`vesseltune serve exited with ${code}:\n${log}`)); });
  });
  const api = async (method, p, body) => {
    const r = await fetch(origin + p, {
      method, headers: body ? { 'Content-Type': 'application/json' } : {}, body: body ? JSON.stringify(body) : undefined,
    });
    const text = await r.text();
    let json = null;
    try { json = JSON.parse(text); } catch { /* not JSON */ }
    return { status: r.status, json, text };
  };
  const { chromium } = await import(pathToFileURL(pw).href);
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS });
  // launch() gives chromium a fresh temporary --user-data-dir of its own (it
  // refuses one in args), removed on close: no state leaks between test runs.
  const context = await browser.newContext({ viewport, ...contextOptions });
  const page = await context.newPage();
  const consoleErrors = [];
  const requests = [];
  context.on('request', (r) => requests.push(r.url()));
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push({ text: m.text(), url: m.location()?.url }); });
  page.on('pageerror', (e) => consoleErrors.push({ text: `uncaught: ${e.message}` }));
  page.on('dialog', onDialog);
  return {
    origin, api, browser, context, page, consoleErrors, requests,
    serverLog: () => log,
    shot: (name) => page.screenshot({ path: path.join(shotsDir, `${name}.png`), fullPage: true }),
    async close() {
      await browser.close();
      if (server.exitCode === null) {
        server.kill('SIGTERM');
        await new Promise((res) => { const t = setTimeout(() => { server.kill('SIGKILL'); res(); }, 5000); server.once('exit', () => { clearTimeout(t); res(); }); });
      }
      fs.rmSync(tmp, { recursive: true, force: true });
    },
  };
}

/** Polls GET /api/tunings/{id} until the job ends (or `ms` passes); answers the job. */
export async function waitForJob(h, id, ms = 300000) {
  const until = Date.now() + ms;
  for (;;) {
    const r = await h.api('GET', `/api/tunings/${id}`);
    if (['done', 'failed', 'cancelled', 'interrupted'].includes(r.json?.status)) return r.json;
    if (Date.now() > until) throw new Error(`job ${id} did not end within ${ms} ms: ${r.text.slice(0, 400)}`);
    await new Promise((res) => setTimeout(res, 250));
  }
}

/**
 * Opens `hash` in a new browser context (an empty cache) and waits for the page's
 * performance mark `mark`; answers the mark's time (ms since navigation start).
 */
export async function coldNavigation(h, hash, mark) {
  const cold = await h.browser.newContext({ viewport: { width: 1280, height: 800 } });
  try {
    cold.on('request', (r) => h.requests.push(r.url()));
    const p = await cold.newPage();
    p.on('pageerror', (e) => h.consoleErrors.push({ text: `uncaught: ${e.message}` }));
    p.on('console', (m) => { if (m.type() === 'error') h.consoleErrors.push({ text: m.text(), url: m.location()?.url }); });
    await p.goto(`${h.origin}/${hash}`);
    await p.waitForFunction((m) => performance.getEntriesByName(m).length > 0, mark, { timeout: 240000 });
    return await p.evaluate((m) => performance.getEntriesByName(m)[0].startTime, mark);
  } finally {
    await cold.close();
  }
}

/**
 * Drags across the middle of the run page's track-x plot with the mouse, from
 * 30 % + 2 i % of its width over a fifth of it (a real drag over uPlot's area).
 */
export async function dragZoomTrackX(page, i = 0) {
  const over = await page.$eval('[data-plot=track-x] .u-over', (o) => { const r = o.getBoundingClientRect(); return { left: r.left, top: r.top, width: r.width, height: r.height }; });
  const y = over.top + over.height / 2;
  const x0 = over.left + over.width * (0.3 + 0.02 * i);
  await page.mouse.move(x0, y);
  await page.mouse.down();
  await page.mouse.move(x0 + over.width * 0.2, y, { steps: 5 });
  await page.mouse.up();
}
