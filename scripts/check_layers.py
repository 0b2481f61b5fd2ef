#!/usr/bin/env python3
"""Checks every #include "..." in the layered folders against the allowed-edges
table in docs/architecture.md (section "Allowed includes").

A file's layer is the longest folder of the table that holds it; an include
resolves against the including file's folder first, then the repository root,
and its layer is found the same way. A file may include its own layer and the
layers its row names; anything else is an error. In server/ every include is
written from the repository root ("server/codec/json_io.h"), so that it reads
the same wherever it stands.

The same document walks through the code by file and function name: every
file it names in backticks must exist, and a function named right after its
file ("`server/http/admission.cpp`: `AdmitRequest`") must occur in that file,
so that the walk-through cannot quietly go stale (--no-references skips this,
for a planted tree that holds only the table).

Exits 1 with one line per offending include or reference.

Usage: check_layers.py [--root DIR] [--table FILE] [--no-references]
"""
import argparse
import pathlib
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)
ROW = re.compile(r"^\|\s*`([^`]+)`\s*\|(.*)\|\s*$")
SOURCE_SUFFIXES = {".h", ".hpp", ".cpp", ".cc", ".in"}


def read_table(path):
    """{folder: set of folders it may include}, from the section's table rows."""
    allowed = {}
    in_section = False
    for line in path.read_text(encoding="utf-8").splitlines():
        if line.startswith("#"):
            in_section = line.lstrip("#").strip().lower() == "allowed includes"
            continue
        m = ROW.match(line) if in_section else None
        if m:
            allowed[m.group(1).strip("/")] = set(re.findall(r"`([^`]+)`", m.group(2)))
    if not allowed:
        raise SystemExit(f"{path}: no table under a heading 'Allowed includes'")
    for folder, targets in allowed.items():
        unknown = targets - allowed.keys()
        if unknown:
            raise SystemExit(f"{path}: row {folder} names folders without a row: {', '.join(sorted(unknown))}")
    return allowed


def layer_of(rel, layers):
    """The longest folder of the table that holds `rel` (a path from the root), or None."""
    best = None
    for folder in layers:
        if rel == folder or rel.startswith(folder + "/"):
            if best is None or len(folder) > len(best):
                best = folder
    return best


def check(root, table):
    allowed = read_table(table)
    errors = []
    tops = sorted({folder.split("/")[0] for folder in allowed})
    for top in tops:
        for path in sorted((root / top).rglob("*")):
            if path.suffix not in SOURCE_SUFFIXES or not path.is_file():
                continue
            rel = path.relative_to(root).as_posix()
            layer = layer_of(rel, allowed)
            if layer is None:
                continue
            text = path.read_text(encoding="utf-8", errors="replace")
            for m in INCLUDE.finditer(text):
                written = m.group(1)
                line = text.count("\n", 0, m.start()) + 1
                where = f"{rel}:{line}"
                local = (path.parent / written).resolve()
                if local.is_file() and local.is_relative_to(root.resolve()):
                    target = local.relative_to(root.resolve()).as_posix()
                else:
                    target = pathlib.PurePosixPath(written).as_posix()
                if rel.startswith("server/") and target != written:
                    errors.append(f'{where}: write the include from the repository root: "{target}"')
                    continue
                target_layer = layer_of(target, allowed)
                if target_layer is None:
                    if not (root / target).is_file() and not target.startswith(tuple(t + "/" for t in tops)):
                        continue  # not a header of this repository (a system or generated one elsewhere)
                    errors.append(f"{where}: includes {written}, which lies in no folder of the table")
                    continue
                if target_layer != layer and target_layer not in allowed[layer]:
                    may = ", ".join(sorted(allowed[layer])) or "nothing outside itself"
                    errors.append(f"{where}: {layer} may not include {written} ({target_layer}); it may include: {may}")
    return errors


FILE_REF = re.compile(r"`((?:engine|tuning|db|server|web|scripts|tests|docs|bench)/[\w./-]+\.(?:cpp|h|py|js|md))`")
SYMBOL_AFTER = re.compile(r":? `([A-Z]\w+)`")


def check_references(root, table):
    """Files the document names that do not exist, and functions not in the file named before them."""
    errors = []
    for number, line in enumerate(table.read_text(encoding="utf-8").splitlines(), 1):
        for m in FILE_REF.finditer(line):
            rel = m.group(1)
            where = f"{table.name}:{number}"
            path = root / rel
            if not path.is_file():
                errors.append(f"{where}: names {rel}, which does not exist")
                continue
            symbol = SYMBOL_AFTER.match(line, m.end())
            if symbol and symbol.group(1) not in path.read_text(encoding="utf-8", errors="replace"):
                errors.append(f"{where}: names {symbol.group(1)} in {rel}, which does not hold it")
    return errors


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", default=pathlib.Path(__file__).resolve().parent.parent, type=pathlib.Path)
    parser.add_argument("--table", type=pathlib.Path, help="default: ROOT/docs/architecture.md")
    parser.add_argument("--no-references", action="store_true", help="check the includes only")
    args = parser.parse_args()
    root = args.root.resolve()
    table = args.table or root / "docs" / "architecture.md"
    errors = check(root, table)
    if not args.no_references:
        errors += check_references(root, table)
    for e in errors:
        print(e, file=sys.stderr)
    if errors:
        print(f"layering: {len(errors)} forbidden include(s) or stale reference(s); the allowed edges are in "
              "docs/architecture.md", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
