// The server held to docs/openapi.yaml: a battery of requests over loopback
// to a started `vesseltune serve` that reaches every route, each documented
// error status and the event stream, and validates every answer (status,
// headers that matter, body, each SSE event) with contract.mjs. Requests that
// should succeed are checked against their documented request schema too.
// Prints the number of validated responses and events; fails on any violation.
// Usage: node responses.test.mjs PATH/TO/vesseltune PATH/TO/docs/openapi.yaml
import { Contract } from './contract.mjs';
import { openStream, rawRequest, request, startServer } from './serve.mjs';

const [exe, openapi] = process.argv.slice(2);
const contract = new Contract(openapi);
const TOKEN = 'contract-token';
const auth = { Authorization: `Bearer ${TOKEN}` };
const violations = [];
let server;

/** Sends, expects `status`, validates the answer; returns it with .json parsed when JSON. */
async function call(method, path, status, opts = {}) {
  if (opts.body !== undefined && typeof opts.body !== 'string' && status < 300) {
    violations.push(...contract.requestErrors(method, path, opts.body));
  }
  const res = opts.raw ? await rawRequest(server.port, opts.raw) : await request(server.port, method, path, opts);
  return record(method, path, status, res);
}

function record(method, path, status, res) {
  if (res.status !== status) violations.push(`${method} ${path}: expected ${status}, got ${res.status}: ${res.body.slice(0, 300)}`);
  violations.push(...contract.check({ method, path, status: res.status, headers: res.headers, body: res.body }));
  try { res.json = JSON.parse(res.body); } catch { res.json = null; }
  return res;
}

const write = (method, path, status, body, extra = {}) => call(method, path, status, { body, headers: { ...auth, ...extra } });

// A bounded wait for a job's state, generous for a sanitizer build.
async function waitForStatus(id, wanted, ms = 600000) {
  const until = Date.now() + ms;
  for (;;) {
    const job = (await call('GET', `/api/tunings/${id}`, 200)).json;
    if (wanted.includes(job.status)) return job;
    if (Date.now() > until) throw new Error(`job ${id} never reached ${wanted} within ${ms} ms`);
    await new Promise((r) => setTimeout(r, 50));
  }
}

async function service() {
  const health = await call('GET', '/api/health', 200);
  if (health.json.api_version !== contract.doc.info.version) {
    violations.push(`health api_version ${health.json.api_version} != info.version ${contract.doc.info.version}`);
  }
  await call('GET', '/metrics', 200);
  await call('GET', '/api/openapi.yaml', 200);
  await call('GET', '/api/health?verbose=1', 200);  // unknown query parameters of parameterless reads are ignored
  await call('DELETE', '/api/health', 405, { headers: auth });
  await call('POST', '/api/controllers', 405, { body: {}, headers: auth });
  await call('POST', '/api/scenarios', 422, { body: {}, headers: auth });
  await call('GET', '/api/schemas/scenario.json', 200);
  const mine = { base: 'calm', name: 'contract-mine', theta: [1, 1, 1] };
  await call('POST', '/api/scenarios', 201, { body: mine, headers: auth });
  await call('POST', '/api/scenarios', 409, { body: mine, headers: auth });
  await call('GET', '/api/scenarios/contract-mine', 200);
  await call('PUT', '/api/scenarios/contract-mine', 200, { body: { ...mine, T: 10 }, headers: auth });
  // The preview of a stored scenario by name, of an object, and of bad input (422 naming the field).
  await call('POST', '/api/scenarios/preview', 200, { body: { scenario: 'contract-mine', points: 50 }, headers: auth });
  await call('POST', '/api/scenarios/preview', 200, { body: { scenario: { base: 'paper-case2', T: 30 } }, headers: auth });
  await call('POST', '/api/scenarios/preview', 422, { body: { scenario: 'calm', points: 1e12 }, headers: auth });
  await call('POST', '/api/scenarios/preview', 401, { body: { scenario: 'calm' } });
  await call('PUT', '/api/scenarios/calm', 403, { body: mine, headers: auth });
  await call('DELETE', '/api/scenarios/calm', 403, { headers: auth });
  await call('DELETE', '/api/scenarios/contract-mine', 204, { headers: auth });
  await call('DELETE', '/api/scenarios/contract-mine', 404, { headers: auth });
  await call('OPTIONS', '/api/runs', 403);
  await call('GET', '/api/nothing-here', 404);
  await call('GET', '/api/health', 403, { headers: { Host: 'evil.example' } });
}

async function catalog() {
  const scenarios = (await call('GET', '/api/scenarios', 200)).json.items;
  for (const s of scenarios) await call('GET', `/api/scenarios/${encodeURIComponent(s.name)}`, 200);
  await call('GET', '/api/scenarios/no-such-scenario', 404);
  const controllers = (await call('GET', '/api/controllers', 200)).json.items;
  for (const c of controllers) await call('GET', `/api/controllers/${encodeURIComponent(c.name)}`, 200);
  await call('GET', '/api/controllers/no-such-controller', 404);
}

async function runs() {
  const created = await write('POST', '/api/runs', 201,
    { scenario: 'paper-case1', controller: 'pid', params: { kp_1: 40 }, overrides: { T: 20 }, tags: ['contract'], label: 'battery', record_every: 2 });
  const id = created.json.id;
  await write('POST', '/api/runs', 201, {
    scenario: { base: 'paper-case2', theta: [3, 3, 3], reference: { kind: 'circle', radius: 5 },
      disturbance: { preset: 'paper-case1' } }, controller: 'tlc', overrides: { T: 10, h: 0.01 } });
  await write('POST', '/api/runs', 201, { scenario: 'calm', controller: 'open_loop', tau_table: [[0, 1, 0, 0], [5, 0, 0, 0.1]], overrides: { T: 10 } });
  // A run that diverges: open loop with a huge constant thrust and no saturation to speak of.
  const diverged = await write('POST', '/api/runs', 201, { scenario: { base: 'calm', tau_max: [1e6, 1e6, 1e6], tau_min: [-1e6, -1e6, -1e6] },
    controller: 'open_loop', tau_table: [[0, 1e6, 1e6, 1e6]], overrides: { T: 5 } });
  if (diverged.json.status !== 'diverged') violations.push(`the open-loop push did not diverge: ${diverged.json.status}`);
  for (const s of scenarios2()) await write('POST', '/api/runs', 201, { scenario: s, controller: 'backstepping', overrides: { T: 5 } });
  await call('POST', '/api/runs', 401, { body: { scenario: 'calm', controller: 'pid' } });
  await write('POST', '/api/runs', 400, '{"scenario": ');
  await write('POST', '/api/runs', 422, { scenario: 'calm', controller: 'pid', params: { no_such_gain: 1 } });
  await write('POST', '/api/runs', 422, { scenario: 'calm', controller: 'pid', overrides: { T: 1e9 } });
  await write('POST', '/api/runs', 422, { scenario: 'calm', controller: 'pid', surprise: true });
  await write('POST', '/api/runs', 415, '{}', { 'Content-Type': 'text/plain' });
  await write('POST', '/api/runs', 403, { scenario: 'calm', controller: 'pid' }, { Origin: 'http://evil.example' });
  await call('POST', '/api/runs', 411, {
    raw: `POST /api/runs HTTP/1.1\r\nHost: 127.0.0.1\r\nAuthorization: Bearer ${TOKEN}\r\nContent-Type: application/json\r\n` +
      'Transfer-Encoding: chunked\r\nConnection: close\r\n\r\n2\r\n{}\r\n0\r\n\r\n' });
  await call('POST', '/api/runs', 413, {
    raw: `POST /api/runs HTTP/1.1\r\nHost: 127.0.0.1\r\nAuthorization: Bearer ${TOKEN}\r\nContent-Type: application/json\r\n` +
      'Content-Length: 99999999\r\nConnection: close\r\n\r\n{}' });

  const page = await call('GET', '/api/runs?limit=2', 200);
  if (page.json.next_cursor === null) violations.push('GET /api/runs?limit=2: expected a next page');
  await call('GET', `/api/runs?limit=2&cursor=${encodeURIComponent(page.json.next_cursor)}`, 200);
  await call('GET', '/api/runs?controller=pid&tag=contract&label=battery&status=done&sort=itae_sum&scenario=paper-case1', 200);
  await call('GET', '/api/runs?created_after=2020-01-01T00:00:00Z&created_before=4102444800000&sort=-id', 200);
  await call('GET', '/api/runs?status=diverged', 200);
  await call('GET', '/api/runs?sort=sideways', 400);
  await call('GET', '/api/runs?limit=0', 400);
  await call('GET', '/api/runs?cursor=garbage', 400);
  await call('GET', '/api/runs?colour=red', 400);

  await call('GET', `/api/runs/${id}`, 200);
  await call('GET', '/api/runs/999999', 404);
  await call('GET', '/api/runs/abc', 404);
  await call('GET', `/api/runs/${id}?extra=1`, 400);
  await call('GET', `/api/runs/${id}/series`, 200);
  await call('GET', `/api/runs/${id}/series?channels=x,y,tau1&max_points=50`, 200);
  await call('GET', `/api/runs/${id}/series?channels=x&t_from=2&t_to=4&max_points=20`, 200);
  await call('GET', `/api/runs/${id}/series?channels=x,,y`, 400);
  await call('GET', `/api/runs/${id}/series?max_points=1`, 400);
  await call('GET', `/api/runs/${id}/series?t_from=5&t_to=1`, 400);
  await call('GET', '/api/runs/999999/series', 404);
  await call('GET', `/api/runs/${id}.csv`, 200);
  await call('GET', '/api/runs/999999.csv', 404);

  await write('PATCH', `/api/runs/${id}`, 200, { tags: ['best', 'paper'] });
  await write('PATCH', `/api/runs/${id}`, 422, { tags: [''] });
  await write('PATCH', `/api/runs/${id}`, 422, { label: 'no' });
  await write('PATCH', '/api/runs/999999', 404, { tags: ['x'] });
  await call('PATCH', `/api/runs/${id}`, 401, { body: { tags: [] } });
  await write('PATCH', `/api/runs/${id}`, 400, 'not json');
  await write('PATCH', `/api/runs/${id}`, 415, '{"tags":[]}', { 'Content-Type': 'application/x-www-form-urlencoded' });

  const victim = (await write('POST', '/api/runs', 201, { scenario: 'calm', controller: 'pid', overrides: { T: 2 } })).json.id;
  await call('DELETE', `/api/runs/${victim}`, 401);
  await call('DELETE', `/api/runs/${victim}`, 403, { headers: { ...auth, Origin: 'http://evil.example' } });
  await call('DELETE', `/api/runs/${victim}`, 204, { headers: auth });
  await call('DELETE', `/api/runs/${victim}`, 404, { headers: auth });
  await call('DELETE', '/api/runs/0', 404, { headers: auth });
  await call('PUT', `/api/runs/${id}`, 405, { body: {}, headers: auth });
}

/** A few of the other built-in scenarios, short. */
function scenarios2() {
  return ['otter-lemniscate', 'supply-waypoints', 'cybership2-survey'];
}

async function comparisons() {
  const made = await write('POST', '/api/compare', 201,
    { scenario: 'paper-case1', controllers: ['tlc', 'backstepping', 'adsmc', 'pid'], params: { tlc: { omega_11: 1.2 } },
      overrides: { T: 10 }, tags: ['contract'], label: 'battery', record_every: 5 });
  await write('POST', '/api/compare', 201, { scenario: { base: 'calm' }, controllers: ['pid', 'open_loop'], overrides: { T: 5 } });
  await write('POST', '/api/compare', 422, { scenario: 'paper-case1', controllers: ['pid', 'pid'] });
  await write('POST', '/api/compare', 422, { scenario: 'paper-case1', controllers: [] });
  await write('POST', '/api/compare', 422, { scenario: 'paper-case1', controllers: ['pid'], params: { tlc: {} } });
  await write('POST', '/api/compare', 400, '[');
  await call('POST', '/api/compare', 401, { body: { scenario: 'paper-case1', controllers: ['pid'] } });
  await call('GET', `/api/comparisons/${made.json.id}`, 200);
  await call('GET', '/api/comparisons/999999', 404);
  await call('GET', '/api/comparisons/x1', 404);
}

/** The event stream of a job to its end, validated event by event. */
async function followEvents(id, query = '') {
  const res = await call('GET', `/api/tunings/${id}/events${query}`, 200);
  return res.body;
}

async function tunings() {
  const spec = { controller: 'pid', scenarios: ['paper-case1'], max_evals: 6, seed: 1, algorithm: 'LN_BOBYQA',
    label: 'battery', objective: { metric: 'itae', weights: [1, 1, 0.5], aggregate: 'sum', effort_weight: 0, saturation_weight: 0 },
    parameters: ['kp_1', { name: 'kd_1', min: 1, max: 100, scale: 'log' }], fixed: { ki_1: 0 }, threads: 1, keep_runs: 'best',
    local_refine: false, max_seconds: 120 };
  // Short scenarios keep the battery fast: a scenario object with T = 20 s.
  spec.scenarios = [{ base: 'paper-case1', T: 20 }, { base: 'paper-case2', T: 20 }];
  const job = (await write('POST', '/api/tunings', 202, spec)).json;
  const stream = await followEvents(job.id);
  for (const name of ['state', 'baseline', 'stage', 'evaluation']) {
    if (!stream.includes(`event: ${name}\n`)) violations.push(`events of job ${job.id}: no '${name}' event`);
  }
  await waitForStatus(job.id, ['done']);
  await followEvents(job.id);                    // a finished job: its one stored state
  await followEvents(job.id, '?after=2');
  await call('GET', `/api/tunings/${job.id}/events`, 200, { headers: { 'Last-Event-ID': '1' } });
  await call('GET', `/api/tunings/${job.id}/events?after=-1`, 400);
  await call('GET', '/api/tunings/999999/events', 404);
  await call('GET', `/api/tunings/${job.id}/evaluations`, 200);
  const page = await call('GET', `/api/tunings/${job.id}/evaluations?limit=2`, 200);
  await call('GET', `/api/tunings/${job.id}/evaluations?limit=2&cursor=${encodeURIComponent(page.json.next_cursor)}`, 200);
  await call('GET', `/api/tunings/${job.id}/evaluations?limit=5000`, 400);
  await call('GET', '/api/tunings/999999/evaluations', 404);
  await call('GET', '/api/tunings', 200);
  await call('GET', '/api/tunings?label=battery&limit=1', 200);
  await call('GET', '/api/tunings?status=done', 200);
  await call('GET', '/api/tunings?status=sleeping', 400);
  await call('GET', '/api/tunings/999999', 404);
  await call('GET', '/api/tunings/-3', 404);
  await write('POST', `/api/tunings/${job.id}/cancel`, 409);
  await write('POST', `/api/tunings/${job.id}/resume`, 409);
  await write('POST', '/api/tunings/999999/cancel', 404);
  await write('POST', '/api/tunings/999999/resume', 404);
  await call('POST', `/api/tunings/${job.id}/cancel`, 401);
  // An ensemble entry and a multi-objective algorithm: the result's ensembles and Pareto front, and a drawn sample.
  const robust = (await write('POST', '/api/tunings', 202, {
    controller: 'pid', algorithm: 'pagmo:nsga2', max_evals: 16, threads: 2,
    objectives: [{ metric: 'itae' }, { metric: 'effort' }, { metric: 'saturation' }],
    objective: { tv_weight: 0.001 },
    scenarios: [{ ensemble: { base: { base: 'paper-case2', T: 10 }, samples: 3, seed: 7, aggregate: 'cvar', alpha: 0.5,
      vary: { 'vessel.m11': { rel_uniform: 0.2 }, 'disturbance.phase': { uniform: [0, 6.28] } } } }] })).json;
  const done = await waitForStatus(robust.id, ['done']);
  if (done.ensembles.length !== 1 || done.pareto.length < 1 || done.result.ensembles.length !== 1) {
    violations.push(`job ${robust.id}: expected 1 ensemble report and a Pareto front, got ${JSON.stringify(done).slice(0, 300)}`);
  }
  const worst = done.ensembles[0].best.worst_index;
  await call('GET', `/api/tunings/${robust.id}/ensembles/0/samples/${worst}`, 200);
  await call('GET', `/api/tunings/${robust.id}/ensembles/0/samples/2?held_out=true`, 200);
  await call('GET', `/api/tunings/${robust.id}/ensembles/0/samples/2?held_out=maybe`, 422);
  await call('GET', `/api/tunings/${robust.id}/ensembles/0/samples/2?other=1`, 400);
  await call('GET', `/api/tunings/${robust.id}/ensembles/0/samples/3`, 404);
  await call('GET', `/api/tunings/${robust.id}/ensembles/1/samples/0`, 404);
  await call('GET', `/api/tunings/${job.id}/ensembles/0/samples/0`, 404);
  await call('GET', '/api/tunings/999999/ensembles/0/samples/0', 404);
  await write('POST', '/api/tunings', 422, { controller: 'pid', scenarios: [{ ensemble: { base: 'paper-case2', vary: { theta: { normal: -1 } } } }] });
  await write('POST', '/api/tunings', 422, { controller: 'pid' });
  await write('POST', '/api/tunings', 422, { controller: 'pid', scenarios: ['paper-case1'], max_evals: 0 });
  await write('POST', '/api/tunings', 422, { controller: 'pid', scenarios: ['paper-case1'], algorithm: 'GUESS' });
  await write('POST', '/api/tunings', 400, '{"controller"');
  await call('POST', '/api/tunings', 401, { body: spec });

  // A long job running and a second one queued behind it (one worker): cancel both.
  const long = { controller: 'tlc', scenarios: ['paper-case1'], max_evals: 100000, seed: 2 };
  const running = (await write('POST', '/api/tunings', 202, long)).json;
  const queued = (await write('POST', '/api/tunings', 202, long)).json;
  await waitForStatus(running.id, ['running']);
  const cancelQueued = await write('POST', `/api/tunings/${queued.id}/cancel`, 202);
  if (cancelQueued.json.status !== 'cancelling') violations.push(`cancel of a job queued here: ${cancelQueued.body}`);
  const streamDone = followEvents(running.id);
  const cancelling = await write('POST', `/api/tunings/${running.id}/cancel`, 202);
  if (cancelling.json.status !== 'cancelling') violations.push(`cancel of a running job: ${cancelling.body}`);
  await streamDone;
  await waitForStatus(running.id, ['cancelled']);
  await waitForStatus(queued.id, ['cancelled']);

  // Interrupted by a server stop, then resumed on a new server on the same database.
  // The queued one is interrupted before its turn and then, with nothing running it, cancelled at once.
  const interrupted = (await write('POST', '/api/tunings', 202, long)).json;
  const alsoInterrupted = (await write('POST', '/api/tunings', 202, long)).json;
  await waitForStatus(interrupted.id, ['running']);
  await server.stop(false);
  server = await startServer(exe, ['--token', TOKEN], server.folder);
  await waitForStatus(interrupted.id, ['interrupted']);
  await waitForStatus(alsoInterrupted.id, ['interrupted']);
  await followEvents(alsoInterrupted.id);
  const atOnce = await write('POST', `/api/tunings/${alsoInterrupted.id}/cancel`, 202);
  if (atOnce.json.status !== 'cancelled') violations.push(`cancel of an interrupted job: ${atOnce.body}`);
  await write('POST', `/api/tunings/${interrupted.id}/resume`, 202);
  await waitForStatus(interrupted.id, ['running']);
  await write('POST', `/api/tunings/${interrupted.id}/cancel`, 202);
  await waitForStatus(interrupted.id, ['cancelled']);
}

/** A server with one event stream allowed: the second stream is 503. */
async function limits() {
  const main = server;
  server = await startServer(exe, ['--token', TOKEN, '--max-streams', '1']);
  try {
    const long = (await write('POST', '/api/tunings', 202, { controller: 'tlc', scenarios: ['paper-case1'], max_evals: 100000 })).json;
    await waitForStatus(long.id, ['running']);
    const first = await openStream(server.port, `/api/tunings/${long.id}/events`);  // holds the one slot
    if (first.status !== 200) violations.push(`the first event stream answered ${first.status}`);
    await call('GET', `/api/tunings/${long.id}/events`, 503);
    await write('POST', `/api/tunings/${long.id}/cancel`, 202);
    record('GET', `/api/tunings/${long.id}/events`, 200, await first.done);
  } finally {
    await server.stop();
    server = main;
  }
}

async function main() {
  server = await startServer(exe, ['--token', TOKEN, '--body-limit', '1048576']);
  const folder = server.folder;
  try {
    await service();
    await catalog();
    await runs();
    await comparisons();
    await tunings();
    await limits();
    await call('GET', '/metrics', 200);  // with every route's counters in it
  } finally {
    await server.stop(false);
    const { rmSync } = await import('node:fs');
    rmSync(folder, { recursive: true, force: true });
  }
  const routes = new Set([...contract.statuses.keys()].map((k) => k.split(' ').slice(0, 2).join(' ')));
  const documented = Object.entries(contract.doc.paths).flatMap(([p, item]) =>
    ['get', 'post', 'patch', 'delete'].filter((m) => item[m]).map((m) => `${m.toUpperCase()} ${p}`));
  for (const op of documented) if (!routes.has(op)) violations.push(`${op}: the battery never reached it`);
  for (const [key, n] of [...contract.statuses.entries()].sort()) console.log(`  ${key}: ${n}`);
  console.log(`validated ${contract.validated} responses and ${contract.events} SSE events against docs/openapi.yaml: ${violations.length} violations`);
  for (const v of violations) console.log(`VIOLATION ${v}`);
  process.exit(violations.length === 0 ? 0 : 1);
}

main().catch((err) => {
  console.error(err);
  process.exit(2);
});
