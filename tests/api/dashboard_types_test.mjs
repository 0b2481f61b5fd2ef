// The dashboard held to docs/openapi.yaml: web/js/api-schema.d.ts must be what
// openapi-typescript makes of the schema (else it is stale), and `tsc --noEmit`
// with checkJs over web/js (web/tsconfig.json) must find 0 errors: the API
// module's functions return the generated types, so a page reading a field the
// schema does not have fails here. It first proves that: with Run.itae_sum
// renamed in a copy of the schema, the same check of a copy of web/js must fail.
// Usage: node dashboard_types_test.mjs SOURCE_DIR
import { execFileSync, spawnSync } from 'node:child_process';
import { cpSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = process.argv[2];
const bin = path.join(path.dirname(fileURLToPath(import.meta.url)), 'node_modules', '.bin');
const openapi = path.join(root, 'docs', 'openapi.yaml');

function generate(schemaPath, outPath) {
  execFileSync(path.join(bin, 'openapi-typescript'), [schemaPath, '-o', outPath], { stdio: 'pipe' });
}

function tsc(webDir) {
  const run = spawnSync(path.join(bin, 'tsc'), ['-p', path.join(webDir, 'tsconfig.json')], { encoding: 'utf8' });
  const errors = (run.stdout.match(/error TS\d+/g) || []).length;
  return { status: run.status, errors, output: run.stdout + run.stderr };
}

const work = mkdtempSync(path.join(os.tmpdir(), 'vesseltune-types-'));
let failed = false;
try {
  generate(openapi, path.join(work, 'api-schema.d.ts'));
  const fresh = readFileSync(path.join(work, 'api-schema.d.ts'), 'utf8');
  const committed = readFileSync(path.join(root, 'web', 'js', 'api-schema.d.ts'), 'utf8');
  if (fresh !== committed) {
    console.log('web/js/api-schema.d.ts is stale: cd web && ../tests/api/node_modules/.bin/openapi-typescript ../docs/openapi.yaml -o js/api-schema.d.ts');
    failed = true;
  } else {
    console.log('web/js/api-schema.d.ts is what openapi-typescript makes of docs/openapi.yaml');
  }

  // The self-check: a renamed field must break the build.
  const copy = path.join(work, 'web');
  cpSync(path.join(root, 'web', 'js'), path.join(copy, 'js'), { recursive: true });
  cpSync(path.join(root, 'web', 'tsconfig.json'), path.join(copy, 'tsconfig.json'));
  const renamed = readFileSync(openapi, 'utf8').replaceAll('itae_sum', 'itae_total');
  writeFileSync(path.join(work, 'renamed.yaml'), renamed);
  generate(path.join(work, 'renamed.yaml'), path.join(copy, 'js', 'api-schema.d.ts'));
  const mutant = tsc(copy);
  console.log(`self-check: with itae_sum renamed in the schema, tsc finds ${mutant.errors} errors`);
  if (mutant.status === 0 || mutant.errors === 0) failed = true;

  const real = tsc(path.join(root, 'web'));
  if (real.errors > 0 || real.status !== 0) console.log(real.output);
  console.log(`tsc --noEmit (checkJs) over web/js: ${real.errors} errors`);
  if (real.status !== 0) failed = true;
} finally {
  rmSync(work, { recursive: true, force: true });
}
process.exit(failed ? 1 : 0);
