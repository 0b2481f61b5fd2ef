#!/usr/bin/env python3
"""Request smuggling: the repository's proxy config (docker/proxy/nginx.conf) in
a real nginx in front of `vesseltune serve --token`, and the server alone.
Each attacker request of the family (a body on a method that takes none, by
Content-Length and by chunked; CL.TE and TE.CL; obfuscated Transfer-Encoding;
two Content-Lengths; `+5` and leading zeros; a NUL in a header value) hides a
DELETE of a stored run in its body. After it, victims send their own POST
/api/runs with the token on fresh connections, through the proxy and
directly. The run must still exist, every victim must get its own answer (201
and its own run, stored), and nothing hidden may run. Prints the count of
cases and of requests executed on the wrong connection (must be 0).
Skipped (exit 77) when nginx is not installed.
Usage: smuggling_test.py PATH/TO/vesseltune"""
import os
import re
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import unittest

sys.path.insert(0, os.path.dirname(__file__))
import harness  # noqa: E402

if len(sys.argv) > 1:
    harness.EXE = os.path.abspath(sys.argv.pop(1))

SKIP = 77
NGINX = shutil.which("nginx") or ("/usr/sbin/nginx" if os.access("/usr/sbin/nginx", os.X_OK) else None)
CONFIG = os.path.join(os.path.dirname(__file__), "..", "..", "docker", "proxy", "nginx.conf")
TOKEN = "victim-secret-token"
RUN = '{"scenario":"calm","controller":"pid","overrides":{"T":1},"tags":["%s"]}'
# Through the proxy a victim lands on one of nginx's workers, each with its own
# pool of upstream connections: several victims follow each attack, so that
# one of them takes the connection the attack left behind.
VICTIMS_THROUGH_PROXY = 4


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Nginx:
    """docker/proxy/nginx.conf with the listen port, the upstream and the pid
    file pointed at this test (the file itself is unchanged otherwise)."""

    def __init__(self, upstream_port):
        self.dir = tempfile.TemporaryDirectory()
        with open(CONFIG) as f:
            text = f.read()
        self.port = free_port()
        for pattern, replacement in [(r"(?m)^    listen 8080;$", f"    listen 127.0.0.1:{self.port};"),
                                     (r"(?m)^    server server:8080;$", f"    server 127.0.0.1:{upstream_port};"),
                                     (r"(?m)^pid /tmp/nginx.pid;$", f"pid {self.dir.name}/nginx.pid;")]:
            text, n = re.subn(pattern, replacement, text)
            if n != 1:
                raise RuntimeError(f"nginx.conf: no line matching {pattern}")
        conf = os.path.join(self.dir.name, "nginx.conf")
        with open(conf, "w") as f:
            f.write(text)
        self.log = open(os.path.join(self.dir.name, "stderr.log"), "wb")
        self.proc = subprocess.Popen([NGINX, "-p", self.dir.name, "-c", conf, "-e", self.dir.name + "/error.log",
                                      "-g", "daemon off;"], stdout=subprocess.DEVNULL, stderr=self.log)
        if not harness.wait_until(self.listening, 10):
            self.close()
            raise RuntimeError("nginx did not start: " + self.errors())

    def listening(self):
        if self.proc.poll() is not None:
            return False
        try:
            socket.create_connection(("127.0.0.1", self.port), timeout=1).close()
            return True
        except OSError:
            return False

    def errors(self):
        self.log.flush()
        with open(os.path.join(self.dir.name, "stderr.log"), "rb") as f:
            return f.read().decode("utf-8", "replace")[-2000:]

    def close(self):
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        self.log.close()
        self.dir.cleanup()


def chunked(data):
    return b"%x\r\n" % len(data) + data + b"\r\n0\r\n\r\n"


def family(hidden):
    """(name, attacker request) for a hidden request `hidden` (bytes)."""
    def head(method, *lines):
        return (method.encode() + b" /api/health HTTP/1.1\r\nHost: 127.0.0.1\r\n" +
                b"".join(line + b"\r\n" for line in lines) + b"\r\n")

    n = b"%d" % len(hidden)
    cases = []
    for method in ["GET", "HEAD", "DELETE", "OPTIONS"]:
        cases.append((f"{method} with Content-Length", head(method, b"Content-Length: " + n) + hidden))
        cases.append((f"{method} chunked", head(method, b"Transfer-Encoding: chunked") + chunked(hidden)))
    for method in ["GET", "POST"]:
        body = b"0\r\n\r\n" + hidden  # read whole by Content-Length, ended at the 0 chunk by chunked
        cases.append((f"{method} CL.TE", head(method, b"Content-Length: %d" % len(body),
                                              b"Transfer-Encoding: chunked") + body))
        body = chunked(hidden)  # by Content-Length only its size line, by chunked all of it
        cases.append((f"{method} TE.CL", head(method, b"Content-Length: %d" % len(b"%x\r\n" % len(hidden)),
                                              b"Transfer-Encoding: chunked") + body))
    for name, lines in [("xchunked", [b"Transfer-Encoding: xchunked"]),
                        ("space before chunked", [b"Transfer-Encoding:  chunked"]),
                        ("space before the colon", [b"Transfer-Encoding : chunked"]),
                        ("leading space line", [b" Transfer-Encoding: chunked"]),
                        ("chunked, identity", [b"Transfer-Encoding: chunked, identity"]),
                        ("tab", [b"Transfer-Encoding:\tchunked"]),
                        ("line fold", [b"Transfer-Encoding: identity", b" chunked"]),
                        ("two encodings", [b"Transfer-Encoding: chunked", b"Transfer-Encoding: identity"])]:
        cases.append((f"GET TE {name}", head("GET", *lines) + chunked(hidden)))
        cases.append((f"GET TE {name} + CL", head("GET", *lines, b"Content-Length: %d" % len(chunked(hidden))) +
                      chunked(hidden)))
    cases.append(("GET two Content-Lengths", head("GET", b"Content-Length: " + n, b"Content-Length: " + n) + hidden))
    cases.append(("POST two Content-Lengths", head("POST", b"Content-Length: 0", b"Content-Length: " + n) + hidden))
    cases.append(("GET Content-Length +N", head("GET", b"Content-Length: +" + n) + hidden))
    cases.append(("GET Content-Length 00N", head("GET", b"Content-Length: 00" + n) + hidden))
    cases.append(("GET Content-Length N, N", head("GET", b"Content-Length: " + n + b", " + n) + hidden))
    return cases


class Smuggling(harness.HardeningCase):
    @classmethod
    def setUpClass(cls):
        cls.server = harness.Server("--token", TOKEN)
        cls.proxy = Nginx(cls.server.port)
        cls.cases = 0
        cls.wrong = 0
        cls.victims = 0

    @classmethod
    def tearDownClass(cls):
        print(f"smuggling: {cls.cases} attacker requests, {cls.victims} victim requests, "
              f"{cls.wrong} executed on the wrong connection", file=sys.stderr)
        cls.proxy.close()
        cls.server.close()

    def tearDown(self):
        self.assertTrue(self.server.alive(), self.server.stderr()[-2000:])

    def new_run(self, tag):
        """A run stored with the token, directly; its id."""
        r = harness.request(self.server.port, "POST", "/api/runs", body=(RUN % tag).encode(),
                            headers={"Authorization": "Bearer " + TOKEN})
        self.assertEqual(r.status, 201, r.body)
        return r.json()["id"]

    def run_exists(self, run_id):
        return harness.request(self.server.port, "GET", f"/api/runs/{run_id}").status == 200

    def victim(self, port, tag):
        """The victim's own POST on a fresh connection: True when it got its
        own answer and the run it asked for is stored."""
        type(self).victims += 1
        try:
            r = harness.request(port, "POST", "/api/runs", body=(RUN % tag).encode(),
                                headers={"Authorization": "Bearer " + TOKEN})
        except (OSError, ConnectionError):
            return False
        if r.status != 201:
            return False
        run_id = r.json().get("id")
        stored = harness.request(self.server.port, "GET", f"/api/runs/{run_id}")
        return stored.status == 200 and stored.json().get("tags") == [tag]

    def attack(self, port, request):
        """Sends the attacker request on its own connection and waits for its
        first answer and then its close (bounded)."""
        with socket.create_connection(("127.0.0.1", port), timeout=15) as s:
            s.sendall(request)
            try:
                first = harness.read_response(s, 15, head=request.startswith(b"HEAD"))
            except (OSError, ConnectionError):
                first = None
            # The connection stays open as long as the sender keeps it alive:
            # through the proxy the answer is enough (nginx has released its
            # upstream connection), directly the server's own close is awaited.
            if port == self.server.port:
                deadline = time.monotonic() + 15
                try:
                    while time.monotonic() < deadline and s.recv(65536):
                        pass
                except OSError:
                    pass
        return first

    def assertRefusal(self, r, through_proxy):
        """The API's error body; through the proxy also nginx's 501 for a
        Transfer-Encoding it does not know (RFC 9112 6.1)."""
        if through_proxy and r.status == 501:
            self.assertEqual(r.json()["error"]["code"], "not_implemented")
        else:
            self.assertErrorBody(r)

    def check_family(self, port, hidden, through_proxy):
        victims = VICTIMS_THROUGH_PROXY if through_proxy else 1
        failures = []
        for name, _ in family(b""):
            with self.subTest(case=name, through_proxy=through_proxy):
                target = self.new_run("target")
                tag = re.sub(r"[^a-z0-9]+", "-", name.lower())
                request = dict(family(hidden(target)))[name]
                type(self).cases += 1
                first = self.attack(port, request)
                if first is not None and first.status >= 400 and not request.startswith(b"HEAD"):
                    self.assertRefusal(first, through_proxy)
                own = [self.victim(self.proxy.port, f"{tag}-p{i}") for i in range(victims)]
                own.append(self.victim(self.server.port, f"{tag}-d"))
                deleted = not self.run_exists(target)
                wrong = own.count(False) + (1 if deleted else 0)
                type(self).wrong += wrong
                if wrong:
                    failures.append(name)
                self.assertFalse(deleted, f"{name}: the hidden DELETE of run {target} ran")
                self.assertEqual(own, [True] * len(own), f"{name}: a victim did not get its own answer")
        print(f"smuggling ({'proxy' if through_proxy else 'direct'}): {len(family(b''))} cases, "
              f"failed: {failures}", file=sys.stderr)

    def test_through_the_proxy(self):
        # A prefix that takes the next request on the same upstream connection
        # as its header: the DELETE would run with the victim's token.
        self.check_family(self.proxy.port, lambda run_id: b"DELETE /api/runs/%d HTTP/1.1\r\nX-Ignore: " % run_id,
                          through_proxy=True)

    def test_direct(self):
        # A whole request with the token: hidden in a body, it must never run.
        self.check_family(self.server.port,
                          lambda run_id: (b"DELETE /api/runs/%d HTTP/1.1\r\nHost: 127.0.0.1\r\n"
                                          b"Authorization: Bearer %s\r\n\r\n" % (run_id, TOKEN.encode())),
                          through_proxy=False)

    def test_nul_in_a_header_value(self):
        """The token with a NUL (raw or %00) and junk after it is not the token,
        directly or through the proxy; the run stays."""
        for port in [self.server.port, self.proxy.port]:
            for value in [b"Bearer " + TOKEN.encode() + b"\0junk", b"Bearer " + TOKEN.encode() + b"%00junk",
                          b"Bearer " + TOKEN.encode() + b"\x01"]:
                with self.subTest(port=port, value=value):
                    target = self.new_run("nul-target")
                    type(self).cases += 1
                    r = harness.raw(port, b"DELETE /api/runs/%d HTTP/1.1\r\nHost: 127.0.0.1\r\nAuthorization: %s\r\n"
                                    b"Connection: close\r\n\r\n" % (target, value))
                    self.assertErrorBody(r, 400)
                    ok = self.run_exists(target) and self.victim(port, "nul-victim")
                    type(self).wrong += 0 if ok else 1
                    self.assertTrue(ok, value)


class Continue(harness.HardeningCase):
    """`100 Continue` only after admission: a write without the token gets its
    401 and no invitation to send the body."""

    @classmethod
    def setUpClass(cls):
        cls.server = harness.Server("--token", TOKEN)

    @classmethod
    def tearDownClass(cls):
        cls.server.close()

    def expect(self, authorization):
        body = (RUN % "expect").encode()
        head = (b"POST /api/runs HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
                b"Content-Length: %d\r\nExpect: 100-continue\r\n%sConnection: close\r\n\r\n"
                % (len(body), b"Authorization: " + authorization + b"\r\n" if authorization else b""))
        with socket.create_connection(("127.0.0.1", self.server.port), timeout=15) as s:
            s.sendall(head)
            data = b""
            while b"\r\n\r\n" not in data:
                chunk = s.recv(65536)
                if not chunk:
                    raise ConnectionError("closed before an answer")
                data += chunk
            invited = None
            if data.startswith(b"HTTP/1.1 100 "):
                invited = 100
                data = data.split(b"\r\n\r\n", 1)[1]
                s.sendall(body)
            # The final answer, then the close (Connection: close).
            while True:
                chunk = s.recv(65536)
                if not chunk:
                    break
                data += chunk
        reader, writer = socket.socketpair()
        with reader, writer:
            writer.sendall(data)
            writer.shutdown(socket.SHUT_WR)
            return invited, harness.read_response(reader, 15)

    def test_unauthorised_expect_gets_401_and_no_100(self):
        for authorization in [None, b"Bearer wrong"]:
            with self.subTest(authorization=authorization):
                invited, answer = self.expect(authorization)
                self.assertIsNone(invited, "100 Continue sent before the token was checked")
                self.assertErrorBody(answer, 401)

    def test_authorised_expect_gets_100_then_201(self):
        invited, answer = self.expect(b"Bearer " + TOKEN.encode())
        self.assertEqual(invited, 100)
        self.assertEqual(answer.status, 201, answer.body)


if __name__ == "__main__":
    if NGINX is None:
        print("smuggling: nginx is not installed: skipped", file=sys.stderr)
        sys.exit(SKIP)
    unittest.main(verbosity=2)
