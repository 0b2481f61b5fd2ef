#!/usr/bin/env python3
"""Robust and multi-objective tuning as a user drives it, through the CLI and
a real server on loopback: the same seed gives the same best (and Pareto
front) on 1, 2 and 4 threads for pagmo and NLopt's auto; a pagmo job killed
mid-way resumes to the uninterrupted result with every evaluation stored once;
an ensemble job's reports, its samples drawn alone (`scenarios sample`, the
API's sample route) reproduce the job's own numbers; the objective flags of
`tune` land in the stored spec and their errors name the flag; `--save-params`
writes what `simulate --params` reads; error fields carry their full path.
Usage: tune_json_test.py PATH/TO/vesseltune"""
import json
import os
import re
import signal
import sqlite3
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
from kill_tune import kill_after  # noqa: E402
from scale import scaled  # noqa: E402
from serve_helper import Server  # noqa: E402

EXE = os.path.abspath(sys.argv.pop(1) if len(sys.argv) > 1 else "build/server/vesseltune")

# Horizons (s) and evaluation counts shrink with VESSELTUNE_TEST_SCALE (tests/scale.py).
T_SHORT = scaled(10, least=2)
SHORT = [{"base": "paper-case1", "T": T_SHORT}, {"base": "paper-case2", "T": T_SHORT}]
# The resumed and interrupted jobs: paper-case1's 300 s horizon at full scale.
T_LONG = scaled(300, least=20)
ENSEMBLE = {"base": {"base": "paper-case2", "T": T_SHORT}, "samples": 6, "seed": 7, "aggregate": "cvar", "alpha": 0.5,
            "vary": {"vessel.m11": {"rel_uniform": 0.2}, "vessel.d22": {"rel_normal": 0.1},
                     "disturbance.phase": {"uniform": [0, 6.283185307179586]}}}


def run(*args, timeout=600):
    return subprocess.run([EXE, *args], capture_output=True, text=True, timeout=timeout)


class TuneJson(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory()

    @classmethod
    def tearDownClass(cls):
        cls.dir.cleanup()

    def path(self, name):
        return os.path.join(self.dir.name, name)

    def write(self, name, obj):
        with open(self.path(name), "w") as f:
            json.dump(obj, f)
        return self.path(name)

    def tune_json(self, spec, *extra):
        r = run("tune", "--spec", self.write("spec.json", spec), "--json", *extra)
        self.assertEqual(r.returncode, 0, r.stderr[-800:])
        return json.loads(r.stdout)

    # --- same seed, same result, whatever the thread count -------------------------------------------

    def test_same_seed_same_result_on_1_2_4_threads(self):
        for algorithm in ("pagmo:cmaes", "pagmo:sade", "auto"):
            results = []
            for threads in (1, 2, 4):
                out = self.tune_json({"controller": "tlc", "scenarios": SHORT, "algorithm": algorithm, "seed": 5,
                                      "max_evals": 30, "threads": threads})
                results.append(out)
            with self.subTest(algorithm=algorithm):
                self.assertEqual(results[0]["evaluations"], 30)
                for other in results[1:]:
                    self.assertEqual(other["best"], results[0]["best"])  # params and objective, bit for bit
                    self.assertEqual(other["evaluations"], results[0]["evaluations"])

    def test_same_pareto_front_on_1_2_4_threads(self):
        fronts = []
        for threads in (1, 2, 4):
            out = self.tune_json({"controller": "pid", "scenarios": SHORT, "algorithm": "pagmo:nsga2", "seed": 3,
                                  "max_evals": 32, "threads": threads,
                                  "objectives": [{"metric": "itae"}, {"metric": "effort"}, {"metric": "saturation"}]})
            fronts.append(out["pareto"])
        self.assertGreater(len(fronts[0]), 0)
        for p in fronts[0]:
            self.assertEqual(set(p), {"index", "params", "objectives"})
            self.assertEqual(len(p["objectives"]), 3)
        self.assertEqual(fronts[1], fronts[0])
        self.assertEqual(fronts[2], fronts[0])
        # Non-dominated: no point of the front is at least as good as another in every objective and better in one.
        for a in fronts[0]:
            for b in fronts[0]:
                dominates = all(x <= y for x, y in zip(a["objectives"], b["objectives"])) and a != b and \
                    any(x < y for x, y in zip(a["objectives"], b["objectives"]))
                self.assertFalse(dominates, "%s dominates %s" % (a, b))

    # --- cancel and resume of a pagmo job -------------------------------------------------------------

    def test_pagmo_job_killed_and_resumed_finishes_on_the_uninterrupted_path(self):
        db = self.path("resume.db")
        evals = scaled(400, least=40)
        kill_at = evals * 3 // 20
        spec = self.write("pagmo.json", {"controller": "pid", "scenarios": [{"base": "paper-case1", "T": T_LONG}],
                                         "algorithm": "pagmo:cmaes", "seed": 11, "max_evals": evals, "threads": 2})
        whole = json.loads(run("tune", "--spec", spec, "--json").stdout)
        job, done = kill_after(EXE, ["--spec", spec, "--db", db, "--json"], evals, kill_at)
        self.assertTrue(job is not None and kill_at <= done < evals, (job, done))
        r = run("tune", "--resume", job, "--db", db, "--json")
        self.assertEqual(r.returncode, 0, r.stderr[-800:])
        resumed = json.loads(r.stdout)
        self.assertEqual(resumed["evaluations"], evals)
        self.assertEqual(resumed["best"], whole["best"])
        with sqlite3.connect(db) as c:
            rows = [i for (i,) in c.execute("SELECT idx FROM evaluations WHERE job_id = ? ORDER BY idx", (int(job),))]
        self.assertEqual(rows, list(range(evals)), "every evaluation stored once, by index")

    def test_pagmo_job_interrupted_with_sigint_is_resumable(self):
        db = self.path("sigint.db")
        evals = scaled(300, least=30)
        spec = self.write("sigint.json", {"controller": "pid", "scenarios": [{"base": "paper-case1", "T": T_LONG}],
                                          "algorithm": "pagmo:pso", "seed": 2, "max_evals": evals})
        p = subprocess.Popen([EXE, "tune", "--spec", spec, "--db", db], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True)
        for line in p.stderr:
            m = re.match(r"tune: (\d+)/%d evaluations" % evals, line)
            if m and int(m.group(1)) >= evals // 10:
                break
        p.send_signal(signal.SIGINT)
        _, err = p.communicate(timeout=120)
        self.assertEqual(p.returncode, 130, err[-500:])
        shown = json.loads(run("tunings", "show", "1", "--db", db, "--json").stdout)
        self.assertEqual(shown["status"], "interrupted")
        r = run("tune", "--resume", "1", "--db", db, "--json")
        self.assertEqual(r.returncode, 0, r.stderr[-800:])
        self.assertEqual(json.loads(r.stdout)["evaluations"], evals)
        whole = json.loads(run("tune", "--spec", spec, "--json").stdout)
        self.assertEqual(json.loads(r.stdout)["best"], whole["best"])

    # --- ensembles: reports and samples drawn alone ---------------------------------------------------

    def test_ensemble_reports_and_the_worst_sample_run_alone(self):
        spec = {"controller": "tlc", "scenarios": [{"base": "calm", "T": T_SHORT}, {"ensemble": ENSEMBLE}],
                "algorithm": "pagmo:xnes", "seed": 4, "max_evals": 20, "threads": 2}
        out = self.tune_json(spec, "--save-params", self.path("best.json"))
        self.assertEqual(len(out["ensembles"]), 1)
        e = out["ensembles"][0]
        self.assertEqual({k: e[k] for k in ("index", "base", "samples", "seed", "held_out_seed", "metric")},
                         {"index": 0, "base": "paper-case2", "samples": 6, "seed": 7, "held_out_seed": 8,
                          "metric": "itae"})
        for which in (e["best"], e["baseline"], e["held_out"]["best"], e["held_out"]["baseline"]):
            self.assertEqual([a["axis"] for a in which["axes"]], ["x", "y", "psi"])
            for s in which["axes"] + [which["cost"]]:
                self.assertLessEqual(s["min"], s["median"])
                self.assertLessEqual(s["median"], s["p90"])
                self.assertLessEqual(s["p90"], s["max"])
            self.assertFalse(which["diverged"])
            # cvar with alpha 0.5 of 6 samples: the mean of the worst 3, between the median and the max.
            self.assertGreaterEqual(which["aggregate"], which["cost"]["median"])
            self.assertLessEqual(which["aggregate"], which["cost"]["max"])
        self.assertEqual(out["pareto"], [])

        # The worst sample drawn alone and run with the saved best: its ITAE is the job's worst cost.
        ens_file = self.write("ensemble.json", {"ensemble": ENSEMBLE})
        worst = e["best"]["worst_index"]
        r = run("scenarios", "sample", ens_file, "--index", str(worst))
        self.assertEqual(r.returncode, 0, r.stderr)
        sample = json.loads(r.stdout)
        self.assertEqual(sample["name"], "paper-case2#%d" % worst)
        # The spec file gives the same sample as the ensemble file.
        self.assertEqual(json.loads(run("scenarios", "sample", self.write("s.json", spec), "--index", str(worst)).stdout),
                         sample)
        sample_path = self.write("worst.json", sample)
        sim = run("simulate", "--scenario", sample_path, "--controller", "tlc", "--params", self.path("best.json"),
                  "--json")
        self.assertEqual(sim.returncode, 0, sim.stderr)
        itae = json.loads(sim.stdout)["metrics"]["itae"]
        self.assertAlmostEqual(itae[0] + itae[1] + itae[2], e["best"]["cost"]["max"], delta=1e-12 * e["best"]["cost"]["max"])
        self.assertEqual(itae[0], max(itae[0], e["best"]["axes"][0]["min"]))
        self.assertLessEqual(itae[0], e["best"]["axes"][0]["max"])
        # Another sample differs; --held-out draws with seed 8.
        other = json.loads(run("scenarios", "sample", ens_file, "--index", str((worst + 1) % 6)).stdout)
        self.assertNotEqual(other["vessel"], sample["vessel"])
        held = json.loads(run("scenarios", "sample", ens_file, "--index", str(worst), "--held-out").stdout)
        self.assertNotEqual(held["vessel"], sample["vessel"])
        r = run("scenarios", "sample", ens_file, "--index", "6")
        self.assertEqual(r.returncode, 2)
        self.assertIn("--index", r.stderr)

    def test_the_api_sample_is_the_cli_sample(self):
        server = Server(EXE, self.path("server.db"))
        try:
            spec = {"controller": "pid", "scenarios": [{"ensemble": ENSEMBLE}], "algorithm": "pagmo:cmaes",
                    "max_evals": 10, "label": "robust"}
            status, job = server.post("/api/tunings", spec)
            self.assertEqual(status, 202, job)
            job = server.wait_for("/api/tunings/%d" % job["id"], lambda j: j["status"] in ("done", "failed"))
            self.assertEqual(job["status"], "done", job.get("error"))
            self.assertEqual(job["ensembles"], job["result"]["ensembles"])
            self.assertEqual(len(job["ensembles"]), 1)
            ens_file = self.write("api_ensemble.json", {"ensemble": ENSEMBLE})
            for i in range(6):
                api = server.get("/api/tunings/%d/ensembles/0/samples/%d" % (job["id"], i))
                cli = json.loads(run("scenarios", "sample", ens_file, "--index", str(i)).stdout)
                self.assertEqual(api, cli)
            held = server.get("/api/tunings/%d/ensembles/0/samples/0?held_out=true" % job["id"])
            self.assertEqual(held, json.loads(run("scenarios", "sample", ens_file, "--index", "0", "--held-out").stdout))
            # The stored spec prints the ensemble back in full (effective held-out seed included).
            self.assertEqual(job["spec"]["scenarios"][0]["ensemble"]["held_out_seed"], 8)
            # tune --server with an ensemble file as --scenario and --save-params: the same keys as locally.
            saved = self.path("remote.json")
            r = run("tune", "--server", server.url, "--controller", "pid", "--scenario", ens_file, "--max-evals", "6",
                    "--algorithm", "pagmo:cmaes", "--save-params", saved, "--json")
            self.assertEqual(r.returncode, 0, r.stderr[-800:])
            remote = json.loads(r.stdout)
            local = json.loads(run("tune", "--controller", "pid", "--scenario", ens_file, "--max-evals", "6",
                                   "--algorithm", "pagmo:cmaes", "--json").stdout)
            self.assertEqual(remote["best"], local["best"])
            self.assertEqual(remote["ensembles"], local["ensembles"])
            with open(saved) as f:
                self.assertEqual(json.load(f), {"pid": remote["best"]["params"]})
        finally:
            server.stop()

    def test_a_cancelled_pagmo_job_keeps_its_evaluations(self):
        server = Server(EXE, self.path("cancel.db"))
        try:
            spec = {"controller": "pid", "algorithm": "pagmo:sade", "max_evals": 5000, "threads": 2,
                    "scenarios": [{"ensemble": {"base": {"base": "paper-case1", "T": scaled(20, least=4)}, "samples": 4,
                                                "vary": {"theta": {"rel_uniform": 0.3}}}}]}
            status, job = server.post("/api/tunings", spec)
            self.assertEqual(status, 202, job)
            url = "/api/tunings/%d" % job["id"]
            server.wait_for(url, lambda j: j["evaluations"] >= 20)
            status, answer = server.post(url + "/cancel", {})
            self.assertEqual(status, 202, answer)
            job = server.wait_for(url, lambda j: j["status"] not in ("queued", "running"))
            self.assertEqual(job["status"], "cancelled")
            n = job["evaluations"]
            self.assertTrue(20 <= n < 5000, n)
            items = server.get(url + "/evaluations?limit=1000")["items"]
            self.assertEqual([e["index"] for e in items], list(range(n)), "every counted evaluation stored once")
            # Cancelled before the held-out runs: the report is there, its held-out part null.
            self.assertEqual(len(job["ensembles"]), 1)
            self.assertIsNone(job["ensembles"][0]["held_out"])
        finally:
            server.stop()

    def test_ensemble_errors_name_the_full_path(self):
        cases = [
            ({"vessel.m11": {"rel_uniform": 2}}, "scenarios[2].ensemble.vary.vessel.m11.rel_uniform"),
            ({"vessel.m11": {"spread": 0.1}}, "scenarios[2].ensemble.vary.vessel.m11.spread"),
            ({"vessel.m12": {"rel_uniform": 0.1}}, "scenarios[2].ensemble.vary.vessel.m12"),
            ({"theta": {"uniform": [1]}}, "scenarios[2].ensemble.vary.theta.uniform"),
        ]
        for vary, field in cases:
            spec = {"controller": "pid",
                    "scenarios": ["calm", "calm", {"ensemble": {"base": "paper-case2", "vary": vary}}]}
            r = run("tune", "--spec", self.write("bad.json", spec), "--json")
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertEqual(json.loads(r.stderr)["error"]["field"], field)
        spec = {"controller": "pid", "scenarios": ["calm", {"ensemble": {"base": "nowhere"}}]}
        r = run("tune", "--spec", self.write("bad.json", spec), "--json")
        self.assertEqual(json.loads(r.stderr)["error"]["field"], "scenarios[1].ensemble.base")
        spec = {"controller": "pid", "scenarios": [{"ensemble": {"base": "calm", "samples": 0}}]}
        r = run("tune", "--spec", self.write("bad.json", spec), "--json")
        self.assertEqual(json.loads(r.stderr)["error"]["field"], "scenarios[0].ensemble.samples")
        spec = {"controller": "pid", "scenarios": ["calm"], "algorithm": "pagmo:nsga2",
                "objectives": [{"metric": "itae"}, {"metric": "nope"}]}
        r = run("tune", "--spec", self.write("bad.json", spec), "--json")
        self.assertEqual(json.loads(r.stderr)["error"]["field"], "objectives[1].metric")
        spec = {"controller": "pid", "scenarios": ["calm", "calm"], "objective": {"scenario_weights": [1]}}
        r = run("tune", "--spec", self.write("bad.json", spec), "--json")
        self.assertEqual(json.loads(r.stderr)["error"]["field"], "objective.scenario_weights")

    # --- the objective as flags (tune), --save-params, keyed --params, error paths -----------------------

    def test_objective_flags_land_in_the_stored_spec(self):
        db = self.path("flags.db")
        scenario = self.write("c10.json", {"base": "calm", "T": 10})
        r = run("tune", "--controller", "tlc", "--scenario", scenario, "--max-evals", "4", "--metric", "iae",
                "--weights", "1,2,0.5", "--aggregate", "max", "--tv-weight", "0.01", "--fixed", "lag_comp=1",
                "--fixed", "beta1=7", "--constraint", "omega_21/omega_11>=3", "--db", db, "--json")
        self.assertEqual(r.returncode, 0, r.stderr[-800:])
        job = json.loads(r.stdout)["id"]
        spec = json.loads(run("tunings", "show", str(job), "--db", db, "--json").stdout)["spec"]
        self.assertEqual(spec["objective"]["metric"], "iae")
        self.assertEqual(spec["objective"]["weights"], [1, 2, 0.5])
        self.assertEqual(spec["objective"]["aggregate"], "max")
        self.assertEqual(spec["objective"]["tv_weight"], 0.01)
        self.assertEqual(spec["fixed"], {"lag_comp": 1, "beta1": 7})
        self.assertEqual(spec["constraints"], ["omega_21/omega_11>=3"])
        # Flags add to a spec file's values.
        base = self.write("base.json", {"controller": "tlc", "scenarios": [{"base": "calm", "T": 10}],
                                        "fixed": {"beta1": 5}, "constraints": ["omega_21/omega_11>=3"],
                                        "objective": {"effort_weight": 0.5}, "max_evals": 3})
        r = run("tune", "--spec", base, "--fixed", "lag_comp=1", "--constraint", "omega_22/omega_12>=3",
                "--metric", "ise", "--db", db, "--json")
        self.assertEqual(r.returncode, 0, r.stderr[-800:])
        spec = json.loads(run("tunings", "show", str(json.loads(r.stdout)["id"]), "--db", db, "--json").stdout)["spec"]
        self.assertEqual(spec["fixed"], {"beta1": 5, "lag_comp": 1})
        self.assertEqual(spec["constraints"], ["omega_21/omega_11>=3", "omega_22/omega_12>=3"])
        self.assertEqual((spec["objective"]["metric"], spec["objective"]["effort_weight"]), ("ise", 0.5))

    def test_objective_flag_errors_name_the_flag(self):
        common = ["tune", "--controller", "tlc", "--scenario", "calm", "--json"]
        cases = [
            (["--metric", "speed"], "--metric"),
            (["--weights", "1,2"], "--weights"),
            (["--weights", "1,x,2"], "--weights"),
            (["--weights", "0,0,0"], "--weights"),
            (["--aggregate", "mean"], "--aggregate"),
            (["--tv-weight", "-1"], "--tv-weight"),
            (["--fixed", "lag_comp"], "--fixed"),
            (["--fixed", "nope=1"], "--fixed"),
            (["--constraint", "omega_21/nope>=3"], "--constraint"),
            (["--algorithm", "pagmo:magic"], "--algorithm"),
        ]
        for extra, field in cases:
            r = run(*common, *extra)
            self.assertEqual(r.returncode, 2, (extra, r.stderr))
            self.assertEqual(json.loads(r.stderr)["error"]["field"], field, extra)
        # A constraint of the spec file keeps its own path.
        spec = self.write("badc.json", {"controller": "tlc", "scenarios": ["calm"], "constraints": ["x/y>=1"]})
        r = run("tune", "--spec", spec, "--constraint", "omega_21/omega_11>=3", "--json")
        self.assertEqual(json.loads(r.stderr)["error"]["field"], "constraints[0]")

    def test_save_params_is_what_simulate_params_runs(self):
        scenario = self.write("c10b.json", {"base": "paper-case1", "T": 10})
        saved = self.path("saved.json")
        r = run("tune", "--controller", "pid", "--scenario", scenario, "--max-evals", "15", "--algorithm",
                "pagmo:cmaes", "--fixed", "ki_3=40", "--save-params", saved, "--json")
        self.assertEqual(r.returncode, 0, r.stderr[-800:])
        out = json.loads(r.stdout)
        with open(saved) as f:
            params = json.load(f)
        self.assertEqual(params, {"pid": out["best"]["params"]})
        self.assertEqual(params["pid"]["ki_3"], 40)
        sim = run("simulate", "--scenario", scenario, "--controller", "pid", "--params", saved, "--json")
        self.assertEqual(sim.returncode, 0, sim.stderr)
        itae = json.loads(sim.stdout)["metrics"]["itae"]
        self.assertAlmostEqual(itae[0] + itae[1] + itae[2], out["best"]["objective"], delta=1e-12 * out["best"]["objective"])
        # The same file for another controller: an error naming the controller, not its defaults.
        sim = run("simulate", "--scenario", scenario, "--controller", "tlc", "--params", saved, "--json")
        self.assertEqual(sim.returncode, 2)
        err = json.loads(sim.stderr)["error"]
        self.assertEqual(err["field"], "--params")
        self.assertIn("'tlc'", err["message"])
        # An unkeyed file still applies to whichever controller runs.
        flat = self.write("flat.json", out["best"]["params"])
        sim = run("simulate", "--scenario", scenario, "--controller", "pid", "--params", flat, "--json")
        self.assertEqual(json.loads(sim.stdout)["metrics"]["itae"], itae)

    def test_scenario_file_errors_carry_their_full_path(self):
        bad_mass = self.write("badm.json", {"base": "calm", "T": 10, "vessel": {"m11": -1}})
        bad_t = self.write("badt.json", {"base": "calm", "T": -10})
        for command in (["simulate", "--controller", "pid"], ["tune", "--controller", "pid"]):
            r = run(*command, "--scenario", bad_mass, "--json")
            self.assertEqual(json.loads(r.stderr)["error"]["field"], "scenario.vessel.m11", command)
        r = run("simulate", "--controller", "pid", "--scenario", bad_t, "--json")
        self.assertEqual(json.loads(r.stderr)["error"]["field"], "scenario.T")
        r = run("simulate", "--controller", "pid", "--scenario", "calm", "--T", "-1", "--json")
        self.assertEqual(json.loads(r.stderr)["error"]["field"], "--T")


if __name__ == "__main__":
    unittest.main(verbosity=2)
