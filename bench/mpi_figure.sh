#!/usr/bin/env bash
# The MPI figures of docs/scale.md on this machine: the work queue's message
# costs (2 ranks), then a tlc job on paper-case1 + paper-case2 run locally on 2
# threads and under mpirun with 3 ranks (rank 0 searches, 2 workers simulate),
# alternating, REPEAT times each, for NLopt auto and pagmo's CMA-ES; prints
# each run's JSON line and the median per-evaluation overhead of MPI.
# Usage: bench/mpi_figure.sh [EVALS] [REPEAT]   (build/bench/mpi_figure built)
# Run it alone: flock /work/wt/heavy.lock bench/mpi_figure.sh
set -euo pipefail
cd "$(dirname "$0")/.."
BIN="${VESSELTUNE_BUILD_DIR:-build}/bench/mpi_figure"
EVALS="${1:-40}"
REPEAT="${2:-3}"
export OMPI_MCA_btl_vader_single_copy_mechanism=none
MPI=(mpirun --oversubscribe --allow-run-as-root --mca btl self,vader)
echo "# load before: $(uptime)"
"${MPI[@]}" -np 2 "$BIN" messages 20000
out="$(mktemp)"
for algorithm in auto pagmo:cmaes; do
  for _ in $(seq "$REPEAT"); do
    "$BIN" job "$EVALS" "$algorithm" | tee -a "$out"
    "${MPI[@]}" -np 3 "$BIN" job "$EVALS" "$algorithm" --mpi | tee -a "$out"
  done
done
echo "# load after: $(uptime)"
python3 - "$out" <<'PY'
import json, statistics, sys
runs = [json.loads(l) for l in open(sys.argv[1])]
for algorithm in sorted({r["algorithm"] for r in runs}):
    per = {m: [r["wall_ms_per_eval"] for r in runs if r["algorithm"] == algorithm and r["mode"] == m]
           for m in ("local", "mpi")}
    local, mpi = statistics.median(per["local"]), statistics.median(per["mpi"])
    bests = {r["best"] for r in runs if r["algorithm"] == algorithm}
    cpu = statistics.median(r["main_thread_cpu_ms_per_eval"] for r in runs
                            if r["algorithm"] == algorithm and r["mode"] == "mpi")
    print("%-12s local 2 threads %.1f ms/eval, mpirun -np 3 %.1f ms/eval: overhead %+.1f %%; "
          "rank 0 CPU %.2f ms/eval; same best in every run: %s" %
          (algorithm, local, mpi, 100 * (mpi / local - 1), cpu, len(bests) == 1))
PY
rm -f "$out"
