#!/usr/bin/env python3
"""Stored runs from the CLI: simulate --db, runs list|show|export|delete, the
database path rules. Usage: runs_test.py PATH/TO/vesseltune"""
import json
import os
import re
import subprocess
import sys
import tempfile
import unittest
import urllib.request

EXE = os.path.abspath(sys.argv.pop(1) if len(sys.argv) > 1 else "build/server/vesseltune")


def run(*args, cwd=None, env=None):
    full_env = dict(os.environ)
    full_env.pop("VESSELTUNE_DB", None)
    full_env.update(env or {})
    return subprocess.run([EXE, *args], capture_output=True, text=True, timeout=120, cwd=cwd, env=full_env)


class StoredRuns(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.db = os.path.join(self.dir.name, "runs.db")

    def tearDown(self):
        self.dir.cleanup()

    def simulate(self, *extra):
        p = run("simulate", "--scenario", "calm", "--controller", "pid", "--T", "5", "--db", self.db, "--json", *extra)
        self.assertEqual(p.returncode, 0, p.stderr)
        return json.loads(p.stdout)

    def test_simulate_stores_the_run_and_reports_its_id(self):
        out = self.simulate("--tag", "nightly", "--label", "first")
        self.assertIsInstance(out["id"], int)
        p = run("runs", "show", str(out["id"]), "--db", self.db, "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        shown = json.loads(p.stdout)
        self.assertEqual(shown["id"], out["id"])
        self.assertEqual(shown["tags"], ["nightly"])
        self.assertEqual(shown["label"], "first")
        self.assertEqual(shown["metrics"]["itae"], out["metrics"]["itae"])
        self.assertEqual(shown["params"], out["params"])
        self.assertEqual(shown["samples"], 501)
        self.assertEqual(shown["channels"], 41)
        self.assertEqual(shown["scenario_spec"]["T"], 5)
        self.assertTrue(shown["engine_version"])

    def test_compare_and_reproduce_store_every_run(self):
        p = run("compare", "--scenario", "calm", "--T", "5", "--controllers", "pid,backstepping",
                "--db", self.db, "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        out = json.loads(p.stdout)
        self.assertEqual(len(out["ids"]), 2)
        self.assertIsInstance(out["comparison_id"], int)
        for run_id, controller in zip(out["ids"], ["pid", "backstepping"]):
            shown = json.loads(run("runs", "show", str(run_id), "--db", self.db, "--json").stdout)
            self.assertEqual(shown["controller"], controller)
            self.assertEqual(shown["samples"], 501)
        p = run("reproduce", "--db", self.db, "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        out = json.loads(p.stdout)
        self.assertEqual(len(out["ids"]), 8)
        listed = json.loads(run("runs", "list", "--db", self.db, "--json", "--tag", "reproduce",
                                "--limit", "100").stdout)["runs"]
        self.assertEqual(sorted(r["id"] for r in listed), sorted(out["ids"]))
        tlc1 = out["cases"]["paper-case1"]["controllers"]["tlc"]["itae"]
        stored = [r for r in listed if r["controller"] == "tlc" and r["scenario"] == "paper-case1"]
        self.assertEqual(stored[0]["itae"], tlc1)

    def test_a_cli_compare_is_the_comparison_the_api_serves(self):
        # One comparison: what `compare --db` stores, the API reopens with the
        # same scenario and the same ratios the CLI printed.
        p = run("compare", "--scenario", "calm", "--T", "5", "--controllers", "pid,backstepping,adsmc",
                "--db", self.db, "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        out = json.loads(p.stdout)
        server = subprocess.Popen([EXE, "serve", "--port", "0", "--db", self.db, "--access-log", "off"],
                                  stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
        try:
            line = server.stdout.readline().decode()
            port = int(re.search(r"listening on http://[^:]+:(\d+)", line).group(1))
            url = f"http://127.0.0.1:{port}/api/comparisons/{out['comparison_id']}"
            with urllib.request.urlopen(url, timeout=10) as r:
                served = json.load(r)
        finally:
            server.terminate()
            server.wait(10)
            server.stdout.close()
        self.assertEqual(served["scenario"], "calm")
        self.assertEqual(served["run_ids"], out["ids"])
        self.assertEqual([row["controller"] for row in served["table"]], out["order"])
        for row in served["table"]:
            cli = out["controllers"][row["controller"]]["ratio_to_best"]
            self.assertEqual(row["ratio_to_best"].keys(), cli.keys())
            for key, value in cli.items():
                if isinstance(value, list):
                    for a, b in zip(row["ratio_to_best"][key], value):
                        if b is None:
                            self.assertIsNone(a, key)
                        else:
                            self.assertAlmostEqual(a, b, places=12, msg=key)
                else:
                    self.assertAlmostEqual(row["ratio_to_best"][key], value, places=12, msg=key)
            self.assertEqual(row["itae_ratio_to_best"], row["ratio_to_best"]["itae"])

    def test_float32_stores_lossy_series_and_needs_db(self):
        import sqlite3
        lossless = self.simulate()["id"]
        lossy = self.simulate("--float32")["id"]
        p = run("compare", "--scenario", "calm", "--controllers", "pid", "--T", "5", "--db", self.db, "--float32")
        self.assertEqual(p.returncode, 0, p.stderr)
        con = sqlite3.connect(self.db)
        enc = lambda rid: dict(con.execute("SELECT name, encoding FROM run_series WHERE run_id = ?", (rid,)))
        self.assertEqual(set(enc(lossless).values()), {1})  # zstd lossless by default
        self.assertEqual(enc(lossy)["t"], 1)  # time stays exact
        self.assertEqual(enc(lossy)["x"], 2)
        newest = con.execute("SELECT max(id) FROM runs").fetchone()[0]
        self.assertEqual(enc(newest)["x"], 2)  # compare --float32
        con.close()
        csv = run("runs", "export", str(lossy), "--db", self.db)
        self.assertEqual(csv.returncode, 0, csv.stderr)
        self.assertTrue(csv.stdout.startswith("t,"))
        p = run("simulate", "--scenario", "calm", "--controller", "pid", "--T", "5", "--float32")
        self.assertEqual(p.returncode, 2, p.stderr)
        self.assertIn("--float32", p.stderr)

    def test_text_output_names_the_stored_id(self):
        p = run("simulate", "--scenario", "calm", "--controller", "pid", "--T", "2", "--db", self.db)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("stored run 1 in", p.stdout)

    def test_list_filters_sorts_and_pages(self):
        ids = [self.simulate("--tag", "a" if i % 2 else "b", "--param", "kp_1=%d" % (i + 1))["id"] for i in range(5)]
        p = run("runs", "list", "--db", self.db, "--json", "--tag", "a")
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual(sorted(r["id"] for r in json.loads(p.stdout)["runs"]), [ids[1], ids[3]])
        seen, cursor = [], None
        while True:
            args = ["runs", "list", "--db", self.db, "--json", "--limit", "2", "--sort", "itae_sum"]
            p = run(*args, *(["--cursor", cursor] if cursor else []))
            self.assertEqual(p.returncode, 0, p.stderr)
            page = json.loads(p.stdout)
            seen += page["runs"]
            cursor = page["next_cursor"]
            if cursor is None:
                break
        self.assertEqual(sorted(r["id"] for r in seen), sorted(ids))
        sums = [r["itae_sum"] for r in seen]
        self.assertEqual(sums, sorted(sums))

    def test_export_is_the_same_csv_as_simulate_writes(self):
        csv_path = os.path.join(self.dir.name, "direct.csv")
        out = self.simulate("--csv", csv_path)
        p = run("runs", "export", str(out["id"]), "--db", self.db)
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(csv_path) as f:
            self.assertEqual(p.stdout, f.read())

    def test_delete_removes_the_run(self):
        rid = self.simulate()["id"]
        self.assertEqual(run("runs", "delete", str(rid), "--db", self.db).returncode, 0)
        p = run("runs", "show", str(rid), "--db", self.db)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("no run %d" % rid, p.stderr)

    def test_bad_input_names_the_option(self):
        self.simulate()
        for args, field in [
            (["list", "--sort", "colour"], "--sort"),
            (["list", "--limit", "0"], "--limit"),
            (["list", "--created-after", "yesterday"], "--created-after"),
            (["list", "--cursor", "garbage"], "--cursor"),
            (["show", "abc"], "ID"),
            (["show"], "ID"),
            (["frob"], "ACTION"),
        ]:
            with self.subTest(args=args):
                p = run("runs", *args, "--db", self.db)
                self.assertNotEqual(p.returncode, 0)
                lines = p.stderr.strip().splitlines()
                self.assertEqual(len(lines), 1, p.stderr)
                self.assertIn(field + ":", lines[0])
        p = run("simulate", "--scenario", "calm", "--controller", "pid", "--tag", "x")
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("--tag:", p.stderr)

    def test_database_path_is_flag_then_environment_then_default(self):
        self.simulate()
        p = run("runs", "list", "--json", env={"VESSELTUNE_DB": self.db})
        self.assertEqual(len(json.loads(p.stdout)["runs"]), 1)
        # The default path is where write commands put the database; a read
        # command finds it there and never creates it.
        default = os.path.join(self.dir.name, "data", "vesseltune.db")
        p = run("runs", "list", "--json", cwd=self.dir.name)
        self.assertEqual(p.returncode, 2)
        self.assertIn("./data/vesseltune.db", json.loads(p.stderr)["error"]["message"])
        self.assertFalse(os.path.exists(default))
        p = run("simulate", "--scenario", "calm", "--controller", "pid", "--T", "5", "--db", default)
        self.assertEqual(p.returncode, 0, p.stderr)
        p = run("runs", "list", "--json", cwd=self.dir.name)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual(len(json.loads(p.stdout)["runs"]), 1)

    def test_read_commands_never_create_a_database(self):
        typo = os.path.join(self.dir.name, "typo.db")
        for args in (["runs", "list"], ["runs", "show", "1"], ["runs", "export", "1"], ["runs", "delete", "1"],
                     ["tunings", "list"], ["tunings", "show", "1"]):
            with self.subTest(args=args):
                p = run(*args, "--db", typo)
                self.assertEqual(p.returncode, 2, p.stderr)
                self.assertEqual(p.stdout, "")
                self.assertIn("--db: no database at '%s'" % typo, p.stderr)
                p = run(*args, "--db", typo, "--json")
                error = json.loads(p.stderr)["error"]
                self.assertEqual(error, {"code": "invalid_field", "field": "--db", "message": error["message"]})
                self.assertIn(typo, error["message"])
                self.assertFalse(os.path.exists(typo))
        p = run("runs", "list", env={"VESSELTUNE_DB": typo})
        self.assertIn("VESSELTUNE_DB: no database at '%s'" % typo, p.stderr)
        # A write command creates it, as before.
        p = run("simulate", "--scenario", "calm", "--controller", "pid", "--T", "1", "--db", typo)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertTrue(os.path.exists(typo))
        self.assertEqual(run("runs", "list", "--db", typo).returncode, 0)

    def test_list_has_items_beside_runs(self):
        self.simulate()
        self.simulate()
        out = json.loads(run("runs", "list", "--db", self.db, "--json").stdout)
        self.assertEqual(len(out["items"]), 2)
        self.assertEqual(out["items"], out["runs"])
        self.assertIn("next_cursor", out)

    def test_help(self):
        for args in (["runs", "--help"], ["runs", "list", "--help"]):
            p = run(*args)
            self.assertEqual(p.returncode, 0)
            self.assertIn("usage: vesseltune runs", p.stdout)
        self.assertIn("--db", run("simulate", "--help").stdout)

    def test_a_newer_database_is_a_clear_error(self):
        import sqlite3
        con = sqlite3.connect(self.db)
        con.execute("PRAGMA user_version = 99")
        con.close()
        p = run("runs", "list", "--db", self.db)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("newer", p.stderr)


if __name__ == "__main__":
    unittest.main(verbosity=2)
