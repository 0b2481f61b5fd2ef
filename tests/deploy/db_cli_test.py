#!/usr/bin/env python3
"""`vesseltune db backup` and `db restore` as a user runs them: a stored run
is in the backup and back after a restore over a database that moved on;
a file that is not a database, or a missing --db, is refused with a clear
error and the target is left alone.
Usage: db_cli_test.py PATH/TO/vesseltune"""
import os
import subprocess
import sys
import tempfile
import unittest

EXE = sys.argv.pop(1) if len(sys.argv) > 1 else "build/server/vesseltune"


def vt(*args):
    return subprocess.run([EXE, *args], capture_output=True, text=True, timeout=120)


def stored_ids(db):
    p = vt("runs", "list", "--db", db, "--json")
    assert p.returncode == 0, p.stderr
    return p.stdout


class DbCli(unittest.TestCase):
    def test_backup_then_restore_brings_the_run_back(self):
        with tempfile.TemporaryDirectory() as d:
            live, backup = os.path.join(d, "live.db"), os.path.join(d, "backup.db")
            first = vt("simulate", "--scenario", "calm", "--controller", "pid", "--db", live)
            self.assertEqual(first.returncode, 0, first.stderr)
            self.assertEqual(vt("db", "backup", "--db", live, "--out", backup).returncode, 0)
            before = stored_ids(live)
            second = vt("simulate", "--scenario", "calm", "--controller", "pid", "--db", live)
            self.assertEqual(second.returncode, 0, second.stderr)
            self.assertNotEqual(stored_ids(live), before)
            p = vt("db", "restore", "--from", backup, "--db", live)
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertEqual(stored_ids(live), before)

    def test_bad_inputs_are_refused_clearly(self):
        with tempfile.TemporaryDirectory() as d:
            live, junk = os.path.join(d, "live.db"), os.path.join(d, "junk.db")
            self.assertEqual(vt("simulate", "--scenario", "calm", "--controller", "pid", "--db", live).returncode, 0)
            before = stored_ids(live)
            with open(junk, "w") as f:
                f.write("not a database " * 100)
            p = vt("db", "restore", "--from", junk, "--db", live)
            self.assertEqual(p.returncode, 1)
            self.assertIn("junk.db", p.stderr)
            self.assertEqual(stored_ids(live), before)
            p = vt("db", "backup", "--out", junk)
            self.assertEqual(p.returncode, 2)
            self.assertIn("--db", p.stderr)
            p = vt("db", "backup", "--db", os.path.join(d, "missing.db"), "--out", os.path.join(d, "o.db"))
            self.assertEqual(p.returncode, 2)
            self.assertIn("--db", p.stderr)
            self.assertIn("missing.db", p.stderr)
            self.assertFalse(os.path.exists(os.path.join(d, "missing.db")))
            self.assertFalse(os.path.exists(os.path.join(d, "o.db")))


if __name__ == "__main__":
    unittest.main(verbosity=2)
