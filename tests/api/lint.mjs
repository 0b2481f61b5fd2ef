// `redocly lint` of docs/openapi.yaml with the recommended rules
// (tests/api/redocly.yaml) that fails on warnings too, not only on errors.
// Usage: node lint.mjs PATH/TO/docs/openapi.yaml
import { spawnSync } from 'node:child_process';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const redocly = path.join(here, 'node_modules', '.bin', 'redocly');
const run = spawnSync(redocly, ['lint', process.argv[2], '--config', path.join(here, 'redocly.yaml'), '--format', 'json'],
  { encoding: 'utf8' });
let report;
try {
  report = JSON.parse(run.stdout);
} catch {
  console.error(run.stdout, run.stderr);
  process.exit(2);
}
for (const p of report.problems) {
  const where = (p.location || []).map((l) => l.pointer).join(', ');
  console.log(`${p.severity} ${p.ruleId}: ${p.message} (${where})`);
}
const { errors, warnings } = report.totals;
console.log(`redocly ${report.version} lint (recommended): ${errors} errors, ${warnings} warnings`);
process.exit(errors === 0 && warnings === 0 ? 0 : 1);
