#!/usr/bin/env python3
"""A full disk (a small tmpfs mounted for the test; skipped when mounting is not
allowed): writes get 503, /api/health says the disk is full, and DELETE still
frees a run. Usage: disk_test.py PATH/TO/vesseltune"""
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
