#!/bin/bash
# bench/read_cpu.sh EXE DB: the server's CPU time (perf stat task-clock, which
# waiting for a core does not inflate) per request, 200 sequential curl
# requests per path after 20 to warm up. DB must hold a run 60 (e.g. 60 runs
# POSTed by the same binary). Compare two binaries on the same machine at once.
EXE=$1; DB=$2
$EXE serve --host 127.0.0.1 --port 0 --db $DB --access-log off --threads 8 > $DB.srv 2>&1 &
pid=$!
for i in $(seq 100); do grep -q "listening on" $DB.srv && break; sleep 0.1; done
B=$(sed -n 's/.*listening on //p' $DB.srv)
for path in /api/health /api/runs/60 "/api/runs?limit=50"; do
  for i in $(seq 20); do curl -s "$B$path" >/dev/null; done
  perf stat -e task-clock -x, -p $pid -o "$DB.stat" -- bash -c "for i in \$(seq 200); do curl -s '$B$path' >/dev/null; done" 
  ins=$(grep task-clock "$DB.stat" | cut -d, -f1)
  echo "$path $(awk -v t=$ins "BEGIN{printf \"%.3f\", t/200}") ms server CPU per request"
done
kill $pid; wait $pid 2>/dev/null
