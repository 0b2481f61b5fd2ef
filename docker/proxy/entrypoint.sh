#!/bin/sh
# The proxy's entrypoint: nginx, reloaded when the server's address changes.
# nginx resolves `server` once, when it reads its config, but a restarted
# server container (a crash, a kill -9, restart: unless-stopped) can come back
# on another address of the compose network (podman's CNI hands out the next
# free one), and nginx would keep sending to the old one. A reload re-reads
# the config and so resolves the name again; unlike a `resolver` with a
# variable in proxy_pass, it keeps the upstream keep-alive pool.
set -eu
upstream="${VESSELTUNE_UPSTREAM_HOST:-server}"

address() {
  # getent prints "ADDRESS NAME..."; nothing while the name does not resolve.
  set -- $(getent hosts "$upstream" || true)
  echo "${1:-}"
}

nginx -e stderr -g 'daemon off;' &
pid=$!
trap 'kill -TERM "$pid" 2>/dev/null || true' TERM INT
trap 'kill -QUIT "$pid" 2>/dev/null || true' QUIT
last="$(address)"
while kill -0 "$pid" 2>/dev/null; do
  sleep 2
  now="$(address)"
  if [ -n "$now" ] && [ "$now" != "$last" ]; then
    echo "proxy: $upstream is now at $now (was ${last:-unresolved}); reloading nginx" >&2
    nginx -e stderr -s reload || true
    last="$now"
  fi
done
wait "$pid"
