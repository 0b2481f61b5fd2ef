# Sourced by the bench scripts: `start_bench_server EXE THREADS` starts
# `vesseltune serve` on a free loopback port with a fresh database in a
# temporary folder, and sets:
#   tmp          the folder (bench.db, the server's stdout and stderr)
#   server_pid   the server's process
#   base         its origin, http://127.0.0.1:PORT
# On exit the server is stopped (SIGTERM, then waited for), the processes in
# $extra_pids are killed, and the folder is removed.
tmp="$(mktemp -d)"
server_pid=""
extra_pids=""
bench_cleanup() {
  local pid
  for pid in $extra_pids; do kill "$pid" 2>/dev/null || true; done
  if [ -n "$server_pid" ]; then kill -TERM "$server_pid" 2>/dev/null || true; wait "$server_pid" 2>/dev/null || true; fi
  rm -rf "$tmp"
}
trap bench_cleanup EXIT

start_bench_server() {
  "$1" serve --host 127.0.0.1 --port 0 --db "$tmp/bench.db" --threads "$2" \
    --access-log off >"$tmp/stdout" 2>"$tmp/stderr" &
  server_pid=$!
  for _ in $(seq 100); do grep -q "listening on" "$tmp/stdout" 2>/dev/null && break; sleep 0.1; done
  base="$(sed -n 's/^listening on //p' "$tmp/stdout")"
  [ -n "$base" ] || { echo "server did not start" >&2; cat "$tmp/stderr" >&2; exit 1; }
}
