// The dashboard's CSV export (web/js/csv.js) without a browser: text cells a
// spreadsheet would run as a formula (=, +, -, @, tab, CR first) come out
// neutralised by a leading single quote inside a quoted cell, numbers stay
// numbers, and every cell reads back as RFC 4180 text.
//
//   node tests/web/csv.test.mjs WEB_DIR
import assert from 'node:assert/strict';
import path from 'node:path';
import { test } from 'node:test';
import { pathToFileURL } from 'node:url';

const webDir = process.argv[2] || path.join(path.dirname(new URL(import.meta.url).pathname), '../../web');
const { toCsv } = await import(pathToFileURL(path.join(webDir, 'js/csv.js')).href);

/** RFC 4180 records of `text` (quoted cells may hold commas, quotes, newlines). */
function parseCsv(text) {
  const rows = [];
  let row = [];
  let cell = '';
  let quoted = false;
  for (let i = 0; i < text.length; i += 1) {
    const c = text[i];
    if (quoted) {
      if (c === '"' && text[i + 1] === '"') { cell += '"'; i += 1; } else if (c === '"') quoted = false; else cell += c;
    } else if (c === '"') quoted = true;
    else if (c === ',') { row.push(cell); cell = ''; } else if (c === '\n') { row.push(cell); rows.push(row); row = []; cell = ''; } else cell += c;
  }
  return rows;
}

const HOSTILE = ["+cmd|' /C calc'!A0", '=1+2', '-2+3+cmd|x', '@SUM(A1:A2)', '\t=1', '\r=1', '=HYPERLINK("http://x")'];

test('a run label and a tag that are formulas reach the file neutralised', () => {
  const csv = toCsv(['id', 'label', 'tags'], [[1, "+cmd|' /C calc'!A0", '=1+2']]);
  assert.equal(csv, `id,label,tags\n1,"'+cmd|' /C calc'!A0","'=1+2"\n`);
});

test('every formula start is neutralised and reads back as the text behind one quote', () => {
  const rows = parseCsv(toCsv(HOSTILE, [HOSTILE]));
  assert.equal(rows.length, 2);
  for (const r of rows) {
    assert.deepEqual(r, HOSTILE.map((s) => `'${s}`));
    for (const c of r) assert.doesNotMatch(c, /^[=+\-@\t\r]/);
  }
});

test('numbers stay numbers, negative ones and numeric text included', () => {
  const csv = toCsv(['itae', 'x', 'y', 'z'], [[-1.5, '-1.5', '+2e-3', 0], [NaN, null, undefined, -0.25]]);
  assert.equal(csv, 'itae,x,y,z\n-1.5,-1.5,+2e-3,0\n,,,-0.25\n');
});

test('ordinary text is unchanged, quoting only where RFC 4180 needs it', () => {
  const csv = toCsv(['label'], [['plain'], ['a,b'], ['say "hi"'], ['two\nlines'], ['x-1'], ['1-2']]);
  assert.deepEqual(parseCsv(csv).slice(1).map((r) => r[0]), ['plain', 'a,b', 'say "hi"', 'two\nlines', 'x-1', '1-2']);
  assert.ok(csv.includes('\nplain\n'));
});
