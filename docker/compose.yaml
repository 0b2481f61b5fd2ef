# docker compose up -d   (from docker/): dashboard and API on http://localhost:8080,
# data on the named volume vesseltune-data, a tuning job every night.
name: vesseltune

services:
  server:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    image: vesseltune:latest
    ports:
      - "${VESSELTUNE_PORT:-8080}:8080"
    volumes:
      - vesseltune-data:/data
    env_file:
      - path: vesseltune.env   # VESSELTUNE_TOKEN=...: the token for writes
        required: false
    restart: unless-stopped
    healthcheck:
      test: ["CMD", "/opt/vesseltune/bin/vesseltune", "health", "--url", "http://127.0.0.1:8080/api/health"]
      interval: 30s
      timeout: 5s
      retries: 3
      start_period: 10s

  # Submits the nightly tuning job to the server over the API (only the server
  # writes the database) and follows it to the end. `docker compose run --rm
  # nightly --once` runs it once now, for a host cron.
  nightly:
    image: vesseltune:latest
    depends_on:
      server:
        condition: service_healthy
    env_file:
      - path: vesseltune.env
        required: false
    environment:
      NIGHTLY_AT: "${NIGHTLY_AT:-02:00}"
      TZ: "${TZ:-UTC}"
    volumes:
      - ./nightly:/nightly:ro
    entrypoint: ["/opt/vesseltune/bin/vesseltune", "nightly", "--server", "http://server:8080",
                 "--spec", "/nightly/tlc-paper.json", "--label", "nightly"]
    command: []
    restart: unless-stopped

volumes:
  vesseltune-data:
