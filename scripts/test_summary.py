#!/usr/bin/env python3
"""The closing summary of ./scripts/test: one line per stage with its time and
its tests passed, failed and skipped, read from what the stages left in the
results folder: `times` (lines "STAGE SECONDS", appended by scripts/test and
scripts/sanitize), ctest's JUnit files (release.xml, asan.xml, tsan.xml) and the
fuzz log (fuzz.log, run_fuzz.py's own output). The container test is a ctest
entry of the release run (deploy.container); it gets its own line and is not
counted in the release line. A stage that did not run says so.
Usage: test_summary.py RESULTS_DIR"""
import os
import re
import sys
import xml.etree.ElementTree as ET

CONTAINER_TEST = "deploy.container"


def read_times(results):
    times = {}
    try:
        with open(os.path.join(results, "times")) as f:
            for line in f:
                stage, _, seconds = line.rpartition(" ")
                times[stage] = times.get(stage, 0) + int(seconds)
    except FileNotFoundError:
        pass
    return times


def junit_counts(path, keep):
    """(passed, failed, skipped, seconds) of the test cases of `path` for which keep(name) holds; None
    without such a case."""
    try:
        cases = ET.parse(path).getroot().iter("testcase")
    except (FileNotFoundError, ET.ParseError):
        return None
    passed = failed = skipped = 0
    seconds = 0.0
    for case in cases:
        if not keep(case.get("name", "")):
            continue
        seconds += float(case.get("time") or 0)
        if case.find("failure") is not None or case.find("error") is not None:
            failed += 1
        elif case.find("skipped") is not None or case.get("status") in ("notrun", "disabled"):
            skipped += 1
        else:
            passed += 1
    if passed + failed + skipped == 0:
        return None
    return passed, failed, skipped, seconds


def fuzz_counts(path):
    try:
        with open(path) as f:
            m = re.search(r"^fuzz: (\d+) passed, (\d+) failed$", f.read(), re.M)
    except FileNotFoundError:
        return None
    return (int(m.group(1)), int(m.group(2)), 0, None) if m else None


def main():
    results = sys.argv[1]
    times = read_times(results)
    rows = [
        ("release", ["release build", "release ctest"],
         junit_counts(os.path.join(results, "release.xml"), lambda n: n != CONTAINER_TEST)),
        ("container", [], junit_counts(os.path.join(results, "release.xml"), lambda n: n == CONTAINER_TEST)),
        ("ASan+UBSan", ["ASan+UBSan build", "ASan+UBSan ctest"], junit_counts(os.path.join(results, "asan.xml"), bool)),
        ("TSan", ["TSan build", "TSan ctest"], junit_counts(os.path.join(results, "tsan.xml"), bool)),
        ("fuzz", ["fuzz build", "fuzzing"], fuzz_counts(os.path.join(results, "fuzz.log"))),
    ]
    print("scripts/test: summary")
    print("  %-11s %8s  %6s %6s %7s  %s" % ("stage", "time", "passed", "failed", "skipped", "where the time went"))
    for name, parts, counts in rows:
        spent = [(p, times[p]) for p in parts if p in times]
        if counts is None and not spent:
            print("  %-11s %8s" % (name, "not run"))
            continue
        total = sum(s for _, s in spent)
        if name == "container" and counts is not None:
            total = round(counts[3])  # its ctest entry's own time, inside the release ctest
        passed, failed, skipped = counts[:3] if counts else ("-", "-", "-")
        print("  %-11s %6d s  %6s %6s %7s  %s" % (name, total, passed, failed, skipped,
                                                  ", ".join("%s %d s" % p for p in spent)))
    if "everything" in times:
        print("  %-11s %6d s" % ("in all", times["everything"]))


if __name__ == "__main__":
    main()
