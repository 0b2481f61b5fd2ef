// docs/openapi.yaml as a response validator: given what a request got back
// (method, path, status, headers, body), it lists every way the answer strays
// from the document: an undocumented status or media type, a missing
// documented header, a body that fails its schema (the schemas forbid
// undocumented fields with additionalProperties: false), an SSE event whose
// data fails its event's schema. Used by responses.test.mjs and by
// validate_cli.mjs (JSON lines on stdin, for harnesses in other languages).
import { readFileSync } from 'node:fs';
import zlib from 'node:zlib';
import Ajv from 'ajv';
import addFormats from 'ajv-formats';
import YAML from 'yaml';

/** OpenAPI 3.0 keeps draft-4's boolean exclusiveMinimum/Maximum; Ajv wants draft-7 numbers. */
function toDraft7(node) {
  if (Array.isArray(node)) return node.map(toDraft7);
  if (node === null || typeof node !== 'object') return node;
  const out = {};
  for (const [k, v] of Object.entries(node)) out[k] = toDraft7(v);
  if (out.exclusiveMinimum === true) { out.exclusiveMinimum = out.minimum; delete out.minimum; }
  if (out.exclusiveMinimum === false) delete out.exclusiveMinimum;
  if (out.exclusiveMaximum === true) { out.exclusiveMaximum = out.maximum; delete out.maximum; }
  if (out.exclusiveMaximum === false) delete out.exclusiveMaximum;
  return out;
}

/** "/api/runs/{id}.csv" -> a RegExp matching whole paths. */
function patternRegex(pattern) {
  const escaped = pattern.replace(/[.*+?^$()|[\]\\]/g, '\\$&').replace(/\{[^}]+\}/g, '[^/]+');
  return new RegExp(`^${escaped}$`);
}

/** Splits an event-stream body into {id, event, data} messages (comments skipped). */
export function parseEventStream(text) {
  const messages = [];
  for (const block of text.split('\n\n')) {
    const msg = {};
    for (const line of block.split('\n')) {
      if (line === '' || line.startsWith(':')) continue;
      const colon = line.indexOf(':');
      const key = colon < 0 ? line : line.slice(0, colon);
      const value = colon < 0 ? '' : line.slice(colon + 1).replace(/^ /, '');
      msg[key] = key in msg ? `${msg[key]}\n${value}` : value;
    }
    if (Object.keys(msg).length > 0) messages.push(msg);
  }
  return messages;
}

export class Contract {
  constructor(openapiPath) {
    this.doc = YAML.parse(readFileSync(openapiPath, 'utf8'));
    this.ajv = new Ajv({ strict: false, allErrors: true });
    addFormats(this.ajv);
    this.ajv.addSchema(toDraft7(this.doc), 'openapi');
    // The most specific route first: the one with the most literal characters
    // (/api/runs/{id}.csv before /api/runs/{id}).
    const literal = (p) => p.replace(/\{[^}]+\}/g, '').length;
    this.routes = Object.entries(this.doc.paths)
      .map(([pattern, item]) => ({ pattern, item, regex: patternRegex(pattern) }))
      .sort((a, b) => literal(b.pattern) - literal(a.pattern));
    this.compiled = new WeakMap();
    this.validated = 0;
    this.outside = 0;
    this.events = 0;
    this.statuses = new Map();  // "GET /api/runs 200" -> count, for the coverage line
  }

  /** The documented route of a path (without query), or null. */
  route(path) {
    const bare = path.split('?')[0];
    return this.routes.find((r) => r.regex.test(bare)) || null;
  }

  resolve(node) {
    let n = node;
    while (n && n.$ref) n = n.$ref.replace(/^#\//, '').split('/').reduce((o, k) => o[k], this.doc);
    return n;
  }

  schemaErrors(schema, value, where) {
    let check = this.compiled.get(schema);
    if (!check) {
      // An inline schema's references point into the document: make them absolute.
      const absolute = JSON.parse(JSON.stringify(toDraft7(schema)).replace(/"\$ref":"#\//g, '"$ref":"openapi#/'));
      check = this.ajv.compile(absolute);
      this.compiled.set(schema, check);
    }
    if (check(value)) return [];
    return check.errors.map((e) => `${where}${e.instancePath} ${e.message}${e.params && e.params.additionalProperty ? ` '${e.params.additionalProperty}'` : ''}`);
  }

  /** The errors of a request body against its operation's requestBody schema. */
  requestErrors(method, path, body) {
    const r = this.route(path);
    const op = r && r.item[method.toLowerCase()];
    if (!op || !op.requestBody) return [`${method} ${path}: no documented request body`];
    const schema = this.resolve(op.requestBody).content['application/json'].schema;
    return this.schemaErrors(schema, body, `${method} ${path} request`);
  }

  /**
   * check() for an answer recorded as JSON (tests/server/http/test_server.cpp,
   * validate_cli.mjs): a compressed body comes as body_base64 and is inflated
   * first; the dashboard's static files are left out (the document covers
   * /api and /metrics) and counted in `outside`.
   */
  checkRecorded(answer) {
    const bare = answer.path.split('?')[0];
    if (!bare.startsWith('/api') && bare !== '/metrics') { this.outside++; return []; }
    if (answer.body_base64 !== undefined) {
      const encoding = answer.headers['content-encoding'];
      const inflate = { gzip: zlib.gunzipSync, deflate: zlib.inflateSync, br: zlib.brotliDecompressSync }[encoding];
      if (!inflate) return [`${answer.method} ${answer.path}: Content-Encoding '${encoding}' is not one a client can read`];
      answer = { ...answer, body: inflate(Buffer.from(answer.body_base64, 'base64')).toString('utf8') };
    }
    return this.check(answer);
  }

  /**
   * Every violation of one response. headers: lower-case names -> value;
   * body: the raw text. Counts it as validated either way.
   */
  check({ method, path, status, headers, body }) {
    this.validated++;
    const what = `${method} ${path} -> ${status}`;
    const errors = [];
    const r = this.route(path);
    const type = (headers['content-type'] || '').split(';')[0].trim();
    const errorBody = () => {
      if (type !== 'application/json') return [`${what}: error with Content-Type '${type}'`];
      let parsed;
      try { parsed = JSON.parse(body); } catch { return [`${what}: error body is not JSON`]; }
      return this.schemaErrors({ $ref: '#/components/schemas/Error' }, parsed, what);
    };
    if (!r) {
      // Not a documented route: only the documented 404 (no such route) is allowed
      // (403/408/414/431 come before routing, for any path).
      const key = `${method} (undocumented path) ${status}`;
      this.statuses.set(key, (this.statuses.get(key) || 0) + 1);
      if (![403, 404, 408, 414, 431].includes(status)) errors.push(`${what}: an undocumented path answered ${status}`);
      return errors.concat(errorBody());
    }
    const op = r.item[method.toLowerCase()];
    const key = `${method} ${r.pattern} ${status}`;
    this.statuses.set(key, (this.statuses.get(key) || 0) + 1);
    if (!op) {
      // A documented path with another method: 405 and the methods it has in Allow
      // (OPTIONS is refused before routing with 403).
      if (method === 'OPTIONS' && status === 403) return errorBody();
      if (status !== 405) return [`${what}: a method the path does not document answered ${status}, not 405`];
      const documented = ['get', 'post', 'patch', 'delete', 'put'].filter((m) => r.item[m]).map((m) => m.toUpperCase());
      const allow = (headers.allow || '').split(',').map((s) => s.trim()).filter(Boolean);
      if (documented.some((m) => !allow.includes(m)) || allow.some((m) => !documented.includes(m) && m !== 'HEAD')) {
        errors.push(`${what}: Allow '${headers.allow}' is not the documented methods ${documented}`);
      }
      return errors.concat(errorBody());
    }
    const declared = op.responses[String(status)];
    if (!declared) return [`${what}: status ${status} is not documented for ${method} ${r.pattern}`];
    const response = this.resolve(declared);
    for (const [name, h] of Object.entries(response.headers || {})) {
      if (!(name.toLowerCase() in headers)) errors.push(`${what}: documented header ${name} is missing`);
      else errors.push(...this.schemaErrors(this.resolve(h).schema, headers[name.toLowerCase()], `${what} header ${name}`));
    }
    if (!response.content) {
      if (body && body.length > 0) errors.push(`${what}: a body where none is documented`);
      return errors;
    }
    const media = response.content[type];
    if (!media) return errors.concat(`${what}: Content-Type '${type}' is not one of ${Object.keys(response.content)}`);
    if (type === 'application/json') {
      let parsed;
      try { parsed = JSON.parse(body); } catch { return errors.concat(`${what}: the body is not JSON`); }
      errors.push(...this.schemaErrors(media.schema, parsed, what));
    } else if (type === 'text/event-stream') {
      const messages = parseEventStream(body).map((m) => {
        let data = m.data;
        try { data = JSON.parse(m.data); } catch { /* left a string: the schema says object */ }
        return { id: Number(m.id), event: m.event, data };
      });
      this.events += messages.length;
      errors.push(...this.schemaErrors(media.schema, messages, `${what} events`));
    } else if (typeof body !== 'string' || body.length === 0) {
      errors.push(`${what}: an empty ${type} body`);
    }
    return errors;
  }
}
