#!/usr/bin/env python3
"""The memory figures of cheap and of ordinary requests against a fresh
`vesseltune serve` on loopback: the server's peak resident memory over idle
(VmHWM after clear_refs, against VmRSS before) and /api/health's max latency
(polled every 20 ms meanwhile) under
  series: one 100,001-sample run, then GET .../series?channels=x (3,900 times)
          &max_points=2 once, 6 times in a row, and 4 at once;
  runs:   4 concurrent POST /api/runs of 1 M steps recorded every step;
  compare: one POST /api/compare of 5 controllers at 1 M steps.
Usage: memory_attacks.py PATH/TO/vesseltune [series|runs|compare]..."""
import os
import sys
import threading
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tests", "hardening"))
import harness  # noqa: E402

harness.EXE = os.path.abspath(sys.argv[1])
WHAT = sys.argv[2:] or ["series", "runs", "compare"]
LONG = {"scenario": "calm", "controller": "pid", "overrides": {"T": 10_000}, "record_every": 1}
COMPARE = {"scenario": "calm", "controllers": ["pid", "tlc", "adsmc", "backstepping", "open_loop"],
           "overrides": {"T": 10_000}, "record_every": 1}


class HealthProbe:
    """/api/health every 20 ms on its own thread; max latency seen."""

    def __init__(self, server):
        self.server, self.worst, self.stop = server, 0.0, threading.Event()
        self.thread = threading.Thread(target=self.run)

    def run(self):
        while not self.stop.is_set():
            t0 = time.monotonic()
            r = harness.request(self.server.port, "GET", "/api/health", timeout=60)
            assert r.status == 200, r.status
            self.worst = max(self.worst, time.monotonic() - t0)
            self.stop.wait(0.02)

    def __enter__(self):
        self.thread.start()
        return self

    def __exit__(self, *exc):
        self.stop.set()
        self.thread.join()


def measure(server, what, work):
    with open(f"/proc/{server.pid()}/clear_refs", "w") as f:
        f.write("5")
    idle_kb = server.memory_kb("VmRSS")
    t0 = time.monotonic()
    with HealthProbe(server) as probe:
        statuses = work()
    seconds = time.monotonic() - t0
    peak_mb = (server.memory_kb("VmHWM") - idle_kb) / 1024
    print(f"{what:<34} peak +{peak_mb:7.1f} MB over idle {idle_kb / 1024:6.1f} MB, "
          f"/api/health max {probe.worst * 1e3:7.1f} ms, {seconds:6.1f} s, statuses {sorted(set(statuses))}",
          flush=True)


def series():
    server = harness.Server("--access-log", "off")
    try:
        r = harness.request(server.port, "POST", "/api/runs", timeout=120,
                            body={**LONG, "overrides": {"T": 1000}})
        assert r.status == 201, r.body
        path = f"/api/runs/{r.json()['id']}/series?channels=" + ",".join(["x"] * 3900) + "&max_points=2"
        get = lambda i=0: harness.request(server.port, "GET", path, timeout=600).status  # noqa: E731
        measure(server, "series x 3900, once", lambda: [get()])
        measure(server, "series x 3900, 6 in a row", lambda: [get() for _ in range(6)])
        measure(server, "series x 3900, 4 at once", lambda: harness.parallel(4, get))
    finally:
        server.close()


def on_a_server(what, work):
    """measure(what, work(server)) on a fresh server."""
    server = harness.Server("--access-log", "off")
    try:
        measure(server, what, lambda: work(server))
    finally:
        server.close()


def runs():
    post = lambda server, i: harness.request(  # noqa: E731
        server.port, "POST", "/api/runs", body=LONG, timeout=900).status
    on_a_server("4 concurrent 1 M-step runs", lambda server: harness.parallel(4, lambda i: post(server, i)))


def compare():
    on_a_server("compare 5 controllers, 1 M steps", lambda server: [harness.request(
        server.port, "POST", "/api/compare", body=COMPARE, timeout=900).status])


for name in WHAT:
    {"series": series, "runs": runs, "compare": compare}[name]()
