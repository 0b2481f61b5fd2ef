#!/usr/bin/env python3
"""A full disk (a small tmpfs mounted for the test; skipped when mounting is not
allowed): writes get 503, /api/health says the disk is full, DELETE still
frees a run, and a tuning job running when the disk fills ends `interrupted`
with the reason and resumes once space is back.
Usage: disk_test.py PATH/TO/vesseltune"""
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(__file__))
import harness  # noqa: E402

if len(sys.argv) > 1:
    harness.EXE = os.path.abspath(sys.argv.pop(1))


class FullDisk(harness.HardeningCase):
    def setUp(self):
        self.mnt = tempfile.mkdtemp()
        p = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=24m", "tmpfs", self.mnt], capture_output=True)
        if p.returncode != 0:
            os.rmdir(self.mnt)
            self.skipTest("cannot mount a tmpfs here: " + p.stderr.decode())

    def tearDown(self):
        subprocess.run(["umount", "-l", self.mnt])
        os.rmdir(self.mnt)

    def fill(self):
        """Takes whatever space is left on the mount (the file `filler`)."""
        fd = os.open(os.path.join(self.mnt, "filler"), os.O_WRONLY | os.O_CREAT | os.O_APPEND)
        try:
            for size in (65536, 4096, 512):
                try:
                    while True:
                        os.write(fd, b"\0" * size)
                except OSError:
                    pass
        finally:
            os.close(fd)

    def test_a_job_running_when_the_disk_fills_is_interrupted_and_resumes(self):
        server = harness.Server("--access-log", "off", db=os.path.join(self.mnt, "full.db"))
        try:
            spec = {"controller": "pid", "scenarios": [{"base": "calm", "T": 200}], "max_evals": 100000,
                    "algorithm": "LN_NELDERMEAD"}
            r = harness.request(server.port, "POST", "/api/tunings", body=spec)
            self.assertEqual(r.status, 202, r.body)
            job = r.json()["id"]

            def state():
                return harness.request(server.port, "GET", f"/api/tunings/{job}").json()

            self.assertTrue(harness.wait_until(lambda: state()["evaluations"] >= 3, 120), state())
            self.fill()
            self.assertTrue(harness.wait_until(lambda: state()["status"] != "running", 120), state())
            stopped = state()
            self.assertEqual(stopped["status"], "interrupted", stopped)
            self.assertIn("disk is full", stopped["error"])
            self.assertIn("SQLITE_FULL", stopped["error"])
            self.assertNotIn(self.mnt, stopped["error"])
            kept = stopped["evaluations"]
            self.assertGreaterEqual(kept, 3)
            # Space comes back: the same job resumes from what it stored and goes on.
            os.remove(os.path.join(self.mnt, "filler"))
            r = harness.request(server.port, "POST", f"/api/tunings/{job}/resume")
            self.assertLess(r.status, 300, r.body)
            self.assertTrue(harness.wait_until(lambda: state()["evaluations"] > kept + 3, 120), state())
            self.assertEqual(state()["status"], "running")
            harness.request(server.port, "POST", f"/api/tunings/{job}/cancel")
            self.assertTrue(harness.wait_until(lambda: state()["status"] == "cancelled", 60), state())
        finally:
            server.close()

    def test_delete_works_and_health_tells_on_a_full_disk(self):
        server = harness.Server("--access-log", "off", db=os.path.join(self.mnt, "full.db"))
        try:
            run = {"scenario": "calm", "controller": "pid", "overrides": {"T": 60}}
            ids = []
            for _ in range(200):
                r = harness.request(server.port, "POST", "/api/runs", body=run)
                if r.status != 201:
                    self.assertErrorBody(r, 503)
                    break
                ids.append(r.json()["id"])
            self.assertGreater(len(ids), 0)
            # Whatever space is left goes too.
            with open(os.path.join(self.mnt, "filler"), "wb") as f:
                try:
                    while True:
                        f.write(b"\0" * 65536)
                        f.flush()
                except OSError:
                    pass
            health = harness.request(server.port, "GET", "/api/health")
            self.assertEqual(health.json()["db"], "full", health.body)
            self.assertNotIn(self.mnt.encode(), health.body)
            r = harness.request(server.port, "DELETE", f"/api/runs/{ids[0]}")
            self.assertEqual(r.status, 204, r.body)
            self.assertEqual(harness.request(server.port, "GET", f"/api/runs/{ids[0]}").status, 404)
        finally:
            server.close()


if __name__ == "__main__":
    harness.main()
