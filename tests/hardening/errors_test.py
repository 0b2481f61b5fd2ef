#!/usr/bin/env python3
"""No request crashes the server or gets a 5xx: invalid UTF-8 anywhere, numbers
that overflow, the library's own statuses; each answer is the documented error
body. Also: a POST without Content-Length, the auth scheme, cursors, health,
log lines. Usage: errors_test.py PATH/TO/vesseltune"""
import json
import os
import socket
import sys
import time

sys.path.insert(0, os.path.dirname(__file__))
import harness  # noqa: E402

if len(sys.argv) > 1:
    harness.EXE = os.path.abspath(sys.argv.pop(1))


class HostileRequests(harness.HardeningCase):
    @classmethod
    def setUpClass(cls):
        cls.server = harness.Server("--access-log", "-")

    @classmethod
    def tearDownClass(cls):
        cls.server.close()

    def tearDown(self):
        self.assertTrue(self.server.alive(), self.server.stderr()[-2000:])

    def test_invalid_utf8_in_an_unrouted_path_of_every_method(self):
        for method in ["GET", "DELETE", "POST", "PATCH", "PUT", "OPTIONS", "HEAD"]:
            r = harness.request(self.server.port, method, b"/%FF", body=b"{}" if method in ("POST", "PATCH", "PUT") else None)
            if method == "HEAD":
                self.assertEqual(r.status, 404)
                continue
            err = self.assertErrorBody(r)
            self.assertNotIn("\ufffd\ufffd", err["message"])

    def test_invalid_utf8_in_query_keys_values_path_segments_and_bodies(self):
        port = self.server.port
        cases = [
            ("GET", b"/api/runs?%FF=1", None),
            ("GET", b"/api/runs?sort=%FF%FE", None),
            ("GET", b"/api/runs?limit=%C3%28", None),
            ("GET", b"/api/runs/%FF", None),
            ("GET", b"/api/runs/%FF.csv", None),
            ("GET", b"/api/scenarios/%FF", None),
            ("GET", b"/api/controllers/\xff\xfe", None),
            ("GET", b"/api/tunings/1/evaluations?cursor=%FF", None),
            ("POST", b"/api/runs", b'{"scenario":"\xff","controller":"pid"}'),
            ("POST", b"/api/runs", b'{"\xff":1}'),
            ("POST", b"/api/compare", b'{"scenario":"calm","controllers":["\xc3\x28"]}'),
            ("POST", b"/api/tunings", b'{"controller":"\xff"}'),
            ("PATCH", b"/api/runs/1", b'{"tags":["\xff"]}'),
        ]
        for method, path, body in cases:
            with self.subTest(path=path, body=body):
                self.assertErrorBody(harness.request(port, method, path, body=body))

    def test_numbers_that_overflow_are_client_errors(self):
        port = self.server.port
        for path, body in [
            ("/api/runs", b'{"scenario":"calm","controller":"pid","overrides":{"T":1e400}}'),
            ("/api/runs", b'{"scenario":"calm","controller":"pid","params":{"kp_1":-1e400}}'),
            ("/api/runs", b'{"scenario":"calm","controller":"pid","record_every":99999999999999999999999}'),
            ("/api/compare", b'{"scenario":"calm","controllers":["pid"],"T":1e999}'),
            ("/api/tunings", b'{"controller":"pid","scenarios":["calm"],"max_evals":1e400}'),
        ]:
            with self.subTest(body=body):
                r = harness.request(port, "POST", path, body=body)
                self.assertIn(r.status, (400, 422))
                self.assertErrorBody(r)
        for q in ["limit=1e400", "limit=99999999999999999999999", "created_after=99999999999999999999999"]:
            self.assertErrorBody(harness.request(port, "GET", "/api/runs?" + q), 400)

    def test_library_statuses_keep_their_code(self):
        port = self.server.port
        self.assertErrorBody(harness.request(port, "GET", "/api/runs?x=" + "a" * 20000), 414)
        self.assertErrorBody(harness.request(port, "GET", "/api/openapi.yaml", headers={"Range": "bytes=x-y"}), 416)
        self.assertErrorBody(harness.raw(port, b"GARBAGE\r\n\r\n"), 400)

    def test_error_answers_are_never_cut_into_ranges(self):
        # Found by fuzz_http: a refused request still had its ranges applied.
        for headers in [{"Host": "rebind.example", "Range": "bytes=0-1,2-3"}, {"Range": "bytes=0-5"}]:
            r = harness.request(self.server.port, "GET", "/api/runs/999/series", headers=headers)
            self.assertNotIn("multipart", r.headers.get("content-type", ""))
            self.assertErrorBody(r)
        r = harness.request(self.server.port, "GET", "/nothing-here.js", headers={"Range": "bytes=0-3"})
        self.assertErrorBody(r, 404)

    def test_post_without_content_length_is_answered_at_once(self):
        # As docs/api.md shows cancel: curl -X POST sends no Content-Length.
        t0 = time.monotonic()
        r = harness.raw(self.server.port, b"POST /api/tunings/999/cancel HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n", 3)
        self.assertLess(time.monotonic() - t0, 1.0)
        self.assertErrorBody(r, 404)
        # No Content-Length and no chunking: no body (RFC 9112), said at once.
        r = harness.raw(self.server.port, b"POST /api/runs HTTP/1.1\r\nHost: 127.0.0.1\r\n"
                        b"Content-Type: application/json\r\n\r\n", 3)
        self.assertEqual(self.assertErrorBody(r, 400)["code"], "malformed_json")

    def test_half_closed_post_gets_its_answer(self):
        with socket.create_connection(("127.0.0.1", self.server.port)) as s:
            s.sendall(b"POST /api/runs HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n\r\n"
                      b'{"scenario":"calm","controller":"pid","overrides":{"T":2}}')
            s.shutdown(socket.SHUT_WR)
            r = harness.read_response(s, 5)
        self.assertErrorBody(r, 400)
        before = harness.request(self.server.port, "GET", "/api/runs").json()["items"]
        self.assertEqual(before, [])  # refused writes store nothing

    def test_malformed_cursors_are_refused(self):
        for cursor in ["created~1e300~1", "-created~nan~1", "-created~inf~1", "-created~1.5~1", "x", "~~", "-created~1~-1"]:
            with self.subTest(cursor=cursor):
                err = self.assertErrorBody(harness.request(self.server.port, "GET", "/api/runs?cursor=" + cursor), 400)
                self.assertEqual(err["field"], "cursor")

    def test_health_hides_the_database_path(self):
        r = harness.request(self.server.port, "GET", "/api/health")
        self.assertEqual(r.status, 200)
        self.assertNotIn(self.server.dir.name.encode(), r.body)
        self.assertNotIn(b"api.db", r.body)
        self.assertEqual(r.json()["status"], "ok")

    def test_a_newline_in_the_path_does_not_forge_a_log_line(self):
        harness.request(self.server.port, "GET", b"/x%0A{\"forged\":1}%0D%0Ay")
        harness.request(self.server.port, "DELETE", b"/x%0A{\"forged\":2}")
        # Checked once the access log holds the second request's line.
        self.assertTrue(harness.wait_until(lambda: '"method":"DELETE"' in self.server.stderr(), harness.STATE_TIMEOUT_S),
                        self.server.stderr()[-2000:])
        for line in self.server.stderr().splitlines():
            if line.startswith("{"):
                entry = json.loads(line)
                self.assertNotIn("forged", entry)
            self.assertFalse(line.startswith('{"forged"'), line)


class TokenScheme(harness.HardeningCase):
    def test_the_auth_scheme_is_case_insensitive(self):
        server = harness.Server("--token", "s3cret")
        try:
            body = {"scenario": "calm", "controller": "pid", "overrides": {"T": 1}}
            self.assertErrorBody(harness.request(server.port, "POST", "/api/runs", body=body), 401)
            for scheme in ["Bearer", "bearer", "BEARER"]:
                r = harness.request(server.port, "POST", "/api/runs", body=body,
                                    headers={"Authorization": scheme + " s3cret"})
                self.assertEqual(r.status, 201, r.body[:200])
            self.assertErrorBody(harness.request(server.port, "POST", "/api/runs", body=body,
                                                 headers={"Authorization": "Bearer s3cre"}), 401)
        finally:
            server.close()


if __name__ == "__main__":
    harness.main()
