openapi: 3.0.3
info:
  title: vesseltune API
  version: "1.2.0"
  license:
    name: No license granted (the repository has no LICENSE file)
    url: https://choosealicense.com/no-permission/
  description: |
    Simulate, compare and auto-tune trajectory-tracking controllers for surface
    vessels. JSON in, JSON (or CSV, or Server-Sent Events) out. Script users: see
    docs/api.md. `info.version` is the API's version (semantic: a removed or
    renamed field, route, parameter or status is a new major version), also in
    GET /api/health as `api_version`.

    Every error has the same body (Error below) and one of the statuses
    400 (not JSON, or a bad query/path value), 401 (a write without the token),
    403 (a Host the server does not answer to, a write from another site's
    Origin, any OPTIONS), 404, 405 (a known path with another method; `Allow`
    lists the methods), 408 (the request did not arrive in time), 409 (state
    conflict), 411 (a chunked body), 413 (body over the limit, default 1 MiB),
    414 (request line over 8 KiB), 415 (a body that is not application/json),
    416 (an unparsable Range on a static file), 422 (valid JSON, invalid value:
    the field is named), 431 (headers too large), 501 (not built in), 503 (a
    limit reached, the database busy, or the server is stopping). A 500 is a bug.
    Writes (POST, PATCH, DELETE) need `Authorization: Bearer TOKEN` when the server was
    started with --token or VESSELTUNE_TOKEN; reads are open.
servers:
  - url: http://127.0.0.1:8080
security:
  - {}
  - bearer: []
tags:
  - {name: service, description: "Health, metrics and this document"}
  - {name: catalog, description: The built-in scenarios and controllers}
  - {name: runs, description: Stored simulations and their series}
  - {name: comparisons, description: Several controllers on one scenario}
  - {name: tunings, description: Tuning jobs on the server's worker pool}
paths:
  /api/health:
    get:
      operationId: getHealth
      tags: [service]
      summary: Liveness, the API version and the database's state
      security: []
      responses:
        "200":
          description: Healthy
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Health"}
        "400": {$ref: "#/components/responses/BadRequest"}
        "403": {$ref: "#/components/responses/Forbidden"}
        "503":
          description: The database does not answer, is damaged, or its disk is read-only or full (status "degraded")
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Health"}
  /metrics:
    get:
      operationId: getMetrics
      tags: [service]
      summary: Prometheus text format (version 0.0.4)
      description: |
        vesseltune_http_requests_total{method,route,status} (counter; route is
        the pattern, e.g. /api/runs/{id}), vesseltune_http_request_duration_seconds
        (histogram), vesseltune_runs_stored (gauge), vesseltune_jobs{state}
        (gauge), vesseltune_simulations_total, vesseltune_simulation_steps_total,
        vesseltune_simulation_seconds_total (counters of the API's simulations),
        vesseltune_simulation_steps_per_second (gauge: steps over seconds so far),
        vesseltune_downloads_in_progress and vesseltune_event_streams_open (gauges:
        slots of --max-downloads and --max-streams held).
        `promtool check metrics` passes on it.
      security: []
      responses:
        "200":
          description: Metrics
          content:
            text/plain: {schema: {type: string}}
        "400": {$ref: "#/components/responses/BadRequest"}
        "403": {$ref: "#/components/responses/Forbidden"}
  /api/openapi.yaml:
    get:
      operationId: getOpenApi
      tags: [service]
      summary: This document
      security: []
      responses:
        "200":
          description: The OpenAPI description compiled into the server
          content:
            application/yaml: {schema: {type: string}}
        "400": {$ref: "#/components/responses/BadRequest"}
        "403": {$ref: "#/components/responses/Forbidden"}
  /api/scenarios:
    get:
      operationId: listScenarios
      tags: [catalog]
      summary: The built-in scenarios, then the stored ones, in full
      security: []
      responses:
        "200":
          description: Scenarios, each with builtin true (read-only) or false (stored)
          content:
            application/json:
              schema:
                type: object
                additionalProperties: false
                required: [items]
                properties:
                  items: {type: array, items: {$ref: "#/components/schemas/Scenario"}}
        "400": {$ref: "#/components/responses/BadRequest"}
        "403": {$ref: "#/components/responses/Forbidden"}
    post:
      operationId: createScenario
      tags: [catalog]
      summary: Store a scenario under its name
      description: |
        The body is a scenario (GET /api/schemas/scenario.json): complete, or a
        patch of a built-in or stored `base`. It must have a name of its own: 1
        to 64 of [A-Za-z0-9._-], starting with a letter or digit, not a
        built-in's (422 on scenario.name). Stored complete, so later changes of
        its base do not change it.
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: "#/components/schemas/ScenarioInput"}
      responses:
        "201":
          description: Stored; Location is its URL
          headers:
            Location: {schema: {type: string}, description: "/api/scenarios/{name}"}
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Scenario"}
        "400": {$ref: "#/components/responses/BadRequest"}
        "401": {$ref: "#/components/responses/Unauthorized"}
        "403": {$ref: "#/components/responses/Forbidden"}
        "409":
          description: A stored scenario of that name exists (PUT replaces it)
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Error"}
        "411": {$ref: "#/components/responses/LengthRequired"}
        "413": {$ref: "#/components/responses/PayloadTooLarge"}
        "415": {$ref: "#/components/responses/UnsupportedMediaType"}
        "422": {$ref: "#/components/responses/InvalidField"}
        "503": {$ref: "#/components/responses/Unavailable"}
  /api/scenarios/{name}:
    parameters:
      - {name: name, in: path, required: true, schema: {type: string}, example: paper-case1}
    get:
      operationId: getScenario
      tags: [catalog]
      summary: One built-in or stored scenario
      security: []
      responses:
        "200":
          description: The scenario
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Scenario"}
        "403": {$ref: "#/components/responses/Forbidden"}
        "404": {$ref: "#/components/responses/NotFound"}
    put:
      operationId: replaceScenario
      tags: [catalog]
      summary: Replace a stored scenario (runs made with it keep the scenario they ran)
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: "#/components/schemas/ScenarioInput"}
      responses:
        "200":
          description: The scenario as now stored
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Scenario"}
        "400": {$ref: "#/components/responses/BadRequest"}
        "401": {$ref: "#/components/responses/Unauthorized"}
        "403":
          description: "A built-in scenario (read-only: error code forbidden, field name), or a Host/Origin refused"
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Error"}
        "404": {$ref: "#/components/responses/NotFound"}
        "411": {$ref: "#/components/responses/LengthRequired"}
        "413": {$ref: "#/components/responses/PayloadTooLarge"}
        "415": {$ref: "#/components/responses/UnsupportedMediaType"}
        "422": {$ref: "#/components/responses/InvalidField"}
        "503": {$ref: "#/components/responses/Unavailable"}
    delete:
      operationId: deleteScenario
      tags: [catalog]
      summary: Delete a stored scenario (runs made with it keep the scenario they ran)
      responses:
        "204": {description: Deleted}
        "401": {$ref: "#/components/responses/Unauthorized"}
        "403":
          description: "A built-in scenario (read-only: error code forbidden, field name), or a Host/Origin refused"
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Error"}
        "404": {$ref: "#/components/responses/NotFound"}
        "503": {$ref: "#/components/responses/Unavailable"}
  /api/schemas/scenario.json:
    get:
      operationId: getScenarioSchema
      tags: [catalog]
      summary: The JSON Schema (draft 2020-12) of a scenario object
      description: |
        Every field with title, description, default (examples when required),
        minimum/maximum and its unit in x-unit; the reference a oneOf per kind
        ($defs/reference). The server checks scenarios by the same table.
      security: []
      responses:
        "200":
          description: The schema
          content:
            application/schema+json:
              schema: {type: object}
        "403": {$ref: "#/components/responses/Forbidden"}
  /api/scenarios/preview:
    post:
      operationId: previewScenario
      tags: [catalog]
      summary: The reference path and the true disturbance of a scenario, before running it
      description: |
        Evaluates the scenario's reference and its disturbance only (no
        controller, no plant) at `points` times of its step grid (k h, evenly
        spread from 0 to T, both ends included; every step when there are
        fewer), so the cost is bounded by `points` whatever the horizon. The
        scenario is parsed and checked as POST /api/runs does it (the same
        422 fields and the same step budget on T / h). Samples are picked,
        not min/max decimated: a disturbance faster than T / points shows
        aliased. A POST, so it needs the token like other writes; it stores nothing.
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: "#/components/schemas/ScenarioPreviewRequest"}
      responses:
        "200":
          description: The previewed series
          content:
            application/json:
              schema: {$ref: "#/components/schemas/ScenarioPreview"}
        "400": {$ref: "#/components/responses/BadRequest"}
        "401": {$ref: "#/components/responses/Unauthorized"}
        "403": {$ref: "#/components/responses/Forbidden"}
        "411": {$ref: "#/components/responses/LengthRequired"}
        "413": {$ref: "#/components/responses/PayloadTooLarge"}
        "415": {$ref: "#/components/responses/UnsupportedMediaType"}
        "422": {$ref: "#/components/responses/InvalidField"}
        "503": {$ref: "#/components/responses/Unavailable"}
  /api/controllers:
    get:
      operationId: listControllers
      tags: [catalog]
      summary: The controllers with their parameter schemas
      security: []
      responses:
        "200":
          description: Controllers
          content:
            application/json:
              schema:
                type: object
                additionalProperties: false
                required: [items]
                properties:
                  items: {type: array, items: {$ref: "#/components/schemas/Controller"}}
        "400": {$ref: "#/components/responses/BadRequest"}
        "403": {$ref: "#/components/responses/Forbidden"}
  /api/controllers/{name}:
    get:
      operationId: getController
      tags: [catalog]
      summary: One controller's parameter schema
      security: []
      parameters:
        - {name: name, in: path, required: true, schema: {type: string}, example: pid}
      responses:
        "200":
          description: The controller
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Controller"}
        "403": {$ref: "#/components/responses/Forbidden"}
        "404": {$ref: "#/components/responses/NotFound"}
  /api/runs:
    post:
      operationId: createRun
      tags: [runs]
      summary: Simulate one scenario with one controller and store the run
      description: |
        Runs on the request thread, so T / h is limited by the server's step
        budget (--max-steps, default 1,000,000 steps; over it is 422 on
        overrides.T or scenario.T). The whole record is stored with the run in
        one transaction.
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: "#/components/schemas/RunRequest"}
      responses:
        "201":
          description: The stored run (Location is its URL)
          headers:
            Location: {$ref: "#/components/headers/Location"}
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Run"}
        "400": {$ref: "#/components/responses/BadRequest"}
        "401": {$ref: "#/components/responses/Unauthorized"}
        "403": {$ref: "#/components/responses/Forbidden"}
        "411": {$ref: "#/components/responses/LengthRequired"}
        "413": {$ref: "#/components/responses/PayloadTooLarge"}
        "415": {$ref: "#/components/responses/UnsupportedMediaType"}
        "422": {$ref: "#/components/responses/InvalidField"}
        "503": {$ref: "#/components/responses/Unavailable"}
    get:
      operationId: listRuns
      tags: [runs]
      summary: List stored runs (filters, sort, cursor pagination)
      security: []
      parameters:
        - {name: scenario, in: query, schema: {type: string}}
        - {name: controller, in: query, schema: {type: string}}
        - {name: tag, in: query, schema: {type: string}, description: runs having this tag}
        - {name: label, in: query, schema: {type: string}}
        - {name: status, in: query, schema: {type: string, enum: [done, diverged]}}
        - {name: created_after, in: query, schema: {type: string}, description: "ISO 8601 UTC (2026-12-14T19:00:00Z) or Unix ms; inclusive"}
        - {name: created_from, in: query, schema: {type: string}, description: "alias of created_after"}
        - {name: created_before, in: query, schema: {type: string}, description: "ISO 8601 UTC or Unix ms; exclusive"}
        - {name: created_to, in: query, schema: {type: string}, description: "alias of created_before"}
        - name: sort
          in: query
          schema: {type: string, default: -created, enum: [created, -created, itae_sum, -itae_sum, itae_x, -itae_x, itae_y, -itae_y, itae_psi, -itae_psi, id, -id]}
        - {$ref: "#/components/parameters/Limit"}
        - {$ref: "#/components/parameters/Cursor"}
      responses:
        "200":
          description: One page, newest first by default
          content:
            application/json:
              schema:
                type: object
                additionalProperties: false
                required: [items, next_cursor]
                properties:
                  items: {type: array, items: {$ref: "#/components/schemas/Run"}}
                  next_cursor: {$ref: "#/components/schemas/NextCursor"}
        "400": {$ref: "#/components/responses/BadRequest"}
        "403": {$ref: "#/components/responses/Forbidden"}
        "503": {$ref: "#/components/responses/Unavailable"}
  /api/runs/{id}:
    parameters:
      - {$ref: "#/components/parameters/Id"}
    get:
      operationId: getRun
      tags: [runs]
      summary: One run, with the scenario as it ran (scenario_spec)
      security: []
      responses:
        "200":
          description: The run
          content:
            application/json:
              schema: {$ref: "#/components/schemas/RunDetail"}
        "400": {$ref: "#/components/responses/BadRequest"}
        "403": {$ref: "#/components/responses/Forbidden"}
        "404": {$ref: "#/components/responses/NotFound"}
    patch:
      operationId: updateRunTags
      tags: [runs]
      summary: Replace the run's tags (nothing else of a run changes)
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              required: [tags]
              additionalProperties: false
              properties:
                tags: {$ref: "#/components/schemas/Tags"}
      responses:
        "200":
          description: The run with its new tags
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Run"}
        "400": {$ref: "#/components/responses/BadRequest"}
        "401": {$ref: "#/components/responses/Unauthorized"}
        "403": {$ref: "#/components/responses/Forbidden"}
        "404": {$ref: "#/components/responses/NotFound"}
        "415": {$ref: "#/components/responses/UnsupportedMediaType"}
        "422": {$ref: "#/components/responses/InvalidField"}
    delete:
      operationId: deleteRun
      tags: [runs]
      summary: Delete the run and its series
      responses:
        "204": {description: Deleted}
        "400": {$ref: "#/components/responses/BadRequest"}
        "401": {$ref: "#/components/responses/Unauthorized"}
        "403": {$ref: "#/components/responses/Forbidden"}
        "404": {$ref: "#/components/responses/NotFound"}
  /api/runs/{id}/series:
    get:
      operationId: getRunSeries
      tags: [runs]
      summary: The run's time series, whole or decimated for plotting
      description: |
        Min/max decimation: the samples are cut into max_points / 2 buckets and
        each keeps its minimum and maximum (first and last samples always kept),
        so spikes and saturation survive. Each channel has its own t. Without
        max_points every sample is returned.
      security: []
      parameters:
        - {$ref: "#/components/parameters/Id"}
        - {name: channels, in: query, schema: {type: string}, example: "x,y,tau1", description: "comma-separated channel names (default all): t, x, y, psi, x_d, y_d, psi_d, x_f, y_f, psi_f, u, v, r, u_c, v_c, r_c, tau_o1..3, tau1..3, d1..3, d_hat1..3, xi1..3, xi_hat1..3, zeta1..3, phi_hat, omega_hat1..3 (GET /api/runs/{id} has the stored names); a name given twice is sent once, an unknown one is 422"}
        - {name: max_points, in: query, schema: {type: integer, minimum: 2, maximum: 100000000}}
        - {name: t_from, in: query, description: "only samples with t >= t_from (s), decimated within the window", schema: {type: number}}
        - {name: t_to, in: query, description: "only samples with t <= t_to (s); 400 when below t_from", schema: {type: number}}
      responses:
        "200":
          description: The series
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Series"}
        "400": {$ref: "#/components/responses/BadRequest"}
        "403": {$ref: "#/components/responses/Forbidden"}
        "404": {$ref: "#/components/responses/NotFound"}
        "422": {$ref: "#/components/responses/InvalidField"}
        "503": {$ref: "#/components/responses/Unavailable"}
  /api/runs/{id}.csv:
    get:
      operationId: getRunCsv
      tags: [runs]
      summary: The run's whole series as CSV (header of channel names, one row per sample)
      security: []
      parameters:
        - {$ref: "#/components/parameters/Id"}
      responses:
        "200":
          description: CSV, numbers in shortest round-trip form
          headers:
            Content-Disposition:
              description: 'attachment; filename="run-ID.csv"'
              schema: {type: string}
          content:
            text/csv: {schema: {type: string}}
        "400": {$ref: "#/components/responses/BadRequest"}
        "403": {$ref: "#/components/responses/Forbidden"}
        "404": {$ref: "#/components/responses/NotFound"}
        "503": {$ref: "#/components/responses/Unavailable"}
  /api/compare:
    post:
      operationId: createComparison
      tags: [comparisons]
      summary: Run several controllers on one scenario; store the runs and the comparison
      description: Every controller's parameters are validated before the first simulation, so a bad request stores nothing.
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: "#/components/schemas/CompareRequest"}
      responses:
        "201":
          description: The comparison with its metrics table (Location is its URL)
          headers:
            Location: {$ref: "#/components/headers/Location"}
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Comparison"}
        "400": {$ref: "#/components/responses/BadRequest"}
        "401": {$ref: "#/components/responses/Unauthorized"}
        "403": {$ref: "#/components/responses/Forbidden"}
        "411": {$ref: "#/components/responses/LengthRequired"}
        "413": {$ref: "#/components/responses/PayloadTooLarge"}
        "415": {$ref: "#/components/responses/UnsupportedMediaType"}
        "422": {$ref: "#/components/responses/InvalidField"}
        "503": {$ref: "#/components/responses/Unavailable"}
  /api/comparisons/{id}:
    get:
      operationId: getComparison
      tags: [comparisons]
      summary: A stored comparison and its table
      security: []
      parameters:
        - {$ref: "#/components/parameters/Id"}
      responses:
        "200":
          description: The comparison
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Comparison"}
        "400": {$ref: "#/components/responses/BadRequest"}
        "403": {$ref: "#/components/responses/Forbidden"}
        "404": {$ref: "#/components/responses/NotFound"}
  /api/tunings:
    post:
      operationId: createTuning
      tags: [tunings]
      summary: Start a tuning job (the tuner's spec, plus an optional label) on the server's worker pool
      description: Jobs run --job-workers at a time (default 1), queued beyond that (503 when the queue is full).
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: "#/components/schemas/TuningRequest"}
      responses:
        "202":
          description: Queued (Location is the job's URL)
          headers:
            Location: {$ref: "#/components/headers/Location"}
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Job"}
        "400": {$ref: "#/components/responses/BadRequest"}
        "401": {$ref: "#/components/responses/Unauthorized"}
        "403": {$ref: "#/components/responses/Forbidden"}
        "413": {$ref: "#/components/responses/PayloadTooLarge"}
        "415": {$ref: "#/components/responses/UnsupportedMediaType"}
        "422": {$ref: "#/components/responses/InvalidField"}
        "501": {$ref: "#/components/responses/NotImplemented"}
        "503": {$ref: "#/components/responses/Unavailable"}
    get:
      operationId: listTunings
      tags: [tunings]
      summary: List tuning jobs, newest first
      security: []
      parameters:
        - {name: label, in: query, schema: {type: string}, description: "e.g. nightly; with limit=1 the latest nightly result"}
        - {name: status, in: query, schema: {$ref: "#/components/schemas/JobStatus"}}
        - {$ref: "#/components/parameters/Limit"}
        - {$ref: "#/components/parameters/Cursor"}
      responses:
        "200":
          description: One page
          content:
            application/json:
              schema:
                type: object
                additionalProperties: false
                required: [items, next_cursor]
                properties:
                  items: {type: array, items: {$ref: "#/components/schemas/Job"}}
                  next_cursor: {$ref: "#/components/schemas/NextCursor"}
        "400": {$ref: "#/components/responses/BadRequest"}
        "403": {$ref: "#/components/responses/Forbidden"}
  /api/tunings/{id}:
    get:
      operationId: getTuning
      tags: [tunings]
      summary: A job's status, evaluations done, best objective and parameters, elapsed time
      security: []
      parameters:
        - {$ref: "#/components/parameters/Id"}
      responses:
        "200":
          description: The job
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Job"}
        "400": {$ref: "#/components/responses/BadRequest"}
        "403": {$ref: "#/components/responses/Forbidden"}
        "404": {$ref: "#/components/responses/NotFound"}
  /api/tunings/{id}/evaluations:
    get:
      operationId: listTuningEvaluations
      tags: [tunings]
      summary: The job's evaluations by index (paginated)
      security: []
      parameters:
        - {$ref: "#/components/parameters/Id"}
        - {$ref: "#/components/parameters/Limit"}
        - {$ref: "#/components/parameters/Cursor"}
      responses:
        "200":
          description: One page
          content:
            application/json:
              schema:
                type: object
                additionalProperties: false
                required: [items, next_cursor]
                properties:
                  items: {type: array, items: {$ref: "#/components/schemas/Evaluation"}}
                  next_cursor: {$ref: "#/components/schemas/NextCursor"}
        "400": {$ref: "#/components/responses/BadRequest"}
        "403": {$ref: "#/components/responses/Forbidden"}
        "404": {$ref: "#/components/responses/NotFound"}
  /api/tunings/{id}/events:
    get:
      operationId: streamTuningEvents
      tags: [tunings]
      summary: Server-Sent Events of the job
      description: |
        Each event has an `id:` (1, 2, ...), an `event:` name and one `data:`
        line of JSON (SseMessage: StateEvent, BaselineEvent, StageEvent,
        EvaluationEvent by event name). One `state` event on every state change,
        `baseline` at the defaults, `stage` when a search stage starts and one
        `evaluation` per evaluation. A client reconnecting with Last-Event-ID
        (or ?after=N) continues after that id. A `: heartbeat` comment line
        comes when nothing happened for 10 s. The stream ends after the job's
        final state. A job not running in this server process gives one
        `state` event with its stored status. Open streams are capped
        (--max-streams, default 8): 503 beyond.
      security: []
      parameters:
        - {$ref: "#/components/parameters/Id"}
        - {name: after, in: query, description: the last event id seen, schema: {type: integer, minimum: 0}}
        - {name: Last-Event-ID, in: header, description: the last event id seen (wins over after), schema: {type: integer, minimum: 0}}
      responses:
        "200":
          description: The event stream
          headers:
            Cache-Control:
              description: no-cache
              schema: {type: string}
          content:
            text/event-stream:
              schema:
                type: array
                description: "The stream's events in order, each as its id, event name and parsed data line"
                items: {$ref: "#/components/schemas/SseMessage"}
        "400": {$ref: "#/components/responses/BadRequest"}
        "403": {$ref: "#/components/responses/Forbidden"}
        "404": {$ref: "#/components/responses/NotFound"}
        "503": {$ref: "#/components/responses/Unavailable"}
  /api/tunings/{id}/cancel:
    post:
      operationId: cancelTuning
      tags: [tunings]
      summary: Cancel a queued, running or interrupted job
      description: A job running or queued in this server process stops within one evaluation (or before it starts) and records `cancelled` itself (status "cancelling" in the answer); one queued or interrupted with no process running it is cancelled at once ("cancelled").
      parameters:
        - {$ref: "#/components/parameters/Id"}
      responses:
        "202":
          description: Cancelling or cancelled
          content:
            application/json:
              schema: {$ref: "#/components/schemas/CancelAnswer"}
        "400": {$ref: "#/components/responses/BadRequest"}
        "401": {$ref: "#/components/responses/Unauthorized"}
        "403": {$ref: "#/components/responses/Forbidden"}
        "404": {$ref: "#/components/responses/NotFound"}
        "409": {$ref: "#/components/responses/Conflict"}
  /api/tunings/{id}/ensembles/{k}/samples/{i}:
    get:
      operationId: getTuningEnsembleSample
      tags: [tunings]
      summary: Sample i of the job's ensemble k as a scenario, drawn as the job drew it (to run it, e.g. the worst sample)
      description: k counts the spec's ensemble entries from 0 (the index of the job's `ensembles`), i the samples from 0. The answer is a scenario POST /api/runs takes.
      security: []
      parameters:
        - {$ref: "#/components/parameters/Id"}
        - {name: k, in: path, required: true, schema: {type: integer, minimum: 0}}
        - {name: i, in: path, required: true, schema: {type: integer, minimum: 0}}
        - {name: held_out, in: query, description: "true: the held-out ensemble's sample (same vary, the held-out seed)", schema: {type: string, enum: ["true", "false"]}}
      responses:
        "200":
          description: The drawn scenario
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Scenario"}
        "400": {$ref: "#/components/responses/BadRequest"}
        "403": {$ref: "#/components/responses/Forbidden"}
        "404": {$ref: "#/components/responses/NotFound"}
        "422": {$ref: "#/components/responses/InvalidField"}
  /api/tunings/{id}/resume:
    post:
      operationId: resumeTuning
      tags: [tunings]
      summary: Resume an interrupted job from its stored evaluations
      description: 409 unless the job is interrupted. The stored evaluations are replayed into the search (none run or counted twice).
      parameters:
        - {$ref: "#/components/parameters/Id"}
      responses:
        "202":
          description: Queued again
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Job"}
        "400": {$ref: "#/components/responses/BadRequest"}
        "401": {$ref: "#/components/responses/Unauthorized"}
        "403": {$ref: "#/components/responses/Forbidden"}
        "404": {$ref: "#/components/responses/NotFound"}
        "409": {$ref: "#/components/responses/Conflict"}
        "503": {$ref: "#/components/responses/Unavailable"}
components:
  securitySchemes:
    bearer: {type: http, scheme: bearer}
  headers:
    Location:
      description: the URL of what was created
      schema: {type: string}
  parameters:
    Id:
      name: id
      in: path
      required: true
      description: "a positive integer id (anything else names nothing: 404)"
      schema: {type: integer, minimum: 1}
    Limit:
      name: limit
      in: query
      description: page size
      schema: {type: integer, minimum: 1, maximum: 1000, default: 50}
    Cursor:
      name: cursor
      in: query
      description: next_cursor of the previous page
      schema: {type: string}
  responses:
    BadRequest:
      description: "Not JSON (malformed_json), or a bad query or path value (bad_request: field names the parameter)"
      content:
        application/json:
          schema: {$ref: "#/components/schemas/Error"}
    Unauthorized:
      description: A write without the server's token
      content:
        application/json:
          schema: {$ref: "#/components/schemas/Error"}
    Forbidden:
      description: A Host the server does not answer to (any request), or a write whose Origin is another site
      content:
        application/json:
          schema: {$ref: "#/components/schemas/Error"}
    NotFound:
      description: No such resource
      content:
        application/json:
          schema: {$ref: "#/components/schemas/Error"}
    Conflict:
      description: The job's state does not allow it
      content:
        application/json:
          schema: {$ref: "#/components/schemas/Error"}
    LengthRequired:
      description: A chunked request body (send Content-Length)
      content:
        application/json:
          schema: {$ref: "#/components/schemas/Error"}
    PayloadTooLarge:
      description: Content-Length over --body-limit
      content:
        application/json:
          schema: {$ref: "#/components/schemas/Error"}
    UnsupportedMediaType:
      description: A body that is not Content-Type application/json, or a Content-Encoding body
      content:
        application/json:
          schema: {$ref: "#/components/schemas/Error"}
    InvalidField:
      description: Valid JSON, invalid value; field names it as the client wrote it
      content:
        application/json:
          schema: {$ref: "#/components/schemas/Error"}
    NotImplemented:
      description: Not built into this server
      content:
        application/json:
          schema: {$ref: "#/components/schemas/Error"}
    Unavailable:
      description: A limit reached (streams, queue), the database busy, or the server stopping
      content:
        application/json:
          schema: {$ref: "#/components/schemas/Error"}
  schemas:
    Error:
      type: object
      additionalProperties: false
      required: [error]
      properties:
        error:
          type: object
          additionalProperties: false
          required: [code, message, field]
          properties:
            code:
              type: string
              enum: [malformed_json, bad_request, unauthorized, forbidden, not_found, method_not_allowed,
                     request_timeout, conflict, length_required, payload_too_large, uri_too_long,
                     unsupported_media_type, range_not_satisfiable, invalid_field, header_too_large,
                     internal, database_corrupt, not_implemented, unavailable]
            message: {type: string}
            field: {type: string, nullable: true, example: params.omega_11, description: "the field at fault as the client wrote it (dotted path; query parameter name for 400 bad_request), null when none"}
    Health:
      type: object
      additionalProperties: false
      required: [status, version, api_version, db, uptime_s, stopping]
      properties:
        status: {type: string, enum: [ok, degraded]}
        version: {type: string, description: git describe of the build}
        api_version: {type: string, description: "info.version of this document, as compiled into the server", example: "1.2.0"}
        db: {type: string, enum: [ok, read-only, full, unavailable, corrupt], description: "full: under 1 MiB left beside the file; corrupt: the file is damaged (restore a backup, docs/deploy.md)"}
        schema_version: {type: integer, description: the database's schema version (absent when it does not answer)}
        uptime_s: {type: number}
        stopping: {type: boolean}
    NextCursor:
      type: string
      nullable: true
      description: pass as cursor for the next page; null on the last page
    Tags:
      type: array
      maxItems: 32
      items: {type: string, minLength: 1, maxLength: 64}
    Label:
      type: string
      maxLength: 200
    Axis3:
      type: array
      items: {type: number}
      minItems: 3
      maxItems: 3
      description: "[x, y, psi] (or surge, sway, yaw)"
    NullableAxis3:
      type: array
      items: {type: number, nullable: true}
      minItems: 3
      maxItems: 3
      description: "[x, y, psi]; null where it is undefined"
    ParamValues:
      type: object
      description: "parameter name to value, every parameter resolved; open_loop's tau_table as given"
      properties:
        tau_table: {type: array, items: {type: array, items: {type: number}, minItems: 4, maxItems: 4}}
      additionalProperties: {type: number}
    ParamInputs:
      type: object
      additionalProperties:
        oneOf: [{type: number}, {type: boolean}]
      description: "parameter name to value (true/false for switches mean 1/0); values within the schema's [min, max]; unknown names are 422"
    Vessel:
      type: object
      additionalProperties: false
      required: [name, m11, m22, m33, m23, m32, d11, d22, d23, d32, d33, d11q, d22q, d33q, length]
      properties:
        name: {type: string}
        m11: {type: number}
        m22: {type: number}
        m33: {type: number}
        m23: {type: number}
        m32: {type: number}
        d11: {type: number}
        d22: {type: number}
        d23: {type: number}
        d32: {type: number}
        d33: {type: number}
        d11q: {type: number}
        d22q: {type: number}
        d33q: {type: number}
        length: {type: number}
    Reference:
      type: object
      description: "kind and that kind's fields only (GET /api/schemas/scenario.json, $defs/reference)"
      additionalProperties: false
      required: [kind]
      properties:
        kind: {$ref: "#/components/schemas/ReferenceKind"}
        radius: {type: number}
        rate: {type: number}
        x0: {type: number}
        y0: {type: number}
        psi0: {type: number}
        speed: {type: number}
        smoothing: {type: number}
        leg_length: {type: number}
        spacing: {type: number}
        legs: {type: integer}
        waypoints:
          type: array
          items: {type: object, additionalProperties: false, required: [x, y], properties: {x: {type: number}, y: {type: number}}}
        table:
          type: array
          items:
            type: object
            additionalProperties: false
            required: [t, x, y, psi]
            properties: {t: {type: number}, x: {type: number}, y: {type: number}, psi: {type: number}}
    ReferenceKind:
      type: string
      enum: [circle, line, point, lemniscate, waypoints, lawnmower, table]
    Harmonic:
      type: object
      additionalProperties: false
      required: [omega, sin_amp, cos_amp]
      properties:
        omega: {type: number}
        sin_amp: {type: number}
        cos_amp: {type: number}
    DisturbanceAxis:
      type: object
      additionalProperties: false
      required: [constant, harmonics]
      properties:
        constant: {type: number}
        harmonics: {type: array, maxItems: 64, items: {$ref: "#/components/schemas/Harmonic"}}
    Disturbance:
      type: object
      additionalProperties: false
      required: [axes, gauss_markov, waves, current]
      properties:
        axes: {type: array, minItems: 3, maxItems: 3, items: {$ref: "#/components/schemas/DisturbanceAxis"}}
        gauss_markov:
          type: object
          additionalProperties: false
          required: [sigma, time_constant, seed]
          properties:
            sigma: {$ref: "#/components/schemas/Axis3"}
            time_constant: {$ref: "#/components/schemas/Axis3"}
            seed: {type: integer}
        waves:
          type: object
          additionalProperties: false
          required: [hs, tp, gamma, components, gain, seed]
          properties:
            hs: {type: number}
            tp: {type: number}
            gamma: {type: number}
            components: {type: integer}
            gain: {$ref: "#/components/schemas/Axis3"}
            seed: {type: integer}
        current:
          type: object
          additionalProperties: false
          required: [speed, direction]
          properties:
            speed: {type: number}
            direction: {type: number}
    Scenario:
      type: object
      description: A scenario in full, as the server runs it
      additionalProperties: false
      required: [name, description, vessel, reference, disturbance, theta, eta0, nu0, tau_max, tau_min, T, h, settle_time]
      properties:
        name: {type: string, description: "its own name, or <base>~<hash> for a changed base left unnamed"}
        description: {type: string}
        modified: {type: boolean, description: "present (true) for a derived name"}
        derived_from: {type: string, description: "the base of a derived name"}
        builtin: {type: boolean, description: "in the /api/scenarios routes: a built-in (read-only) or a stored scenario"}
        created_at: {type: string, description: "stored scenarios: when stored (ISO 8601)"}
        updated_at: {type: string, description: "stored scenarios: when last replaced"}
        vessel: {$ref: "#/components/schemas/Vessel"}
        controller_vessel: {$ref: "#/components/schemas/Vessel"}
        reference: {$ref: "#/components/schemas/Reference"}
        disturbance: {$ref: "#/components/schemas/Disturbance"}
        theta: {$ref: "#/components/schemas/Axis3"}
        eta0: {$ref: "#/components/schemas/Axis3"}
        nu0: {$ref: "#/components/schemas/Axis3"}
        tau_max: {$ref: "#/components/schemas/Axis3"}
        tau_min: {$ref: "#/components/schemas/Axis3"}
        T: {type: number, description: duration (s)}
        h: {type: number, description: step (s)}
        settle_time: {type: number, description: "(s) metrics after it are the settled ones"}
    ScenarioInput:
      type: object
      description: "A scenario as input: complete (no base: name, vessel, reference, tau_max, tau_min, T and h required, the rest at its default) or a patch of the built-in or stored scenario named by base. Every field with its bounds and unit: the JSON Schema at GET /api/schemas/scenario.json (docs/scenarios.md). vessel and controller_vessel may also be a built-in vessel's name."
      additionalProperties: false
      properties:
        base: {type: string, example: paper-case2}
        name: {type: string}
        description: {type: string}
        vessel:
          type: object
          additionalProperties: false
          properties:
            name: {type: string}
            m11: {type: number}
            m22: {type: number}
            m33: {type: number}
            d11: {type: number}
            d22: {type: number}
            d23: {type: number}
            d32: {type: number}
            d33: {type: number}
            m23: {type: number}
            m32: {type: number}
            d11q: {type: number}
            d22q: {type: number}
            d33q: {type: number}
            length: {type: number}
        modified: {type: boolean}
        derived_from: {type: string}
        controller_vessel:
          type: object
          nullable: true
          description: the controller's model (any fields; the rest from the vessel)
          additionalProperties: true
          properties:
            name: {type: string}
            m11: {type: number}
            m22: {type: number}
            m33: {type: number}
            d11: {type: number}
            d22: {type: number}
            d23: {type: number}
            d32: {type: number}
            d33: {type: number}
            m23: {type: number}
            m32: {type: number}
            d11q: {type: number}
            d22q: {type: number}
            d33q: {type: number}
            length: {type: number}
        reference:
          type: object
          additionalProperties: false
          properties:
            kind: {$ref: "#/components/schemas/ReferenceKind"}
            radius: {type: number}
            rate: {type: number}
            x0: {type: number}
            y0: {type: number}
            psi0: {type: number}
            speed: {type: number}
            smoothing: {type: number}
            leg_length: {type: number}
            spacing: {type: number}
            legs: {type: integer}
            waypoints: {type: array, items: {type: object, additionalProperties: true}}
            table: {type: array, items: {type: object, additionalProperties: true}}
        disturbance:
          type: object
          nullable: true
          additionalProperties: false
          description: null is no disturbance; a preset, then axes replacing all three axes
          properties:
            preset: {type: string, enum: [none, paper-case1, paper-case2]}
            axes: {type: array, minItems: 3, maxItems: 3, items: {$ref: "#/components/schemas/DisturbanceAxisInput"}}
            gauss_markov: {type: object, additionalProperties: true}
            waves: {type: object, additionalProperties: true}
            current: {type: object, additionalProperties: true}
        theta: {$ref: "#/components/schemas/Axis3"}
        eta0: {$ref: "#/components/schemas/Axis3"}
        nu0: {$ref: "#/components/schemas/Axis3"}
        tau_max: {$ref: "#/components/schemas/Axis3"}
        tau_min: {$ref: "#/components/schemas/Axis3"}
        T: {type: number}
        h: {type: number, exclusiveMinimum: true, minimum: 0}
        settle_time: {type: number}

    DisturbanceAxisInput:
      type: object
      additionalProperties: false
      properties:
        constant: {type: number}
        harmonics:
          type: array
          maxItems: 64
          items:
            type: object
            additionalProperties: false
            properties:
              omega: {type: number}
              sin_amp: {type: number}
              cos_amp: {type: number}
    ScenarioChoice:
      description: a built-in scenario's name, or a scenario object
      oneOf:
        - {type: string, example: paper-case1}
        - {$ref: "#/components/schemas/ScenarioInput"}
    ScenarioPreviewRequest:
      type: object
      additionalProperties: false
      required: [scenario]
      properties:
        scenario: {$ref: "#/components/schemas/ScenarioChoice"}
        overrides:
          description: any scenario field to change, as in POST /api/runs
          allOf: [{$ref: "#/components/schemas/ScenarioInput"}]
        points: {type: integer, minimum: 2, maximum: 10000, default: 2000, description: samples in the answer (at most)}
    ScenarioPreview:
      type: object
      additionalProperties: false
      required: [name, T, h, points, t, reference, disturbance]
      properties:
        name: {type: string}
        T: {type: number, description: horizon (s)}
        h: {type: number, description: step (s)}
        points: {type: integer, description: samples in every series below}
        t: {type: array, items: {type: number}, description: "sample times (s): steps of the grid k h"}
        reference:
          type: object
          additionalProperties: false
          required: [kind, x_d, y_d, psi_d, waypoints]
          properties:
            kind: {$ref: "#/components/schemas/ReferenceKind"}
            x_d: {type: array, items: {type: number}, description: (m)}
            y_d: {type: array, items: {type: number}, description: (m)}
            psi_d: {type: array, items: {type: number}, description: (rad)}
            waypoints:
              type: array
              description: the corner points of a waypoint or lawn-mower path ([x, y] in m); empty for other kinds
              items: {type: array, items: {type: number}, minItems: 2, maxItems: 2}
        disturbance:
          type: object
          additionalProperties: false
          required: [b1, b2, b3, current]
          properties:
            b1: {type: array, items: {type: number}, description: "true b in surge (N): constant, harmonics, waves and Gauss-Markov"}
            b2: {type: array, items: {type: number}, description: true b in sway (N)}
            b3: {type: array, items: {type: number}, description: true b in yaw (N m)}
            current:
              type: object
              nullable: true
              description: the ocean current (null when there is none)
              additionalProperties: false
              required: [speed, direction, vx, vy, u_c, v_c]
              properties:
                speed: {type: number, description: V_c (m/s)}
                direction: {type: number, description: "beta_c (rad): where it flows towards, from the x axis"}
                vx: {type: number, description: earth-frame x velocity (m/s)}
                vy: {type: number, description: earth-frame y velocity (m/s)}
                u_c: {type: array, items: {type: number}, description: "body-frame surge current (m/s) of a vessel on the reference (heading psi_d)"}
                v_c: {type: array, items: {type: number}, description: "body-frame sway current (m/s), the same"}
    ParamSpec:
      type: object
      additionalProperties: false
      required: [name, default, min, max, unit, doc, tunable, scale]
      properties:
        name: {type: string}
        default: {type: number}
        min: {type: number}
        max: {type: number}
        unit: {type: string}
        doc: {type: string}
        tunable: {type: boolean}
        scale: {$ref: "#/components/schemas/Scale"}
    Scale:
      type: string
      enum: [linear, log]
    Controller:
      type: object
      additionalProperties: false
      required: [name, summary, params]
      properties:
        name: {type: string}
        summary: {type: string}
        params: {type: array, items: {$ref: "#/components/schemas/ParamSpec"}}
    RunRequest:
      type: object
      required: [scenario, controller]
      additionalProperties: false
      properties:
        scenario: {$ref: "#/components/schemas/ScenarioChoice"}
        controller: {type: string, example: tlc}
        params: {$ref: "#/components/schemas/ParamInputs"}
        tau_table: {type: array, items: {type: array, items: {type: number}, minItems: 4, maxItems: 4}, description: "open_loop only: rows [t, tau_u, tau_v, tau_r]"}
        overrides: {$ref: "#/components/schemas/ScenarioInput"}
        tags: {$ref: "#/components/schemas/Tags"}
        label: {$ref: "#/components/schemas/Label"}
        record_every: {$ref: "#/components/schemas/RecordEvery"}
        storage: {$ref: "#/components/schemas/RunStorage"}
    RunStorage:
      type: object
      additionalProperties: false
      description: how the run's series is stored (docs/storage.md, "Compressed series")
      properties:
        series:
          type: string
          enum: [lossless, float32]
          default: lossless
          description: "lossless: zstd, bit-exact; float32: each value rounded to float32 (lossy, about 4.5x smaller), t kept exact"
    RecordEvery:
      type: integer
      minimum: 1
      maximum: 1000000
      default: 1
      description: keep every k-th sample in the stored series
    RunStatus:
      type: string
      enum: [done, diverged]
    Run:
      type: object
      additionalProperties: false
      required: [id, created_at, label, tags, scenario, controller, params, metrics, itae, itae_sum, engine_version, status, wall_ms, samples, channels, links]
      properties:
        id: {type: integer}
        created_at: {type: string, format: date-time}
        label: {type: string}
        tags: {type: array, items: {type: string}}
        scenario: {type: string}
        controller: {type: string}
        params: {$ref: "#/components/schemas/ParamValues"}
        metrics: {$ref: "#/components/schemas/Metrics"}
        itae: {$ref: "#/components/schemas/NullableAxis3"}
        itae_sum: {type: number, nullable: true}
        engine_version: {type: string}
        status: {$ref: "#/components/schemas/RunStatus"}
        wall_ms: {type: number}
        samples: {type: integer}
        channels: {type: integer}
        scenario_spec: {description: "the scenario as it ran (GET /api/runs/{id} only)", allOf: [{$ref: "#/components/schemas/Scenario"}]}
        links:
          type: object
          additionalProperties: false
          required: [self, series, csv]
          properties:
            self: {type: string}
            series: {type: string}
            csv: {type: string}
    RunDetail:
      description: A run as GET /api/runs/{id} answers it, always with scenario_spec
      allOf:
        - {$ref: "#/components/schemas/Run"}
        - type: object
          required: [scenario_spec]
          properties:
            scenario_spec: {$ref: "#/components/schemas/Scenario"}
    Metrics:
      type: object
      additionalProperties: false
      required: [itae, itae_sum, itae_vs_filtered, iae, ise, max_error_after_settle, control_energy, total_variation, saturated_fraction, settle_time, steps, wall_ms, diverged]
      properties:
        itae: {$ref: "#/components/schemas/NullableAxis3"}
        itae_sum: {type: number, nullable: true}
        itae_vs_filtered: {$ref: "#/components/schemas/NullableAxis3"}
        iae: {$ref: "#/components/schemas/NullableAxis3"}
        ise: {$ref: "#/components/schemas/NullableAxis3"}
        max_error_after_settle: {$ref: "#/components/schemas/NullableAxis3"}
        control_energy: {$ref: "#/components/schemas/NullableAxis3"}
        total_variation: {$ref: "#/components/schemas/NullableAxis3"}
        saturated_fraction: {$ref: "#/components/schemas/NullableAxis3"}
        settle_time: {type: number}
        steps: {type: integer}
        wall_ms: {type: number}
        diverged: {type: boolean}
        diverged_at: {type: number, description: only when diverged}
    Series:
      type: object
      additionalProperties: false
      required: [run_id, source_samples, decimated, channels]
      properties:
        run_id: {type: integer}
        source_samples: {type: integer}
        decimated: {type: boolean}
        channels:
          type: array
          items:
            type: object
            additionalProperties: false
            required: [name, t, values]
            properties:
              name: {type: string}
              t: {type: array, items: {type: number}}
              values: {type: array, items: {type: number, nullable: true}, description: non-finite values are null}
    CompareRequest:
      type: object
      required: [scenario, controllers]
      additionalProperties: false
      properties:
        scenario: {$ref: "#/components/schemas/ScenarioChoice"}
        controllers: {type: array, minItems: 1, maxItems: 8, items: {type: string}, uniqueItems: true}
        params:
          type: object
          description: "keyed by controller: {tlc: {omega_11: 2}}"
          additionalProperties: {$ref: "#/components/schemas/ParamInputs"}
        overrides: {$ref: "#/components/schemas/ScenarioInput"}
        tags: {$ref: "#/components/schemas/Tags"}
        label: {$ref: "#/components/schemas/Label"}
        record_every: {$ref: "#/components/schemas/RecordEvery"}
    Comparison:
      type: object
      additionalProperties: false
      required: [id, created_at, label, scenario, run_ids, table, links]
      properties:
        id: {type: integer}
        created_at: {type: string, format: date-time}
        label: {type: string}
        scenario: {type: string, nullable: true}
        run_ids: {type: array, items: {type: integer}}
        table:
          type: array
          items:
            type: object
            additionalProperties: false
            required: [run_id, controller, status, itae, itae_sum, itae_ratio_to_best, ratio_to_best, metrics, links]
            properties:
              run_id: {type: integer}
              controller: {type: string}
              status: {$ref: "#/components/schemas/RunStatus"}
              itae: {$ref: "#/components/schemas/NullableAxis3"}
              itae_sum: {type: number, nullable: true}
              itae_ratio_to_best: {$ref: "#/components/schemas/NullableAxis3"}
              ratio_to_best:
                type: object
                description: "per compared metric its [x, y, psi] ratio to the best run's (1 is the best, null where not finite), and itae_sum's; the CLI's compare --json gives the same"
                additionalProperties: false
                required: [itae, iae, max_error_after_settle, control_energy, saturated_fraction, itae_sum]
                properties:
                  itae: {$ref: "#/components/schemas/NullableAxis3"}
                  iae: {$ref: "#/components/schemas/NullableAxis3"}
                  max_error_after_settle: {$ref: "#/components/schemas/NullableAxis3"}
                  control_energy: {$ref: "#/components/schemas/NullableAxis3"}
                  saturated_fraction: {$ref: "#/components/schemas/NullableAxis3"}
                  itae_sum: {type: number, nullable: true}
              metrics: {$ref: "#/components/schemas/Metrics"}
              links:
                type: object
                additionalProperties: false
                required: [run]
                properties:
                  run: {type: string}
        links:
          type: object
          additionalProperties: false
          required: [self]
          properties:
            self: {type: string}
    Algorithm:
      type: string
      enum: [auto, GN_DIRECT_L, GN_CRS2_LM, GN_ISRES, GN_ESCH, LN_BOBYQA, LN_NELDERMEAD, LN_SBPLX, LN_COBYLA,
             "pagmo:cmaes", "pagmo:xnes", "pagmo:sade", "pagmo:pso", "pagmo:nsga2", "pagmo:moead"]
    KeepRuns:
      type: string
      enum: [best, all, none]
      description: which evaluations' runs are stored
    ObjectiveMetric:
      type: string
      enum: [itae, itae_vs_filtered, iae, ise, max_error_after_settle]
    TuningRequest:
      type: object
      description: The tuner's spec (docs/tuning.md) and the job's label
      additionalProperties: false
      required: [controller, scenarios]
      properties:
        label: {$ref: "#/components/schemas/Label"}
        controller: {type: string, example: pid}
        scenarios:
          type: array
          minItems: 1
          items:
            anyOf:
              - {$ref: "#/components/schemas/ScenarioChoice"}
              - {$ref: "#/components/schemas/EnsembleEntryInput"}
        parameters:
          type: array
          description: the tuned parameters (default every tunable one), a name or a range
          items:
            oneOf:
              - {type: string}
              - type: object
                additionalProperties: false
                required: [name]
                properties:
                  name: {type: string}
                  min: {type: number}
                  max: {type: number}
                  scale: {$ref: "#/components/schemas/Scale"}
        fixed: {$ref: "#/components/schemas/ParamInputs"}
        objective:
          type: object
          additionalProperties: false
          properties:
            metric: {$ref: "#/components/schemas/ObjectiveMetric"}
            weights: {$ref: "#/components/schemas/Axis3"}
            aggregate: {type: string, enum: [sum, max]}
            effort_weight: {type: number}
            saturation_weight: {type: number}
            tv_weight: {type: number, description: weight of the total variation of tau (chattering)}
            scenario_weights: {type: array, items: {type: number}, description: "one per plain (non-ensemble) scenario, in order"}
        objectives:
          type: array
          description: pagmo:nsga2 and pagmo:moead only, 2 to 8 terms
          items: {$ref: "#/components/schemas/ObjectiveTerm"}
        constraints: {type: array, items: {type: string}, example: ["max_error_after_settle[0] < 0.5"]}
        algorithm: {$ref: "#/components/schemas/Algorithm"}
        local_refine: {type: boolean}
        local_starts: {type: integer, minimum: 1, maximum: 8, description: "a refinement's local optimisers, from as many distinct best points, run in lockstep (default 1)"}
        max_evals: {type: integer, minimum: 1, maximum: 1000000}
        max_seconds: {type: number}
        seed: {type: integer, minimum: 0, maximum: 4294967295}
        threads: {type: integer, minimum: 1, maximum: 64}
        keep_runs: {$ref: "#/components/schemas/KeepRuns"}
    TuningSpec:
      type: object
      description: The spec as the job runs it (every default filled in)
      additionalProperties: false
      required: [controller, scenarios, parameters, fixed, objective, constraints, algorithm, local_refine, local_starts, max_evals, max_seconds, seed, threads, keep_runs]
      properties:
        controller: {type: string}
        scenarios:
          type: array
          items:
            description: a built-in scenario's name, or the scenario in full when it differs from every built-in one, or an ensemble (after the plain scenarios)
            oneOf:
              - {type: string}
              - {$ref: "#/components/schemas/Scenario"}
              - type: object
                additionalProperties: false
                required: [ensemble]
                properties:
                  ensemble: {$ref: "#/components/schemas/Ensemble"}
        parameters:
          type: array
          items:
            type: object
            additionalProperties: false
            required: [name]
            properties:
              name: {type: string}
              min: {type: number}
              max: {type: number}
              scale: {$ref: "#/components/schemas/Scale"}
        fixed: {$ref: "#/components/schemas/ParamValues"}
        objective:
          type: object
          additionalProperties: false
          required: [metric, weights, aggregate, effort_weight, saturation_weight]
          properties:
            metric: {$ref: "#/components/schemas/ObjectiveMetric"}
            weights: {$ref: "#/components/schemas/Axis3"}
            aggregate: {type: string, enum: [sum, max]}
            effort_weight: {type: number}
            saturation_weight: {type: number}
            tv_weight: {type: number}
            scenario_weights: {type: array, items: {type: number}}
        objectives: {type: array, items: {$ref: "#/components/schemas/ObjectiveTerm"}}
        constraints: {type: array, items: {type: string}}
        algorithm: {$ref: "#/components/schemas/Algorithm"}
        local_refine: {type: boolean}
        local_starts: {type: integer}
        max_evals: {type: integer}
        max_seconds: {type: number}
        seed: {type: integer}
        threads: {type: integer}
        keep_runs: {$ref: "#/components/schemas/KeepRuns"}
    JobStatus:
      type: string
      enum: [queued, running, done, failed, cancelled, interrupted]
    Job:
      type: object
      additionalProperties: false
      required: [id, label, status, error, spec, created_at, started_at, finished_at, updated_at, elapsed_s, evaluations, best, result, ensembles, pareto, links]
      properties:
        id: {type: integer}
        label: {type: string}
        status: {$ref: "#/components/schemas/JobStatus"}
        error: {type: string, nullable: true}
        spec: {$ref: "#/components/schemas/TuningSpec"}
        created_at: {type: string, format: date-time}
        started_at: {type: string, format: date-time, nullable: true}
        finished_at: {type: string, format: date-time, nullable: true}
        updated_at: {type: string, format: date-time}
        elapsed_s: {type: number}
        evaluations: {type: integer, description: evaluations done}
        best:
          type: object
          nullable: true
          additionalProperties: false
          required: [objective, params, index, run_id]
          properties:
            objective: {type: number}
            params: {$ref: "#/components/schemas/ParamValues"}
            index: {type: integer, nullable: true}
            run_id: {type: integer, nullable: true}
        result: {$ref: "#/components/schemas/JobResult"}
        ensembles: {type: array, items: {$ref: "#/components/schemas/EnsembleReport"}, description: "the result's ensembles ([] until the job has them)"}
        pareto: {type: array, items: {$ref: "#/components/schemas/ParetoPoint"}, description: "the result's Pareto front ([] unless multi-objective)"}
        links:
          type: object
          additionalProperties: false
          required: [self, evaluations, events, cancel, resume]
          properties:
            self: {type: string}
            evaluations: {type: string}
            events: {type: string}
            cancel: {type: string}
            resume: {type: string}
    JobResult:
      type: object
      nullable: true
      description: "null before the baseline; then {baseline}; at the end also best, evaluations, seconds, id, stop_reason, best_runs"
      additionalProperties: false
      required: [baseline]
      properties:
        baseline: {$ref: "#/components/schemas/TuningEvaluation"}
        best:
          type: object
          nullable: true
          additionalProperties: false
          required: [objective, params]
          properties:
            objective: {type: number}
            params: {$ref: "#/components/schemas/ParamValues"}
        evaluations: {type: integer}
        seconds: {type: number}
        id: {type: integer, nullable: true}
        stop_reason: {type: string}
        best_runs: {type: array, items: {type: integer}, description: "run ids kept for keep_runs best, one per scenario"}
        ensembles: {type: array, items: {$ref: "#/components/schemas/EnsembleReport"}, description: one per ensemble of the spec}
        pareto: {type: array, items: {$ref: "#/components/schemas/ParetoPoint"}, description: "multi-objective jobs: the non-dominated feasible evaluations, by index; else []"}
    ObjectiveTerm:
      type: object
      additionalProperties: false
      required: [metric]
      properties:
        metric: {type: string, enum: [itae, itae_vs_filtered, iae, ise, max_error_after_settle, effort, saturation]}
        weights: {$ref: "#/components/schemas/Axis3"}
    Distribution:
      type: object
      description: exactly one of these (x the base value, U uniform, N standard normal)
      additionalProperties: false
      minProperties: 1
      maxProperties: 1
      properties:
        rel_uniform: {type: number, minimum: 0, maximum: 1, description: "x (1 + U(-a, a))"}
        rel_normal: {type: number, minimum: 0, maximum: 1, description: "x (1 + s N)"}
        add_uniform: {type: number, minimum: 0, description: "x + U(-a, a)"}
        normal: {type: number, minimum: 0, description: "x + s N"}
        uniform: {type: array, items: {type: number}, minItems: 2, maxItems: 2, description: "U(lo, hi)"}
    EnsembleVary:
      type: object
      description: "quantity -> distribution; quantities: vessel.m11 .. vessel.d33, theta, eta0, nu0, tau_max, tau_min, tau_limits, disturbance.amplitude, disturbance.phase, disturbance.constant"
      additionalProperties: {$ref: "#/components/schemas/Distribution"}
    EnsembleAggregate:
      type: string
      enum: [mean, max, cvar, quantile]
    EnsembleInput:
      type: object
      description: A scenario ensemble (docs/tuning.md)
      additionalProperties: false
      required: [base]
      properties:
        base: {$ref: "#/components/schemas/ScenarioChoice"}
        samples: {type: integer, minimum: 1, maximum: 4096}
        seed: {type: integer, minimum: 0}
        vary: {$ref: "#/components/schemas/EnsembleVary"}
        aggregate: {$ref: "#/components/schemas/EnsembleAggregate"}
        alpha: {type: number, description: "cvar: the worst fraction averaged"}
        q: {type: number, minimum: 0, maximum: 1, description: "quantile: which one"}
        held_out_seed: {type: integer, minimum: 0, nullable: true, description: "default seed + 1"}
    EnsembleEntryInput:
      type: object
      additionalProperties: false
      required: [ensemble]
      properties:
        ensemble: {$ref: "#/components/schemas/EnsembleInput"}
    Ensemble:
      type: object
      additionalProperties: false
      required: [base, samples, seed, vary, aggregate, alpha, q, held_out_seed]
      properties:
        base:
          oneOf:
            - {type: string}
            - {$ref: "#/components/schemas/Scenario"}
        samples: {type: integer}
        seed: {type: integer}
        vary: {$ref: "#/components/schemas/EnsembleVary"}
        aggregate: {$ref: "#/components/schemas/EnsembleAggregate"}
        alpha: {type: number}
        q: {type: number}
        held_out_seed: {type: integer}
    Spread:
      type: object
      additionalProperties: false
      required: [min, median, p90, max]
      properties:
        min: {type: number}
        median: {type: number}
        p90: {type: number}
        max: {type: number}
    AxisSpread:
      type: object
      additionalProperties: false
      required: [axis, min, median, p90, max]
      properties:
        axis: {type: string, enum: [x, y, psi]}
        min: {type: number}
        median: {type: number}
        p90: {type: number}
        max: {type: number}
    EnsembleDistribution:
      type: object
      additionalProperties: false
      required: [axes, cost, worst_index, aggregate, diverged]
      properties:
        axes: {type: array, minItems: 3, maxItems: 3, items: {$ref: "#/components/schemas/AxisSpread"}, description: "the objective's metric per axis"}
        cost: {$ref: "#/components/schemas/Spread"}
        worst_index: {type: integer, description: the sample with the highest cost}
        aggregate: {type: number, description: the ensemble's aggregate of the sample costs}
        diverged: {type: boolean}
    EnsembleReport:
      type: object
      additionalProperties: false
      required: [index, base, samples, seed, held_out_seed, metric, best, baseline, held_out]
      properties:
        index: {type: integer, description: "k of /api/tunings/{id}/ensembles/{k}/samples/{i}"}
        base: {type: string}
        samples: {type: integer}
        seed: {type: integer}
        held_out_seed: {type: integer}
        metric: {type: string}
        best: {$ref: "#/components/schemas/EnsembleDistribution"}
        baseline: {$ref: "#/components/schemas/EnsembleDistribution"}
        held_out:
          type: object
          nullable: true
          description: null when the job was cancelled before the held-out runs
          additionalProperties: false
          required: [best, baseline]
          properties:
            best: {$ref: "#/components/schemas/EnsembleDistribution"}
            baseline: {$ref: "#/components/schemas/EnsembleDistribution"}
    ParetoPoint:
      type: object
      additionalProperties: false
      required: [index, params, objectives]
      properties:
        index: {type: integer, description: the evaluation}
        params: {$ref: "#/components/schemas/ParamValues"}
        objectives: {type: array, items: {type: number}, description: "the spec's objectives, in order"}
    ScenarioOutcome:
      type: object
      additionalProperties: false
      required: [scenario, cost, metrics]
      properties:
        scenario: {type: string}
        cost: {type: number, nullable: true}
        metrics: {$ref: "#/components/schemas/Metrics"}
    TuningEvaluation:
      type: object
      description: One evaluation of the tuner (the baseline is the one at the defaults, index -1)
      additionalProperties: false
      required: [index, stage, params, objective, search_value, feasible, diverged, seconds, best_index, best_objective, scenarios]
      properties:
        index: {type: integer}
        stage: {type: string}
        params: {$ref: "#/components/schemas/ParamValues"}
        requested: {$ref: "#/components/schemas/ParamValues"}
        objective: {type: number, nullable: true}
        search_value: {type: number, nullable: true}
        feasible: {type: boolean}
        diverged: {type: boolean}
        seconds: {type: number}
        best_index: {type: integer}
        best_objective: {type: number, nullable: true}
        scenarios: {type: array, items: {$ref: "#/components/schemas/ScenarioOutcome"}}
    Evaluation:
      type: object
      additionalProperties: false
      required: [index, params, objective, metrics, run_id, created_at]
      properties:
        index: {type: integer}
        params: {$ref: "#/components/schemas/ParamValues"}
        objective: {type: number, nullable: true}
        metrics:
          description: the tuner's whole record of the evaluation; null when none was stored
          anyOf:
            - {$ref: "#/components/schemas/TuningEvaluation"}
            - {type: object, nullable: true, enum: [null]}
        run_id: {type: integer, nullable: true}
        created_at: {type: string, format: date-time}
    CancelAnswer:
      type: object
      additionalProperties: false
      required: [id, status]
      properties:
        id: {type: integer}
        status: {type: string, enum: [cancelling, cancelled]}
    StateEvent:
      type: object
      description: "event: state. The job's state changed; error when it failed"
      additionalProperties: false
      required: [id, state]
      properties:
        id: {type: integer}
        state: {$ref: "#/components/schemas/JobStatus"}
        error: {type: string}
    BaselineEvent:
      type: object
      description: "event: baseline. The objective at the controller's defaults"
      additionalProperties: false
      required: [objective, params]
      properties:
        objective: {type: number, nullable: true}
        params: {$ref: "#/components/schemas/ParamValues"}
    StageEvent:
      type: object
      description: "event: stage. A search stage starts; it runs until budget_end evaluations"
      additionalProperties: false
      required: [stage, algorithm, budget_end]
      properties:
        stage: {type: string}
        algorithm: {type: string}
        budget_end: {type: integer}
    Progress:
      type: object
      additionalProperties: false
      required: [done, budget, best_objective, best_index, elapsed_seconds, eta_seconds, stage]
      properties:
        done: {type: integer}
        budget: {type: integer}
        best_objective: {type: number, nullable: true}
        best_index: {type: integer}
        elapsed_seconds: {type: number}
        eta_seconds: {type: number, nullable: true}
        stage: {type: string}
    EvaluationEvent:
      type: object
      description: "event: evaluation. One evaluation (the fields of TuningEvaluation) and the job's progress"
      additionalProperties: false
      required: [index, stage, params, objective, search_value, feasible, diverged, seconds, best_index, best_objective, scenarios, progress]
      properties:
        index: {type: integer}
        stage: {type: string}
        params: {$ref: "#/components/schemas/ParamValues"}
        requested: {$ref: "#/components/schemas/ParamValues"}
        objective: {type: number, nullable: true}
        search_value: {type: number, nullable: true}
        feasible: {type: boolean}
        diverged: {type: boolean}
        seconds: {type: number}
        best_index: {type: integer}
        best_objective: {type: number, nullable: true}
        scenarios: {type: array, items: {$ref: "#/components/schemas/ScenarioOutcome"}}
        progress: {$ref: "#/components/schemas/Progress"}
    SseMessage:
      description: One event of the stream
      oneOf:
        - type: object
          additionalProperties: false
          required: [id, event, data]
          properties:
            id: {type: integer, minimum: 1}
            event: {type: string, enum: [state]}
            data: {$ref: "#/components/schemas/StateEvent"}
        - type: object
          additionalProperties: false
          required: [id, event, data]
          properties:
            id: {type: integer, minimum: 1}
            event: {type: string, enum: [baseline]}
            data: {$ref: "#/components/schemas/BaselineEvent"}
        - type: object
          additionalProperties: false
          required: [id, event, data]
          properties:
            id: {type: integer, minimum: 1}
            event: {type: string, enum: [stage]}
            data: {$ref: "#/components/schemas/StageEvent"}
        - type: object
          additionalProperties: false
          required: [id, event, data]
          properties:
            id: {type: integer, minimum: 1}
            event: {type: string, enum: [evaluation]}
            data: {$ref: "#/components/schemas/EvaluationEvent"}
