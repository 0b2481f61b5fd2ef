// The HTTP API of `vesseltune serve` (docs/openapi.yaml), same origin only.
// Every failure becomes an ApiError carrying the server's error body
// {"error":{"code","message","field"}} so pages can show it beside a field.
//
// One function per operation, typed by the model generated from the schema
// (api-schema.d.ts, openapi-typescript): `tsc` (ctest -R api.dashboard_types)
// checks every page's use of an answer against it, so a renamed or removed
// field breaks the build, not the page. Pages call these, never a raw path.

/** @typedef {import('./api-schema').components['schemas']} Schemas */
/** @typedef {import('./api-schema').operations} Operations */
/** @typedef {Schemas['Health']} Health */
/** @typedef {Schemas['Scenario']} Scenario */
/** @typedef {Schemas['Controller']} Controller */
/** @typedef {Schemas['ScenarioPreviewRequest']} ScenarioPreviewRequest */
/** @typedef {Schemas['ScenarioPreview']} ScenarioPreview */
/** @typedef {Schemas['ParamSpec']} ParamSpec */
/** @typedef {Schemas['Run']} Run */
/** @typedef {Schemas['RunDetail']} RunDetail */
/** @typedef {Schemas['RunRequest']} RunRequest */
/** @typedef {Schemas['Series']} Series */
/** @typedef {Schemas['CompareRequest']} CompareRequest */
/** @typedef {Schemas['Comparison']} Comparison */
/** @typedef {Schemas['TuningRequest']} TuningRequest */
/** @typedef {Schemas['TuningSpec']} TuningSpec */
/** @typedef {Schemas['Job']} Job */
/** @typedef {Schemas['Evaluation']} Evaluation */
/** @typedef {Schemas['TuningEvaluation']} TuningEvaluation */
/** @typedef {Schemas['CancelAnswer']} CancelAnswer */
/** @typedef {Schemas['StateEvent']} StateEvent */
/** @typedef {Schemas['BaselineEvent']} BaselineEvent */
/** @typedef {Schemas['StageEvent']} StageEvent */
/** @typedef {Schemas['EvaluationEvent']} EvaluationEvent */
/** @typedef {Schemas['Progress']} Progress */
/** @typedef {NonNullable<Operations['listRuns']['parameters']['query']>} RunQuery */
/** @typedef {NonNullable<Operations['listTunings']['parameters']['query']>} TuningQuery */
/** @template T @typedef {{items: T[], next_cursor: string | null}} Page */

const TOKEN_KEY = 'vesseltune.token';

export class ApiError extends Error {
  constructor(status, code, message, field) {
    super(message);
    this.status = status;
    this.code = code;
    this.field = field || null;
  }
  /** One line a user can read: "422 invalid_field: params.kp_1: must be >= 0". */
  describe() {
    const where = this.field ? ` (${this.field})` : '';
    const status = this.status ? `${this.status} ` : '';
    return `${status}${this.code}: ${this.message}${where}`;
  }
}

// Read once: localStorage is synchronous storage, slow to ask on every request.
let tokenValue = null;
export function token() {
  tokenValue ??= localStorage.getItem(TOKEN_KEY) || '';
  return tokenValue;
}
export function setToken(value) {
  tokenValue = value || '';
  if (value) localStorage.setItem(TOKEN_KEY, value);
  else localStorage.removeItem(TOKEN_KEY);
}

async function errorFrom(response) {
  let body = null;
  try { body = await response.json(); } catch { /* not JSON: fall through */ }
  const e = body && body.error;
  if (e) return new ApiError(response.status, e.code || 'error', e.message || response.statusText, e.field);
  if (response.status === 401) {
    return new ApiError(401, 'unauthorized', 'the server needs a token for writes: enter it under "Token"');
  }
  return new ApiError(response.status, 'http_error', response.statusText || 'request failed');
}

/** @param {string} method @param {string} path @param {unknown} [body] @returns {Promise<any>} */
async function request(method, path, body) {
  const headers = { Accept: 'application/json' };
  if (body !== undefined) headers['Content-Type'] = 'application/json';
  if (method !== 'GET' && token()) headers.Authorization = `Bearer ${token()}`;
  let response;
  try {
    response = await fetch(path, { method, headers, body: body === undefined ? undefined : JSON.stringify(body) });
  } catch (err) {
    throw new ApiError(0, 'network', `cannot reach the server (${err.message})`);
  }
  if (!response.ok) throw await errorFrom(response);
  if (response.status === 204) return null;
  const type = response.headers.get('Content-Type') || '';
  return type.includes('json') ? response.json() : response.text();
}

const get = (path) => request('GET', path);
const post = (path, body) => request('POST', path, body);
const enc = (v) => encodeURIComponent(String(v));

/** Builds "path?a=1&b=2" leaving out empty values. @param {string} path @param {Record<string, unknown>} query */
export function withQuery(path, query) {
  const q = new URLSearchParams();
  for (const [k, v] of Object.entries(query)) {
    if (v !== undefined && v !== null && v !== '') q.set(k, String(v));
  }
  const s = q.toString();
  return s ? `${path}?${s}` : path;
}

/** The list of a listing response ({"items": [...], "next_cursor": ...}). @template T @param {{items: T[]}} listing */
export function items(listing) {
  return listing.items;
}

// Catalog (cached: it does not change while the server runs).
let scenariosCache = null;
let controllersCache = null;
const schemaCache = new Map();

/** @returns {Promise<Health>} */
export const health = () => get('/api/health');

/** @returns {Promise<Scenario[]>} */
export async function scenarios() {
  scenariosCache ??= get('/api/scenarios').then((r) => items(r));
  return scenariosCache;
}
/** @returns {Promise<Controller[]>} */
export async function controllers() {
  controllersCache ??= get('/api/controllers').then((r) => items(r));
  return controllersCache;
}
/** @param {string} name @returns {Promise<Controller>} */
export async function controller(name) {
  if (!schemaCache.has(name)) schemaCache.set(name, get(`/api/controllers/${enc(name)}`));
  return schemaCache.get(name);
}
/** @param {string} name @returns {Promise<Scenario>} */
export async function scenario(name) {
  return get(`/api/scenarios/${enc(name)}`);
}
/** The scenario list changed (a scenario saved or deleted): the next scenarios() asks again. */
export function invalidateScenarios() { scenariosCache = null; }
/** The JSON Schema of a scenario (the editor is generated from it). @returns {Promise<any>} */
export const scenarioSchema = () => get('/api/schemas/scenario.json');
/** A new stored scenario (201; 409 when the name exists). @param {any} body @returns {Promise<Scenario>} */
export async function createScenario(body) {
  const r = await post('/api/scenarios', body);
  invalidateScenarios();
  return r;
}
/** Replaces a stored scenario (built-ins are refused). @param {string} name @param {any} body @returns {Promise<Scenario>} */
export async function updateScenario(name, body) {
  const r = await request('PUT', `/api/scenarios/${enc(name)}`, body);
  invalidateScenarios();
  return r;
}
/** @param {string} name @returns {Promise<null>} */
export async function deleteScenario(name) {
  const r = await request('DELETE', `/api/scenarios/${enc(name)}`);
  invalidateScenarios();
  return r;
}
/** The reference path and the true disturbance of a scenario, before running it. @param {ScenarioPreviewRequest} body @returns {Promise<ScenarioPreview>} */
export const previewScenario = (body) => post('/api/scenarios/preview', body);

/** @param {number | string} id @returns {Promise<RunDetail>} */
export const getRun = (id) => get(`/api/runs/${enc(id)}`);
/** @param {RunQuery} query @returns {Promise<Page<Run>>} */
export const listRuns = (query) => get(withQuery('/api/runs', query));
/** @param {RunRequest} body @returns {Promise<Run>} */
export const createRun = (body) => post('/api/runs', body);
/** @param {number} id @param {string[]} tags @returns {Promise<Run>} */
export const setRunTags = (id, tags) => request('PATCH', `/api/runs/${enc(id)}`, { tags });
/** @param {number} id @returns {Promise<null>} */
export const deleteRun = (id) => request('DELETE', `/api/runs/${enc(id)}`);

/** @param {CompareRequest} body @returns {Promise<Comparison>} */
export const compare = (body) => post('/api/compare', body);
/** @param {number | string} id @returns {Promise<Comparison>} */
export const getComparison = (id) => get(`/api/comparisons/${enc(id)}`);

/** @param {TuningQuery} query @returns {Promise<Page<Job>>} */
export const listTunings = (query) => get(withQuery('/api/tunings', query));
/** @param {number | string} id @returns {Promise<Job>} */
export const getTuning = (id) => get(`/api/tunings/${enc(id)}`);
/**
 * Sample i of ensemble k of a job as a scenario object (POST /api/runs takes it).
 * @param {number | string} id @param {number} k @param {number} i @param {boolean} [heldOut] a sample of the held-out ensemble
 * @returns {Promise<any>}
 */
export const ensembleSample = (id, k, i, heldOut = false) =>
  get(withQuery(`/api/tunings/${enc(id)}/ensembles/${enc(k)}/samples/${enc(i)}`, { held_out: heldOut ? 'true' : '' }));
/** @param {number | string} id @param {{limit?: number, cursor?: string}} query @returns {Promise<Page<Evaluation>>} */
export const listEvaluations = (id, query) => get(withQuery(`/api/tunings/${enc(id)}/evaluations`, query));
/** @param {TuningRequest} body @returns {Promise<Job>} */
export const createTuning = (body) => post('/api/tunings', body);
/** @param {number | string} id @returns {Promise<CancelAnswer>} */
export const cancelTuning = (id) => post(`/api/tunings/${enc(id)}/cancel`);
/** @param {number | string} id @returns {Promise<Job>} */
export const resumeTuning = (id) => post(`/api/tunings/${enc(id)}/resume`);
/** The job's event stream (Server-Sent Events). @param {number | string} id */
export const tuningEvents = (id) => new EventSource(`/api/tunings/${enc(id)}/events`);

// The data of each event of that stream, by event name (schemas StateEvent, ...).
/** @param {MessageEvent} ev @returns {StateEvent} */
export const stateEvent = (ev) => JSON.parse(ev.data);
/** @param {MessageEvent} ev @returns {BaselineEvent} */
export const baselineEvent = (ev) => JSON.parse(ev.data);
/** @param {MessageEvent} ev @returns {StageEvent} */
export const stageEvent = (ev) => JSON.parse(ev.data);
/** @param {MessageEvent} ev @returns {EvaluationEvent} */
export const evaluationEvent = (ev) => JSON.parse(ev.data);

/** A JSON number array as Float64Array, null -> NaN (a plain loop: no callback per value). */
function toArray(a) {
  const out = new Float64Array(a.length);
  for (let i = 0; i < a.length; i++) { const v = a[i]; out[i] = v === null ? NaN : v; }
  return out;
}

/**
 * A run's series as {channel: {t, v}} (Float64Arrays; null values become NaN).
 * Each channel has its own time stamps: the server's min/max decimation keeps
 * different samples per channel. maxPoints 0 = every sample; `window`
 * {min, max} (seconds) limits the answer to the samples inside it.
 * @param {number | string} id @param {string[]} channels @param {number} [maxPoints]
 * @param {{min: number, max: number}} [window]
 * @returns {Promise<Record<string, {t: Float64Array, v: Float64Array}>>}
 */
export async function series(id, channels, maxPoints, window) {
  /** @type {Record<string, unknown>} */
  const query = { channels: channels.join(',') };
  if (maxPoints) query.max_points = maxPoints;
  // A zoomed plot asks for its visible window only (decimated within it).
  if (window) { query.t_from = window.min; query.t_to = window.max; }
  /** @type {Series} */
  const r = await get(withQuery(`/api/runs/${enc(id)}/series`, query));
  /** @type {Record<string, {t: Float64Array, v: Float64Array}>} */
  const out = {};
  for (const c of r.channels) out[c.name] = { t: toArray(c.t), v: toArray(c.values) };
  return out;
}
