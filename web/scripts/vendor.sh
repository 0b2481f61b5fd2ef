#!/usr/bin/env bash
# Copies the pinned uPlot build (web/package-lock.json) from node_modules into
# web/vendor/, the folder the dashboard loads it from. vendor/ is git-ignored:
# scripts/setup runs `npm ci` and then this script on a fresh machine.
set -euo pipefail
cd "$(dirname "$0")/.."
src=node_modules/uplot/dist
if [ ! -f "$src/uPlot.iife.min.js" ]; then
  echo "web/scripts/vendor.sh: $src/uPlot.iife.min.js missing: run 'npm ci' in web/ first" >&2
  exit 1
fi
mkdir -p vendor
# The minified build (22 kB gzip against 42 kB for the unminified ES module);
# it defines the global `uPlot` that js/plots.js reads.
rm -f vendor/uPlot.esm.js
cp "$src/uPlot.iife.min.js" vendor/uPlot.iife.min.js
cp "$src/uPlot.min.css" vendor/uPlot.min.css
cp node_modules/uplot/LICENSE vendor/uPlot.LICENSE
echo "web/scripts/vendor.sh: uPlot $(node -p "require('./node_modules/uplot/package.json').version") -> web/vendor/"
# The reproduction notes the ITAE tables link to ("why our numbers differ from
# the paper's"), served beside uPlot so the link works from the dashboard.
mkdir -p vendor/docs
cp ../docs/reproduction.md vendor/docs/reproduction.md
