#!/usr/bin/env python3
"""vesseltune API from a script, standard library only (docs/api.md).

Creates a run, fetches its series, starts a tuning job and follows its events
to the end. Usage:
    python3 docs/api_example.py [--url http://127.0.0.1:8080] [--token TOKEN]
The token defaults to $VESSELTUNE_TOKEN (needed only when the server has one).
Exits non-zero on any unexpected answer, so CI notices when the docs rot.
"""
import argparse
import json
import os
import sys
import urllib.error
import urllib.request


def call(base, method, path, body=None, token=None):
    """One request; returns (status, parsed JSON or None)."""
    data = json.dumps(body).encode() if body is not None else None
    req = urllib.request.Request(base + path, data=data, method=method)
    req.add_header("Content-Type", "application/json")
    if token:
        req.add_header("Authorization", "Bearer " + token)
    try:
        with urllib.request.urlopen(req, timeout=120) as res:
            text = res.read()
            return res.status, json.loads(text) if text else None
    except urllib.error.HTTPError as err:  # 4xx/5xx: the standard error body
        return err.code, json.loads(err.read() or b"null")


def expect(status, body, wanted, what):
    if status != wanted:
        sys.exit(f"{what}: expected {wanted}, got {status}: {json.dumps(body)}")
    return body


def follow_events(base, job_id):
    """Reads the job's Server-Sent Events until the server ends the stream."""
    final = None
    with urllib.request.urlopen(f"{base}/api/tunings/{job_id}/events", timeout=600) as stream:
        event = {}
        for raw in stream:
            line = raw.decode().rstrip("\n")
            if line.startswith(":"):
                continue  # heartbeat
            if line == "":
                if event.get("event") == "evaluation":
                    e = json.loads(event["data"])
                    print(f"  evaluation {e.get('index')}: objective {e.get('objective')}")
                elif event.get("event") == "state":
                    final = json.loads(event["data"])["state"]
                    print(f"  state: {final}")
                event = {}
                continue
            key, _, value = line.partition(": ")
            event[key] = value
    return final


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--url", default="http://127.0.0.1:8080")
    parser.add_argument("--token", default=os.environ.get("VESSELTUNE_TOKEN"))
    args = parser.parse_args()
    base = args.url.rstrip("/")

    health = expect(*call(base, "GET", "/api/health"), 200, "health")
    print(f"server {health['version']}, database {health['db']}")

    # 1. A run: 60 s of the paper's first case with the PID baseline.
    run = expect(*call(base, "POST", "/api/runs",
                       {"scenario": "paper-case1", "controller": "pid", "overrides": {"T": 60},
                        "tags": ["api-example"]}, args.token), 201, "create run")
    print(f"run {run['id']}: ITAE x/y/psi = {run['metrics']['itae']}")

    # 2. Its series, decimated to 200 points per channel for a plot.
    series = expect(*call(base, "GET", f"/api/runs/{run['id']}/series?channels=x,y,x_d,y_d&max_points=200"),
                    200, "series")
    for ch in series["channels"]:
        print(f"  {ch['name']}: {len(ch['values'])} of {series['source_samples']} samples, "
              f"last {ch['values'][-1]:.3f} at t = {ch['t'][-1]} s")

    # 3. A small tuning job, followed live to its end.
    spec = {"controller": "pid", "scenarios": ["paper-case1"], "max_evals": 10, "seed": 1,
            "algorithm": "LN_BOBYQA", "label": "api-example"}
    status, body = call(base, "POST", "/api/tunings", spec, args.token)
    if status == 501:
        print(f"tuning: not built into this server ({body['error']['message']})")
        return
    job = expect(status, body, 202, "start tuning")
    print(f"tuning job {job['id']} queued")
    final = follow_events(base, job["id"])
    result = expect(*call(base, "GET", f"/api/tunings/{job['id']}"), 200, "tuning job")
    if final != "done" or result["status"] != "done":
        sys.exit(f"tuning job ended {result['status']}: {result.get('error')}")
    print(f"best objective {result['best']['objective']} with {result['best']['params']} "
          f"after {result['evaluations']} evaluations in {result['elapsed_s']:.1f} s")


if __name__ == "__main__":
    main()
