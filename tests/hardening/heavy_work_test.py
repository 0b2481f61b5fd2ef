#!/usr/bin/env python3
"""Huge valid work stays bounded: a run's CSV and series are streamed with
the server's peak memory (VmHWM, reset through /proc/PID/clear_refs) less than
LIMIT_MB above its start; heavy downloads beyond --max-downloads are answered
503 at once while light requests still pass; a tuning spec's steps summed
over its scenarios obey --max-steps; cancel and SIGTERM end a job within
STOP_S of the request even in the middle of a 10 M-step evaluation.
Usage: heavy_work_test.py PATH/TO/vesseltune"""
import os
import signal
import sys
import time

sys.path.insert(0, os.path.dirname(__file__))
import harness  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))
from scale import SCALE, scaled  # noqa: E402

if len(sys.argv) > 1:
    harness.EXE = os.path.abspath(sys.argv.pop(1))

STOP_S = 1.0
# 200,000 steps at full scale: 65 MB stored, a 157 MB series answer and an 84
# MB CSV. At least 100,000 (VESSELTUNE_TEST_SCALE < 1): the series must stay a
# heavy download (more than kHeavySeriesValues values) for the cap to apply.
BIG_T = scaled(2000, least=1000)
SAMPLES = BIG_T * 100 + 1


class Downloads(harness.PeakMemoryCase):
    @classmethod
    def setUpClass(cls):
        cls.server = harness.Server("--access-log", "off", "--max-downloads", "2")
        r = harness.request(cls.server.port, "POST", "/api/runs", timeout=120,
                            body={"scenario": "calm", "controller": "pid", "overrides": {"T": BIG_T}})
        assert r.status == 201, r.body
        cls.run_id = r.json()["id"]

    @classmethod
    def tearDownClass(cls):
        cls.server.close()

    def setUp(self):
        # A download the previous case finished (or abandoned) gives its slot back
        # once the server has closed its response, which a slow server does after
        # the client has seen the last byte: wait for the server's own gauge.
        self.assertTrue(harness.wait_for_metric(self.server.port, "vesseltune_downloads_in_progress", 0),
                        "a download slot is still held")
        super().setUp()

    def test_full_csv_and_series_stream_in_bounded_memory(self):
        csv = harness.download(self.server.port, f"/api/runs/{self.run_id}.csv")
        self.assertEqual(csv.status, 200)
        self.assertEqual(csv.lines, SAMPLES + 1)  # the header and every sample
        self.assertTrue(csv.head.startswith(b"t,"), csv.head)
        series = harness.download(self.server.port, f"/api/runs/{self.run_id}/series")
        self.assertEqual(series.status, 200)
        self.assertTrue(series.head.startswith(b'{"run_id":%d,"source_samples":%d,"decimated":false,'
                                               % (self.run_id, SAMPLES)), series.head)
        self.assertTrue(series.tail.endswith(b"]}]}"), series.tail)
        self.assertGreater(series.size, SAMPLES * 100)  # every channel of every sample
        if SCALE == 1:
            self.assertGreater(series.size, 100 << 20)  # the whole series, far more than the bound
        # Decimated to just under the sample count: every channel reduced on its own.
        part = harness.download(self.server.port, f"/api/runs/{self.run_id}/series?max_points={SAMPLES - 1000}")
        self.assertEqual(part.status, 200)
        self.assertIn(b'"decimated":true', part.head)
        self.assertPeakBounded()

    def test_parallel_downloads_up_to_the_cap_stay_bounded(self):
        out = harness.parallel(2, lambda i: harness.download(
            self.server.port, f"/api/runs/{self.run_id}" + (".csv" if i == 0 else "/series")))
        self.assertEqual([d.status for d in out], [200, 200])
        self.assertEqual(out[0].lines, SAMPLES + 1)
        self.assertTrue(out[1].tail.endswith(b"]}]}"))
        self.assertPeakBounded()

    def test_heavy_downloads_beyond_the_cap_are_refused_at_once(self):
        # Two downloads held open by clients that read nothing past the head.
        held = [harness.start_download(self.server.port, f"/api/runs/{self.run_id}.csv") for _ in range(2)]
        try:
            self.assertEqual([h[2] for h in held], [200, 200])
            t0 = time.monotonic()
            r = harness.request(self.server.port, "GET", f"/api/runs/{self.run_id}/series", timeout=5)
            self.assertLess(time.monotonic() - t0, 1.0)
            err = self.assertErrorBody(r, 503)
            self.assertEqual(err["code"], "unavailable")
            self.assertIn("downloads", err["message"])
            self.assertErrorBody(harness.request(self.server.port, "GET", f"/api/runs/{self.run_id}.csv"), 503)
            # A plot of the same run is light: it is served beside them.
            plot = harness.request(self.server.port, "GET", f"/api/runs/{self.run_id}/series?max_points=500")
            self.assertEqual(plot.status, 200)
            self.assertTrue(plot.json()["decimated"])
        finally:
            for s, f, _, _ in held:
                f.close()
                s.close()
        # The slots come back once the server sees the clients gone, and a heavy
        # download is served again.
        self.assertTrue(harness.wait_for_metric(self.server.port, "vesseltune_downloads_in_progress", 0))
        s, f, status, _ = harness.start_download(self.server.port, f"/api/runs/{self.run_id}.csv")
        f.close()
        s.close()
        self.assertEqual(status, 200)
        self.assertPeakBounded()


def spec(scenarios, evals=3):
    return {"controller": "pid", "scenarios": scenarios, "max_evals": evals, "algorithm": "LN_NELDERMEAD"}


class TuningBudget(harness.HardeningCase):
    def test_the_steps_of_every_scenario_are_summed(self):
        server = harness.Server("--access-log", "off", "--max-steps", "100000")
        try:
            def post(body):
                return harness.request(server.port, "POST", "/api/tunings", body=body)

            # T / h = 50,000 steps each: two fit the budget, three do not, nor 64.
            ok = post(spec([{"base": "calm", "T": 500}] * 2))
            self.assertEqual(ok.status, 202, ok.body)
            for n in (3, 64):
                r = post(spec([{"base": "calm", "T": 500}] * n))
                err = self.assertErrorBody(r, 422)
                self.assertEqual(err["field"], "scenarios")
                self.assertIn(str(n * 50_000), err["message"])
            harness.request(server.port, "POST", f"/api/tunings/{ok.json()['id']}/cancel")
        finally:
            server.close()


class StopALongEvaluation(harness.HardeningCase):
    # One evaluation is one 10 M-step simulation (~9 s on this machine when idle);
    # not scaled: it is cut in the middle, so its length costs no time.
    LONG = spec([{"base": "calm", "T": 100_000}], evals=2)

    def start_job(self, server):
        r = harness.request(server.port, "POST", "/api/tunings", body=self.LONG)
        self.assertEqual(r.status, 202, r.body)
        job = r.json()["id"]
        self.assertTrue(harness.wait_until(lambda: harness.request(
            server.port, "GET", f"/api/tunings/{job}").json()["status"] == "running", 30))
        time.sleep(1.0)  # well inside the first evaluation
        self.assertEqual(harness.request(server.port, "GET", f"/api/tunings/{job}").json()["evaluations"], 0)
        return job

    def test_cancel_and_sigterm_stop_within_a_second(self):
        keep = harness.Server("--access-log", "off", "--max-steps", "10000000")
        db = keep.db
        try:
            job = self.start_job(keep)
            t0 = time.monotonic()
            r = harness.request(keep.port, "POST", f"/api/tunings/{job}/cancel")
            self.assertIn(r.status, (200, 202), r.body)
            self.assertTrue(harness.wait_until(lambda: harness.request(
                keep.port, "GET", f"/api/tunings/{job}").json()["status"] == "cancelled", 10))
            cancel_s = time.monotonic() - t0
            # The cut evaluation is not stored as one.
            self.assertEqual(harness.request(keep.port, "GET", f"/api/tunings/{job}").json()["evaluations"], 0)

            second = self.start_job(keep)
            t0 = time.monotonic()
            keep.proc.send_signal(signal.SIGTERM)
            keep.proc.wait(30)
            term_s = time.monotonic() - t0
            print(f"cancel took {cancel_s:.3f} s, SIGTERM exit {term_s:.3f} s", file=sys.stderr)
            self.assertLess(cancel_s, STOP_S)
            self.assertLess(term_s, STOP_S)
            self.assertEqual(keep.proc.returncode, 0, keep.stderr()[-2000:])
            # Stopped by SIGTERM, not cancelled: interrupted, so it can be resumed.
            again = harness.Server("--access-log", "off", db=db)
            try:
                r = harness.request(again.port, "GET", f"/api/tunings/{second}")
                self.assertEqual(r.json()["status"], "interrupted")
            finally:
                again.close()
        finally:
            keep.close()


if __name__ == "__main__":
    harness.main()
