#!/usr/bin/env bash
# The MPI figures of docs/scale.md on this machine: the work queue's message
# costs (2 ranks), then a tlc job on paper-case1 + paper-case2 run locally on 2
# threads and under mpirun with 3 ranks (rank 0 searches, 2 workers simulate),
# alternating, REPEAT times each, for NLopt auto and pagmo's CMA-ES. Prints
# each run's JSON lines and, per algorithm, the medians of
#   wall time per evaluation (what a user waits; moves with the machine's load)
#   CPU time per evaluation, every rank's summed against the local process's
#   (what the MPI job costs beyond the simulations; barely moves with load).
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
    "$BIN" job "$EVALS" "$algorithm" | tee -a /dev/stderr | python3 -c 'import json,sys; print(json.dumps([json.loads(l) for l in sys.stdin]))' >> "$out"
    "${MPI[@]}" -np 3 "$BIN" job "$EVALS" "$algorithm" --mpi | tee -a /dev/stderr |
      python3 -c 'import json,sys; print(json.dumps([json.loads(l) for l in sys.stdin]))' >> "$out"
  done
done 2>&1
echo "# load after: $(uptime)"
python3 - "$out" <<'PY'
import json, statistics, sys
runs = []
for line in open(sys.argv[1]):
    ranks = json.loads(line)
    main = next(r for r in ranks if r["mode"] in ("local", "mpi"))
    cpu_s = main["process_cpu_ms_per_eval"] * main["n"] / 1e3 + sum(r["process_cpu_s"] for r in ranks if r["mode"] == "worker")
    runs.append(dict(main, cpu_ms_per_eval=cpu_s / main["n"] * 1e3))
for algorithm in sorted({r["algorithm"] for r in runs}):
    def median(mode, key):
        return statistics.median(r[key] for r in runs if r["algorithm"] == algorithm and r["mode"] == mode)
    wl, wm = median("local", "wall_ms_per_eval"), median("mpi", "wall_ms_per_eval")
    cl, cm = median("local", "cpu_ms_per_eval"), median("mpi", "cpu_ms_per_eval")
    same = len({r["best"] for r in runs if r["algorithm"] == algorithm}) == 1
    print("%-12s wall: local 2 threads %.1f ms/eval, mpirun -np 3 %.1f ms/eval (%+.1f %%); "
          "CPU: local %.1f ms/eval, all ranks %.1f ms/eval (%+.1f %%), rank 0 %.2f ms/eval; same best every run: %s" %
          (algorithm, wl, wm, 100 * (wm / wl - 1), cl, cm, 100 * (cm / cl - 1),
           median("mpi", "main_thread_cpu_ms_per_eval"), same))
PY
rm -f "$out"
