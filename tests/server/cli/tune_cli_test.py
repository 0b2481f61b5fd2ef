#!/usr/bin/env python3
"""`vesseltune tune` as a user sees it, locally and with --server against a
real server on loopback: progress lines on a pipe, a progress bar with stage
and ETA on a terminal (a pty), the stop reason at the end, the same JSON keys
in both modes, `tune --spec` taking every field POST /api/tunings takes
(label included), and `vesseltune tunings list|show` for the stored jobs.
Usage: tune_cli_test.py PATH/TO/vesseltune"""
import fcntl
import json
import os
import pty
import re
import select
import struct
import subprocess
import sys
import tempfile
import termios
import time
import unittest
import urllib.request

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from serve_helper import Server  # noqa: E402

EXE = os.path.abspath(sys.argv.pop(1) if len(sys.argv) > 1 else "build/server/vesseltune")

LINE = re.compile(r"^tune: \d+/\d+ evaluations, best \S+( \(evaluation \d+\))?, [\d.]+ s, eta \d+ s$")
STOPPED = re.compile(r"^tune: stopped: (budget|converged|time_limit) \(.+\)$")
BAR = re.compile(r"tune \[[#.]{24}\] \d+/\d+ +\d+%  \S+ s  eta \S+ s")


def run(*args, timeout=300):
    return subprocess.run([EXE, *args], capture_output=True, text=True, timeout=timeout)


def run_on_a_terminal(*args, timeout=300, term="xterm"):
    """Runs with stderr on a 120-column pseudo-terminal (stdout a pipe); (status, stdout, what the terminal got)."""
    master, slave = pty.openpty()
    fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 40, 120, 0, 0))
    env = dict(os.environ, TERM=term)
    proc = subprocess.Popen([EXE, *args], stdout=subprocess.PIPE, stderr=slave, env=env)
    os.close(slave)
    screen = b""
    while True:
        ready, _, _ = select.select([master], [], [], timeout)
        if not ready:
            proc.kill()
            raise AssertionError("no output for %s s" % timeout)
        try:
            chunk = os.read(master, 65536)
        except OSError:  # EIO: the child closed the terminal
            break
        if not chunk:
            break
        screen += chunk
    out = proc.stdout.read()
    proc.stdout.close()
    proc.wait(timeout=timeout)
    os.close(master)
    return proc.returncode, out.decode(), screen.decode()


class Tune(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory()
        cls.scenario = os.path.join(cls.dir.name, "short.json")
        with open(cls.scenario, "w") as f:
            json.dump({"base": "calm", "name": "calm-10s", "T": 10}, f)
        cls.server_db = os.path.join(cls.dir.name, "server.db")
        cls.server = Server(EXE, cls.server_db)

    @classmethod
    def tearDownClass(cls):
        cls.server.stop()
        cls.dir.cleanup()

    def args(self, *extra):
        return ["tune", "--controller", "pid", "--scenario", self.scenario, "--max-evals", "12", *extra]

    def check_lines(self, stderr):
        lines = stderr.splitlines()
        self.assertNotIn("\r", stderr)
        self.assertNotIn("\033", stderr)
        self.assertTrue(any(l.startswith("tune: baseline (defaults) objective ") for l in lines), stderr)
        self.assertTrue(any(re.match(r"^tune: \w+ stage, \w+, up to evaluation \d+$", l) for l in lines), stderr)
        progress = [l for l in lines if re.match(r"^tune: \d+/", l)]
        self.assertTrue(progress, stderr)
        for l in progress:
            self.assertRegex(l, LINE)
        self.assertTrue(progress[-1].startswith("tune: 12/12 evaluations"), progress)
        self.assertRegex(lines[-1], STOPPED)

    def test_lines_when_stderr_is_not_a_terminal_locally_and_with_server(self):
        local = run(*self.args())
        self.assertEqual(local.returncode, 0, local.stderr)
        self.check_lines(local.stderr)
        self.assertRegex(local.stdout.splitlines()[0], r"^pid: 12 evaluations in [\d.]+ s \((budget|converged)\)$")
        remote = run(*self.args("--server", self.server.url))
        self.assertEqual(remote.returncode, 0, remote.stderr)
        self.check_lines(remote.stderr)
        self.assertIn("tune: job ", remote.stderr)
        self.assertRegex(remote.stdout.splitlines()[0], r"^job \d+: 12 evaluations in [\d.]+ s \((budget|converged)\)$")

    def check_bar(self, status, out, screen):
        self.assertEqual(status, 0, screen)
        self.assertIsInstance(json.loads(out)["best"]["objective"], float)  # stdout stays clean JSON
        self.assertIn("\r", screen)
        self.assertRegex(screen, BAR)
        self.assertRegex(screen, r"tune \[#{24}\] 12/12 100%")
        self.assertRegex(screen, r"best \S+  (global|local) [A-Z]{2}_\w+\x1b\[K")  # the stage and its algorithm
        self.assertNotRegex(screen, r"(?m)^tune: \d+/\d+ evaluations")  # no progress lines on a terminal
        last = screen.replace("\r\n", "\n").split("\n")
        last = [l for l in last if l.strip()][-1]
        self.assertRegex(last, STOPPED)

    def test_a_bar_on_a_terminal_locally_and_with_server(self):
        self.check_bar(*run_on_a_terminal(*self.args("--json")))
        self.check_bar(*run_on_a_terminal(*self.args("--json", "--server", self.server.url)))

    def test_lines_on_a_dumb_terminal(self):
        status, out, screen = run_on_a_terminal(*self.args(), term="dumb")
        self.assertEqual(status, 0, screen)
        self.check_lines(screen.replace("\r\n", "\n"))

    def test_json_has_the_same_keys_locally_and_with_server(self):
        shapes = []
        for extra in ([], ["--db", os.path.join(self.dir.name, "local.db")], ["--server", self.server.url]):
            p = run(*self.args("--json", *extra))
            self.assertEqual(p.returncode, 0, p.stderr)
            out = json.loads(p.stdout)
            shapes.append({"": set(out), "best": set(out["best"]), "baseline": set(out["baseline"])})
            self.assertIn(out["stop_reason"], ("budget", "converged"))
            self.assertEqual(out["evaluations"], 12)
        self.assertEqual(shapes[0], shapes[1])
        self.assertEqual(shapes[1], shapes[2])
        for key in ("best", "baseline", "evaluations", "seconds", "id", "stop_reason", "best_runs"):
            self.assertIn(key, shapes[0][""])

    def test_spec_takes_the_api_body_with_its_label(self):
        spec = os.path.join(self.dir.name, "labelled.json")
        with open(spec, "w") as f:
            json.dump({"label": "night-7", "controller": "pid", "scenarios": [{"base": "calm", "name": "calm-10s", "T": 10}],
                       "max_evals": 3, "algorithm": "LN_SBPLX"}, f)
        db = os.path.join(self.dir.name, "labels.db")
        p = run("tune", "--spec", spec, "--db", db, "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        local_id = json.loads(p.stdout)["id"]
        p = run("tune", "--spec", spec, "--db", db, "--label", "override", "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        listed = json.loads(run("tunings", "list", "--db", db, "--json").stdout)["items"]
        self.assertEqual([j["label"] for j in listed], ["override", "night-7"])
        self.assertEqual(listed[1]["id"], local_id)
        p = run("tune", "--spec", spec, "--server", self.server.url, "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        remote = self.server.get("/api/tunings/%d" % json.loads(p.stdout)["id"])
        self.assertEqual(remote["label"], "night-7")
        # A bad label is refused naming the field, as the API does.
        with open(spec, "w") as f:
            json.dump({"label": 7, "controller": "pid", "scenarios": ["calm"], "max_evals": 3}, f)
        err = json.loads(run("tune", "--spec", spec, "--json").stderr)["error"]
        self.assertEqual((err["code"], err["field"]), ("invalid_field", "label"))

    def test_a_remote_job_that_does_not_finish_is_a_json_error(self):
        client = subprocess.Popen([EXE, "tune", "--controller", "pid", "--scenario", self.scenario,
                                   "--max-evals", "100000", "--server", self.server.url, "--label", "to-cancel",
                                   "--json"],
                                  stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        deadline = time.monotonic() + 600  # bounded, generous for a sanitizer build
        job = None
        while time.monotonic() < deadline and job is None:
            items = self.server.get("/api/tunings?label=to-cancel")["items"]
            if items and items[0]["status"] == "running":
                job = items[0]["id"]
            time.sleep(0.05)
        self.assertIsNotNone(job)
        status, _ = self.server.post("/api/tunings/%d/cancel" % job, {})
        self.assertEqual(status, 202)
        out, err = client.communicate(timeout=120)
        self.assertEqual(client.returncode, 1, err)
        self.assertEqual(out, "")
        error = json.loads(err.splitlines()[-1])["error"]
        self.assertEqual(error["code"], "unavailable")
        self.assertIn("job %d ended cancelled" % job, error["message"])

    def test_tunings_list_and_show_locally_and_from_the_server(self):
        p = run(*self.args("--server", self.server.url, "--json"))
        self.assertEqual(p.returncode, 0, p.stderr)
        job_id = json.loads(p.stdout)["id"]
        api_list = self.server.get("/api/tunings")
        api_job = self.server.get("/api/tunings/%d" % job_id)
        remote = json.loads(run("tunings", "list", "--server", self.server.url, "--json").stdout)
        local = json.loads(run("tunings", "list", "--db", self.server_db, "--json").stdout)
        ids = [j["id"] for j in api_list["items"]]
        self.assertIn(job_id, ids)
        self.assertEqual([j["id"] for j in remote["items"]], ids)
        self.assertEqual([j["id"] for j in local["items"]], ids)
        self.assertIn("next_cursor", local)
        for source in (["--server", self.server.url], ["--db", self.server_db]):
            p = run("tunings", "show", str(job_id), *source, "--json")
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertEqual(json.loads(p.stdout), api_job)
            p = run("tunings", "show", str(job_id), *source, "--evaluations", "--json")
            self.assertEqual(len(json.loads(p.stdout)["evaluation_items"]), 12)
        text = run("tunings", "list", "--db", self.server_db)
        self.assertEqual(text.returncode, 0, text.stderr)
        self.assertRegex(text.stdout, r"(?m)^ +%d  \S+  done +\S+ +pid +12 " % job_id)
        p = run("tunings", "list", "--db", self.server_db, "--limit", "1", "--json")
        page = json.loads(p.stdout)
        self.assertEqual(len(page["items"]), 1)
        if len(ids) > 1:
            nxt = json.loads(run("tunings", "list", "--db", self.server_db, "--limit", "1", "--cursor",
                                 page["next_cursor"], "--json").stdout)
            self.assertEqual(nxt["items"][0]["id"], ids[1])


if __name__ == "__main__":
    unittest.main(verbosity=2)
