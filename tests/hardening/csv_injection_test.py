#!/usr/bin/env python3
"""CSV formula injection: a run stored with the label `+cmd|' /C calc'!A0` and
the tag `=1+2` over a real socket; its CSV (GET /api/runs/ID.csv, and
`vesseltune runs export`) carries no cell a spreadsheet would run as a
formula, even when a stored channel name is one (a file written by another
tool), while negative numbers stay plain numbers.
Usage: csv_injection_test.py PATH/TO/vesseltune"""
import csv
import io
import os
import sqlite3
import subprocess
import sys
import unittest

sys.path.insert(0, os.path.dirname(__file__))
import harness  # noqa: E402

if len(sys.argv) > 1:
    harness.EXE = os.path.abspath(sys.argv.pop(1))

LABEL = "+cmd|' /C calc'!A0"
TAG = "=1+2"
FORMULA_START = ("=", "+", "-", "@", "\t", "\r")


def is_number(text):
    try:
        float(text)
        return text.strip() == text and text.lower().lstrip("+-") not in ("inf", "nan", "infinity")
    except ValueError:
        return False


class CsvInjection(harness.HardeningCase):
    def setUp(self):
        self.server = harness.Server("--access-log", "off")

    def tearDown(self):
        self.server.close()

    def assertNoLiveFormula(self, text):
        rows = list(csv.reader(io.StringIO(text)))
        self.assertGreater(len(rows), 2)
        for row in rows:
            for cell in row:
                if cell.startswith(FORMULA_START):
                    self.assertTrue(is_number(cell), "a live formula cell: %r" % cell)
        return rows

    def test_hostile_label_tag_and_channel_name_reach_no_spreadsheet_as_formulas(self):
        body = {"scenario": "paper-case1", "controller": "pid", "overrides": {"T": 5}, "label": LABEL, "tags": [TAG]}
        r = harness.request(self.server.port, "POST", "/api/runs", body=body)
        self.assertEqual(r.status, 201, r.body)
        run_id = r.json()["id"]
        stored = harness.request(self.server.port, "GET", f"/api/runs/{run_id}").json()
        self.assertEqual((stored["label"], stored["tags"]), (LABEL, [TAG]))  # kept as written
        # A channel name that is a formula, as a file from another tool could hold.
        with sqlite3.connect(self.server.db) as db:
            db.execute("UPDATE run_series SET name = ? WHERE run_id = ? AND name = 'x'", (TAG, run_id))
            db.execute("UPDATE run_series SET name = ? WHERE run_id = ? AND name = 'y'", (LABEL, run_id))
        r = harness.request(self.server.port, "GET", f"/api/runs/{run_id}.csv")
        self.assertEqual(r.status, 200, r.body[:300])
        served = r.body.decode()
        proc = subprocess.run([harness.EXE, "runs", "export", str(run_id), "--db", self.server.db],
                              capture_output=True, text=True, timeout=60)
        self.assertEqual(proc.returncode, 0, proc.stderr)
        for text in (served, proc.stdout):
            rows = self.assertNoLiveFormula(text)
            header = rows[0]
            self.assertIn("'" + TAG, header)
            self.assertIn("'" + LABEL, header)
            self.assertIn('"\'=1+2"', text.splitlines()[0])
            # Every data cell is a number, negative ones written plainly (no quote, no prefix).
            negatives = [c for row in rows[1:] for c in row if c.startswith("-")]
            self.assertTrue(negatives, "the run has negative samples")
            for row in rows[1:]:
                self.assertEqual(len(row), len(header))
                for c in row:
                    self.assertTrue(is_number(c), c)
            self.assertNotIn("\"-", text)


if __name__ == "__main__":
    unittest.main()
