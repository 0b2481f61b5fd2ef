// The response validator for harnesses in any language (a fuzzer's 4xx checks,
// a script): reads answers as JSON lines on stdin,
// {"method", "path", "status", "headers": {lower-case name: value}, "body"}
// (or "body_base64" when Content-Encoding is set), and prints each violation
// of docs/openapi.yaml and the count. Exit 0 when there is none.
// Usage: node validate_cli.mjs PATH/TO/docs/openapi.yaml < answers.jsonl
import { readFileSync } from 'node:fs';
import { Contract } from './contract.mjs';

const contract = new Contract(process.argv[2]);
const violations = [];
for (const line of readFileSync(0, 'utf8').split('\n')) {
  if (line.trim()) violations.push(...contract.checkRecorded(JSON.parse(line)));
}
for (const v of violations) console.log(`VIOLATION ${v}`);
console.log(`validated ${contract.validated} responses: ${violations.length} violations`);
process.exit(violations.length === 0 ? 0 : 1);
