# docker compose up -d   (from docker/; or podman-compose up -d): the dashboard
# and the API on http://localhost:8080 through the proxy, data on the named
# volume vesseltune-data, a tuning job every night (docs/deploy.md).
# The token for writes: VESSELTUNE_TOKEN in docker/.env (cp vesseltune.env.example .env),
# which every compose implementation reads for ${...} interpolation. A value that
# may be empty is written ${NAME}, never ${NAME:-}: podman-compose 1.0.3 leaves
# ${NAME:-} in place, literally, even when NAME is set.
name: vesseltune

services:
  server:
    build:
      context: ..
      dockerfile: docker/Dockerfile
      target: runtime
      args:
        VESSELTUNE_VERSION: "${VESSELTUNE_VERSION}"
    image: vesseltune:latest
    # The image's command, and the names the server answers to besides IP
    # literals and localhost: `server` (the nightly service and the proxy's
    # upstream) and VESSELTUNE_HOSTS, the names the proxy is reached under,
    # which it passes on in the Host header.
    command: ["serve", "--host", "0.0.0.0", "--port", "8080", "--db", "/data/vesseltune.db",
              "--web", "/opt/vesseltune/share/vesseltune/web", "--allowed-hosts", "server,${VESSELTUNE_HOSTS}"]
    # No published port: only the proxy reaches it, on the compose network.
    expose:
      - "8080"
    volumes:
      - vesseltune-data:/data
      - vesseltune-backup:/backup
    environment:
      VESSELTUNE_TOKEN: "${VESSELTUNE_TOKEN}"
    read_only: true
    tmpfs:
      - /tmp
    cap_drop: [ALL]
    security_opt:
      - no-new-privileges
    restart: unless-stopped
    healthcheck:
      test: ["CMD", "/opt/vesseltune/bin/vesseltune", "health", "--url", "http://127.0.0.1:8080/api/health"]
      interval: 30s
      timeout: 5s
      retries: 3
      start_period: 10s

  # nginx in front of the server (docker/proxy/nginx.conf): owns the published
  # port, buffers slow clients, serves the dashboard, streams SSE unbuffered.
  proxy:
    build:
      context: ..
      dockerfile: docker/Dockerfile
      target: proxy
    image: vesseltune-proxy:latest
    ports:
      - "${VESSELTUNE_PORT:-8080}:8080"
    depends_on:
      server:
        condition: service_healthy
    read_only: true
    tmpfs:
      - /tmp
    cap_drop: [ALL]
    security_opt:
      - no-new-privileges
    restart: unless-stopped

  # Submits the nightly tuning job to the server over the API (only the server
  # writes the database) and follows it to the end. `docker compose run --rm
  # --no-deps nightly --once` runs it once now, for a host cron.
  nightly:
    image: vesseltune:latest
    depends_on:
      server:
        condition: service_healthy
    environment:
      VESSELTUNE_TOKEN: "${VESSELTUNE_TOKEN}"
      NIGHTLY_AT: "${NIGHTLY_AT:-02:00}"
      TZ: "${TZ:-UTC}"
    volumes:
      - ./nightly:/nightly:ro
    entrypoint: ["/opt/vesseltune/bin/vesseltune", "nightly", "--server", "http://server:8080",
                 "--spec", "/nightly/tlc-paper.json", "--label", "nightly"]
    command: []
    read_only: true
    cap_drop: [ALL]
    security_opt:
      - no-new-privileges
    # The image's HEALTHCHECK probes a server on 127.0.0.1:8080; this container
    # runs none.
    healthcheck:
      test: ["NONE"]
    restart: unless-stopped

volumes:
  vesseltune-data:
  vesseltune-backup:
