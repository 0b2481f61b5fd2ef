#!/usr/bin/env python3
"""The vesseltune CLI as a script sees it: JSON on stdout, exit status, and a
one-line error naming the field. Usage: cli_test.py PATH/TO/vesseltune"""
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

EXE = sys.argv.pop(1) if len(sys.argv) > 1 else "build/server/vesseltune"


def run(*args):
    return subprocess.run([EXE, *args], capture_output=True, text=True, timeout=120)


class Simulate(unittest.TestCase):
    def test_json_has_the_documented_fields(self):
        p = run("simulate", "--scenario", "paper-case2", "--controller", "pid", "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        out = json.loads(p.stdout)
        for key in ("itae", "iae", "ise", "itae_vs_filtered"):
            self.assertEqual(len(out["metrics"][key]), 3)
            self.assertTrue(all(math.isfinite(v) and v > 0 for v in out["metrics"][key]))
        self.assertEqual(len(out["final"]["eta"]), 3)
        self.assertEqual(len(out["final"]["nu"]), 3)
        self.assertEqual(out["steps"], 30000)
        self.assertGreater(out["wall_ms"], 0)

    def test_csv_has_a_header_and_every_sample(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "run.csv")
            p = run("simulate", "--scenario", "calm", "--controller", "pid", "--T", "10", "--csv", path)
            self.assertEqual(p.returncode, 0, p.stderr)
            with open(path) as f:
                lines = f.read().splitlines()
            self.assertTrue(lines[0].startswith("t,x,y,psi,"))
            self.assertEqual(len(lines), 1 + 1001)

    def test_params_file_and_param_override(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "p.json")
            with open(path, "w") as f:
                json.dump({"kp_1": 5.0}, f)
            p = run("simulate", "--scenario", "calm", "--controller", "pid", "--T", "5",
                    "--params", path, "--param", "kd_1=7", "--json")
            self.assertEqual(p.returncode, 0, p.stderr)
            params = json.loads(p.stdout)["params"]
            self.assertEqual(params["kp_1"], 5.0)
            self.assertEqual(params["kd_1"], 7.0)


class BadInput(unittest.TestCase):
    CASES = [
        (["--scenario", "nope", "--controller", "pid"], "--scenario"),
        (["--scenario", "calm", "--controller", "nope"], "controller"),
        (["--scenario", "calm", "--controller", "pid", "--h", "-0.01"], "--h"),
        (["--scenario", "calm", "--controller", "pid", "--h", "0"], "--h"),
        (["--scenario", "calm", "--controller", "pid", "--h", "nan"], "--h"),
        (["--scenario", "calm", "--controller", "pid", "--T", "1e9"], "--T"),
        (["--scenario", "calm", "--controller", "pid", "--T", "abc"], "--T"),
        (["--scenario", "calm", "--controller", "pid", "--param", "kp_1=nan"], "params.kp_1"),
        (["--scenario", "calm", "--controller", "pid", "--param", "kp_9=1"], "params.kp_9"),
        (["--scenario", "calm", "--controller", "pid", "--param", "kp_1=-3"], "params.kp_1"),
        (["--scenario", "calm", "--controller", "pid", "--param", "kp_1"], "--param"),
        (["--scenario", "calm", "--controller", "pid", "--bogus", "1"], "--bogus"),
        (["--controller", "pid"], "--scenario"),
    ]

    def test_each_case_exits_nonzero_with_one_line_naming_the_field(self):
        for args, field in self.CASES:
            with self.subTest(args=args):
                p = run("simulate", *args)
                self.assertNotEqual(p.returncode, 0)
                lines = p.stderr.strip().splitlines()
                self.assertEqual(len(lines), 1, p.stderr)
                self.assertIn(field + ":", lines[0])
                self.assertEqual(p.stdout, "")


class Catalog(unittest.TestCase):
    def test_scenarios_json_lists_the_presets(self):
        p = run("scenarios", "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        names = [s["name"] for s in json.loads(p.stdout)["items"]]
        for n in ("paper-case1", "paper-case2", "calm"):
            self.assertIn(n, names)

    def test_controllers_json_has_schemas(self):
        p = run("controllers", "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        ctl = {c["name"]: c for c in json.loads(p.stdout)["items"]}
        self.assertIn("pid", ctl)
        for spec in ctl["pid"]["params"]:
            for key in ("name", "default", "min", "max", "unit", "doc", "tunable"):
                self.assertIn(key, spec)

    def test_every_subcommand_has_help(self):
        for cmd in ("simulate", "scenarios", "controllers"):
            p = run(cmd, "--help")
            self.assertEqual(p.returncode, 0)
            self.assertIn("usage: vesseltune " + cmd, p.stdout)


if __name__ == "__main__":
    unittest.main(verbosity=2)
