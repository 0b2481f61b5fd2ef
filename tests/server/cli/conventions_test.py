#!/usr/bin/env python3
"""The conventions every `vesseltune` sub-command follows: --version (the
version /api/health reports), -h/--help generated from the parser's own
option table (`vesseltune help --json` prints the tables main parses each
command with: every flag there must be in --help with its help, default and
required marker, and each command has examples), errors as the API's JSON error body with --json, list outputs with
"items" as the API writes them. Usage: conventions_test.py PATH/TO/vesseltune"""
import json
import os
import re
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from serve_helper import Server  # noqa: E402

EXE = os.path.abspath(sys.argv.pop(1) if len(sys.argv) > 1 else "build/server/vesseltune")


def run(*args, cwd=None):
    env = dict(os.environ)
    env.pop("VESSELTUNE_DB", None)
    return subprocess.run([EXE, *args], capture_output=True, text=True, timeout=120, cwd=cwd, env=env)


def command_table():
    p = run("help", "--json")
    assert p.returncode == 0, p.stderr
    return json.loads(p.stdout)["items"]


class Version(unittest.TestCase):
    def test_version_is_the_one_health_reports(self):
        p = run("--version")
        self.assertEqual(p.returncode, 0, p.stderr)
        m = re.fullmatch(r"vesseltune (\S+)\n", p.stdout)
        self.assertIsNotNone(m, p.stdout)
        version = m.group(1)
        self.assertEqual(run("version").stdout, p.stdout)
        for args in (["version", "--json"], ["--version", "--json"]):
            out = json.loads(run(*args).stdout)
            self.assertEqual(out["version"], version)
            self.assertIsInstance(out["schema_version"], int)
        with tempfile.TemporaryDirectory() as d:
            server = Server(EXE, os.path.join(d, "v.db"))
            try:
                health = server.get("/api/health")
            finally:
                server.stop()
        self.assertEqual(health["version"], version)
        self.assertEqual(health["schema_version"], json.loads(run("version", "--json").stdout)["schema_version"])


class Help(unittest.TestCase):
    def test_every_command_documents_every_flag_its_parser_accepts(self):
        table = command_table()
        top = run("--help")
        self.assertEqual(top.returncode, 0)
        names = [c["name"] for c in table]
        for expected in ("simulate", "scenarios", "controllers", "compare", "reproduce", "runs", "tune",
                         "tunings", "serve", "health", "nightly", "db", "version"):
            self.assertIn(expected, names)
        for command in table:
            name = command["name"]
            with self.subTest(command=name):
                self.assertRegex(top.stdout, r"\n  %s +\S" % re.escape(name))
                p = run(name, "--help")
                self.assertEqual(p.returncode, 0, p.stderr)
                self.assertEqual(p.stderr, "")
                self.assertEqual(run(name, "-h").stdout, p.stdout)
                self.assertEqual(run("help", name).stdout, p.stdout)
                text = p.stdout
                self.assertTrue(text.startswith("usage: vesseltune " + name), text)
                lines = text.splitlines()
                self.assertTrue(command["options"] or name == "version")
                for option in command["options"]:
                    flag = "--" + option["name"]
                    self.assertTrue(option["help"].strip(), flag + " has no help")
                    line = [l for l in lines if re.match(r"  %s( VALUE)?(\s|$)" % re.escape(flag), l)]
                    self.assertEqual(len(line), 1, "%s is not in %s --help" % (flag, name))
                    line = line[0]
                    self.assertIn(option["help"], line)
                    if option["default"] is not None:
                        self.assertIn("(default: %s)" % option["default"], line)
                    if option["required"] == "yes":
                        self.assertIn("(required)", line)
                    elif option["required"] is not None:
                        self.assertIn("(required %s)" % option["required"], line)
                self.assertIn("  -h, --help", text)
                examples = re.split(r"\nexamples?:\n", text)[1].splitlines()
                self.assertTrue(examples, name + " has no example")
                for e in examples:
                    self.assertTrue(e.startswith("  vesseltune "), e)
                self.assertEqual(len(examples), len(command["examples"]))
                # A flag outside the table is refused, naming it.
                p = run(name, "--no-such-flag", "--json")
                self.assertNotEqual(p.returncode, 0)
                error = json.loads(p.stderr)["error"]
                self.assertEqual(error["field"], "--no-such-flag")

    def test_help_of_an_action_and_of_nothing(self):
        for args in (["runs", "list", "--help"], ["tunings", "show", "-h"], ["db", "backup", "--help"]):
            p = run(*args)
            self.assertEqual(p.returncode, 0, args)
            self.assertIn("usage: vesseltune " + args[0], p.stdout)
        for name in ("runs", "tunings", "db"):
            p = run(name)
            self.assertEqual(p.returncode, 2)
            self.assertIn("usage: vesseltune " + name, p.stdout)
            p = run(name, "--json")
            self.assertEqual(p.returncode, 2)
            self.assertEqual(p.stdout, "")
            self.assertEqual(json.loads(p.stderr)["error"]["field"], "ACTION")
        self.assertEqual(run().returncode, 2)

    def test_help_asked_of_help_is_help(self):
        top = run("--help")
        for args in (["help", "--help"], ["help", "-h"], ["help"]):
            p = run(*args)
            self.assertEqual(p.returncode, 0, (args, p.stderr))
            self.assertEqual(p.stdout, top.stdout)
        p = run("help", "serve", "--help")
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual(p.stdout, run("serve", "--help").stdout)

    def test_serve_help_says_how_many_threads_start(self):
        text = run("serve", "--help").stdout
        line = [ln for ln in text.splitlines() if ln.lstrip().startswith("--threads")]
        self.assertEqual(len(line), 1, text)
        m = re.search(r"(\d+) on this machine", line[0])
        self.assertIsNotNone(m, line[0])
        promised = int(m.group(1))
        self.assertGreaterEqual(promised, 8)
        with tempfile.TemporaryDirectory() as d:
            proc = subprocess.Popen([EXE, "serve", "--port", "0", "--db", os.path.join(d, "t.db"), "--access-log",
                                     "off"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            try:
                started = proc.stderr.readline()
            finally:
                proc.terminate()
                proc.wait(timeout=30)
                proc.stdout.close()
                proc.stderr.close()
        m = re.search(r", (\d+) threads", started)
        self.assertIsNotNone(m, started)
        self.assertEqual(int(m.group(1)), promised, started)


class JsonErrors(unittest.TestCase):
    CASES = [
        (["simulate", "--scenario", "nope", "--controller", "pid"], "invalid_field", "--scenario", 2),
        (["simulate", "--scenario", "calm", "--controller", "pid", "--param", "kp_1=-3"], "invalid_field",
         "params.kp_1", 2),
        (["simulate", "--scenario", "calm", "--controller", "pid", "--bogus"], "invalid_field", "--bogus", 2),
        (["tune", "--controller", "pid", "--scenario", "calm", "--max-evals", "0"], "invalid_field", "--max-evals", 2),
        (["runs", "frob", "--db", "{db}"], "invalid_field", "ACTION", 2),
        (["runs", "show", "999", "--db", "{db}"], "not_found", None, 1),
        (["tunings", "show", "999", "--db", "{db}"], "not_found", None, 1),
        (["tunings", "list", "--status", "sleeping", "--db", "{db}"], "invalid_field", "--status", 2),
        (["frobnicate"], "invalid_field", "COMMAND", 2),
        (["tune", "--controller", "pid", "--scenario", "calm", "--server", "http://127.0.0.1:1"], "unavailable",
         "--server", 1),
        # A typo in a file to read is bad input naming the option, as runs list does.
        (["db", "backup", "--db", "{dir}/typo.db", "--out", "{dir}/b.db"], "invalid_field", "--db", 2),
        (["db", "restore", "--from", "{dir}/typo.db", "--db", "{db}"], "invalid_field", "--from", 2),
        (["db", "check", "--db", "{dir}/typo.db"], "invalid_field", "--db", 2),
        (["runs", "list", "--db", "{dir}/typo.db"], "invalid_field", "--db", 2),
    ]

    def test_each_error_is_the_api_body_on_stderr(self):
        with tempfile.TemporaryDirectory() as d:
            db = os.path.join(d, "e.db")
            self.assertEqual(run("simulate", "--scenario", "calm", "--controller", "pid", "--T", "1",
                                 "--db", db).returncode, 0)
            for args, code, field, status in self.CASES:
                args = [a.replace("{db}", db).replace("{dir}", d) for a in args]
                with self.subTest(args=args):
                    p = run(*args, "--json")
                    self.assertEqual(p.returncode, status, p.stderr)
                    self.assertEqual(p.stdout, "")
                    lines = p.stderr.splitlines()
                    self.assertEqual(len(lines), 1, p.stderr)
                    body = json.loads(lines[0])
                    self.assertEqual(set(body), {"error"})
                    self.assertEqual(set(body["error"]), {"code", "message", "field"})
                    self.assertEqual(body["error"]["code"], code)
                    self.assertEqual(body["error"]["field"], field)
                    self.assertTrue(body["error"]["message"])
                    # Without --json: the one text line naming the field, as before.
                    p = run(*args)
                    self.assertEqual(p.returncode, status)
                    self.assertEqual(len(p.stderr.splitlines()), 1, p.stderr)
                    self.assertIn("error: " + (field + ": " if field else ""), p.stderr)

    def test_an_unreachable_server_is_explained_in_full(self):
        p = run("tune", "--controller", "pid", "--scenario", "calm", "--server", "http://127.0.0.1:1", "--json")
        message = json.loads(p.stderr)["error"]["message"]
        self.assertTrue(message.startswith("cannot reach the server at http://127.0.0.1:1: "), message)
        self.assertFalse(message.endswith(": Connection"), message)
        self.assertIn("connection failed", message)
        self.assertIn("is the server running", message)
        p = run("health", "--url", "http://127.0.0.1:1")
        self.assertEqual(p.returncode, 1)
        self.assertIn("connection failed", p.stderr)

    def test_the_body_is_the_one_the_api_sends(self):
        with tempfile.TemporaryDirectory() as d:
            server = Server(EXE, os.path.join(d, "api.db"))
            try:
                status, api = server.post("/api/runs", {"scenario": "nope", "controller": "pid"})
                _, api_tuning = server.post("/api/tunings", {"controller": "pid", "scenarios": ["calm"],
                                                             "max_evals": 0})
            finally:
                server.stop()
        self.assertEqual(status, 422)
        cli = json.loads(run("simulate", "--scenario", "nope", "--controller", "pid", "--json").stderr)
        self.assertEqual(set(cli["error"]), set(api["error"]))
        self.assertEqual(cli["error"]["code"], api["error"]["code"])
        self.assertEqual(cli["error"]["message"], api["error"]["message"])
        # The same spec file the API refused is refused by tune --spec with the same field and message.
        with tempfile.TemporaryDirectory() as d:
            spec = os.path.join(d, "spec.json")
            with open(spec, "w") as f:
                json.dump({"controller": "pid", "scenarios": ["calm"], "max_evals": 0}, f)
            cli = json.loads(run("tune", "--spec", spec, "--json").stderr)
        self.assertEqual(cli, api_tuning)


class Lists(unittest.TestCase):
    def test_catalogue_lists_are_the_api_bodies(self):
        with tempfile.TemporaryDirectory() as d:
            server = Server(EXE, os.path.join(d, "c.db"))
            try:
                api = {path: server.get("/api/" + path) for path in ("scenarios", "controllers")}
            finally:
                server.stop()
        for name in ("scenarios", "controllers"):
            p = run(name, "--json")
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertEqual(json.loads(p.stdout), api[name])
            self.assertTrue(api[name]["items"])

    def test_a_second_server_on_a_taken_port_is_refused(self):
        with tempfile.TemporaryDirectory() as tmp:
            server = Server(EXE, os.path.join(tmp, "a.db"))
            try:
                port = server.url.rsplit(":", 1)[1]
                p = run("serve", "--host", "127.0.0.1", "--port", port, "--db", os.path.join(tmp, "b.db"),
                        "--access-log", "off")
                self.assertEqual(p.returncode, 2, p.stdout + p.stderr)
                self.assertIn("--port", p.stderr)
                self.assertIn("in use", p.stderr)
                self.assertEqual(server.get("/api/health")["status"], "ok")
            finally:
                server.stop()

    def test_variant_list_has_items(self):
        items = json.loads(run("reproduce", "--variant", "list", "--json").stdout)["items"]
        text = run("reproduce", "--variant", "list").stdout
        names = [l.split()[0] for l in text.splitlines() if l and not l.startswith(" ")]
        self.assertEqual([v["name"] for v in items], names)
        self.assertEqual(sum(v["best_fit"] for v in items), 1)
        self.assertIn("(best fit)", text)


if __name__ == "__main__":
    unittest.main(verbosity=2)
