# vesseltune: multi-stage image on Debian bookworm.
# The build stage runs the same scripts/setup and build as the README's quick
# start (one source of truth: CI runs those scripts, so these steps cannot drift).

FROM debian:bookworm AS build
WORKDIR /src
COPY . /src
# No browser in the image: the browser test runs in CI, not here.
ENV VESSELTUNE_NO_BROWSER=1 VESSELTUNE_BUILD_DIR=build-docker
RUN ./scripts/setup \
 && ./scripts/build \
 && cd build-docker && ctest --output-on-failure -LE browser -j"$(nproc)" \
 && cmake --install . --prefix /opt/vesseltune

FROM debian:bookworm-slim AS runtime
RUN apt-get update \
# The shared libraries the binary links (tests/deploy/docker_files_test.py checks
# this list against `ldd vesseltune`), and the time zones for the nightly job.
 && apt-get install -y --no-install-recommends \
      libsqlite3-0 libnlopt0 libpagmo8 libtbb12 libboost-serialization1.74.0 libcpp-httplib0.11 libssl3 libbrotli1 zlib1g libstdc++6 tzdata \
 && rm -rf /var/lib/apt/lists/* \
 && useradd --system --uid 10001 --home-dir /data --shell /usr/sbin/nologin vesseltune \
 && mkdir -p /data && chown vesseltune:vesseltune /data
COPY --from=build /opt/vesseltune /opt/vesseltune
USER vesseltune
VOLUME /data
EXPOSE 8080
HEALTHCHECK --interval=30s --timeout=5s --start-period=10s --retries=3 \
  CMD ["/opt/vesseltune/bin/vesseltune", "health", "--url", "http://127.0.0.1:8080/api/health"]
ENTRYPOINT ["/opt/vesseltune/bin/vesseltune"]
CMD ["serve", "--host", "0.0.0.0", "--port", "8080", "--db", "/data/vesseltune.db", \
     "--web", "/opt/vesseltune/share/vesseltune/web"]
