#!/usr/bin/env python3
"""`vesseltune tune --server` and `vesseltune nightly --once` against a real
server on loopback: submit, follow the events, print the result, exit 0; a
result worse than --fail-if-worse-than exits 4; a server that dies mid-job
makes the client exit non-zero with a clear message.
Usage: remote_tune_test.py PATH/TO/vesseltune"""
import json
import os
import re
import signal
import subprocess
import sys
import tempfile
import time
import unittest

EXE = sys.argv.pop(1) if len(sys.argv) > 1 else "build/server/vesseltune"


class Server:
    def __init__(self, db):
        self.proc = subprocess.Popen([EXE, "serve", "--host", "127.0.0.1", "--port", "0", "--db", db],
                                     stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
        deadline = time.time() + 30
        self.url = None
        while time.time() < deadline and self.url is None:
            line = self.proc.stdout.readline()
            if not line:
                break
            m = re.search(r"http://127\.0\.0\.1:\d+", line)
            if m:
                self.url = m.group(0)
        if self.url is None:
            self.proc.kill()
            raise RuntimeError("server did not start")

    def stop(self, sig=signal.SIGTERM):
        if self.proc.poll() is None:
            self.proc.send_signal(sig)
            self.proc.wait(timeout=10)
        self.proc.stdout.close()


class RemoteTune(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.server = Server(os.path.join(self.dir.name, "t.db"))
        self.scenario = os.path.join(self.dir.name, "short.json")
        with open(self.scenario, "w") as f:
            json.dump({"base": "calm", "name": "calm-20s", "T": 20}, f)

    def tearDown(self):
        self.server.stop()
        self.dir.cleanup()

    def tune(self, *extra, timeout=120):
        return subprocess.run([EXE, "tune", "--server", self.server.url, "--controller", "pid",
                               "--scenario", self.scenario, "--algorithm", "LN_SBPLX", *extra],
                              capture_output=True, text=True, timeout=timeout)

    def test_submits_follows_and_prints_the_result(self):
        p = self.tune("--max-evals", "6", "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        out = json.loads(p.stdout)
        self.assertIsInstance(out["id"], int)
        self.assertGreater(out["best"]["objective"], 0)
        self.assertIn("kp_1", out["best"]["params"])
        self.assertEqual(out["evaluations"], 6)
        self.assertIn("objective", out["baseline"])
        self.assertIn("evaluations", p.stderr)  # progress on stderr

    def test_fail_if_worse_than_below_the_result_exits_nonzero(self):
        p = self.tune("--max-evals", "4", "--fail-if-worse-than", "1e-12")
        self.assertEqual(p.returncode, 4, p.stderr)
        self.assertIn("worse than --fail-if-worse-than", p.stderr)

    def test_a_bad_spec_is_rejected_naming_the_field(self):
        p = self.tune("--max-evals", "0")
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("max", p.stderr.strip().splitlines()[-1])

    def test_server_stopped_mid_job_exits_nonzero_with_a_message(self):
        with open(self.scenario, "w") as f:
            json.dump({"base": "paper-case1", "T": 300}, f)
        client = subprocess.Popen([EXE, "tune", "--server", self.server.url, "--controller", "pid",
                                   "--scenario", self.scenario, "--max-evals", "5000"],
                                  stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        deadline = time.time() + 60
        seen = ""
        while time.time() < deadline:
            line = client.stderr.readline()
            seen += line
            if "evaluations" in line or "baseline" in line:
                break
        self.server.stop(signal.SIGKILL)
        _, err = client.communicate(timeout=90)
        self.assertNotEqual(client.returncode, 0)
        self.assertRegex(seen + err, r"lost the server|cannot reach the server|ended before the job")

    def test_nightly_once_runs_one_job_with_its_label(self):
        spec = os.path.join(self.dir.name, "spec.json")
        with open(spec, "w") as f:
            json.dump({"controller": "pid", "scenarios": [{"base": "calm", "T": 20}],
                       "algorithm": "LN_SBPLX", "max_evals": 3}, f)
        p = subprocess.run([EXE, "nightly", "--server", self.server.url, "--spec", spec, "--once", "--json"],
                           capture_output=True, text=True, timeout=120)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual(json.loads(p.stdout)["evaluations"], 3)
        import urllib.request
        with urllib.request.urlopen(self.server.url + "/api/tunings?label=nightly&limit=1") as r:
            items = json.load(r)["items"]
        self.assertEqual(len(items), 1)
        self.assertEqual(items[0]["label"], "nightly")
        self.assertEqual(items[0]["status"], "done")


if __name__ == "__main__":
    unittest.main(verbosity=2)
