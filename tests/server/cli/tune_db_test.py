"""`vesseltune tune --db` runs the same job lifecycle as the server: with
keep_runs "best" (the default) the best point's runs, one per scenario, are
stored in the database, tagged with the job, and named in the job's result."""
import json
import os
import sqlite3
import subprocess
import sys
import tempfile

BIN = sys.argv[1]


def expect(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        sys.exit(1)


with tempfile.TemporaryDirectory() as tmp:
    db = os.path.join(tmp, "t.db")
    spec = os.path.join(tmp, "spec.json")
    with open(spec, "w") as f:
        json.dump({"controller": "pid", "scenarios": ["paper-case1", "calm"], "max_evals": 4, "keep_runs": "best"}, f)
    r = subprocess.run([BIN, "tune", "--spec", spec, "--db", db, "--json"], capture_output=True, text=True,
                       timeout=300)
    expect(r.returncode == 0, "tune --db exits 0: " + r.stderr[-400:])
    job_id = json.loads(r.stdout)["id"]
    con = sqlite3.connect(db)
    status, result = con.execute("SELECT status, result_json FROM tuning_jobs WHERE id = ?", (job_id,)).fetchone()
    expect(status == "done", "the job is done: " + status)
    best_runs = json.loads(result)["best_runs"]
    expect(len(best_runs) == 2, "the result names one best run per scenario: %s" % best_runs)
    rows = con.execute("SELECT id, scenario, controller FROM runs ORDER BY id").fetchall()
    expect([row[0] for row in rows] == best_runs, "exactly those runs are stored: %s" % rows)
    expect([row[1] for row in rows] == ["paper-case1", "calm"] and {row[2] for row in rows} == {"pid"},
           "one per scenario, with the tuned controller")
    listed = subprocess.run([BIN, "runs", "list", "--db", db, "--tag", "tuning-job-%d" % job_id, "--json"],
                            capture_output=True, text=True, timeout=60)
    expect(listed.returncode == 0 and len(json.loads(listed.stdout)["runs"]) == 2,
           "they are tagged with the job: " + listed.stdout[-300:] + listed.stderr[-300:])

    # keep_runs "none" stores no run.
    db2 = os.path.join(tmp, "none.db")
    with open(spec, "w") as f:
        json.dump({"controller": "pid", "scenarios": ["calm"], "max_evals": 3, "keep_runs": "none"}, f)
    r = subprocess.run([BIN, "tune", "--spec", spec, "--db", db2, "--json"], capture_output=True, text=True,
                       timeout=300)
    expect(r.returncode == 0, "keep_runs none exits 0")
    expect(sqlite3.connect(db2).execute("SELECT count(*) FROM runs").fetchone()[0] == 0, "keep_runs none stores no run")

    # A heavier vessel: its pid gains (and their bounds) follow its masses, and
    # the best run is stored with those gains, not refused against CyberShip II's bounds.
    db3 = os.path.join(tmp, "heavy.db")
    heavy = os.path.join(tmp, "heavy.json")
    with open(heavy, "w") as f:
        json.dump({"base": "calm", "name": "heavy", "vessel": {"m11": 300, "m22": 400, "m33": 30}, "T": 20}, f)
    r = subprocess.run([BIN, "tune", "--controller", "pid", "--scenario", heavy, "--max-evals", "4", "--db", db3,
                        "--json"], capture_output=True, text=True, timeout=300)
    expect(r.returncode == 0, "tune --db on a heavier vessel exits 0: " + r.stderr[-400:])
    best = json.loads(r.stdout)["best"]["params"]
    stored = json.loads(sqlite3.connect(db3).execute("SELECT params_json FROM runs").fetchone()[0])
    expect(all(stored[k] == v for k, v in best.items()), "the stored best run has the best's gains: %s" % stored)
    expect(stored["kd_1"] > 10000, "its surge kd is past CyberShip II's bound: %s" % stored["kd_1"])
print("tune --db stores the best runs")
