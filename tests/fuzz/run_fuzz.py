#!/usr/bin/env python3
"""Runs every fuzz target for SECONDS each from a copy of its seed corpus and
prints one line per target (executions, crashes, status). Fails when a target
crashed, reported a sanitizer error, or answered a 5xx (the harness aborts).
Usage: run_fuzz.py BUILD/tests/fuzz tests/fuzz/corpus SECONDS"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

ENTRIES = ["http", "run", "compare", "tuning", "patch", "scenario", "stored_scenario", "query", "cursor", "series", "framing"]


def main():
    bin_dir, corpus_dir, seconds = sys.argv[1], sys.argv[2], int(sys.argv[3])
    failed = []
    total = 0
    print(f"fuzz: {len(ENTRIES)} targets x {seconds} s = {len(ENTRIES) * seconds} s budget", flush=True)
    for entry in ENTRIES:
        with tempfile.TemporaryDirectory() as work:
            corpus = os.path.join(work, "corpus")
            shutil.copytree(os.path.join(corpus_dir, entry), corpus)
            artifacts = os.path.join(work, "artifacts") + "/"
            os.makedirs(artifacts)
            p = subprocess.run([os.path.join(bin_dir, "fuzz_" + entry), corpus, "-max_total_time=%d" % seconds,
                                "-timeout=10", "-rss_limit_mb=2048", "-max_len=8192", "-print_final_stats=1",
                                "-artifact_prefix=" + artifacts],
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, errors="replace")
            m = re.findall(r"stat::number_of_executed_units:\s*(\d+)", p.stdout)
            execs = int(m[-1]) if m else 0
            total += execs
            crashes = len(os.listdir(artifacts))
            ok = p.returncode == 0 and crashes == 0
            print(f"fuzz_{entry}: {execs} executions, {crashes} crashes, {'ok' if ok else 'FAILED'}", flush=True)
            if not ok:
                failed.append(entry)
                print(p.stdout[-6000:])
                for name in os.listdir(artifacts):
                    with open(os.path.join(artifacts, name), "rb") as f:
                        print(f"  {name}: {f.read()[:400]!r}")
    print(f"fuzz: {total} executions in all")
    print(f"fuzz: {len(ENTRIES) - len(failed)} passed, {len(failed)} failed")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
