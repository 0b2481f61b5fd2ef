#!/usr/bin/env python3
"""Cross-site writes and DNS rebinding: writes need application/json (when they
have a body), a foreign Origin is refused, only IP literals, localhost and the
names of --allowed-hosts are served as Host, and with a token the CORS
preflight is refused explicitly. Usage: origin_test.py PATH/TO/vesseltune"""
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
import harness  # noqa: E402

if len(sys.argv) > 1:
    harness.EXE = os.path.abspath(sys.argv.pop(1))

RUN = b'{"scenario":"calm","controller":"pid","overrides":{"T":1}}'


class NoToken(harness.HardeningCase):
    @classmethod
    def setUpClass(cls):
        cls.server = harness.Server("--allowed-hosts", "vessel.test,vessel2.test:9")

    @classmethod
    def tearDownClass(cls):
        cls.server.close()

    def runs(self):
        return harness.request(self.server.port, "GET", "/api/runs").json()["items"]

    def test_writes_need_json(self):
        port = self.server.port
        n = len(self.runs())
        for ctype in ["text/plain", "application/x-www-form-urlencoded", "multipart/form-data; boundary=x", None]:
            with self.subTest(ctype=ctype):
                r = harness.request(port, "POST", "/api/runs", body=RUN, headers={"Content-Type": ctype})
                self.assertErrorBody(r, 415)
        self.assertEqual(len(self.runs()), n)
        r = harness.request(port, "POST", "/api/runs", body=RUN,
                            headers={"Content-Type": "application/json; charset=utf-8"})
        self.assertEqual(r.status, 201, r.body)

    def test_foreign_origins_are_refused(self):
        port = self.server.port
        n = len(self.runs())
        for origin in ["http://evil.example", f"http://127.0.0.1:{port + 1}", "null", f"https://127.0.0.1:{port}"]:
            with self.subTest(origin=origin):
                r = harness.request(port, "POST", "/api/runs", body=RUN, headers={"Origin": origin})
                self.assertErrorBody(r, 403)
                r = harness.request(port, "DELETE", "/api/runs/1", headers={"Origin": origin})
                self.assertErrorBody(r, 403)
        self.assertEqual(len(self.runs()), n)
        r = harness.request(port, "POST", "/api/runs", body=RUN, headers={"Origin": f"http://127.0.0.1:{port}"})
        self.assertEqual(r.status, 201, r.body)

    def test_only_known_hosts_are_served(self):
        port = self.server.port
        for host in ["evil.example", f"evil.example:{port}", "rebind.example", f"vessel.test.evil:{port}", ""]:
            with self.subTest(host=host):
                self.assertErrorBody(harness.request(port, "GET", "/api/runs", headers={"Host": host}), 403)
        for host in [f"127.0.0.1:{port}", f"localhost:{port}", "localhost", f"vessel.test:{port}", "vessel2.test:9"]:
            with self.subTest(host=host):
                self.assertEqual(harness.request(port, "GET", "/api/health", headers={"Host": host}).status, 200)


class WithToken(harness.HardeningCase):
    def test_cors_preflight_is_refused_explicitly(self):
        server = harness.Server("--token", "t")
        try:
            r = harness.request(server.port, "OPTIONS", "/api/runs",
                                headers={"Origin": "http://evil.example", "Access-Control-Request-Method": "POST"})
            self.assertErrorBody(r, 403)
            self.assertNotIn("access-control-allow-origin", r.headers)
        finally:
            server.close()


if __name__ == "__main__":
    harness.main()
