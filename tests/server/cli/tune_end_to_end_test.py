"""`vesseltune tune` end to end: the result shape, improvement on the
defaults, exit statuses, and a job killed with SIGKILL that resumes from the
database and finishes its budget on the uninterrupted path."""
import json
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
from kill_tune import kill_after  # noqa: E402
from scale import scaled  # noqa: E402

BIN = sys.argv[1]
failures = []
passed = []
# paper-case1, its 300 s horizon shortened by VESSELTUNE_TEST_SCALE (tests/scale.py);
# at least 100 s, where 40 evaluations still improve on the defaults (at 60 s they do not).
SCRATCH = tempfile.TemporaryDirectory()
PAPER1 = os.path.join(SCRATCH.name, "paper-case1.json")
with open(PAPER1, "w") as f:
    json.dump({"base": "paper-case1", "T": scaled(300, least=100)}, f)


def check(cond, what, detail=""):
    print(("ok   " if cond else "FAIL ") + what + ("" if cond or not detail else "\n" + detail))
    (passed if cond else failures).append(what)


def run(*args):
    return subprocess.run([BIN, "tune", *args], capture_output=True, text=True, timeout=300)


# 1. paper-case1, pid, 40 evaluations: improves on the defaults (as measured).
r = run("--controller", "pid", "--scenario", PAPER1, "--max-evals", "40", "--json")
check(r.returncode == 0, "tune exits 0", r.stderr[-500:])
out = json.loads(r.stdout)
# The original keys, plus those the stored result (and so tune --server --json) has: stop_reason, best_runs,
# ensembles and pareto (empty for one plain scenario and one objective).
check(set(out) == {"best", "baseline", "evaluations", "seconds", "id", "stop_reason", "best_runs", "ensembles", "pareto"},
      "--json has the documented keys (docs/tuning.md) and the stored result's: %s" % sorted(out))
check(set(out["best"]) == {"objective", "params"} and "objective" in out["baseline"] and
      out["baseline"]["objective"] > 0, "best/baseline shape")
check(out["stop_reason"] in ("budget", "converged") and out["best_runs"] == [], "stop reason; no runs stored without --db")
check(out["evaluations"] == 40 and out["id"] is None, "40 evaluations, no id without --db")
check(out["ensembles"] == [] and out["pareto"] == [], "no ensembles, no Pareto front")
print("     measured: best %.6g vs defaults %.6g" % (out["best"]["objective"], out["baseline"]["objective"]))
check(out["best"]["objective"] < out["baseline"]["objective"], "best improves on the defaults")
check(re.search(r"tune: 40/40 evaluations, best", r.stderr) is not None, "progress on stderr")

# 2. exit statuses a nightly job relies on.
r = run("--controller", "pid", "--scenario", PAPER1, "--max-evals", "5", "--fail-if-worse-than", "1e-9")
check(r.returncode == 4 and "worse than" in r.stderr, "--fail-if-worse-than exits 4")
r = run("--controller", "pid", "--scenario", "paper-case1", "--algorithm", "GD_MAGIC")
check(r.returncode == 2 and "--algorithm" in r.stderr, "bad --algorithm exits 2 naming it")
with tempfile.TemporaryDirectory() as tmp:
    spec = os.path.join(tmp, "spec.json")
    with open(spec, "w") as f:
        json.dump({"controller": "pid", "scenarios": ["paper-case1"], "objective": {"weights": [1, 1]}}, f)
    r = run("--spec", spec)
    check(r.returncode == 2 and "objective.weights" in r.stderr, "bad spec field named: " + r.stderr.strip())

    # 3. kill -9 in the middle, resume from the database.
    db = os.path.join(tmp, "t.db")
    common = ["--controller", "pid", "--scenario", PAPER1, "--algorithm", "GN_CRS2_LM", "--seed", "3",
              "--max-evals", "140"]
    whole = json.loads(run(*common, "--json").stdout)
    job, done = kill_after(BIN, [*common, "--db", db, "--json"], 140, 42)
    check(job is not None and 42 <= done < 140, "killed job %s after %d evaluations" % (job, done))
    r = run("--resume", job, "--db", db, "--json")
    check(r.returncode == 0, "resume exits 0", r.stderr[-500:])
    resumed = json.loads(r.stdout)
    check(resumed["evaluations"] == 140, "resumed job finishes with evaluations = budget (%d)" % resumed["evaluations"])
    check(str(resumed["id"]) == job, "same job id")
    m = re.search(r"resuming job \d+ with (\d+) stored evaluations", r.stderr)
    check(m is not None and int(m.group(1)) >= done, "resume replays the stored evaluations")
    check(resumed["best"] == whole["best"], "same best as the uninterrupted job")
    r = run("--resume", job, "--db", db)
    check(r.returncode == 2 and "done" in r.stderr, "a finished job does not resume again")

print("%d passed, %d failed" % (len(passed), len(failures)))
sys.exit(1 if failures else 0)
