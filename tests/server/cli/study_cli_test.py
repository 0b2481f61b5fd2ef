#!/usr/bin/env python3
"""vesseltune compare / reproduce as a script sees them: the JSON shape, all
eight runs with finite metrics and the paper's values, a printed table that
matches the runs, the figure files, and one-line errors naming the option.
Usage: study_cli_test.py PATH/TO/vesseltune"""
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import unittest

EXE = sys.argv.pop(1) if len(sys.argv) > 1 else "build/server/vesseltune"
CONTROLLERS = ["tlc", "backstepping", "adsmc", "pid"]
PAPER = {
    "paper-case1": {"tlc": [2.991, 2.643, 0.102], "backstepping": [44.77, 53.32, 2.427],
                    "adsmc": [44.6, 76.49, 4.369], "pid": [59.92, 81.02, 3.574]},
    "paper-case2": {"tlc": [3.428, 7.493, 1.141], "backstepping": [451.4, 533.6, 24.62],
                    "adsmc": [88.36, 162, 16.87], "pid": [600.4, 812.6, 34.93]},
}


def run(*args):
    return subprocess.run([EXE, *args], capture_output=True, text=True, timeout=120)


class Reproduce(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        p = run("reproduce", "--json")
        assert p.returncode == 0, p.stderr
        cls.out = json.loads(p.stdout)
        p = run("reproduce")
        assert p.returncode == 0, p.stderr
        cls.table = p.stdout

    def test_json_has_all_eight_runs_with_finite_metrics(self):
        cases = self.out["cases"]
        self.assertEqual(sorted(cases), ["paper-case1", "paper-case2"])
        for name, case in cases.items():
            self.assertEqual(sorted(case["controllers"]), sorted(CONTROLLERS))
            for c in CONTROLLERS:
                entry = case["controllers"][c]
                self.assertEqual(len(entry["itae"]), 3)
                self.assertTrue(all(math.isfinite(v) and v > 0 for v in entry["itae"]), (name, c))
                self.assertTrue(all(math.isfinite(v) for v in entry["itae_vs_filtered"]))
                self.assertFalse(entry["metrics"]["diverged"], (name, c))
                self.assertEqual(entry["metrics"]["steps"], 30000)

    def test_json_has_the_papers_values(self):
        for name, values in PAPER.items():
            self.assertEqual(self.out["cases"][name]["paper"]["itae"], values)
            percent = self.out["cases"][name]["paper"]["percent"]
            for c in CONTROLLERS[1:]:
                for a in range(3):
                    self.assertAlmostEqual(percent[c][a], 100 * values["tlc"][a] / values[c][a], delta=0.01)

    def test_printed_table_matches_the_runs(self):
        blocks = self.table.split("\n\n")
        for name in PAPER:
            block = next(b for b in blocks if b.startswith(name))
            lines = block.splitlines()
            itae_rows = lines[2:6]
            for row, c in zip(itae_rows, CONTROLLERS):
                fields = row.split()
                self.assertEqual(fields[0], c)
                ours = [float(v) for v in fields[1:4]]
                paper = [float(v) for v in fields[5:8]]
                for a in range(3):
                    self.assertAlmostEqual(ours[a], self.out["cases"][name]["controllers"][c]["itae"][a],
                                           delta=5e-4 * abs(ours[a]))
                    self.assertEqual(paper[a], PAPER[name][c][a])
            for row, c in zip(lines[7:10], CONTROLLERS[1:]):
                fields = row.replace("%", "").split()
                self.assertEqual(fields[0], c)
                for a in range(3):
                    expected = self.out["cases"][name]["controllers"][c]["percent"][a]
                    self.assertAlmostEqual(float(fields[1 + a]), expected, delta=5e-3 * abs(expected))
        self.assertRegex(self.table, r"8 runs in [0-9.]+ ms")

    def test_out_writes_one_csv_per_figure(self):
        with tempfile.TemporaryDirectory() as d:
            p = run("reproduce", "--out", d, "--record-every", "100")
            self.assertEqual(p.returncode, 0, p.stderr)
            files = sorted(os.listdir(d))
            self.assertEqual([f[:5] for f in files], ["fig%02d" % n for n in range(4, 14)])
            with open(os.path.join(d, "fig05_tracking.csv")) as f:
                lines = f.read().splitlines()
            self.assertTrue(lines[0].startswith("t,x_d,y_d,psi_d,x_tlc,y_tlc,psi_tlc,"))
            self.assertEqual(len(lines), 1 + 301)


class ReproduceWithOverrides(unittest.TestCase):
    def test_params_keyed_by_controller_override_only_the_named_one(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "p.json")
            with open(path, "w") as f:
                json.dump({"tlc": {"lag_comp": 1}}, f)
            p = run("reproduce", "--params", path, "--json")
            self.assertEqual(p.returncode, 0, p.stderr)
            case = json.loads(p.stdout)["cases"]["paper-case1"]["controllers"]
            self.assertEqual(case["tlc"]["params"]["lag_comp"], 1)
            p = run("reproduce", "--params", path)
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertTrue(p.stdout.startswith("configuration: tlc.lag_comp = 1\n"))
        p = run("reproduce")
        self.assertTrue(p.stdout.startswith("configuration: every controller at its defaults\n"))


class Compare(unittest.TestCase):
    def test_json_ratios_and_csv_dir(self):
        with tempfile.TemporaryDirectory() as d:
            p = run("compare", "--scenario", "paper-case1", "--controllers", "pid,backstepping", "--T", "30",
                    "--json", "--csv-dir", d)
            self.assertEqual(p.returncode, 0, p.stderr)
            out = json.loads(p.stdout)
            self.assertEqual(out["order"], ["pid", "backstepping"])
            sums = {c: out["controllers"][c]["metrics"]["itae_sum"] for c in out["order"]}
            best = min(sums.values())
            for c, s in sums.items():
                self.assertAlmostEqual(out["controllers"][c]["ratio_to_best"]["itae_sum"], s / best)
            self.assertEqual(sorted(os.listdir(d)), ["backstepping.csv", "pid.csv"])

    def test_table_lists_every_metric(self):
        p = run("compare", "--scenario", "calm", "--T", "20")
        self.assertEqual(p.returncode, 0, p.stderr)
        for label in ("ITAE", "IAE", "max |e| after settling", "control energy", "saturated fraction"):
            self.assertIn(label, p.stdout)
        for c in CONTROLLERS:
            self.assertRegex(p.stdout, r"\n  %s\s" % re.escape(c))
        self.assertNotIn("open_loop", p.stdout)

    def test_bad_input_names_the_option(self):
        for args, field in [(["--scenario", "calm", "--controllers", "pid,nope"], "--controllers"),
                            (["--scenario", "calm", "--controllers", "pid,pid"], "--controllers"),
                            (["--controllers", "pid"], "--scenario")]:
            p = run("compare", *args)
            self.assertEqual(p.returncode, 2, args)
            self.assertEqual(len(p.stderr.strip().splitlines()), 1)
            self.assertIn("error: " + field + ":", p.stderr)
        p = run("reproduce", "--record-every", "0")
        self.assertEqual(p.returncode, 2)
        self.assertIn("--record-every", p.stderr)


class ReproduceVariants(unittest.TestCase):
    def test_list_names_every_variant_and_marks_the_best_fit(self):
        p = run("reproduce", "--variant", "list")
        self.assertEqual(p.returncode, 0, p.stderr)
        for name in ["faithful", "loop-error", "loop-error-heading-on-reference", "h-1ms", "h-0.1ms",
                     "loop-bw-0.5-beta1-10"]:
            self.assertRegex(p.stdout, r"(?m)^%s\b" % re.escape(name))
        self.assertIn("loop-bw-0.5-beta1-10  (best fit)", p.stdout)

    def test_json_carries_the_convention_and_the_ratio_to_the_paper(self):
        p = run("reproduce", "--variant", "loop-error-heading-on-reference", "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        out = json.loads(p.stdout)
        self.assertEqual(out["variant"], "loop-error-heading-on-reference")
        self.assertIn("eta_d*", out["convention"])
        self.assertIn("eta0 = (0.5, 0.5, 0)", out["convention"])
        self.assertIn("tlc / paper per axis", out["convention_note"])
        for name, values in PAPER.items():
            case = out["cases"][name]
            for c in CONTROLLERS:
                entry = case["controllers"][c]
                self.assertEqual(entry["itae_compared"], entry["itae_vs_filtered"])
                for a in range(3):
                    self.assertAlmostEqual(case["ratio_to_paper"][c][a], entry["itae_compared"][a] / values[c][a])
        # the default run says it is faithful: the paper columns beside ITAE against eta_d
        p = run("reproduce", "--json")
        out = json.loads(p.stdout)
        self.assertEqual(out["variant"], "faithful")
        tlc = out["cases"]["paper-case1"]["controllers"]["tlc"]
        self.assertEqual(tlc["itae_compared"], tlc["itae"])

    def test_a_users_parameters_win_over_the_variants(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "p.json")
            with open(path, "w") as f:
                json.dump({"tlc": {"beta1": 7}}, f)
            p = run("reproduce", "--variant", "loop-bw-0.5-beta1-10", "--params", path, "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        params = json.loads(p.stdout)["cases"]["paper-case1"]["controllers"]["tlc"]["params"]
        self.assertEqual(params["beta1"], 7)
        self.assertEqual(params["omega_11"], 0.5)

    def test_unknown_variant_names_the_option(self):
        p = run("reproduce", "--variant", "nope")
        self.assertEqual(p.returncode, 2)
        self.assertIn("error: --variant:", p.stderr)
        self.assertIn("faithful", p.stderr)

    def test_ablation_prints_every_stress_case(self):
        p = run("reproduce", "--ablation", "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        out = json.loads(p.stdout)
        self.assertEqual(out["metric"], "itae_vs_filtered")
        names = [c["name"] for c in out["cases"]]
        self.assertIn("slow-eso-strong-robust", names)
        p = run("reproduce", "--ablation")
        self.assertEqual(p.returncode, 0, p.stderr)
        for name in names:
            self.assertIn(name, p.stdout)
        p = run("reproduce", "--ablation", "--variant", "faithful")
        self.assertEqual(p.returncode, 2)
        self.assertIn("error: --variant:", p.stderr)


if __name__ == "__main__":
    unittest.main()
