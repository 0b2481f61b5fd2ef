#!/usr/bin/env bash
# The write figure: POST /api/runs (tlc, paper-case1, T = 300 s: 30,001 samples
# x 41 channels stored, lossless) at 2, 16 and 64 connections, SECONDS (20) s
# each, with wrk on loopback against a fresh database. Per level it prints:
#   runs/s       runs stored (the server's vesseltune_runs_stored) / SECONDS
#   errors       wrk's non-2xx responses + socket errors (connect, read, write, timeout)
#   wal_max      the -wal file's largest size, sampled every 5 ms
#   cpu_ms/run   the server process's user + sys CPU (/proc/PID/stat) per run
#                stored: waiting for a core does not inflate it, so it holds on
#                a loaded machine where runs/s does not
#   p50, p99     wrk's latency
# and the bound the WAL is held to (wal_limit + 2 x batch, docs/storage.md).
# Usage: bench/write_figure.sh [BUILD_DIR]    (default build; needs wrk, curl, python3)
#   SECONDS_EACH=20 CONNECTIONS="2 16 64" SERVER_THREADS=80 bench/write_figure.sh build
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${1:-build}"
EXE="$BUILD_DIR/server/vesseltune"
SECONDS_EACH="${SECONDS_EACH:-20}"
CONNECTIONS="${CONNECTIONS:-2 16 64}"
THREADS="${SERVER_THREADS:-80}"   # more than the 64 connections
[ -x "$EXE" ] || { echo "no $EXE (cmake --build $BUILD_DIR --target vesseltune)" >&2; exit 2; }

. bench/bench_server.sh
start_bench_server "$EXE" "$THREADS"
load() { cut -d' ' -f1-3 /proc/loadavg; }
cpu_ticks() { awk '{print $14 + $15}' "/proc/$server_pid/stat"; }
stored() { curl -sf "$base/metrics" | sed -n 's/^vesseltune_runs_stored //p'; }

curl -sf "$base/api/controllers/tlc" >/dev/null || { echo "the server has no tlc controller" >&2; exit 1; }
body='{"scenario":"paper-case1","controller":"tlc"}'
cat >"$tmp/post.lua" <<LUA
wrk.method = "POST"
wrk.body = '$body'
wrk.headers["Content-Type"] = "application/json"
LUA
# Warm-up: the first runs pay for the threads' record pools and the file's first pages.
for _ in 1 2 3; do curl -sf -X POST "$base/api/runs" -H 'Content-Type: application/json' -d "$body" >/dev/null; done

hz="$(getconf CLK_TCK)"
echo "vesseltune $("$EXE" --version 2>/dev/null | head -1); $(nproc) cores; server $THREADS threads; ${SECONDS_EACH} s per level"
echo "start: $(date -u +%H:%M:%S) UTC, load $(load)"
printf '%-12s %8s %7s %13s %11s %8s %8s  %s\n' connections runs/s errors wal_max_bytes cpu_ms/run p50 p99 load
for c in $CONNECTIONS; do
  : >"$tmp/wal_max"
  python3 - "$tmp/bench.db-wal" "$tmp/wal_max" <<'PY' &
import os, sys, time
path, out, top = sys.argv[1], sys.argv[2], 0
while True:
    try:
        top = max(top, os.stat(path).st_size)
    except FileNotFoundError:
        pass
    with open(out + ".tmp", "w") as f:
        f.write(str(top))
    os.replace(out + ".tmp", out)
    time.sleep(0.005)
PY
  sampler_pid=$!
  extra_pids="$sampler_pid"
  before="$(stored)"; ticks0="$(cpu_ticks)"; load_at="$(load)"
  wrk -t2 -c"$c" -d"${SECONDS_EACH}s" --timeout 60s --latency -s "$tmp/post.lua" "$base/api/runs" >"$tmp/wrk_$c.txt"
  ticks1="$(cpu_ticks)"; after="$(stored)"
  kill "$sampler_pid"; wait "$sampler_pid" 2>/dev/null || true; extra_pids=""
  n=$((after - before))
  errors="$(awk '/Non-2xx or 3xx responses:/ {e += $NF} /Socket errors:/ {for (i = 1; i <= NF; i++) if ($i ~ /^[0-9]+,?$/) e += $i} END {print e + 0}' "$tmp/wrk_$c.txt")"
  p50="$(awk '$1 == "50%" {print $2}' "$tmp/wrk_$c.txt")"
  p99="$(awk '$1 == "99%" {print $2}' "$tmp/wrk_$c.txt")"
  printf '%-12s %8s %7s %13s %11s %8s %8s  %s\n' "$c" \
    "$(awk -v n="$n" -v s="$SECONDS_EACH" 'BEGIN { printf "%.1f", n / s }')" "$errors" "$(cat "$tmp/wal_max")" \
    "$(awk -v t=$((ticks1 - ticks0)) -v hz="$hz" -v n="$n" 'BEGIN { printf "%.1f", n ? 1000 * t / hz / n : 0 }')" \
    "${p50:-?}" "${p99:-?}" "$load_at"
done
echo "WAL bound: wal_limit 64 MiB + 2 x batch 16 MiB = $(( (64 + 32) << 20 )) bytes (the server's defaults)"
echo "database: $(du -sh "$tmp/bench.db" | cut -f1), $(stored) runs; end: $(date -u +%H:%M:%S) UTC, load $(load)"
