#!/usr/bin/env python3
"""No client holds the server: slow headers (slowloris), idle keep-alive
connections and many keep-alive clients leave /api/health answering; a request
that does not arrive in --request-timeout is 408; one address may hold at most
--max-connections-per-address; the listen backlog is above 5.
Usage: connections_test.py PATH/TO/vesseltune"""
import os
import socket
import subprocess
import sys
import threading
import time

sys.path.insert(0, os.path.dirname(__file__))
import harness  # noqa: E402

if len(sys.argv) > 1:
    harness.EXE = os.path.abspath(sys.argv.pop(1))

GET_HEALTH = b"GET /api/health HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n"


def health_latencies(port, seconds):
    out = []
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        t0 = time.monotonic()
        r = harness.request(port, "GET", "/api/health", timeout=10)
        assert r.status == 200, r.status
        out.append(time.monotonic() - t0)
        time.sleep(0.02)
    return out


class SlowAndIdleClients(harness.HardeningCase):
    def test_slowloris_does_not_take_the_workers(self):
        server = harness.Server("--access-log", "off", "--request-timeout", "4")
        try:
            slow = []
            for _ in range(256):
                s = socket.create_connection(("127.0.0.1", server.port))
                s.sendall(b"GET /api/health HTTP/1.1\r\n")
                slow.append(s)
            stop = threading.Event()

            def drip():
                i = 0
                while not stop.is_set() and i < 10:
                    for s in slow:
                        try:
                            s.sendall(b"X")
                        except OSError:
                            pass
                    i += 1
                    stop.wait(0.5)

            t = threading.Thread(target=drip)
            t.start()
            lat = health_latencies(server.port, 3)
            stop.set()
            t.join()
            p99 = harness.percentile(lat, 99)
            print(f"slowloris 256: health p99 {p99 * 1e3:.1f} ms over {len(lat)} requests", file=sys.stderr)
            self.assertLess(p99, 1.0)
            # The slow requests are then cut at their deadline with 408.
            slow[0].settimeout(6)
            r = harness.read_response(slow[0], 6)
            self.assertErrorBody(r, 408)
            for s in slow:
                s.close()
        finally:
            server.close()

    def test_idle_keep_alive_connections_do_not_take_the_workers(self):
        server = harness.Server("--access-log", "off", "--keep-alive", "30")
        try:
            idle = []
            for _ in range(200):
                s = socket.create_connection(("127.0.0.1", server.port))
                s.sendall(GET_HEALTH)
                self.assertEqual(harness.read_response(s).status, 200)
                idle.append(s)  # kept open, idle
            lat = health_latencies(server.port, 1)
            self.assertLess(harness.percentile(lat, 99), 1.0)
            for s in idle:
                s.close()
        finally:
            server.close()

    def test_every_keep_alive_client_is_answered(self):
        server = harness.Server("--access-log", "off")
        try:
            counts = [0] * 64
            end = time.monotonic() + 2

            def client(i):
                with socket.create_connection(("127.0.0.1", server.port)) as s:
                    while time.monotonic() < end:
                        s.sendall(GET_HEALTH)
                        r = harness.read_response(s, 5)
                        assert r.status == 200
                        counts[i] += 1
                        if r.headers.get("connection") == "close":
                            return

            harness.parallel(64, client)
            self.assertTrue(all(c > 0 for c in counts), counts)
        finally:
            server.close()


class Limits(harness.HardeningCase):
    def test_request_deadline_and_per_address_cap_and_backlog(self):
        server = harness.Server("--access-log", "off", "--request-timeout", "1",
                                "--max-connections-per-address", "8")
        try:
            t0 = time.monotonic()
            r = harness.raw(server.port, b"GET /api/health HTTP/1.1\r\nHo", timeout=5)
            self.assertErrorBody(r, 408)
            self.assertLess(time.monotonic() - t0, 2.5)

            held = [socket.create_connection(("127.0.0.1", server.port)) for _ in range(8)]
            # Refused once the server has taken the 8 connections in (however slow it is).
            self.assertErrorBody(harness.wait_for_status(server.port, "/api/health", 503), 503)
            for s in held:
                s.close()
            self.assertEqual(harness.wait_for_status(server.port, "/api/health", 200).status, 200)

            ss = subprocess.run(["ss", "-ltnH", f"sport = :{server.port}"], capture_output=True, text=True)
            if ss.returncode == 0 and ss.stdout.strip():
                backlog = int(ss.stdout.split()[2])  # Send-Q of a listening socket is its backlog
                self.assertGreater(backlog, 5)
        finally:
            server.close()


if __name__ == "__main__":
    harness.main()
