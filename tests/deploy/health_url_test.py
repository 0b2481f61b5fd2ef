#!/usr/bin/env python3
"""`vesseltune health --url` and `--server` against a real server on loopback,
with every form of a server's address a user writes: the bare origin, a
trailing "/", the health endpoint itself (the image's HEALTHCHECK form) with
and without "/". A path that is not the server's (a prefix it does not serve)
is an answer of 404, exit 1, not a connection error.
Usage: health_url_test.py PATH/TO/vesseltune"""
import json
import os
import re
import subprocess
import sys
import tempfile
import unittest

EXE = sys.argv.pop(1) if len(sys.argv) > 1 else "build/vesseltune"


class HealthUrl(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory()
        cls.proc = subprocess.Popen([EXE, "serve", "--host", "127.0.0.1", "--port", "0", "--db",
                                     os.path.join(cls.dir.name, "t.db")],
                                    stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
        cls.url = None
        for _ in range(20):
            line = cls.proc.stdout.readline()
            m = re.search(r"http://127\.0\.0\.1:\d+", line or "")
            if m:
                cls.url = m.group(0)
                break
        if cls.url is None:
            cls.proc.kill()
            raise RuntimeError("server did not start")

    @classmethod
    def tearDownClass(cls):
        cls.proc.terminate()
        cls.proc.wait(timeout=10)
        cls.proc.stdout.close()
        cls.dir.cleanup()

    def health(self, url):
        return subprocess.run([EXE, "health", "--url", url, "--timeout", "5"], capture_output=True, text=True,
                              timeout=30)

    def test_every_form_of_the_address_is_healthy(self):
        for url in (self.url, self.url + "/", self.url + "/api/health", self.url + "/api/health/"):
            p = self.health(url)
            self.assertEqual(p.returncode, 0, url + ": " + p.stderr)
            self.assertEqual(json.loads(p.stdout)["status"], "ok")

    def test_a_path_the_server_does_not_serve_is_its_404(self):
        p = self.health(self.url + "/elsewhere")
        self.assertEqual(p.returncode, 1)
        self.assertIn("answered 404", p.stderr)
        self.assertNotIn("did not answer", p.stderr)

    def test_not_a_url_is_a_clear_error(self):
        for url in ("127.0.0.1:8080", "ftp://x/", "http://", "http://a b/"):
            p = self.health(url)
            self.assertEqual(p.returncode, 2, url)
            self.assertIn("--url", p.stderr)

    def test_server_accepts_a_trailing_slash(self):
        # `--server` takes the same forms: the nightly scheduler's first request is the latest job's time.
        with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
            json.dump({"controller": "pid", "scenarios": [{"base": "calm", "T": 10}], "algorithm": "LN_SBPLX",
                       "max_evals": 3, "threads": 1}, f)
        try:
            p = subprocess.run([EXE, "nightly", "--server", self.url + "/", "--spec", f.name, "--once", "--json"],
                               capture_output=True, text=True, timeout=300)
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertEqual(json.loads(p.stdout)["evaluations"], 3)
        finally:
            os.unlink(f.name)


if __name__ == "__main__":
    unittest.main(verbosity=2)
