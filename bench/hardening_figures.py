#!/usr/bin/env python3
"""The hardening figures against a fresh `vesseltune serve` on loopback:
slowloris (N slow connections vs /api/health p99), peak server memory above
idle (VmHWM after clear_refs) under 20 ranges, a 400 MB gzip bomb and 8
parallel full downloads of a STEPS-step run. Bounded in time and count.
Usage: hardening_figures.py PATH/TO/vesseltune [slowloris|memory]..."""
import os
import socket
import sys
import threading
import time
import zlib

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tests", "hardening"))
import harness  # noqa: E402

harness.EXE = os.path.abspath(sys.argv[1])
WHAT = sys.argv[2:] or ["slowloris", "memory"]


def slowloris(n=256, seconds=8):
    server = harness.Server("--access-log", "off")
    try:
        slow = []
        for _ in range(n):
            s = socket.create_connection(("127.0.0.1", server.port))
            s.sendall(b"GET /api/health HTTP/1.1\r\n")
            slow.append(s)
        stop = threading.Event()

        def drip():
            while not stop.is_set():
                for s in slow:
                    try:
                        s.sendall(b"X")
                    except OSError:
                        pass
                stop.wait(1.0)

        t = threading.Thread(target=drip)
        t.start()
        lat = []
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            t0 = time.monotonic()
            r = harness.request(server.port, "GET", "/api/health", timeout=30)
            assert r.status == 200
            lat.append(time.monotonic() - t0)
            time.sleep(0.02)
        stop.set()
        t.join()
        open_slow = sum(1 for s in slow if s.fileno() >= 0)
        print(f"slowloris: {n} slow connections ({open_slow} held), /api/health over {len(lat)} requests: "
              f"p50 {harness.percentile(lat, 50) * 1e3:.1f} ms, p99 {harness.percentile(lat, 99) * 1e3:.1f} ms, "
              f"max {max(lat) * 1e3:.1f} ms")
        for s in slow:
            s.close()
    finally:
        server.close()


def peak_above_idle(server, action):
    with open(f"/proc/{server.pid()}/clear_refs", "w") as f:
        f.write("5")
    base = server.memory_kb("VmRSS")
    action()
    return (server.memory_kb("VmHWM") - base) / 1024


def memory(steps=int(os.environ.get("STEPS", "1000000"))):
    server = harness.Server("--access-log", "off", "--max-steps", str(max(steps, 1000000)))
    try:
        t0 = time.monotonic()
        r = harness.request(server.port, "POST", "/api/runs", timeout=600, body={
            "scenario": "calm", "controller": "pid", "overrides": {"T": steps * 0.01, "h": 0.01}})
        assert r.status == 201, r.body[:300]
        run_id = r.json()["id"]
        print(f"memory: a {steps}-step run stored in {time.monotonic() - t0:.1f} s; idle RSS "
              f"{server.memory_kb('VmRSS') / 1024:.0f} MB")
        ranges = ",".join(f"{i}-{i + 100_000_000}" for i in range(0, 200, 10))

        def twenty_ranges():
            d = harness.download(server.port, f"/api/runs/{run_id}/series", {"Range": "bytes=" + ranges})
            assert d.status == 200 and d.tail.endswith(b"]}]}"), d.status  # the ranges ignored: the whole answer
        print(f"memory: 20 ranges on a series: peak {peak_above_idle(server, twenty_ranges):.1f} MB above idle")

        c = zlib.compressobj(9, zlib.DEFLATED, 31)
        bomb = b"".join(c.compress(bytes(1 << 20)) for _ in range(400)) + c.flush()

        def gzip_bomb():
            r = harness.request(server.port, "POST", "/api/runs", body=bomb, headers={"Content-Encoding": "gzip"})
            print(f"memory: gzip bomb answered {r.status}")
        print(f"memory: a 400 MB gzip bomb ({len(bomb)} bytes sent): peak "
              f"{peak_above_idle(server, gzip_bomb):.1f} MB above idle")

        if os.environ.get("DOWNLOADS") != "0":
            downloads(server, run_id, "the default --max-downloads 4")
    finally:
        server.close()
    if os.environ.get("DOWNLOADS") != "0":
        # All 8 at once: a cap of 8 and threads to spare for them.
        server = harness.Server("--access-log", "off", "--max-steps", str(max(steps, 1000000)),
                                "--max-downloads", "8", "--threads", "16")
        try:
            r = harness.request(server.port, "POST", "/api/runs", timeout=600, body={
                "scenario": "calm", "controller": "pid", "overrides": {"T": steps * 0.01, "h": 0.01}})
            assert r.status == 201, r.body[:300]
            downloads(server, r.json()["id"], "--max-downloads 8 --threads 16")
        finally:
            server.close()


def downloads(server, run_id, setting):
    """8 parallel full downloads of the run, each read as it arrives (never held)."""
    for path in [f"/api/runs/{run_id}.csv", f"/api/runs/{run_id}/series"]:
        results = []

        def eight():
            def one(_):
                t = time.monotonic()
                d = harness.download(server.port, path)
                results.append((d.status, d.size, time.monotonic() - t))
            harness.parallel(8, one)
        peak = peak_above_idle(server, eight)
        ok = [r for r in results if r[0] == 200]
        print(f"memory ({setting}): 8 parallel GET {path}: statuses "
              f"{sorted(r[0] for r in results)}, {max(r[1] for r in ok) / 1e6:.0f} MB each, "
              f"slowest {max(r[2] for r in ok):.1f} s, peak {peak:.1f} MB above idle")


for w in WHAT:
    {"slowloris": slowloris, "memory": memory}[w]()
