#!/usr/bin/env bash
# `nginx -t` on the proxy's config (docker/proxy/nginx.conf) with Debian's
# nginx. The upstream's host name `server` resolves only on the compose
# network, so it is pointed at 127.0.0.1 here: that is the only change
# (scripts/container-test runs `nginx -t` on the file itself inside the proxy).
# Usage: nginx_config_test.sh REPO_ROOT
set -euo pipefail
conf="$(mktemp)"
trap 'rm -f "$conf"' EXIT
grep -q '^    server server:8080;$' "$1/docker/proxy/nginx.conf"
sed 's/^    server server:8080;$/    server 127.0.0.1:8080;/' "$1/docker/proxy/nginx.conf" > "$conf"
nginx -t -q -e stderr -c "$conf"
