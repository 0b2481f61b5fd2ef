#!/usr/bin/env python3
"""kill -9 during concurrent writes, a compare and a tuning job, KILLS times
(default 5; VESSELTUNE_KILLS=20 for the closing figure): after each kill the
database passes integrity_check, no comparison lacks a run, no compare run
lacks its comparison, and every write the server acknowledged (201) is there.
Usage: kill_test.py PATH/TO/vesseltune"""
import os
import random
import signal
import sqlite3
import sys
import tempfile
import threading
import time

sys.path.insert(0, os.path.dirname(__file__))
import harness  # noqa: E402

if len(sys.argv) > 1:
    harness.EXE = os.path.abspath(sys.argv.pop(1))

KILLS = int(os.environ.get("VESSELTUNE_KILLS", "5"))
COMPARE = {"scenario": "calm", "controllers": ["tlc", "backstepping", "adsmc"], "overrides": {"T": 20}}


class KillNine(harness.HardeningCase):
    def test_kill_nine_keeps_every_acknowledged_write_and_compares_whole(self):
        keep = tempfile.TemporaryDirectory()  # the database outlives each killed server
        db = os.path.join(keep.name, "kill.db")
        acknowledged = []
        lock = threading.Lock()
        rng = random.Random(13)
        server = None
        try:
            for k in range(KILLS):
                if server is None:
                    server = harness.Server("--access-log", "off", db=db)
                stop = threading.Event()

                def writer(i, port=server.port):
                    n = 0
                    while not stop.is_set():
                        try:
                            r = harness.request(port, "POST", "/api/runs", timeout=5, body={
                                "scenario": "calm", "controller": "pid", "overrides": {"T": 1}, "tags": [f"w{i}"]})
                        except OSError:
                            return
                        # Acknowledged: a 201 whose body arrived whole (a kill can cut it after the status line).
                        try:
                            run_id = r.json()["id"] if r.status == 201 else None
                        except ValueError:
                            run_id = None
                        if run_id is not None:
                            with lock:
                                acknowledged.append(run_id)
                        n += 1

                def comparer(port=server.port):
                    while not stop.is_set():
                        try:
                            harness.request(port, "POST", "/api/compare", body=COMPARE, timeout=10)
                        except OSError:
                            return

                threads = [threading.Thread(target=writer, args=(i,)) for i in range(3)]
                threads.append(threading.Thread(target=comparer))
                for t in threads:
                    t.start()
                r = harness.request(server.port, "POST", "/api/tunings", timeout=5, body={
                    "controller": "pid", "scenarios": [{"base": "calm", "T": 5}], "max_evals": 50, "seed": k})
                self.assertEqual(r.status, 202, r.body)
                time.sleep(rng.uniform(0.4, 1.5))
                os.kill(server.pid(), signal.SIGKILL)
                server.proc.wait()
                stop.set()
                for t in threads:
                    t.join()
                server.close()
                server = None
                self.check(db, acknowledged)
            print(f"kill -9 x {KILLS}: integrity ok, {len(acknowledged)} acknowledged writes present, "
                  f"{self.comparisons} comparisons each with all {len(COMPARE['controllers'])} runs, "
                  f"{self.jobs} tuning jobs", file=sys.stderr)
            # A server starts on what is left and serves it.
            server = harness.Server("--access-log", "off", db=db)
            self.assertEqual(harness.request(server.port, "GET", "/api/health").status, 200)
        finally:
            if server is not None:
                server.close()
            keep.cleanup()

    def check(self, db, acknowledged):
        c = sqlite3.connect(db, timeout=30)
        try:
            self.assertEqual(c.execute("PRAGMA integrity_check").fetchone()[0], "ok")
            self.assertEqual(c.execute("PRAGMA foreign_key_check").fetchall(), [])
            present = {row[0] for row in c.execute("SELECT id FROM runs")}
            missing = [i for i in acknowledged if i not in present]
            self.assertEqual(missing, [], "acknowledged runs lost")
            sizes = c.execute("SELECT c.id, count(r.run_id) FROM comparisons c "
                              "LEFT JOIN comparison_runs r ON r.comparison_id = c.id GROUP BY c.id").fetchall()
            for cid, n in sizes:
                self.assertEqual(n, len(COMPARE["controllers"]), f"comparison {cid} has {n} runs")
            self.comparisons = len(sizes)
            self.jobs = c.execute("SELECT count(*) FROM tuning_jobs").fetchone()[0]
            orphans = c.execute("SELECT count(*) FROM runs WHERE controller IN ('tlc','backstepping','adsmc') "
                                "AND id NOT IN (SELECT run_id FROM comparison_runs)").fetchone()[0]
            self.assertEqual(orphans, 0, "compare runs stored without their comparison")
        finally:
            c.close()


if __name__ == "__main__":
    harness.main()
