#!/usr/bin/env python3
"""No client holds the server: slow headers (slowloris), idle keep-alive
connections and many keep-alive clients leave /api/health answering; a request
that does not arrive in --request-timeout is 408; one address may hold at most
--max-connections-per-address; the listen backlog is above 5. Unfinished header
blocks over the limit are answered 431 at once, silent connections filling the
idle cap make room for newcomers, slow readers of a large answer hold no
worker, and Keep-Alive says the server's real limits.
Under AddressSanitizer (VESSELTUNE_SANITIZED=1) the latency bounds are
multiplied by SANITIZED_SLOWDOWN; what is answered, and how, is asserted alike.
Usage: connections_test.py PATH/TO/vesseltune"""
import os
import socket
import subprocess
import sys
import threading
import time

sys.path.insert(0, os.path.dirname(__file__))
import attacks  # noqa: E402
import harness  # noqa: E402

if len(sys.argv) > 1:
    harness.EXE = os.path.abspath(sys.argv.pop(1))

GET_HEALTH = b"GET /api/health HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n"
# ASan+UBSan run the server several times slower: latency bounds scale by this.
SANITIZED_SLOWDOWN = 5.0 if harness.SANITIZED else 1.0
HEALTH_MAX_S = 1.0 * SANITIZED_SLOWDOWN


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


def server_recv_queues(port):
    """The bytes waiting unread in each of the server's connected sockets (ss)."""
    ss = subprocess.run(["ss", "-tnH", "state", "established", f"sport = :{port}"],
                        capture_output=True, text=True, check=True)
    return [int(line.split()[0]) for line in ss.stdout.splitlines() if line.strip()]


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

            ss = subprocess.run(["ss", "-ltnH", f"sport = :{server.port}"], capture_output=True, text=True)
            if ss.returncode == 0 and ss.stdout.strip():
                backlog = int(ss.stdout.split()[2])  # Send-Q of a listening socket is its backlog
                self.assertGreater(backlog, 5)
        finally:
            server.close()

    def test_per_address_cap_refuses_when_none_is_idle(self):
        server = harness.Server("--access-log", "off", "--max-connections-per-address", "8")
        try:
            # Eight requests under way (none idle to make room): a ninth connection is 503.
            held = [socket.create_connection(("127.0.0.1", server.port)) for _ in range(8)]
            for s in held:
                s.sendall(b"GET /api/health HTTP/1.1\r\n")
            # The server has read them all (each of its sockets' Recv-Q is 0): they are under way.
            self.assertTrue(harness.wait_until(lambda: server_recv_queues(server.port) == [0] * 8, 5))
            self.assertErrorBody(harness.request(server.port, "GET", "/api/health"), 503)
            for s in held:
                s.close()
            self.assertTrue(harness.wait_until(
                lambda: harness.request(server.port, "GET", "/api/health").status == 200, 3))
        finally:
            server.close()


class Attacks(harness.HardeningCase):
    def test_unfinished_header_blocks_are_answered_431_at_once(self):
        server = harness.Server("--access-log", "off", "--request-timeout", "10")
        try:
            probe = attacks.HealthProbe(server.port)
            held = []
            try:
                t0 = time.monotonic()
                held = attacks.unfinished_header_blocks(server.port, 16)
                answers = [harness.read_response(s, 5) for s in held]
                answered_s = time.monotonic() - t0
                time.sleep(0.5)  # health keeps being probed a little after the last answer
            finally:
                probe.stop()  # before the server stops: a probe must not outlive it
                attacks.close_all(held)
            print(f"16 unfinished header blocks: 431 after {answered_s:.3f} s, health max "
                  f"{probe.max() * 1e3:.1f} ms over {len(probe.latencies)}", file=sys.stderr)
            for r in answers:
                err = self.assertErrorBody(r, 431)
                self.assertEqual(err["code"], "header_too_large")
                self.assertEqual(r.headers.get("connection"), "close")
            self.assertLess(answered_s, 2 * HEALTH_MAX_S)  # not after --request-timeout
            self.assertEqual(probe.failures, [])
            self.assertLessEqual(probe.max(), HEALTH_MAX_S)
            # A complete block with one header line over 8 KiB, and a request line over 8 KiB.
            long_line = b"GET /api/health HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Long: " + b"b" * 9000 + b"\r\n\r\n"
            self.assertEqual(self.assertErrorBody(harness.raw(server.port, long_line, 5), 431)["code"],
                             "header_too_large")
            long_uri = b"GET /api/health?" + b"c" * 9000 + b" HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n"
            self.assertErrorBody(harness.raw(server.port, long_uri, 5), 414)
            # Just under the limit is still served.
            fits = b"GET /api/health HTTP/1.1\r\nHost: 127.0.0.1\r\n" + b"X-Pad: " + b"d" * 8000 + b"\r\n" \
                + b"X-Pad: " + b"d" * 8000 + b"\r\n\r\n"
            self.assertEqual(harness.raw(server.port, fits, 5).status, 200)
        finally:
            server.close()

    def test_silent_connections_at_the_idle_cap_do_not_lock_out_newcomers(self):
        # --max-connections 2048: the idle cap is 1,024, 512 per address is the per-address cap.
        server = harness.Server("--access-log", "off", "--max-connections", "2048",
                                "--max-connections-per-address", "512")
        silent = []
        try:
            silent = attacks.silent_connections(server.port, 512, ("127.0.0.1", "127.0.0.2"))
            # Newcomers from a third address, and from one at its cap, are all answered.
            for source in ("127.0.0.3", "127.0.0.3", "127.0.0.2", "127.0.0.1", "127.0.0.4"):
                with attacks.connect(server.port, source, timeout=5) as s:
                    s.sendall(b"GET /api/health HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n")
                    self.assertEqual(harness.read_response(s, 5).status, 200, source)
            # The ones that made room were the oldest: the first of each address is closed.
            for oldest in (silent[0], silent[512]):
                oldest.settimeout(5)
                try:
                    self.assertEqual(oldest.recv(1), b"")
                except ConnectionResetError:
                    pass  # closed, by a reset: as good
            probe = attacks.probe_health(server.port, 1.0, source="127.0.0.5")
            print(f"1,024 silent connections: health max {probe.max() * 1e3:.1f} ms over "
                  f"{len(probe.latencies)}", file=sys.stderr)
            self.assertEqual(probe.failures, [])
            self.assertLessEqual(probe.max(), HEALTH_MAX_S)
        finally:
            attacks.close_all(silent)
            server.close()

    def test_slow_readers_of_a_large_series_hold_no_worker(self):
        server = harness.Server("--access-log", "off", "--max-steps", "10000000")
        readers = []
        try:
            # A 3 MB answer (8,000 samples, 15 channels) fills any socket buffer of a
            # client that does not read, yet costs little CPU to make, so that the
            # latency measured is what slow readers hold, not the CPU of 16 answers.
            _, path = attacks.make_long_run(server.port, samples=8_000)
            readers = attacks.slow_readers(server.port, path, 16)
            probe = attacks.probe_health(server.port, 1.5)
            print(f"16 slow readers: health max {probe.max() * 1e3:.1f} ms over {len(probe.latencies)}",
                  file=sys.stderr)
            self.assertEqual(probe.failures, [])
            self.assertLessEqual(probe.max(), HEALTH_MAX_S)
            # A slow reader that starts reading still gets its whole answer.
            r = harness.read_response(readers[0], 30)
            self.assertEqual(r.status, 200)
            self.assertTrue(r.body.endswith(b"]}]}"), r.body[-100:])
            self.assertGreater(len(r.body), 2 << 20)
        finally:
            attacks.close_all(readers)
            server.close()

    def test_keep_alive_header_says_the_real_limits(self):
        server = harness.Server("--access-log", "off", "--keep-alive", "7")
        try:
            with socket.create_connection(("127.0.0.1", server.port), timeout=5) as s:
                s.sendall(GET_HEALTH)
                r = harness.read_response(s, 5)
            self.assertEqual(r.status, 200)
            self.assertEqual(r.headers.get("keep-alive"), "timeout=7, max=10000")
        finally:
            server.close()


if __name__ == "__main__":
    harness.main()
