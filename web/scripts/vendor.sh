#!/usr/bin/env bash
# Copies the pinned uPlot build (web/package-lock.json) from node_modules into
# web/vendor/, the folder the dashboard loads it from. vendor/ is git-ignored:
# scripts/setup runs `npm ci` and then this script on a fresh machine.
set -euo pipefail
cd "$(dirname "$0")/.."
src=node_modules/uplot/dist
if [ ! -f "$src/uPlot.esm.js" ]; then
  echo "web/scripts/vendor.sh: $src/uPlot.esm.js missing: run 'npm ci' in web/ first" >&2
  exit 1
fi
mkdir -p vendor
cp "$src/uPlot.esm.js" vendor/uPlot.esm.js
cp "$src/uPlot.min.css" vendor/uPlot.min.css
cp node_modules/uplot/LICENSE vendor/uPlot.LICENSE
echo "web/scripts/vendor.sh: uPlot $(node -p "require('./node_modules/uplot/package.json').version") -> web/vendor/"
