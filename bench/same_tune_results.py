"""Old binary against new: small `vesseltune tune --spec ... --json --db` jobs
give the same best, Pareto front, ensemble reports and stored evaluations
(every row: params, objective, metrics), wall times left out. Covers auto,
every NLopt and pagmo algorithm, nsga2/moead fronts, an ensemble, constraints,
local_starts, one and two threads, a job interrupted (SIGINT) and resumed, and
a job under mpirun (3 ranks). Run from the repository root:
  python3 bench/same_tune_results.py OLD/vesseltune NEW/vesseltune [CASE_SUBSTRING]
Exit status: the number of cases that differ or fail."""
import json, os, shutil, signal, sqlite3, subprocess, sys, tempfile, time

old, new = sys.argv[1], sys.argv[2]
only = sys.argv[3] if len(sys.argv) > 3 else ""
TIMES = ("seconds", "wall_ms", "elapsed_seconds", "eta_seconds", "created_at", "started_at", "finished_at",
         "updated_at")
ENV = dict(os.environ, OMPI_MCA_btl_vader_single_copy_mechanism="none", OMPI_MCA_rmaps_base_oversubscribe="1")


def timeless(x):
    if isinstance(x, dict): return {k: timeless(v) for k, v in x.items() if k not in TIMES}
    if isinstance(x, list): return [timeless(v) for v in x]
    return x


PID = [{"base": "paper-case1", "T": 6}, {"base": "paper-case2", "T": 6}]
TLC = [{"base": "paper-case2", "T": 8}]
ENSEMBLE = [{"base": "paper-case1", "T": 6},
            {"ensemble": {"base": "paper-case2", "samples": 4, "seed": 7,
                          "vary": {"vessel.m11": {"rel_uniform": 0.2}, "eta0": {"normal": 0.5}}}}]
TWO = [{"metric": "itae"}, {"metric": "effort"}]


def spec(controller, scenarios, algorithm, evals, threads=2, **more):
    s = {"controller": controller, "scenarios": scenarios, "algorithm": algorithm, "max_evals": evals, "seed": 3,
         "threads": threads, "keep_runs": "best"}
    s.update(more)
    return s


CASES = {"auto": spec("pid", PID, "auto", 60), "auto-1thread": spec("pid", PID, "auto", 60, threads=1)}
for a in ["GN_DIRECT_L", "GN_CRS2_LM", "GN_ISRES", "GN_ESCH", "LN_BOBYQA", "LN_NELDERMEAD", "LN_SBPLX", "LN_COBYLA"]:
    CASES[a] = spec("pid", PID, a, 30)
CASES["GN_CRS2_LM-refine"] = spec("pid", PID, "GN_CRS2_LM", 60, local_refine=True)
for a in ["cmaes", "xnes", "sade", "pso"]:
    CASES["pagmo:" + a] = spec("pid", PID, "pagmo:" + a, 32)
CASES["pagmo:nsga2-front"] = spec("pid", PID, "pagmo:nsga2", 32, objectives=TWO)
CASES["pagmo:moead-front"] = spec("pid", PID, "pagmo:moead", 32, objectives=TWO)
CASES["ensemble-auto"] = spec("pid", ENSEMBLE, "auto", 40)
CASES["ensemble-nsga2"] = spec("pid", ENSEMBLE, "pagmo:nsga2", 24, objectives=TWO)
CASES["constraints-auto"] = spec("tlc", TLC, "auto", 60, constraints=["omega_21/omega_11>=3"])
CASES["constraints-isres"] = spec("tlc", TLC, "GN_ISRES", 30, constraints=["omega_21/omega_11>=3"])
CASES["constraints-cmaes"] = spec("tlc", TLC, "pagmo:cmaes", 24, constraints=["omega_21/omega_11>=3"])
CASES["local_starts-3"] = spec("pid", PID, "auto", 90, local_starts=3)
CASES["local_starts-3-constraints"] = spec("tlc", TLC, "auto", 80, local_starts=3,
                                           constraints=["omega_21/omega_11>=3"])


def evaluations(db):
    with sqlite3.connect(db) as c:
        rows = c.execute("SELECT idx, params_json, objective, metrics_json FROM evaluations ORDER BY idx").fetchall()
    return [[i, json.loads(p), o, timeless(json.loads(m))] for i, p, o, m in rows]


def run(binary, tmp, name, s, how):
    """(timeless --json result, stored evaluations) or an error string."""
    path = os.path.join(tmp, name.replace(":", "_") + ".json")
    db = os.path.join(tmp, name.replace(":", "_") + ".db")
    with open(path, "w") as f:
        json.dump(s, f)
    cmd = [binary, "tune", "--spec", path, "--json", "--db", db]
    if how == "mpi":
        cmd = [shutil.which("mpirun"), "--oversubscribe", "--allow-run-as-root", "-np", "3"] + cmd + ["--mpi"]
    if how == "resume":
        # Interrupt once a few evaluations are stored, then resume to the end.
        p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=ENV)
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and p.poll() is None:
            try:
                if len(evaluations(db)) >= s["max_evals"] // 3: break
            except sqlite3.Error:
                pass
            time.sleep(0.02)
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=120)
        if p.returncode != 130: return "the interrupted run exited %d: %s" % (p.returncode, err.decode()[-300:])
        cut = len(evaluations(db))
        cmd = [binary, "tune", "--resume", "1", "--db", db, "--json"]
        print("          interrupted after %d evaluations, then resumed" % cut)
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=600, env=ENV)
    if r.returncode != 0: return "exit %d: %s" % (r.returncode, r.stderr[-300:])
    return timeless(json.loads(r.stdout)), evaluations(db)


def compare(name, s, how="local"):
    if only not in name: return 0
    with tempfile.TemporaryDirectory() as ta, tempfile.TemporaryDirectory() as tb:
        t0 = time.monotonic()
        a = run(old, ta, name, s, "local" if how == "resume" else how)
        b = run(new, tb, name, s, how)
    if isinstance(a, str) or isinstance(b, str):
        print("FAILED   ", name, a if isinstance(a, str) else "", b if isinstance(b, str) else "")
        return 1
    same = a == b
    fields = [k for k in sorted(set(a[0]) | set(b[0])) if a[0].get(k) != b[0].get(k)]
    if a[1] != b[1]: fields.append("the stored evaluations")
    print("%-9s %-28s %3d evaluations, best %.10g, front %d, %.1f s%s" % (
        "equal" if same else "DIFFERENT", name + ("" if how == "local" else " (" + how + ")"), len(a[1]),
        (a[0].get("best") or {}).get("objective", float("nan")), len(a[0].get("pareto", [])),
        time.monotonic() - t0, "" if same else "; differs in " + ", ".join(fields)))
    return 0 if same else 1


bad = 0
for name, s in CASES.items():
    bad += compare(name, s)
bad += compare("resume-auto", spec("pid", PID, "auto", 60, threads=1), "resume")
bad += compare("resume-cmaes", spec("pid", PID, "pagmo:cmaes", 40, threads=1), "resume")
if shutil.which("mpirun"):
    bad += compare("mpi-auto", spec("pid", PID, "auto", 36), "mpi")
    bad += compare("mpi-nsga2-ensemble", spec("pid", ENSEMBLE, "pagmo:nsga2", 24, objectives=TWO), "mpi")
else:
    print("skipped  mpi: no mpirun on PATH")
print("all equal" if bad == 0 else "%d cases differ or failed" % bad)
sys.exit(bad)
