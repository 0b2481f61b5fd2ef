#!/usr/bin/env python3
"""Cheap requests stay cheap and ordinary work stays bounded in memory, over a
real socket on loopback:
- a series request naming one channel 3,900 times (max_points=2) is answered
  with that channel once, and the server's peak (VmHWM over its start) rises
  less than SERIES_LIMIT_MB, one at a time six times in a row and four at once;
  an unknown channel is 422 naming `channels`;
- four concurrent 1 M-step runs recorded every step, and a comparison of five
  controllers at 1 M steps, rise less than RUN_LIMIT_MB (their records are
  spooled to disk as they are simulated) and are stored whole;
- a simulation beyond `serve --max-memory` is 503 `unavailable` saying why,
  alone or beside one in progress, and the budget is given back after;
- kill -9 in the middle of a spooled run leaves no run, no series row and no
  spill file.
Under AddressSanitizer (VESSELTUNE_SANITIZED=1) the memory bounds are printed,
not asserted, and the long runs are MILLION_STEPS / 10 steps to stay in time.
Usage: memory_test.py PATH/TO/vesseltune"""
import os
import re
import signal
import sqlite3
import subprocess
import sys
import tempfile
import threading
import unittest

sys.path.insert(0, os.path.dirname(__file__))
import harness  # noqa: E402

if len(sys.argv) > 1:
    harness.EXE = os.path.abspath(sys.argv.pop(1))

SERIES_LIMIT_MB = 100
RUN_LIMIT_MB = 256
# T / h with calm's h = 0.01 s.
LONG_T = 10_000 if not harness.SANITIZED else 1_000
LONG_SAMPLES = int(LONG_T / 0.01) + 1


def long_run(**extra):
    return {"scenario": "calm", "controller": "pid", "overrides": {"T": LONG_T}, "record_every": 1, **extra}


def gauge(server, name):
    text = harness.request(server.port, "GET", "/metrics").body.decode()
    m = re.search(r"^%s (\d+)" % name, text, re.M)
    return int(m.group(1)) if m else None


class SeriesAmplification(harness.PeakMemoryCase):
    LIMIT_MB = SERIES_LIMIT_MB
    QUERY = "channels=" + ",".join(["x"] * 3900) + "&max_points=2"

    @classmethod
    def setUpClass(cls):
        cls.server = harness.Server("--access-log", "off")
        r = harness.request(cls.server.port, "POST", "/api/runs", timeout=120,
                            body={"scenario": "calm", "controller": "pid", "overrides": {"T": 1000}, "record_every": 1})
        assert r.status == 201, r.body
        cls.run_id = r.json()["id"]
        assert r.json()["samples"] == 100_001

    @classmethod
    def tearDownClass(cls):
        cls.server.close()

    def series(self, query):
        return harness.request(self.server.port, "GET", f"/api/runs/{self.run_id}/series?{query}", timeout=120)

    def assertOneChannel(self, r):
        self.assertEqual(r.status, 200, r.body[:300])
        body = r.json()
        self.assertEqual([c["name"] for c in body["channels"]], ["x"])
        self.assertTrue(body["decimated"])
        self.assertLessEqual(len(body["channels"][0]["values"]), 2)

    def test_a_channel_named_3900_times_is_sent_once_six_times_in_a_row(self):
        for _ in range(6):
            self.assertOneChannel(self.series(self.QUERY))
        self.assertPeakBounded()

    def test_four_at_once(self):
        for r in harness.parallel(4, lambda i: self.series(self.QUERY)):
            self.assertOneChannel(r)
        self.assertPeakBounded()

    def test_an_unknown_channel_is_422_naming_channels(self):
        for query in ("channels=x,nope&max_points=2", "channels=" + ",".join(f"c{i}" for i in range(1000))):
            err = self.assertErrorBody(self.series(query), 422)
            self.assertEqual(err["field"], "channels")
        self.assertPeakBounded()


class SimulationMemory(harness.PeakMemoryCase):
    LIMIT_MB = RUN_LIMIT_MB

    @classmethod
    def setUpClass(cls):
        cls.server = harness.Server("--access-log", "off")

    @classmethod
    def tearDownClass(cls):
        cls.server.close()

    def assertLastTime(self, run_id):
        r = harness.request(self.server.port, "GET", f"/api/runs/{run_id}/series?channels=t&t_from={LONG_T - 0.005}")
        self.assertEqual(r.status, 200, r.body[:300])
        self.assertEqual(r.json()["channels"][0]["t"], [LONG_T])

    def test_four_concurrent_million_step_runs_recorded_every_step(self):
        out = harness.parallel(4, lambda i: harness.request(
            self.server.port, "POST", "/api/runs", body=long_run(label=f"long {i}"), timeout=600))
        for r in out:
            self.assertEqual(r.status, 201, r.body[:300])
            self.assertEqual(r.json()["samples"], LONG_SAMPLES)
            self.assertEqual(r.json()["channels"], 41)
        self.assertLastTime(out[3].json()["id"])
        self.assertPeakBounded()
        self.assertEqual(gauge(self.server, "vesseltune_memory_reserved_bytes"), 0)

    def test_a_five_controller_comparison_at_a_million_steps(self):
        body = {"scenario": "calm", "controllers": ["pid", "tlc", "adsmc", "backstepping", "open_loop"],
                "overrides": {"T": LONG_T}, "record_every": 1}
        r = harness.request(self.server.port, "POST", "/api/compare", body=body, timeout=600)
        self.assertEqual(r.status, 201, r.body[:300])
        ids = r.json()["run_ids"]
        self.assertEqual(len(ids), 5)
        for run_id in ids:
            run = harness.request(self.server.port, "GET", f"/api/runs/{run_id}").json()
            self.assertEqual(run["samples"], LONG_SAMPLES)
        self.assertLastTime(ids[-1])
        self.assertPeakBounded()


class MemoryBudget(harness.HardeningCase):
    def test_a_simulation_larger_than_the_whole_budget_is_503(self):
        server = harness.Server("--access-log", "off", "--max-memory", "1M")
        try:
            for path, body in (("/api/runs", {"scenario": "calm", "controller": "pid", "overrides": {"T": 10}}),
                               ("/api/compare", {"scenario": "calm", "controllers": ["pid"], "overrides": {"T": 10}})):
                err = self.assertErrorBody(harness.request(server.port, "POST", path, body=body), 503)
                self.assertEqual(err["code"], "unavailable")
                self.assertIn("--max-memory 1.0 MiB", err["message"])
                self.assertIn("does not fit even alone", err["message"])
            self.assertEqual(harness.request(server.port, "GET", "/api/runs").json()["items"], [])
        finally:
            server.close()

    def test_one_beyond_the_budget_beside_a_run_in_progress_is_503_until_it_ends(self):
        # A spooled 1 M-step run is predicted at about 7 MB: one fits in 10 MB, two do not.
        server = harness.Server("--access-log", "off", "--max-memory", "10M")
        try:
            first = {}
            t = threading.Thread(target=lambda: first.update(r=harness.request(
                server.port, "POST", "/api/runs", body=long_run(), timeout=600)))
            t.start()
            self.assertTrue(harness.wait_until(
                lambda: (gauge(server, "vesseltune_memory_reserved_bytes") or 0) > 0, 60))
            err = self.assertErrorBody(harness.request(server.port, "POST", "/api/runs", body=long_run()), 503)
            self.assertEqual(err["code"], "unavailable")
            self.assertIn("retry later", err["message"])
            self.assertIn("held by simulations in progress", err["message"])
            t.join(600)
            self.assertEqual(first["r"].status, 201, first["r"].body[:300])
            self.assertEqual(gauge(server, "vesseltune_memory_reserved_bytes"), 0)
            self.assertEqual(gauge(server, "vesseltune_memory_budget_bytes"), 10 << 20)
            again = harness.request(server.port, "POST", "/api/runs",
                                    body={"scenario": "calm", "controller": "pid", "overrides": {"T": 10}})
            self.assertEqual(again.status, 201, again.body[:300])
        finally:
            server.close()

    def test_a_bad_max_memory_is_refused_at_start(self):
        with tempfile.TemporaryDirectory() as folder:
            for value in ("lots", "12Q", "0", "-5M", "99999999999999999T"):
                p = subprocess.run([harness.EXE, "serve", "--port", "0", "--db", os.path.join(folder, "x.db"),
                                    "--max-memory", value], capture_output=True, timeout=60)
                self.assertNotEqual(p.returncode, 0, value)
                self.assertIn(b"--max-memory", p.stderr, value)


class KillDuringASpooledRun(harness.HardeningCase):
    def test_kill_nine_mid_run_leaves_nothing_half_written(self):
        server = harness.Server("--access-log", "off")
        folder = os.path.dirname(server.db)
        db = server.db
        try:
            def post():
                try:
                    harness.request(server.port, "POST", "/api/runs", body=long_run(), timeout=600)
                except OSError:
                    pass  # the server is killed under it: no answer is the expected end

            t = threading.Thread(target=post, daemon=True)
            t.start()
            self.assertTrue(harness.wait_until(
                lambda: (gauge(server, "vesseltune_memory_reserved_bytes") or 0) > 0, 60))
            os.kill(server.pid(), signal.SIGKILL)
            server.proc.wait(30)
            t.join(30)
            with sqlite3.connect(db) as c:
                self.assertEqual(c.execute("PRAGMA integrity_check").fetchone()[0], "ok")
                self.assertEqual(c.execute("SELECT count(*) FROM runs").fetchone()[0], 0)
                self.assertEqual(c.execute("SELECT count(*) FROM run_series").fetchone()[0], 0)
            left = [n for n in os.listdir(folder) if "spool" in n]
            self.assertEqual(left, [])
        finally:
            server.close()


if __name__ == "__main__":
    unittest.main()
