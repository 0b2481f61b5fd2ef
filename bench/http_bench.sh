#!/usr/bin/env bash
# HTTP API figures (throughput and latency of the API routes), on loopback only, each wrk run bounded in time:
#   1. GET /api/health, GET /api/runs/{id}, GET /api/runs?limit=50: 64 connections, GET_SECONDS (20) s each,
#      one after the other in the same run (the ratio to health is the figure)
#   2. POST /api/runs, 300 s paper-case1 run (tlc when registered), at 2, 16 and 64 connections,
#      POST_SECONDS (20) s each: runs/s, errors, the -wal file's largest size (sampled every 10 ms)
#   3. GET /api/runs/{id}/series?max_points=2000, all channels: latency
# Usage: bench/http_bench.sh [BUILD_DIR]   (default build; needs wrk and curl)
#   GET_ONLY=1: part 1 only (the read figures; seeds with the same 60 runs)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${1:-build}"
EXE="$BUILD_DIR/server/vesseltune"
GET_SECONDS="${GET_SECONDS:-20}"
POST_SECONDS="${POST_SECONDS:-20}"
SERIES_SECONDS="${SERIES_SECONDS:-10}"
THREADS="${SERVER_THREADS:-80}"   # > 64: each keep-alive connection holds one server thread

. bench/bench_server.sh
start_bench_server "$EXE" "$THREADS"
rss() { awk '/VmRSS/ {print $2 " kB"}' "/proc/$server_pid/status"; }
load() { cut -d' ' -f1-3 /proc/loadavg; }

controller=pid
curl -sf "$base/api/controllers/tlc" >/dev/null && controller=tlc
body="{\"scenario\":\"paper-case1\",\"controller\":\"$controller\"}"
echo "server $base, $THREADS threads, controller $controller; machine: $(nproc) cores, load $(load)"

# Seed: 60 runs (a full list page and more); the one read back is the last, a full 300 s run.
short="{\"scenario\":\"paper-case1\",\"controller\":\"$controller\",\"overrides\":{\"T\":10}}"
for _ in $(seq 59); do curl -sf -X POST "$base/api/runs" -H 'Content-Type: application/json' -d "$short" >/dev/null; done
id="$(curl -sf -X POST "$base/api/runs" -H 'Content-Type: application/json' -d "$body" | sed -n 's/.*"id":\([0-9]*\).*/\1/p')"
echo "seeded 60 stored runs; reading run $id (300 s, full record)"

get() {  # get NAME PATH
  echo
  echo "== $1: GET $2, 64 connections, ${GET_SECONDS} s (load $(load))"
  wrk -t2 -c64 -d"${GET_SECONDS}s" --latency "$base$2" | tee "$tmp/get.txt" | sed -n '/Latency Distribution/,$p'
  grep -qE "Non-2xx|Socket errors" "$tmp/get.txt" || echo "errors: none (no Non-2xx responses, no socket errors)"
  sed -n 's/^Requests\/sec: *//p' "$tmp/get.txt" >"$tmp/rps_$1"
}
echo "server RSS before: $(rss)"
get health /api/health
get run "/api/runs/$id"
get list "/api/runs?limit=50"
echo "server RSS after:  $(rss)"
awk -v h="$(cat "$tmp/rps_health")" -v r="$(cat "$tmp/rps_run")" -v l="$(cat "$tmp/rps_list")" \
  'BEGIN { printf "GET /api/runs/{id}: %.0f req/s = %.0f %% of health (%.0f req/s); GET /api/runs?limit=50: %.0f req/s\n", r, 100 * r / h, h, l }'

if [ "${GET_ONLY:-0}" = 1 ]; then echo "load at the end: $(load)"; exit 0; fi

cat >"$tmp/post.lua" <<LUA
wrk.method = "POST"
wrk.body = '$body'
wrk.headers["Content-Type"] = "application/json"
LUA
for c in 2 16 64; do
  echo
  echo "== POST /api/runs ($controller, paper-case1, T = 300 s: 30,001 samples x 41 channels stored), $c connections, ${POST_SECONDS} s (load $(load))"
  before="$(curl -sf "$base/metrics" | sed -n 's/^vesseltune_runs_stored //p')"
  : >"$tmp/wal_sizes"
  ( while :; do stat -c %s "$tmp/bench.db-wal" 2>/dev/null >>"$tmp/wal_sizes" || true; sleep 0.01; done ) &
  sampler=$!
  extra_pids="$sampler"
  wrk -t2 -c"$c" -d"${POST_SECONDS}s" --timeout 30s --latency -s "$tmp/post.lua" "$base/api/runs" | tee "$tmp/post.txt" |
    sed -n '/Latency Distribution/,$p'
  kill "$sampler"; wait "$sampler" 2>/dev/null || true; extra_pids=""
  grep -qE "Non-2xx|Socket errors" "$tmp/post.txt" || echo "errors: none (no Non-2xx responses, no socket errors)"
  after="$(curl -sf "$base/metrics" | sed -n 's/^vesseltune_runs_stored //p')"
  echo "stored $((after - before)) runs: $(awk -v n=$((after - before)) -v s="$POST_SECONDS" 'BEGIN { printf "%.1f", n / s }') runs/s;" \
       "largest -wal file $(sort -n "$tmp/wal_sizes" | tail -1) bytes; database $(du -sh "$tmp/bench.db" | cut -f1)"
done

echo
echo "== GET /api/runs/$id/series?max_points=2000 (all channels), 1 connection, ${SERIES_SECONDS} s"
curl -s -o "$tmp/series.json" -w "one request: %{time_total} s, %{size_download} bytes\n" "$base/api/runs/$id/series?max_points=2000"
wrk -t1 -c1 -d"${SERIES_SECONDS}s" --latency "$base/api/runs/$id/series?max_points=2000" | sed -n '/Latency Distribution/,$p'
echo "load at the end: $(load)"
