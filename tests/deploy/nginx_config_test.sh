#!/usr/bin/env bash
# `nginx -t` on the proxy's config (docker/proxy/nginx.conf) with Debian's
# nginx, as shipped and with the TLS snippet (docker/proxy/tls.conf.example)
# and a self-signed certificate. The upstream's host name `server` resolves
# only on the compose network, so it is pointed at 127.0.0.1 here, and the
# snippet's directory and certificate paths at a scratch folder: those are the
# only changes (scripts/container-test runs `nginx -t` on the file itself
# inside the proxy).
# Usage: nginx_config_test.sh REPO_ROOT
set -euo pipefail
src="$1/docker/proxy"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
grep -q '^    server server:8080;$' "$src/nginx.conf"
grep -q '^    include /etc/nginx/vesseltune.d/\*.conf;$' "$src/nginx.conf"
sed -e 's/^    server server:8080;$/    server 127.0.0.1:8080;/' \
    -e "s|/etc/nginx/vesseltune.d/|$tmp/d/|" "$src/nginx.conf" > "$tmp/nginx.conf"
echo "plain:"
nginx -t -q -e stderr -c "$tmp/nginx.conf"
mkdir "$tmp/d" "$tmp/tls"
openssl req -x509 -newkey rsa:2048 -nodes -days 1 -subj /CN=localhost \
  -keyout "$tmp/tls/privkey.pem" -out "$tmp/tls/fullchain.pem" 2>/dev/null
sed "s|/etc/nginx/tls/|$tmp/tls/|" "$src/tls.conf.example" > "$tmp/d/tls.conf"
grep -q '^listen 8443 ssl;$' "$tmp/d/tls.conf"
echo "with TLS:"
nginx -t -q -e stderr -c "$tmp/nginx.conf"
# The snippet is really read: a broken one fails the test.
echo "listen 8443 ssl; bogus_directive on;" > "$tmp/d/tls.conf"
if nginx -t -q -e stderr -c "$tmp/nginx.conf" 2>/dev/null; then
  echo "nginx -t accepted a broken snippet: the include is not read" >&2
  exit 1
fi
echo "ok"
