"""`vesseltune tune --mpi` under mpirun on this machine (3 ranks: rank 0
searches, 2 workers simulate): the result equals the local one with the same
seed, for NLopt auto and a pagmo algorithm; a worker killed mid-job ends the
job with a clear error, its evaluations stored, and a local `tune --resume`
finishes it on the uninterrupted path; a worker that hangs is given up after
VESSELTUNE_MPI_TIMEOUT and the job resumes under mpirun. Exits 77 (skipped)
without mpirun."""
import json
import os
import re
import shutil
import signal
import sqlite3
import subprocess
import sys
import tempfile
import time

BIN = sys.argv[1]
MPIRUN = shutil.which("mpirun")
if MPIRUN is None:
    print("skipped: no mpirun on PATH (apt-get install openmpi-bin)")
    sys.exit(77)

# Root in a container: mpirun refuses root without the flag, and shared-memory
# single copy (CMA) is often not permitted there.
ENV = dict(os.environ, OMPI_MCA_btl_vader_single_copy_mechanism="none", OMPI_MCA_rmaps_base_oversubscribe="1")
MPI = [MPIRUN, "--oversubscribe", "--allow-run-as-root", "-np", "3"]
failures, passed = [], []


def check(cond, what, detail=""):
    print(("ok   " if cond else "FAIL ") + what + ("" if cond or not detail else "\n" + detail))
    (passed if cond else failures).append(what)


def local(*args):
    return subprocess.run([BIN, "tune", *args], capture_output=True, text=True, timeout=120, env=ENV)


def mpi(*args, extra_env=None):
    return subprocess.run([*MPI, BIN, "tune", *args, "--mpi"], capture_output=True, text=True, timeout=120,
                          env=dict(ENV, **(extra_env or {})))


def timeless(o):
    """The result without its wall times (which differ between any two runs)."""
    if isinstance(o, dict):
        return {k: timeless(v) for k, v in o.items() if k not in ("seconds", "wall_ms")}
    if isinstance(o, list):
        return [timeless(v) for v in o]
    return o


def ranks_of(spec):
    """{MPI rank: pid} of this test's job (its spec path is unique to the test)."""
    found = {}
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            with open(f"/proc/{pid}/cmdline", "rb") as f:
                cmd = f.read().split(b"\0")
            with open(f"/proc/{pid}/environ", "rb") as f:
                env = dict(e.split(b"=", 1) for e in f.read().split(b"\0") if b"=" in e)
        except OSError:
            continue
        if os.path.basename(cmd[0]) == b"vesseltune" and spec.encode() in cmd and b"OMPI_COMM_WORLD_RANK" in env:
            found[int(env[b"OMPI_COMM_WORLD_RANK"])] = int(pid)
    return found


def start_and_wait(spec, db, at, extra_env=None):
    """Starts the MPI job and returns (process, job id) once `at` evaluations are done."""
    p = subprocess.Popen([*MPI, BIN, "tune", "--spec", spec, "--mpi", "--db", db, "--json"], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True, env=dict(ENV, **(extra_env or {})))
    job, done, lines = None, 0, []
    for line in p.stderr:
        lines.append(line)
        m = re.match(r"tune: job (\d+)", line)
        job = m.group(1) if m else job
        m = re.match(r"tune: (\d+)/\d+ evaluations", line)
        if m and int(m.group(1)) >= at:
            done = int(m.group(1))
            break
    return p, job, done, lines


def finish(p, lines):
    out, err = p.communicate(timeout=60)
    return p.returncode, "".join(lines) + err


def wait_gone(pids, seconds=15):
    """mpirun can return while a rank it killed is still being torn down; a
    resume right then would find the job's owner alive (and rightly refuse)."""
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline and any(os.path.exists(f"/proc/{p}") for p in pids):
        time.sleep(0.05)


def stored(db, job):
    with sqlite3.connect(db) as c:
        n = c.execute("SELECT COUNT(*) FROM evaluations WHERE job_id = ?", (int(job),)).fetchone()[0]
        status, error = c.execute("SELECT status, error FROM tuning_jobs WHERE id = ?", (int(job),)).fetchone()
    return n, status, error


with tempfile.TemporaryDirectory() as tmp:
    # 1. Same seed, same result: NLopt auto (DIRECT then BOBYQA, one point at a
    # time) and pagmo's CMA-ES (whole generations), short runs of two cases.
    for name, algorithm, evals in (("auto", "auto", 36), ("pagmo_cmaes", "pagmo:cmaes", 40),
                                   ("pagmo_sade", "pagmo:sade", 32)):
        spec = os.path.join(tmp, name + ".json")
        with open(spec, "w") as f:
            json.dump({"controller": "pid", "scenarios": [{"base": "paper-case1", "T": 6}, {"base": "paper-case2", "T": 6}],
                       "algorithm": algorithm, "max_evals": evals, "seed": 3, "threads": 2, "keep_runs": "best"}, f)
        a = local("--spec", spec, "--json")
        b = mpi("--spec", spec, "--json")
        check(a.returncode == 0 and b.returncode == 0, f"{name}: local and mpirun -np 3 exit 0",
              a.stderr[-300:] + b.stderr[-800:])
        if a.returncode or b.returncode:
            continue
        x, y = json.loads(a.stdout), json.loads(b.stdout)
        check(y["best"] == x["best"], f"{name}: best params and objective bit-identical ({x['best']['objective']!r})",
              f"{x['best']}\n{y['best']}")
        check(y["evaluations"] == x["evaluations"] == evals, f"{name}: same evaluation count ({y['evaluations']})")
        check(timeless(y) == timeless(x), f"{name}: the whole --json result equal but its wall times")

    # 1b. An ensemble (its held-out samples re-simulated on the workers too)
    # with two objectives: the Pareto front and the ensemble reports equal.
    spec = os.path.join(tmp, "ensemble.json")
    with open(spec, "w") as f:
        json.dump({"controller": "pid", "scenarios": [
            {"base": "paper-case1", "T": 6},
            {"ensemble": {"base": "paper-case2", "samples": 6, "seed": 7,
                          "vary": {"vessel.m11": {"rel_uniform": 0.2}, "eta0": {"normal": 0.5}}}}],
            "objectives": [{"metric": "itae"}, {"metric": "effort"}],
            "algorithm": "pagmo:nsga2", "max_evals": 32, "seed": 5, "threads": 2, "keep_runs": "best"}, f)
    a, b = local("--spec", spec, "--json"), mpi("--spec", spec, "--json")
    check(a.returncode == 0 and b.returncode == 0, "ensemble nsga2: local and mpirun exit 0",
          a.stderr[-300:] + b.stderr[-800:])
    if a.returncode == 0 and b.returncode == 0:
        x, y = json.loads(a.stdout), json.loads(b.stdout)
        check(timeless(y) == timeless(x) and len(x.get("pareto", [])) > 0 and len(x.get("ensembles", [])) == 1,
              "ensemble nsga2: front (%d points), ensemble reports and best equal" % len(x.get("pareto", [])))

    # 2. With --db: every evaluation stored by rank 0, the job done.
    db = os.path.join(tmp, "store.db")
    r = mpi("--spec", os.path.join(tmp, "auto.json"), "--db", db, "--json")
    job = json.loads(r.stdout)["id"] if r.returncode == 0 else None
    check(job is not None and stored(db, job)[:2] == (36, "done"), "--db: 36 evaluations stored, job done",
          r.stderr[-800:])

    # 3. A worker killed mid-job.
    spec = os.path.join(tmp, "long.json")
    with open(spec, "w") as f:
        json.dump({"controller": "pid", "scenarios": [{"base": "paper-case1", "T": 20}, {"base": "paper-case2", "T": 20}],
                   "algorithm": "GN_CRS2_LM", "max_evals": 400, "seed": 3, "threads": 2, "keep_runs": "best"}, f)
    whole = json.loads(local("--spec", spec, "--json").stdout)
    db = os.path.join(tmp, "killed.db")
    p, job, done, lines = start_and_wait(spec, db, 25)
    pids = ranks_of(spec)
    check(sorted(pids) == [0, 1, 2], "three ranks found: %s" % pids)
    t0 = time.monotonic()
    if 1 in pids:
        os.kill(pids[1], signal.SIGKILL)
    rc, err = finish(p, lines)
    print("     after the kill: mpirun exited %d in %.1f s" % (rc, time.monotonic() - t0))
    check(rc != 0, "the MPI job ends with a non-zero status (%d)" % rc)
    # mpirun names the dead rank; rank 0 adds its own line unless mpirun's
    # SIGKILL came before it could write it.
    check(re.search(r"rank 1 .* exited on signal 9", err) is not None or
          ("rank 1" in err and "MPI job was stopped" in err), "the error names the dead rank", err[-1500:])
    wait_gone(pids.values())
    n, status, _ = stored(db, job)
    check(n >= done and status in ("interrupted", "running"),
          "evaluations stored (%d >= %d seen), job %s" % (n, done, status))
    r = local("--resume", job, "--db", db, "--json")
    check(r.returncode == 0, "local resume exits 0", r.stderr[-500:])
    if r.returncode == 0:
        resumed = json.loads(r.stdout)
        check(re.search(r"resuming job \d+ with %d stored evaluations" % n, r.stderr) is not None,
              "resume replays the %d stored evaluations" % n)
        check(resumed["evaluations"] == 400 and resumed["best"] == whole["best"],
              "resumed job: 400 evaluations, the uninterrupted local run's best")

    # 4. A worker that stops answering (SIGSTOP: mpirun sees nothing wrong).
    db = os.path.join(tmp, "hung.db")
    p, job, done, lines = start_and_wait(spec, db, 15, {"VESSELTUNE_MPI_TIMEOUT": "2"})
    pids = ranks_of(spec)
    t0 = time.monotonic()
    if 2 in pids:
        os.kill(pids[2], signal.SIGSTOP)
    rc, err = finish(p, lines)
    elapsed = time.monotonic() - t0
    wait_gone(pids.values())
    check(rc != 0 and elapsed < 30, "a hung worker ends the job (exit %d after %.1f s)" % (rc, elapsed))
    check(re.search(r"worker rank 2 has not answered for 2 s.*resume with --resume %s --db" % job, err) is not None,
          "the error names the hung rank and how to resume", err[-1500:])
    n, status, error = stored(db, job)
    check(n >= done and status == "interrupted" and "rank 2" in (error or ""),
          "job interrupted with the reason, %d evaluations stored" % n)
    r = mpi("--resume", job, "--db", db, "--json")
    check(r.returncode == 0 and json.loads(r.stdout)["best"] == whole["best"],
          "resumed under mpirun (--resume --mpi) to the same best", r.stderr[-800:])

    # 5. Refusals.
    r = local("--spec", os.path.join(tmp, "auto.json"), "--mpi")
    check(r.returncode == 2 and "at least 2 ranks" in r.stderr, "--mpi without mpirun: exit 2, says why",
          r.stderr[-300:])
    r = mpi("--spec", os.path.join(tmp, "missing.json"))
    check(r.returncode == 2 and "--spec" in r.stderr, "a bad spec under mpirun: exit 2 naming it, workers released",
          r.stderr[-500:])

print("%d passed, %d failed" % (len(passed), len(failures)))
sys.exit(1 if failures else 0)
