#!/usr/bin/env python3
"""/api/health's latency beside three connection attacks, each against a fresh
`vesseltune serve` on loopback (defaults but for the options named):
  headers  16 sockets each sending 16.5 KiB of header lines without the blank line
  idle     1,024 silent connections, 512 each from 127.0.0.1 and 127.0.0.2
           (the idle cap of --max-connections 2048); health probed from 127.0.0.3
  slow     16 clients with a 2 KB receive buffer asking for a ~12 MB series
           (15 channels, under the heavy-download threshold) and reading nothing
  slow3    the same with a 3 MB series (8,000 samples): what slow readers hold,
           with little CPU spent making the 16 answers
Health is asked on a fresh connection every 20 ms for SECONDS (default 6) and
every probe waits at most 15 s; a probe without a 200 counts as failed.
Usage: connection_attacks.py PATH/TO/vesseltune [headers|idle|slow|slow3]... [--seconds S]"""
import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tests", "hardening"))
import attacks  # noqa: E402
import harness  # noqa: E402

args = sys.argv[1:]
seconds = 6.0
if "--seconds" in args:
    i = args.index("--seconds")
    seconds = float(args[i + 1])
    del args[i:i + 2]
harness.EXE = os.path.abspath(args[0])
WHAT = args[1:] or ["headers", "idle", "slow", "slow3"]


def measure(name, server_args, attack, source="127.0.0.1", prepare=None):
    """Starts a server, `prepare(port)`, then health probes, then `attack(port,
    prepared)`; prints the probes' figures after SECONDS."""
    server = harness.Server("--access-log", "off", *server_args)
    try:
        prepared = prepare(server.port) if prepare else None
        probe = attacks.HealthProbe(server.port, source)
        held = []
        try:
            held = attack(server.port, prepared)
            time.sleep(seconds)
        finally:
            probe.stop()  # before the server stops: a probe must not outlive it
            attacks.close_all(held)
        lat = sorted(probe.latencies)
        p50 = harness.percentile(lat, 50) * 1e3 if lat else float("nan")
        print(f"{name:8s} health max {probe.max() * 1e3:8.1f} ms  p50 {p50:6.1f} ms  probes {len(lat):4d}  "
              f"failed {len(probe.failures)}", flush=True)
    finally:
        server.close()


ATTACKS = {
    "headers": lambda: measure("headers", [], lambda port, _: attacks.unfinished_header_blocks(port, 16)),
    "idle": lambda: measure("idle", ["--max-connections", "2048"],
                            lambda port, _: attacks.silent_connections(port, 512), source="127.0.0.3"),
    "slow": lambda: measure("slow", [], lambda port, path: attacks.slow_readers(port, path, 16),
                            prepare=lambda port: attacks.make_long_run(port)[1]),
    "slow3": lambda: measure("slow3", [], lambda port, path: attacks.slow_readers(port, path, 16),
                             prepare=lambda port: attacks.make_long_run(port, samples=8_000)[1]),
}

for what in WHAT:
    ATTACKS[what]()
