#!/usr/bin/env bash
# The keep-alive figure on loopback: GET /api/runs/{id} of a stored 300 s run
# with wrk at 64 and 256 connections for DURATION seconds each (req/s, p50/p99,
# errors), then the same connection counts from bench/keepalive_clients.py,
# which counts the connections that got answers (wrk does not).
# Usage: bench/keepalive_figure.sh [BUILD_DIR]   (needs wrk and curl; DURATION seconds, default 20)
set -euo pipefail
cd "$(dirname "$0")/.."
EXE="${1:-build}/server/vesseltune"
SECONDS_EACH="${DURATION:-20}"
tmp="$(mktemp -d)"
server_pid=""
cleanup() {
  if [ -n "$server_pid" ]; then kill -TERM "$server_pid" 2>/dev/null || true; wait "$server_pid" 2>/dev/null || true; fi
  rm -rf "$tmp"
}
trap cleanup EXIT
"$EXE" serve --host 127.0.0.1 --port 0 --db "$tmp/bench.db" --access-log off >"$tmp/stdout" 2>"$tmp/stderr" &
server_pid=$!
for _ in $(seq 100); do grep -q "listening on" "$tmp/stdout" 2>/dev/null && break; sleep 0.1; done
base="$(sed -n 's/^listening on //p' "$tmp/stdout")"
port="${base##*:}"
id="$(curl -sf -X POST "$base/api/runs" -H 'Content-Type: application/json' \
  -d '{"scenario":"paper-case1","controller":"pid"}' | sed -n 's/.*"id":\([0-9]*\).*/\1/p')"
echo "server $base (default options), run $id; $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
for c in 64 256; do
  echo "== wrk -t2 -c$c -d${SECONDS_EACH}s GET /api/runs/$id (load $(cut -d' ' -f1 /proc/loadavg))"
  wrk -t2 -c"$c" -d"${SECONDS_EACH}s" --latency "$base/api/runs/$id" | sed -n '/Latency Distribution/,$p'
  echo "== bench/keepalive_clients.py $c connections, ${SECONDS_EACH} s"
  python3 bench/keepalive_clients.py "$port" "/api/runs/$id" "$c" "$SECONDS_EACH"
done
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
