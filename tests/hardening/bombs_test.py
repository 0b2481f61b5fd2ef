#!/usr/bin/env python3
"""Memory bombs stay bounded: many ranges on a large response, a gzip bomb
body, chunked and unbounded bodies, huge Content-Length, a body sent to a
write without its token. Each asserts the server's peak memory (VmHWM, reset
through /proc/PID/clear_refs) rose less than LIMIT_MB.
Usage: bombs_test.py PATH/TO/vesseltune"""
import os
import socket
import sys
import time
import zlib

sys.path.insert(0, os.path.dirname(__file__))
import harness  # noqa: E402

if len(sys.argv) > 1:
    harness.EXE = os.path.abspath(sys.argv.pop(1))



def gzip_of_zeros(size):
    c = zlib.compressobj(9, zlib.DEFLATED, 31)  # 31: gzip framing
    block = bytes(1 << 20)
    out = [c.compress(block) for _ in range(size >> 20)]
    out.append(c.flush())
    return b"".join(out)


class MemoryBombs(harness.PeakMemoryCase):
    @classmethod
    def setUpClass(cls):
        cls.server = harness.Server("--access-log", "off")
        # A run whose series answer is several MB: what the ranges multiply.
        r = harness.request(cls.server.port, "POST", "/api/runs",
                            body={"scenario": "calm", "controller": "pid", "overrides": {"T": 120}})
        assert r.status == 201, r.body
        cls.run_id = r.json()["id"]

    @classmethod
    def tearDownClass(cls):
        cls.server.close()

    def test_many_ranges_on_an_api_response(self):
        ranges = ",".join(f"{i}-{i + 4_000_000}" for i in range(0, 20 * 10, 10))
        for path in [f"/api/runs/{self.run_id}/series", f"/api/runs/{self.run_id}.csv"]:
            r = harness.request(self.server.port, "GET", path, headers={"Range": "bytes=" + ranges})
            self.assertEqual(r.status, 200)  # Range is ignored on API routes: the whole answer, once
            self.assertNotIn("multipart", r.headers.get("content-type", ""))
        self.assertPeakBounded()

    def test_gzip_bomb_body(self):
        bomb = gzip_of_zeros(400 << 20)
        self.assertLess(len(bomb), 1 << 20)  # under --body-limit: only the decoded size is a bomb
        for encoding in ["gzip", "deflate", "br", "GZIP"]:
            r = harness.request(self.server.port, "POST", "/api/runs", body=bomb,
                                headers={"Content-Encoding": encoding})
            self.assertErrorBody(r, 415)
        self.assertPeakBounded()

    def test_chunked_body_past_the_limit(self):
        with socket.create_connection(("127.0.0.1", self.server.port)) as s:
            s.sendall(b"POST /api/runs HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
                      b"Transfer-Encoding: chunked\r\n\r\n")
            try:
                chunk = b"%x\r\n" % (1 << 16) + b" " * (1 << 16) + b"\r\n"
                for _ in range(64):  # 4 MB, over the 1 MB limit
                    s.sendall(chunk)
            except (BrokenPipeError, ConnectionResetError):
                pass  # refused before it was all sent
            r = harness.read_response(s, 5)
        self.assertErrorBody(r, 411)
        self.assertPeakBounded()

    def test_content_length_over_the_limit_is_refused_unread(self):
        t0 = time.monotonic()
        r = harness.raw(self.server.port, b"POST /api/runs HTTP/1.1\r\nHost: 127.0.0.1\r\n"
                        b"Content-Type: application/json\r\nContent-Length: 1000000000000\r\n\r\n{", 5)
        self.assertErrorBody(r, 413)
        self.assertLess(time.monotonic() - t0, 2)
        r = harness.raw(self.server.port, b"POST /api/runs HTTP/1.1\r\nHost: 127.0.0.1\r\n"
                        b"Content-Type: application/json\r\nContent-Length: 99999999999999999999999\r\n\r\n{", 5)
        self.assertIn(r.status, (400, 413))
        self.assertErrorBody(r)


class TokenBeforeBody(harness.HardeningCase):
    def test_a_write_without_the_token_is_refused_before_its_body(self):
        server = harness.Server("--token", "t0k")
        try:
            with socket.create_connection(("127.0.0.1", server.port)) as s:
                s.sendall(b"POST /api/runs HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
                          b"Content-Length: 900000\r\n\r\n")
                r = harness.read_response(s, 3)  # no body byte sent: the answer comes anyway
            self.assertErrorBody(r, 401)
            self.assertEqual(r.headers.get("connection"), "close")
        finally:
            server.close()


if __name__ == "__main__":
    harness.main()
