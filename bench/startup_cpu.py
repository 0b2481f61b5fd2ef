#!/usr/bin/env python3
"""Whole-process CPU time (user + sys, from wait4's rusage) of a vesseltune
command, the minimum over N runs (the machine is shared: the minimum is the
run least disturbed by others). Default: `simulate --json` of an almost empty
run (calm, open_loop, T = 0.01 s), where start-up is nearly all of the cost.

  python3 bench/startup_cpu.py [--binary build/server/vesseltune] [--runs 10] [-- ARGS...]
"""
import argparse
import os
import subprocess
import sys

DEFAULT_ARGS = ["simulate", "--scenario", "calm", "--controller", "open_loop", "--T", "0.01", "--json"]


def cpu_seconds(argv):
    proc = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(proc.pid, 0)
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"{' '.join(argv)} failed with status {status}")
    return usage.ru_utime + usage.ru_stime, usage.ru_utime, usage.ru_stime


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--binary", default="build/server/vesseltune")
    parser.add_argument("--runs", type=int, default=10)
    parser.add_argument("args", nargs="*", default=DEFAULT_ARGS)
    opts = parser.parse_args()
    argv = [opts.binary] + (opts.args or DEFAULT_ARGS)
    samples = sorted(cpu_seconds(argv) for _ in range(opts.runs))
    total, user, sys_ = samples[0]
    median = samples[len(samples) // 2][0]
    print(f"{opts.binary}: min {total * 1e3:.1f} ms CPU (user {user * 1e3:.1f}, sys {sys_ * 1e3:.1f}), "
          f"median {median * 1e3:.1f} ms over {opts.runs} runs: {' '.join(argv[1:])}")


if __name__ == "__main__":
    main()
