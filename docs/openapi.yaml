openapi: 3.0.3
info:
  title: vesseltune API
  version: "1"
  description: |
    Simulate, compare and auto-tune trajectory-tracking controllers for surface
    vessels. JSON in, JSON (or CSV, or Server-Sent Events) out. Script users: see
    docs/api.md. Every error has the same body (Error below) and one of the
    statuses 400 (not JSON, or a bad query/path value), 401 (a write without the
    token), 404, 405, 409 (state conflict), 413 (body over the limit, default
    1 MiB), 422 (valid JSON, invalid value: the field is named), 501 (not built
    in), 503 (a limit reached, or the server is stopping). A 500 is a bug.
    Writes (POST, PATCH, DELETE) need `Authorization: Bearer TOKEN` when the server was
    started with --token or VESSELTUNE_TOKEN; reads are open.
servers:
  - url: http://127.0.0.1:8080
security:
  - {}
  - bearer: []
paths:
  /api/health:
    get:
      summary: Liveness and the database's state
      security: []
      responses:
        "200":
          description: Healthy
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Health"}
        "503":
          description: The database does not answer (status "degraded")
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Health"}
  /metrics:
    get:
      summary: Prometheus text format (version 0.0.4)
      description: |
        vesseltune_http_requests_total{method,route,status} (route is the
        pattern, e.g. /api/runs/{id}), vesseltune_http_request_duration_seconds
        (histogram), vesseltune_runs_stored, vesseltune_jobs{state},
        vesseltune_simulations_total, vesseltune_simulation_steps_total,
        vesseltune_simulation_seconds_total, vesseltune_simulation_steps_per_second.
      security: []
      responses:
        "200":
          description: Metrics
          content:
            text/plain: {schema: {type: string}}
  /api/openapi.yaml:
    get:
      summary: This document
      security: []
      responses:
        "200":
          description: The OpenAPI description compiled into the server
          content:
            application/yaml: {schema: {type: string}}
  /api/scenarios:
    get:
      summary: The built-in scenarios, in full
      security: []
      responses:
        "200":
          description: Scenarios
          content:
            application/json:
              schema:
                type: object
                properties:
                  items: {type: array, items: {$ref: "#/components/schemas/Scenario"}}
  /api/scenarios/{name}:
    get:
      summary: One built-in scenario
      security: []
      parameters:
        - {name: name, in: path, required: true, schema: {type: string}, example: paper-case1}
      responses:
        "200":
          description: The scenario
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Scenario"}
        "404": {$ref: "#/components/responses/Error"}
  /api/controllers:
    get:
      summary: The controllers with their parameter schemas
      security: []
      responses:
        "200":
          description: Controllers
          content:
            application/json:
              schema:
                type: object
                properties:
                  items: {type: array, items: {$ref: "#/components/schemas/Controller"}}
  /api/controllers/{name}:
    get:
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
        "404": {$ref: "#/components/responses/Error"}
  /api/runs:
    post:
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
            Location: {schema: {type: string}}
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Run"}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "413": {$ref: "#/components/responses/Error"}
        "422": {$ref: "#/components/responses/Error"}
    get:
      summary: List stored runs (filters, sort, cursor pagination)
      security: []
      parameters:
        - {name: scenario, in: query, schema: {type: string}}
        - {name: controller, in: query, schema: {type: string}}
        - {name: tag, in: query, schema: {type: string}, description: runs having this tag}
        - {name: label, in: query, schema: {type: string}}
        - {name: status, in: query, schema: {type: string, enum: [done, diverged]}}
        - {name: created_after, in: query, schema: {type: string}, description: "ISO 8601 UTC (2026-12-14T19:00:00Z) or Unix ms; inclusive (alias created_from)"}
        - {name: created_before, in: query, schema: {type: string}, description: "exclusive (alias created_to)"}
        - name: sort
          in: query
          schema: {type: string, default: -created, enum: [created, -created, itae_sum, -itae_sum, itae_x, -itae_x, itae_y, -itae_y, itae_psi, -itae_psi, id, -id]}
        - {name: limit, in: query, schema: {type: integer, minimum: 1, maximum: 1000, default: 50}}
        - {name: cursor, in: query, schema: {type: string}, description: next_cursor of the previous page}
      responses:
        "200":
          description: One page, newest first by default
          content:
            application/json:
              schema:
                type: object
                properties:
                  items: {type: array, items: {$ref: "#/components/schemas/Run"}}
                  next_cursor: {type: string, nullable: true, description: null on the last page}
        "400": {$ref: "#/components/responses/Error"}
  /api/runs/{id}:
    parameters:
      - {$ref: "#/components/parameters/Id"}
    get:
      summary: One run, with the scenario as it ran (scenario_spec)
      security: []
      responses:
        "200":
          description: The run
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Run"}
        "404": {$ref: "#/components/responses/Error"}
    patch:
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
                tags: {type: array, maxItems: 32, items: {type: string, minLength: 1, maxLength: 64}}
      responses:
        "200":
          description: The run with its new tags
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Run"}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
        "422": {$ref: "#/components/responses/Error"}
    delete:
      summary: Delete the run and its series
      responses:
        "204": {description: Deleted}
        "401": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
  /api/runs/{id}/series:
    get:
      summary: The run's time series, whole or decimated for plotting
      description: |
        Min/max decimation: the samples are cut into max_points / 2 buckets and
        each keeps its minimum and maximum (first and last samples always kept),
        so spikes and saturation survive. Each channel has its own t. Without
        max_points every sample is returned.
      security: []
      parameters:
        - {$ref: "#/components/parameters/Id"}
        - {name: channels, in: query, schema: {type: string}, example: "x,y,tau1", description: "comma-separated channel names (default all): t, x, y, psi, x_d, y_d, psi_d, x_f, y_f, psi_f, u, v, r, u_c, v_c, r_c, tau_o1..3, tau1..3, d1..3, d_hat1..3, xi1..3, xi_hat1..3, zeta1..3, phi_hat, omega_hat1..3 (GET /api/runs/{id} has the stored names)"}
        - {name: max_points, in: query, schema: {type: integer, minimum: 2}}
        - {name: t_from, in: query, description: "only samples with t >= t_from (s), decimated within the window", schema: {type: number}}
        - {name: t_to, in: query, description: "only samples with t <= t_to (s); 400 when below t_from", schema: {type: number}}
      responses:
        "200":
          description: The series
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Series"}
        "400": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
  /api/runs/{id}.csv:
    get:
      summary: The run's whole series as CSV (header of channel names, one row per sample)
      security: []
      parameters:
        - {$ref: "#/components/parameters/Id"}
      responses:
        "200":
          description: CSV, numbers in shortest round-trip form
          content:
            text/csv: {schema: {type: string}}
        "404": {$ref: "#/components/responses/Error"}
  /api/compare:
    post:
      summary: Run several controllers on one scenario; store the runs and the comparison
      description: Every controller's parameters are validated before the first simulation, so a bad request stores nothing.
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: "#/components/schemas/CompareRequest"}
      responses:
        "201":
          description: The comparison with its metrics table
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Comparison"}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "413": {$ref: "#/components/responses/Error"}
        "422": {$ref: "#/components/responses/Error"}
  /api/comparisons/{id}:
    get:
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
        "404": {$ref: "#/components/responses/Error"}
  /api/tunings:
    post:
      summary: Start a tuning job (the tuner's spec, plus an optional label) on the server's worker pool
      description: Jobs run --job-workers at a time (default 1), queued beyond that (503 when the queue is full).
      requestBody:
        required: true
        content:
          application/json:
            schema: {type: object, description: "The tuning spec of docs/tuning.md (controller, scenarios, parameters, fixed, objective, constraints, algorithm, local_refine, max_evals, max_seconds, seed, threads, keep_runs) and label"}
      responses:
        "202":
          description: Queued (Location is the job's URL)
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Job"}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "422": {$ref: "#/components/responses/Error"}
        "503": {$ref: "#/components/responses/Error"}
    get:
      summary: List tuning jobs, newest first
      security: []
      parameters:
        - {name: label, in: query, schema: {type: string}, description: "e.g. nightly; with limit=1 the latest nightly result"}
        - {name: status, in: query, schema: {type: string, enum: [queued, running, done, failed, cancelled, interrupted]}}
        - {name: limit, in: query, schema: {type: integer, minimum: 1, maximum: 1000, default: 50}}
        - {name: cursor, in: query, schema: {type: string}}
      responses:
        "200":
          description: One page
          content:
            application/json:
              schema:
                type: object
                properties:
                  items: {type: array, items: {$ref: "#/components/schemas/Job"}}
                  next_cursor: {type: string, nullable: true}
        "400": {$ref: "#/components/responses/Error"}
  /api/tunings/{id}:
    get:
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
        "404": {$ref: "#/components/responses/Error"}
  /api/tunings/{id}/evaluations:
    get:
      summary: The job's evaluations by index (paginated)
      security: []
      parameters:
        - {$ref: "#/components/parameters/Id"}
        - {name: limit, in: query, schema: {type: integer, minimum: 1, maximum: 1000, default: 50}}
        - {name: cursor, in: query, schema: {type: string}}
      responses:
        "200":
          description: One page
          content:
            application/json:
              schema:
                type: object
                properties:
                  items: {type: array, items: {$ref: "#/components/schemas/Evaluation"}}
                  next_cursor: {type: string, nullable: true}
        "400": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
  /api/tunings/{id}/events:
    get:
      summary: Server-Sent Events of the job
      description: |
        One `state` event on every state change ({"id","state"[,"error"]}),
        `baseline` ({"objective","params"} at the defaults), `stage`
        ({"stage","algorithm","budget_end"}) and one `evaluation` event per
        evaluation (index, stage, params, objective, feasible, diverged,
        best_index, best_objective, scenarios, progress {done, budget,
        best_objective, elapsed_seconds, eta_seconds}); each has an `id:` (1, 2, ...), so
        a client reconnecting with Last-Event-ID (or ?after=N) continues after
        it. A `: heartbeat` comment line comes when nothing happened for 10 s.
        The stream ends after the job's final state. A job not running in this
        server process gives one `state` event with its stored status. Open
        streams are capped (--max-streams, default threads/4): 503 beyond.
      security: []
      parameters:
        - {$ref: "#/components/parameters/Id"}
        - {name: after, in: query, schema: {type: integer, minimum: 0}}
        - {name: Last-Event-ID, in: header, schema: {type: integer, minimum: 0}}
      responses:
        "200":
          description: The event stream
          content:
            text/event-stream: {schema: {type: string}}
        "400": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
        "503": {$ref: "#/components/responses/Error"}
  /api/tunings/{id}/cancel:
    post:
      summary: Cancel a queued, running or interrupted job
      description: A running job stops within one evaluation and records `cancelled` itself (status "cancelling" in the answer); others are cancelled at once.
      parameters:
        - {$ref: "#/components/parameters/Id"}
      responses:
        "202":
          description: Cancelling or cancelled
          content:
            application/json:
              schema:
                type: object
                properties:
                  id: {type: integer}
                  status: {type: string, enum: [cancelling, cancelled]}
        "401": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
        "409": {$ref: "#/components/responses/Error"}
  /api/tunings/{id}/resume:
    post:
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
        "401": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
        "409": {$ref: "#/components/responses/Error"}
        "503": {$ref: "#/components/responses/Error"}
components:
  securitySchemes:
    bearer: {type: http, scheme: bearer}
  parameters:
    Id:
      name: id
      in: path
      required: true
      schema: {type: integer, minimum: 1}
  responses:
    Error:
      description: The error body
      content:
        application/json:
          schema: {$ref: "#/components/schemas/Error"}
  schemas:
    Error:
      type: object
      required: [error]
      properties:
        error:
          type: object
          required: [code, message, field]
          properties:
            code:
              type: string
              enum: [malformed_json, bad_request, unauthorized, not_found, method_not_allowed, conflict,
                     payload_too_large, invalid_field, internal, not_implemented, unavailable]
            message: {type: string}
            field: {type: string, nullable: true, example: params.omega_11, description: "the field at fault as the client wrote it (dotted path; query parameter name for 400 bad_request), null when none"}
    Health:
      type: object
      properties:
        status: {type: string, enum: [ok, degraded]}
        version: {type: string, description: git describe of the build}
        db: {type: string, description: '"ok" or the error'}
        schema_version: {type: integer}
        uptime_s: {type: number}
        stopping: {type: boolean}
    Axis3:
      type: array
      items: {type: number}
      minItems: 3
      maxItems: 3
      description: "[x, y, psi] (or surge, sway, yaw)"
    Scenario:
      type: object
      description: "name, description, vessel {name, m11, m22, m33, d11, d22, d23, d32, d33}, reference {kind, radius, rate, x0, y0, psi0, speed}, disturbance {axes: [{constant, harmonics: [{omega, sin_amp, cos_amp}]}] x3} (as input also {preset: none|paper-case1|paper-case2}), theta, eta0, nu0, tau_max, tau_min (Axis3), T, h, settle_time. As input: a name, or an object with an optional base (default paper-case1) and any of these fields."
      additionalProperties: true
    ParamSpec:
      type: object
      properties:
        name: {type: string}
        default: {type: number}
        min: {type: number}
        max: {type: number}
        unit: {type: string}
        doc: {type: string}
        tunable: {type: boolean}
        scale: {type: string, enum: [linear, log]}
    Controller:
      type: object
      properties:
        name: {type: string}
        summary: {type: string}
        params: {type: array, items: {$ref: "#/components/schemas/ParamSpec"}}
    RunRequest:
      type: object
      required: [scenario, controller]
      additionalProperties: false
      properties:
        scenario: {description: "a scenario name or object (Scenario)", oneOf: [{type: string}, {$ref: "#/components/schemas/Scenario"}]}
        controller: {type: string, example: tlc}
        params: {type: object, additionalProperties: {type: number}, description: "values within the schema's [min, max]; unknown names are 422"}
        tau_table: {type: array, items: {type: array, items: {type: number}, minItems: 4, maxItems: 4}, description: "open_loop only: rows [t, tau_u, tau_v, tau_r]"}
        overrides: {type: object, description: "any scenario field, e.g. {T: 120, h: 0.01}"}
        tags: {type: array, maxItems: 32, items: {type: string, minLength: 1, maxLength: 64}}
        label: {type: string, maxLength: 200}
        record_every: {type: integer, minimum: 1, maximum: 1000000, default: 1, description: keep every k-th sample in the stored series}
    Run:
      type: object
      properties:
        id: {type: integer}
        created_at: {type: string, format: date-time}
        label: {type: string}
        tags: {type: array, items: {type: string}}
        scenario: {type: string}
        controller: {type: string}
        params: {type: object, additionalProperties: {type: number}, description: every parameter, resolved}
        metrics: {$ref: "#/components/schemas/Metrics"}
        itae: {$ref: "#/components/schemas/Axis3"}
        itae_sum: {type: number}
        engine_version: {type: string}
        status: {type: string, enum: [done, diverged]}
        wall_ms: {type: number}
        samples: {type: integer}
        channels: {type: integer}
        scenario_spec: {$ref: "#/components/schemas/Scenario"}
        links:
          type: object
          properties:
            self: {type: string}
            series: {type: string}
            csv: {type: string}
    Metrics:
      type: object
      properties:
        itae: {$ref: "#/components/schemas/Axis3"}
        itae_sum: {type: number}
        itae_vs_filtered: {$ref: "#/components/schemas/Axis3"}
        iae: {$ref: "#/components/schemas/Axis3"}
        ise: {$ref: "#/components/schemas/Axis3"}
        max_error_after_settle: {$ref: "#/components/schemas/Axis3"}
        control_energy: {$ref: "#/components/schemas/Axis3"}
        total_variation: {$ref: "#/components/schemas/Axis3"}
        saturated_fraction: {$ref: "#/components/schemas/Axis3"}
        settle_time: {type: number}
        steps: {type: integer}
        wall_ms: {type: number}
        diverged: {type: boolean}
        diverged_at: {type: number}
    Series:
      type: object
      properties:
        run_id: {type: integer}
        source_samples: {type: integer}
        decimated: {type: boolean}
        channels:
          type: array
          items:
            type: object
            properties:
              name: {type: string}
              t: {type: array, items: {type: number}}
              values: {type: array, items: {type: number, nullable: true}, description: non-finite values are null}
    CompareRequest:
      type: object
      required: [scenario, controllers]
      additionalProperties: false
      properties:
        scenario: {oneOf: [{type: string}, {$ref: "#/components/schemas/Scenario"}]}
        controllers: {type: array, minItems: 1, maxItems: 8, items: {type: string}, uniqueItems: true}
        params: {type: object, description: "keyed by controller: {tlc: {omega_11: 2}}", additionalProperties: {type: object}}
        overrides: {type: object}
        tags: {type: array, items: {type: string}}
        label: {type: string}
        record_every: {type: integer}
    Comparison:
      type: object
      properties:
        id: {type: integer}
        created_at: {type: string}
        label: {type: string}
        scenario: {type: string}
        run_ids: {type: array, items: {type: integer}}
        table:
          type: array
          items:
            type: object
            properties:
              run_id: {type: integer}
              controller: {type: string}
              status: {type: string}
              itae: {$ref: "#/components/schemas/Axis3"}
              itae_sum: {type: number}
              itae_ratio_to_best: {$ref: "#/components/schemas/Axis3"}
              ratio_to_best:
                type: object
                description: >-
                  Per compared metric (itae, iae, max_error_after_settle, control_energy,
                  saturated_fraction) its [x, y, psi] ratio to the best run's, and itae_sum's;
                  1 is the best, null where the ratio is not finite. The CLI's `compare --json` gives the same.
              metrics: {$ref: "#/components/schemas/Metrics"}
              links: {type: object}
        links: {type: object}
    Job:
      type: object
      properties:
        id: {type: integer}
        label: {type: string}
        status: {type: string, enum: [queued, running, done, failed, cancelled, interrupted]}
        error: {type: string, nullable: true}
        spec: {type: object}
        created_at: {type: string}
        started_at: {type: string, nullable: true}
        finished_at: {type: string, nullable: true}
        updated_at: {type: string}
        elapsed_s: {type: number}
        evaluations: {type: integer, description: evaluations done}
        best:
          type: object
          nullable: true
          properties:
            objective: {type: number}
            params: {type: object}
            index: {type: integer}
            run_id: {type: integer, nullable: true}
        result: {type: object, nullable: true, description: "at the end: best, baseline {objective}, evaluations, seconds, stop_reason, best_runs (run ids kept for keep_runs best)"}
        links: {type: object}
    Evaluation:
      type: object
      properties:
        index: {type: integer}
        params: {type: object}
        objective: {type: number}
        metrics: {type: object, nullable: true}
        run_id: {type: integer, nullable: true}
        created_at: {type: string}
