#!/usr/bin/env bash
# HTTP API figures (throughput and latency of the API routes), on loopback only, each wrk run bounded in time:
#   1. GET /api/runs/{id}            64 connections, 20 s: req/s, p99, errors, server RSS before/after
#   2. POST /api/runs                300 s paper-case1 run (tlc when registered), 2 connections, 10 s: runs/s
#   3. GET /api/runs/{id}/series?max_points=2000, all channels: latency
# Usage: bench/http_bench.sh [BUILD_DIR]   (default build; needs wrk and curl)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${1:-build}"
EXE="$BUILD_DIR/server/vesseltune"
GET_SECONDS="${GET_SECONDS:-20}"
POST_SECONDS="${POST_SECONDS:-10}"
SERIES_SECONDS="${SERIES_SECONDS:-10}"
THREADS="${SERVER_THREADS:-80}"   # > 64: each keep-alive connection holds one server thread

tmp="$(mktemp -d)"
server_pid=""
cleanup() {
  if [ -n "$server_pid" ]; then kill -TERM "$server_pid" 2>/dev/null || true; wait "$server_pid" 2>/dev/null || true; fi
  rm -rf "$tmp"
}
trap cleanup EXIT

"$EXE" serve --host 127.0.0.1 --port 0 --db "$tmp/bench.db" --threads "$THREADS" \
  --access-log "$tmp/access.log" >"$tmp/stdout" 2>"$tmp/stderr" &
server_pid=$!
for _ in $(seq 100); do grep -q "listening on" "$tmp/stdout" 2>/dev/null && break; sleep 0.1; done
base="$(sed -n 's/^listening on //p' "$tmp/stdout")"
[ -n "$base" ] || { echo "server did not start" >&2; cat "$tmp/stderr" >&2; exit 1; }
rss() { awk '/VmRSS/ {print $2 " kB"}' "/proc/$server_pid/status"; }

controller=pid
curl -sf "$base/api/controllers/tlc" >/dev/null && controller=tlc
body="{\"scenario\":\"paper-case1\",\"controller\":\"$controller\"}"
echo "server $base, $THREADS threads, controller $controller; machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"

# Seed: 20 runs, the one read back is the last.
for _ in $(seq 20); do
  id="$(curl -sf -X POST "$base/api/runs" -H 'Content-Type: application/json' -d "$body" | sed -n 's/.*"id":\([0-9]*\).*/\1/p')"
done
echo "seeded 20 stored runs (300 s, full record); reading run $id"

echo
echo "== 1. GET /api/runs/$id, 64 connections, ${GET_SECONDS} s"
echo "server RSS before: $(rss)"
wrk -t2 -c64 -d"${GET_SECONDS}s" --latency "$base/api/runs/$id" | tee "$tmp/get.txt" | sed -n '/Latency Distribution/,$p'
grep -qE "Non-2xx|Socket errors" "$tmp/get.txt" || echo "errors: none (no Non-2xx responses, no socket errors)"
echo "server RSS after:  $(rss)"
wrk -t2 -c64 -d"${GET_SECONDS}s" --latency "$base/api/runs/$id" >/dev/null
echo "server RSS after a second ${GET_SECONDS} s run: $(rss)"

echo
echo "== 2. POST /api/runs ($controller, paper-case1, T = 300 s, h = 0.01: 30,000 steps, 30,001 samples stored), 2 connections, ${POST_SECONDS} s"
cat >"$tmp/post.lua" <<LUA
wrk.method = "POST"
wrk.body = '$body'
wrk.headers["Content-Type"] = "application/json"
LUA
wrk -t2 -c2 -d"${POST_SECONDS}s" --latency -s "$tmp/post.lua" "$base/api/runs" | sed -n '/Latency Distribution/,$p'
echo "runs stored now: $(curl -sf "$base/metrics" | sed -n 's/^vesseltune_runs_stored //p'), database $(du -sh "$tmp" | cut -f1)"

echo
echo "== 3. GET /api/runs/$id/series?max_points=2000 (all channels), 1 connection, ${SERIES_SECONDS} s"
curl -s -o "$tmp/series.json" -w "one request: %{time_total} s, %{size_download} bytes\n" "$base/api/runs/$id/series?max_points=2000"
wrk -t1 -c1 -d"${SERIES_SECONDS}s" --latency "$base/api/runs/$id/series?max_points=2000" | sed -n '/Latency Distribution/,$p'
echo "load at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
