// Every answer the C++ API tests (server_tests: the in-process server over
// loopback) receive, validated against docs/openapi.yaml: the tests run with
// $VESSELTUNE_RECORD_RESPONSES set, so their client and raw-socket helpers
// (tests/server/http/test_server.cpp) append each answer to a file, which
// contract.mjs then checks one by one. Fails when the tests fail, when
// nothing was recorded, or on any violation.
// Usage: node server_tests_validated.mjs PATH/TO/server_tests PATH/TO/docs/openapi.yaml
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { Contract } from './contract.mjs';

const [serverTests, openapi] = process.argv.slice(2);
const work = mkdtempSync(path.join(os.tmpdir(), 'vesseltune-record-'));
const file = path.join(work, 'responses.jsonl');
try {
  const run = spawnSync(serverTests, [], { env: { ...process.env, VESSELTUNE_RECORD_RESPONSES: file }, encoding: 'utf8' });
  const summary = run.stdout.split('\n').filter((l) => /^\[  (PASSED|FAILED) /.test(l));
  console.log(summary.join('\n'));
  if (run.status !== 0) {
    console.log(run.stdout.slice(-4000), run.stderr.slice(-2000));
    process.exit(1);
  }
  const contract = new Contract(openapi);
  const violations = [];
  let lines = [];
  try { lines = readFileSync(file, 'utf8').split('\n').filter(Boolean); } catch { /* none recorded */ }
  for (const line of lines) violations.push(...contract.checkRecorded(JSON.parse(line)));
  for (const [key, n] of [...contract.statuses.entries()].sort()) console.log(`  ${key}: ${n}`);
  console.log(`validated ${contract.validated} responses of the C++ API tests against docs/openapi.yaml ` +
    `(${contract.outside} static-file answers left out): ${violations.length} violations`);
  for (const v of violations) console.log(`VIOLATION ${v}`);
  process.exit(lines.length > 0 && violations.length === 0 ? 0 : 1);
} finally {
  rmSync(work, { recursive: true, force: true });
}
