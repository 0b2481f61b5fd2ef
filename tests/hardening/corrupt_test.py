#!/usr/bin/env python3
"""A damaged database file: 4 KiB of (seeded) random bytes written over the
first page of the run_series table of a real SQLite file. The server still
starts, /api/health says "db":"corrupt" (503), a read of the damaged data
answers 500 database_corrupt naming the recovery, what is undamaged is still
served, and `vesseltune db check` exits 1 (0 on a sound file, 2 on a missing
one). Usage: corrupt_test.py PATH/TO/vesseltune"""
import json
import os
import random
import sqlite3
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(__file__))
import harness  # noqa: E402

if len(sys.argv) > 1:
    harness.EXE = os.path.abspath(sys.argv.pop(1))


def vt(*args):
    return subprocess.run([harness.EXE, *args], capture_output=True, text=True, timeout=120)


def damage(path, table, seed=27):
    """Writes 4 KiB of random bytes at the start of `table`'s root page."""
    with sqlite3.connect(path) as db:
        db.execute("PRAGMA wal_checkpoint(TRUNCATE)")
        page_size = db.execute("PRAGMA page_size").fetchone()[0]
        root = db.execute("SELECT rootpage FROM sqlite_master WHERE name = ?", (table,)).fetchone()[0]
    db.close()
    with open(path, "r+b") as f:
        f.seek((root - 1) * page_size)
        f.write(random.Random(seed).randbytes(4096))


class CorruptDatabase(harness.HardeningCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.db = os.path.join(self.dir.name, "damaged.db")
        for controller in ("pid", "tlc"):
            p = vt("simulate", "--scenario", "paper-case1", "--controller", controller, "--T", "20", "--db", self.db)
            self.assertEqual(p.returncode, 0, p.stderr)

    def tearDown(self):
        self.dir.cleanup()

    def test_db_check_tells_a_sound_file_from_a_damaged_one(self):
        p = vt("db", "check", "--db", self.db, "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual(json.loads(p.stdout), {"action": "check", "file": self.db, "ok": True, "problems": []})
        damage(self.db, "run_series")
        p = vt("db", "check", "--db", self.db, "--json")
        self.assertEqual(p.returncode, 1, p.stderr)
        out = json.loads(p.stdout)
        self.assertFalse(out["ok"])
        self.assertTrue(out["problems"])
        p = vt("db", "check", "--db", self.db)
        self.assertEqual(p.returncode, 1)
        self.assertIn("damaged", p.stderr)
        self.assertIn("restore a backup", p.stderr)
        p = vt("db", "check", "--db", os.path.join(self.dir.name, "typo.db"), "--json")
        self.assertEqual(p.returncode, 2)
        self.assertEqual(json.loads(p.stderr)["error"]["field"], "--db")
        self.assertFalse(os.path.exists(os.path.join(self.dir.name, "typo.db")))

    def test_the_server_says_the_file_is_damaged_and_names_the_recovery(self):
        damage(self.db, "run_series")
        server = harness.Server("--access-log", "off", db=self.db)
        try:
            health = harness.request(server.port, "GET", "/api/health")
            self.assertEqual(health.status, 503, health.body)
            self.assertEqual(health.json()["db"], "corrupt")
            self.assertEqual(health.json()["status"], "degraded")
            self.assertNotIn(self.db.encode(), health.body)
            # Undamaged tables still answer.
            runs = harness.request(server.port, "GET", "/api/runs")
            self.assertEqual(runs.status, 200, runs.body)
            self.assertEqual(len(runs.json()["items"]), 2)
            run_id = runs.json()["items"][0]["id"]
            for path in (f"/api/runs/{run_id}/series?channels=x", f"/api/runs/{run_id}.csv"):
                r = harness.request(server.port, "GET", path)
                err = self.assertErrorBody(r, 500)
                self.assertEqual(err["code"], "database_corrupt", r.body)
                self.assertIn("restore", err["message"])
                self.assertIn("backup", err["message"])
                self.assertIn("docs/deploy.md", err["message"])
                self.assertNotIn("retry later", err["message"])
            self.assertIn("quick_check", server.stderr())
        finally:
            server.close()


if __name__ == "__main__":
    unittest.main()
