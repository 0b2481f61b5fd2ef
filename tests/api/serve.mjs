// A `vesseltune serve` child on a free loopback port with a fresh database in
// a temp folder, and a request helper over node:http (any header can be set,
// Host and Origin included, and nothing is retried or rewritten).
import { spawn } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import http from 'node:http';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';

export async function startServer(exe, args = [], dir = null) {
  const folder = dir || mkdtempSync(path.join(os.tmpdir(), 'vesseltune-api-'));
  const child = spawn(exe, ['serve', '--host', '127.0.0.1', '--port', '0', '--db', path.join(folder, 'api.db'),
    '--access-log', 'off', ...args], { stdio: ['ignore', 'pipe', 'inherit'] });
  const line = await new Promise((resolve, reject) => {
    let out = '';
    child.stdout.on('data', (chunk) => {
      out += chunk;
      if (out.includes('\n')) resolve(out.split('\n')[0]);
    });
    child.on('exit', (code) => reject(new Error(`vesseltune serve exited ${code} before listening`)));
  });
  const m = /listening on http:\/\/[^:]+:(\d+)/.exec(line);
  if (!m) throw new Error(`the server did not start: ${line}`);
  return {
    port: Number(m[1]),
    folder,
    /** SIGTERM and wait; the folder (the database) stays unless remove is set. */
    async stop(remove = true) {
      if (child.exitCode === null) {
        const done = new Promise((resolve) => child.on('exit', resolve));
        child.kill('SIGTERM');
        await done;
      }
      if (remove && !dir) rmSync(folder, { recursive: true, force: true });
    },
  };
}

/** One request; resolves {status, headers (lower-case), body (text)}. */
export function request(port, method, pathAndQuery, { body, headers = {}, timeoutMs = 300000 } = {}) {
  return new Promise((resolve, reject) => {
    const text = body === undefined ? undefined : typeof body === 'string' ? body : JSON.stringify(body);
    const all = { Connection: 'close', ...headers };
    if (text !== undefined && !Object.keys(all).some((k) => k.toLowerCase() === 'content-type')) {
      all['Content-Type'] = 'application/json';
    }
    if (text !== undefined) all['Content-Length'] = Buffer.byteLength(text);
    const req = http.request({ host: '127.0.0.1', port, method, path: pathAndQuery, headers: all, timeout: timeoutMs }, (res) => {
      let data = '';
      res.setEncoding('utf8');
      res.on('data', (c) => { data += c; });
      res.on('end', () => resolve({ status: res.statusCode, headers: res.headers, body: data }));
    });
    req.on('timeout', () => req.destroy(new Error(`${method} ${pathAndQuery}: timed out`)));
    req.on('error', reject);
    if (text !== undefined) req.write(text);
    req.end();
  });
}

/** Exact bytes on a socket (for what node:http would not send); parses the answer. */
export function rawRequest(port, bytes) {
  return new Promise((resolve, reject) => {
    const sock = net.connect(port, '127.0.0.1');
    let data = Buffer.alloc(0);
    sock.on('connect', () => sock.write(bytes));
    sock.on('data', (c) => { data = Buffer.concat([data, c]); });
    sock.on('error', reject);
    sock.on('close', () => {
      const text = data.toString('utf8');
      const end = text.indexOf('\r\n\r\n');
      if (!text.startsWith('HTTP/1.1 ') || end < 0) return reject(new Error(`not an HTTP answer: ${text.slice(0, 200)}`));
      const lines = text.slice(0, end).split('\r\n');
      const headers = {};
      for (const l of lines.slice(1)) {
        const c = l.indexOf(':');
        headers[l.slice(0, c).trim().toLowerCase()] = l.slice(c + 1).trim();
      }
      resolve({ status: Number(lines[0].slice(9, 12)), headers, body: text.slice(end + 4) });
    });
  });
}

/**
 * A GET whose answer is followed as it streams: resolves once the status and
 * headers are in, with `done`, a promise of the whole answer when it ends.
 */
export function openStream(port, pathAndQuery) {
  return new Promise((resolve, reject) => {
    const req = http.get({ host: '127.0.0.1', port, path: pathAndQuery, headers: { Connection: 'close' } }, (res) => {
      let data = '';
      res.setEncoding('utf8');
      const done = new Promise((end) => {
        res.on('data', (c) => { data += c; });
        res.on('end', () => end({ status: res.statusCode, headers: res.headers, body: data }));
      });
      resolve({ status: res.statusCode, done });
    });
    req.on('error', reject);
  });
}
