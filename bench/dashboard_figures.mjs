// The dashboard's timing figures, in Debian's headless chromium against a
// `vesseltune serve --port 0` with a temporary database (tests/web/harness.mjs):
//
//   node bench/dashboard_figures.mjs BUILD/server/vesseltune web [OUTPUT_DIR]
//
// - navigation (cold cache) to all plots drawn for a 300 s tlc run (30,001 samples), target 1,000 ms;
// - navigation (cold cache) to the compare of 4 stored runs drawn, target 1,500 ms;
// - drag-zoom on the run page: mouseup to the next animation frame, 7 drags, target 100 ms at most.
// Navigations are the median of 3. Prints one line per figure with its target and the load
// average, and writes OUTPUT_DIR/dashboard_figures.json. A figure, not a test: it never fails
// on a missed target (a loaded machine misses them).
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

import { coldNavigation, dragZoomTrackX, startHarness } from '../tests/web/harness.mjs';

const [binary, webDir, outDir = '.'] = process.argv.slice(2);

/** Median and every value (ms) of `times`. */
function summary(times) {
  const sorted = [...times].sort((a, b) => a - b);
  return { median_ms: Math.round(sorted[sorted.length >> 1]), runs_ms: times.map(Math.round) };
}

async function navigations(h, hash, mark, repeat = 3) {
  const times = [];
  for (let i = 0; i < repeat; i++) times.push(await coldNavigation(h, hash, mark));
  return summary(times);
}

async function dragZoomTimes(h, runId, drags = 7) {
  const { page } = h;
  await page.goto(`${h.origin}/#/run?run=${runId}`);
  await page.waitForFunction(() => performance.getEntriesByName('plots-drawn').length > 0, null, { timeout: 240000 });
  await page.$eval('[data-plot=track-x]', (el) => el.scrollIntoView({ block: 'center' }));
  await page.evaluate(() => {
    window.__zoomTimes = [];
    document.addEventListener('mouseup', (e) => {
      if (!e.target.closest?.('[data-plot=track-x] .u-over')) return;  // only the drags, not the Reset clicks
      const t0 = performance.now();
      requestAnimationFrame(() => window.__zoomTimes.push(performance.now() - t0));
    }, true);
  });
  for (let i = 0; i < drags; i++) {
    await page.click('[data-plot=track-x] [data-act=reset]');
    await page.waitForFunction(() => !document.querySelector('[data-plot=track-x]').dataset.zoomed);
    await dragZoomTrackX(page, i);
  }
  await page.waitForFunction((n) => window.__zoomTimes.length >= n, drags);
  const times = await page.evaluate((n) => window.__zoomTimes.slice(0, n), drags);
  return { ...summary(times), max_ms: Math.round(Math.max(...times)) };
}

const h = await startHarness({ binary, webDir, outDir });
try {
  const names = (await h.api('GET', '/api/controllers')).json;
  const list = (Array.isArray(names) ? names : names.controllers || names.items).map((c) => c.name);
  if (!list.includes('tlc')) throw new Error(`tlc is not registered in this build (${list.join(', ')})`);
  const run = await h.api('POST', '/api/runs', { scenario: 'paper-case1', controller: 'tlc', record_every: 1 });
  if (run.status !== 201 || run.json.samples !== 30001) throw new Error(`the 300 s run: ${run.status} ${run.text.slice(0, 300)}`);
  const compare = await h.api('POST', '/api/compare', { scenario: 'paper-case1', controllers: ['tlc', 'backstepping', 'adsmc', 'pid'] });
  if (compare.status !== 201) throw new Error(`the comparison: ${compare.status} ${compare.text.slice(0, 300)}`);
  const figures = {
    navigation_to_plots_drawn: { ...(await navigations(h, `#/run?run=${run.json.id}`, 'plots-drawn')), target_ms: 1000 },
    compare_4_runs: { ...(await navigations(h, `#/compare?runs=${compare.json.run_ids.join(',')}`, 'compare-drawn')), target_ms: 1500 },
    drag_zoom_input_to_paint: { ...(await dragZoomTimes(h, run.json.id)), target_ms: 100 },
  };
  figures.drag_zoom_input_to_paint.met = figures.drag_zoom_input_to_paint.max_ms <= 100;
  for (const f of [figures.navigation_to_plots_drawn, figures.compare_4_runs]) f.met = f.median_ms <= f.target_ms;
  figures.load_average = os.loadavg();
  for (const [name, f] of Object.entries(figures)) {
    if (name !== 'load_average') console.log(`${name}: median ${f.median_ms} ms${f.max_ms === undefined ? '' : `, max ${f.max_ms} ms`} of ${f.runs_ms.join(', ')} (target ${f.target_ms} ms: ${f.met ? 'met' : 'missed'})`);
  }
  console.log(`load average ${figures.load_average.map((x) => x.toFixed(1)).join(' ')}`);
  fs.mkdirSync(outDir, { recursive: true });
  fs.writeFileSync(path.join(outDir, 'dashboard_figures.json'), `${JSON.stringify(figures, null, 2)}\n`);
} finally {
  await h.close();
}
