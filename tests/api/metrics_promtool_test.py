#!/usr/bin/env python3
"""GET /metrics of a server that has answered requests (a run, a comparison,
a tuning job, errors) through `promtool check metrics` (Debian's prometheus
package): the exposition must parse and follow Prometheus' naming conventions
(units in names, _total on counters, help on every family); prints the
problems promtool reports, 0 to pass. Also expects every documented family.
Usage: metrics_promtool_test.py PATH/TO/vesseltune"""
import json
import shutil
import subprocess
import sys
import time
import urllib.error

from serve import Server

FAMILIES = ["vesseltune_http_requests_total", "vesseltune_http_request_duration_seconds", "vesseltune_runs_stored",
            "vesseltune_jobs", "vesseltune_simulations_total", "vesseltune_simulation_steps_total",
            "vesseltune_simulation_seconds_total", "vesseltune_simulation_steps_per_second",
            "vesseltune_downloads_in_progress", "vesseltune_event_streams_open"]


def main():
    promtool = shutil.which("promtool")
    if not promtool:
        sys.exit("promtool is missing: scripts/setup installs Debian's prometheus package")
    with Server(sys.argv[1]) as server:
        server.post("/api/runs", {"scenario": "paper-case1", "controller": "pid", "overrides": {"T": 20}})
        server.post("/api/compare", {"scenario": "calm", "controllers": ["pid", "tlc"], "overrides": {"T": 10}})
        job = server.post("/api/tunings", {"controller": "pid", "scenarios": [{"base": "paper-case1", "T": 10}],
                                           "max_evals": 3, "seed": 1})
        deadline = time.monotonic() + 600  # bounded, generous for a sanitizer build
        while json.loads(server.get(f"/api/tunings/{job['id']}"))["status"] != "done" and time.monotonic() < deadline:
            time.sleep(0.05)
        try:
            server.get("/api/runs/999")
        except urllib.error.HTTPError:
            pass
        text = server.get("/metrics")
    check = subprocess.run([promtool, "check", "metrics"], input=text, capture_output=True, text=True)
    problems = [line for line in (check.stdout + check.stderr).splitlines() if line.strip()]
    for p in problems:
        print("promtool:", p)
    missing = [f for f in FAMILIES if f"# TYPE {f} " not in text]
    for f in missing:
        print("missing family:", f)
    print(f"promtool check metrics: exit {check.returncode}, {len(problems)} problems "
          f"({len(text.splitlines())} lines, {len(FAMILIES) - len(missing)} of {len(FAMILIES)} families)")
    sys.exit(0 if check.returncode == 0 and not problems and not missing else 1)


if __name__ == "__main__":
    main()
