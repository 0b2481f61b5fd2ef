// The HTTP API of `vesseltune serve` (docs/openapi.yaml), same origin only.
// Every failure becomes an ApiError carrying the server's error body
// {"error":{"code","message","field"}} so pages can show it beside a field.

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

export async function request(method, path, body) {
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

export const get = (path) => request('GET', path);
export const post = (path, body) => request('POST', path, body);
export const del = (path) => request('DELETE', path);
export const patch = (path, body) => request('PATCH', path, body);

/** Builds "path?a=1&b=2" leaving out empty values. */
export function withQuery(path, query) {
  const q = new URLSearchParams();
  for (const [k, v] of Object.entries(query)) {
    if (v !== undefined && v !== null && v !== '') q.set(k, String(v));
  }
  const s = q.toString();
  return s ? `${path}?${s}` : path;
}

/** The list of a listing response ({"items": [...], "next_cursor": ...}). */
export function items(listing) {
  return listing.items;
}

// Catalog (cached: it does not change while the server runs).
let scenariosCache = null;
let controllersCache = null;
const schemaCache = new Map();

export async function scenarios() {
  scenariosCache ??= get('/api/scenarios').then((r) => items(r));
  return scenariosCache;
}
export async function controllers() {
  controllersCache ??= get('/api/controllers').then((r) => items(r));
  return controllersCache;
}
export async function controller(name) {
  if (!schemaCache.has(name)) schemaCache.set(name, get(`/api/controllers/${encodeURIComponent(name)}`));
  return schemaCache.get(name);
}
export async function scenario(name) {
  return get(`/api/scenarios/${encodeURIComponent(name)}`);
}

export const getRun = (id) => get(`/api/runs/${encodeURIComponent(id)}`);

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
 */
export async function series(id, channels, maxPoints, window) {
  const query = { channels: channels.join(',') };
  if (maxPoints) query.max_points = maxPoints;
  // A zoomed plot asks for its visible window only (decimated within it).
  if (window) { query.t_from = window.min; query.t_to = window.max; }
  const r = await get(withQuery(`/api/runs/${encodeURIComponent(id)}/series`, query));
  const out = {};
  for (const c of r.channels) out[c.name] = { t: toArray(c.t), v: toArray(c.values) };
  return out;
}
