#!/bin/bash
# bench/read_cpu.sh EXE DB [RUN_ID]: what one read request costs the server, in
# figures a loaded machine does not inflate, for GET /api/health,
# GET /api/runs/RUN_ID (default 60) and GET /api/runs?limit=50:
#   cpu: the server's CPU time (perf stat task-clock: waiting for a core does
#        not count) over READ_CPU_SECONDS (5) s of wrk on 4 keep-alive
#        connections, divided by the requests wrk completed;
#   Ir:  the server's instructions per request on a worker thread (callgrind,
#        counting inside ConnectionServer::Serve only: one request's parse,
#        handler and answer, not the epoll waiting room), READ_IR_REQUESTS (200)
#        requests over one keep-alive connection, unless READ_IR=0.
# DB must hold RUN_ID (e.g. runs POSTed by the same binary; bench/http_bench.sh
# seeds 60). Compare two binaries on the same machine one after the other.
set -euo pipefail
EXE=$1; DB=$2; ID=${3:-60}
SECONDS_EACH=${READ_CPU_SECONDS:-5}
IR_REQUESTS=${READ_IR_REQUESTS:-200}
PATHS=(/api/health "/api/runs/$ID" "/api/runs?limit=50")
pid=""
cleanup() { if [ -n "$pid" ]; then kill "$pid" 2>/dev/null || true; wait "$pid" 2>/dev/null || true; fi; }
trap cleanup EXIT

start() {  # start [wrapper...]: the server on a free port; sets pid and B
  "$@" "$EXE" serve --host 127.0.0.1 --port 0 --db "$DB" --access-log off --threads 8 >"$DB.srv" 2>&1 &
  pid=$!
  for _ in $(seq 600); do grep -q "listening on" "$DB.srv" && break; sleep 0.1; done
  B=$(sed -n 's/.*listening on //p' "$DB.srv")
  [ -n "$B" ] || { echo "server did not start" >&2; cat "$DB.srv" >&2; exit 1; }
}

echo "load $(cut -d' ' -f1-3 /proc/loadavg)"
start
for path in "${PATHS[@]}"; do
  curl -sf "$B$path" -o /dev/null || { echo "GET $path failed" >&2; exit 1; }
  wrk -t1 -c4 -d1s "$B$path" >/dev/null  # warm up
  perf stat -e task-clock -x, -p "$pid" -o "$DB.stat" -- wrk -t1 -c4 -d"${SECONDS_EACH}s" "$B$path" >"$DB.wrk"
  ms=$(grep task-clock "$DB.stat" | cut -d, -f1)
  n=$(sed -n 's/^ *\([0-9]*\) requests in.*/\1/p' "$DB.wrk")
  bytes=$(curl -s "$B$path" | wc -c)
  echo "cpu $path: $(awk -v t="$ms" -v n="$n" 'BEGIN{printf "%.1f", 1000 * t / n}') us server CPU per request ($n requests, $bytes body bytes)"
done
cleanup; pid=""

[ "${READ_IR:-1}" = 0 ] && exit 0
out="$DB.callgrind"
rm -f "$out"*
start valgrind --tool=callgrind --collect-atstart=no "--toggle-collect=vt::ConnectionServer::Serve*" --callgrind-out-file="$out"
for path in "${PATHS[@]}"; do
  python3 - "$B$path" 20 <<'PY'  # warm up (statements prepared, connection opened)
import http.client, sys, urllib.parse
u = urllib.parse.urlsplit(sys.argv[1]); c = http.client.HTTPConnection(u.hostname, u.port)
for _ in range(int(sys.argv[2])):
    c.request("GET", u.path + ("?" + u.query if u.query else "")); r = c.getresponse(); r.read(); assert r.status == 200
PY
  callgrind_control -z "$pid" >/dev/null 2>&1
  python3 - "$B$path" "$IR_REQUESTS" <<'PY'
import http.client, sys, urllib.parse
u = urllib.parse.urlsplit(sys.argv[1]); c = http.client.HTTPConnection(u.hostname, u.port)
for _ in range(int(sys.argv[2])):
    c.request("GET", u.path + ("?" + u.query if u.query else "")); r = c.getresponse(); r.read(); assert r.status == 200
PY
  callgrind_control -d "$pid" >/dev/null 2>&1
  sleep 0.5
  last=$(ls -t "$out"* | head -1)
  ir=$(sed -n 's/^summary: *\([0-9]*\).*/\1/p;s/^totals: *\([0-9]*\).*/\1/p' "$last" | head -1)
  echo "Ir  $path: $(awk -v i="$ir" -v n="$IR_REQUESTS" 'BEGIN{printf "%.0f", i / n}') instructions per request (callgrind, $IR_REQUESTS requests)"
done
