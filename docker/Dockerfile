# vesseltune: multi-stage image on Debian bookworm. Targets: `runtime` (the
# server, the default) and `proxy` (nginx in front of it, with the dashboard).
# The build stage runs the same scripts/setup and scripts/build as the README's
# quick start (one source of truth: CI runs those scripts, so these steps cannot drift).

FROM debian:bookworm AS build
WORKDIR /src
# No browser, no container tools and no clang in the image; npm trusts the system's CA
# bundle, which holds a corporate proxy's CA when the base image does
# (docs/deploy.md, "Behind a TLS-intercepting proxy").
ENV DEBIAN_FRONTEND=noninteractive VESSELTUNE_NO_BROWSER=1 VESSELTUNE_NO_CONTAINERS=1 VESSELTUNE_NO_CLANG=1 VESSELTUNE_NO_MPI=1 \
    VESSELTUNE_BUILD_DIR=build-docker CCACHE_DIR=/root/.ccache \
    npm_config_cafile=/etc/ssl/certs/ca-certificates.crt NODE_EXTRA_CA_CERTS=/etc/ssl/certs/ca-certificates.crt
# The Debian packages in a layer of their own: it stays cached while the sources change.
COPY scripts/setup scripts/setup
RUN ./scripts/setup --packages-only
COPY . /src
# The version stamped on every stored run (.git is not in the build context):
# docker build --build-arg VESSELTUNE_VERSION="$(git describe --always --dirty --tags)".
ARG VESSELTUNE_VERSION=
# Only the binary: the test suite ran in CI (scripts/test) before the image is
# built, so the stage checks that the installed binary serves and answers its
# own health probe. ccache's cache is a cache mount: it outlives the build, so
# a rebuild after a change compiles only what changed. VESSELTUNE_CCACHE_DIR
# names another cache folder the builder mounts in instead (scripts/container-test
# mounts the host's, warm from CI's build of the same sources just before):
# paths relative to CCACHE_BASEDIR make the host's entries match here, and
# VESSELTUNE_CCACHE_MAXSIZE is then the host's limit (a smaller one would
# evict the host's entries).
ARG VESSELTUNE_CCACHE_DIR=/root/.ccache
ARG VESSELTUNE_CCACHE_MAXSIZE=5G
RUN --mount=type=cache,target=/root/.ccache \
    CCACHE_DIR="${VESSELTUNE_CCACHE_DIR}" CCACHE_MAXSIZE="${VESSELTUNE_CCACHE_MAXSIZE}" \
    CCACHE_BASEDIR=/src CCACHE_NOHASHDIR=1 \
    VESSELTUNE_CMAKE_ARGS="-DBUILD_TESTING=OFF -DVESSELTUNE_BUILD_BENCH=OFF -DVESSELTUNE_VERSION=${VESSELTUNE_VERSION}" \
    VESSELTUNE_BUILD_TARGET=vesseltune ./scripts/build \
 && cmake --install build-docker --prefix /opt/vesseltune \
 && ./scripts/smoke-check /opt/vesseltune

FROM debian:bookworm-slim AS proxy
RUN apt-get update \
 && apt-get install -y --no-install-recommends nginx \
 && apt-get clean && rm -rf /var/lib/apt/lists/* /etc/nginx/sites-enabled /etc/nginx/conf.d
COPY docker/proxy/nginx.conf /etc/nginx/nginx.conf
COPY docker/proxy/entrypoint.sh /usr/local/bin/vesseltune-proxy
COPY --from=build /opt/vesseltune/share/vesseltune/web /srv/vesseltune/web
# www-data (uid 33) owns nothing but reads the config and the dashboard; the
# listening port is above 1024, so the proxy needs no capability either.
USER www-data
EXPOSE 8080
# Healthy when the server's health answers ok through the proxy (bash's
# /dev/tcp: no curl in the image). The Host header: the server refuses a request
# without one.
HEALTHCHECK --interval=30s --timeout=5s --start-period=5s --retries=3 \
  CMD ["bash", "-c", "exec 3<>/dev/tcp/127.0.0.1/8080 && printf 'GET /api/health HTTP/1.0\\r\\nHost: localhost\\r\\n\\r\\n' >&3 && grep -q '\"status\":\"ok\"' <&3"]
# nginx, reloaded when the server's container comes back on another address.
ENTRYPOINT ["/usr/local/bin/vesseltune-proxy"]

FROM debian:bookworm-slim AS runtime
RUN apt-get update \
# The shared libraries the binary links (tests/deploy/docker_files_test.py checks
# this list against `ldd vesseltune`), and the time zones for the nightly job.
 && apt-get install -y --no-install-recommends \
      libsqlite3-0 libnlopt0 libtbb12 libboost-serialization1.74.0 libcpp-httplib0.11 libssl3 libbrotli1 zlib1g libzstd1 libstdc++6 tzdata \
 && apt-get clean && rm -rf /var/lib/apt/lists/* \
 && useradd --system --uid 10001 --home-dir /data --shell /usr/sbin/nologin vesseltune \
 && mkdir -p /data && chown vesseltune:vesseltune /data
COPY --from=build /opt/vesseltune /opt/vesseltune
# `docker compose exec server vesseltune db backup ...` (docs/deploy.md) finds it.
ENV PATH=/opt/vesseltune/bin:/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin
USER vesseltune
VOLUME /data
EXPOSE 8080
HEALTHCHECK --interval=30s --timeout=5s --start-period=10s --retries=3 \
  CMD ["/opt/vesseltune/bin/vesseltune", "health", "--url", "http://127.0.0.1:8080/api/health"]
ENTRYPOINT ["/opt/vesseltune/bin/vesseltune"]
CMD ["serve", "--host", "0.0.0.0", "--port", "8080", "--db", "/data/vesseltune.db", \
     "--web", "/opt/vesseltune/share/vesseltune/web"]
