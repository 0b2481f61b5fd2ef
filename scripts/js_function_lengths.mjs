// Prints "LINES\tFILE:LINE\tNAME" for every function, method and arrow
// function with a body in the JavaScript files below the given folders (lines
// from the first line of the function to its closing brace, both included).
// Parsed with TypeScript's own parser (tests/api/node_modules, installed by
// scripts/setup), which ctags' JavaScript parser cannot replace: it reports
// no end line. Used by scripts/longest_functions.
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const ts = createRequire(path.join(root, 'tests', 'api', 'package.json'))('typescript');

function* jsFiles(dir) {
  for (const name of readdirSync(dir).sort()) {
    const full = path.join(dir, name);
    if (name === 'node_modules' || name === 'vendor') continue;
    if (statSync(full).isDirectory()) yield* jsFiles(full);
    else if (/\.(m?js)$/.test(name)) yield full;
  }
}

function nameOf(node) {
  if (node.name && ts.isIdentifier(node.name)) return node.name.text;
  if (node.name) return node.name.getText();
  const parent = node.parent;
  if (parent && ts.isVariableDeclaration(parent) && ts.isIdentifier(parent.name)) return parent.name.text;
  if (parent && ts.isPropertyAssignment(parent)) return parent.name.getText();
  return '(anonymous)';
}

for (const dir of process.argv.slice(2)) {
  for (const file of jsFiles(dir)) {
    const text = readFileSync(file, 'utf8');
    const source = ts.createSourceFile(file, text, ts.ScriptTarget.Latest, true, ts.ScriptKind.JS);
    const visit = (node) => {
      if (ts.isFunctionLike(node) && node.body && ts.isBlock(node.body)) {
        const first = source.getLineAndCharacterOfPosition(node.getStart(source)).line + 1;
        const last = source.getLineAndCharacterOfPosition(node.getEnd()).line + 1;
        console.log(`${last - first + 1}\t${path.relative(process.cwd(), file)}:${first}\t${nameOf(node)}`);
      }
      ts.forEachChild(node, visit);
    };
    visit(source);
  }
}
