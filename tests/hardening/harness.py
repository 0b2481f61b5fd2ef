"""What the hardening tests share: a `vesseltune serve` child process on a free
loopback port, raw-socket requests (so that the bytes sent are exactly the
hostile ones), the documented error body check, and the server's memory
(VmRSS and its peak VmHWM from /proc)."""
import json
import os
import re
import socket
import subprocess
import sys
import tempfile
import threading
import time
import unittest

EXE = os.environ.get("VESSELTUNE_EXE", "build/server/vesseltune")
# An AddressSanitizer build (set by tests/hardening/CMakeLists.txt): memory
# bounds are not asserted there, since its quarantine and shadow memory dominate.
SANITIZED = os.environ.get("VESSELTUNE_SANITIZED") == "1"
ERROR_CODES = {
    400: {"malformed_json", "bad_request"}, 401: {"unauthorized"}, 403: {"forbidden"}, 404: {"not_found"},
    405: {"method_not_allowed"}, 408: {"request_timeout"}, 409: {"conflict"}, 411: {"length_required"},
    413: {"payload_too_large"}, 414: {"uri_too_long"}, 415: {"unsupported_media_type"},
    416: {"range_not_satisfiable"}, 422: {"invalid_field"}, 431: {"header_too_large"},
    # The one 500 a test may expect: a damaged database file (never bad input).
    500: {"database_corrupt"}, 503: {"unavailable"},
}


class Server:
    """`vesseltune serve --port 0` on a fresh database; stops on close()."""

    def __init__(self, *extra, db=None):
        self.dir = tempfile.TemporaryDirectory()
        self.db = db or os.path.join(self.dir.name, "api.db")
        self.log_path = os.path.join(self.dir.name, "serve.log")
        self.log = open(self.log_path, "wb")
        self.proc = subprocess.Popen([EXE, "serve", "--port", "0", "--db", self.db, *extra],
                                     stdout=subprocess.PIPE, stderr=self.log)
        line = self.proc.stdout.readline().decode()
        m = re.search(r"listening on http://[^:]+:(\d+)", line)
        if not m:
            self.close()
            raise RuntimeError("server did not start: " + line + self.stderr())
        self.port = int(m.group(1))
        self.host = f"127.0.0.1:{self.port}"

    def pid(self):
        return self.proc.pid

    def memory_kb(self, key):
        with open(f"/proc/{self.proc.pid}/status") as f:
            for line in f:
                if line.startswith(key + ":"):
                    return int(line.split()[1])
        raise RuntimeError(key + " not in /proc status")

    def alive(self):
        return self.proc.poll() is None

    def stderr(self):
        self.log.flush()
        with open(self.log_path, "rb") as f:
            return f.read().decode("utf-8", "replace")

    def close(self, sig=None):
        if self.proc.poll() is None:
            if sig is None:
                self.proc.terminate()
            else:
                self.proc.send_signal(sig)
            try:
                self.proc.wait(10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        self.proc.stdout.close()
        self.log.close()
        self.dir.cleanup()


class Response:
    def __init__(self, status, headers, body):
        self.status, self.headers, self.body = status, headers, body

    def json(self):
        return json.loads(self.body)


def read_response(sock, timeout=10.0, head=False):
    """One HTTP/1.1 response from `sock` (Content-Length, chunked or until close)."""
    sock.settimeout(timeout)
    data = b""
    while b"\r\n\r\n" not in data:
        chunk = sock.recv(65536)
        if not chunk:
            raise ConnectionError("closed before a response: %r" % data[:200])
        data += chunk
    head_bytes, rest = data.split(b"\r\n\r\n", 1)
    lines = head_bytes.decode("latin-1").split("\r\n")
    status = int(lines[0].split()[1])
    headers = {}
    for line in lines[1:]:
        k, _, v = line.partition(":")
        headers[k.strip().lower()] = v.strip()
    if head:
        return Response(status, headers, b"")
    if "content-length" in headers:
        n = int(headers["content-length"])
        while len(rest) < n:
            chunk = sock.recv(65536)
            if not chunk:
                break
            rest += chunk
        return Response(status, headers, rest[:n])
    if headers.get("transfer-encoding") == "chunked":
        body = b""
        while True:
            while b"\r\n" not in rest:
                rest += sock.recv(65536)
            size_line, rest = rest.split(b"\r\n", 1)
            size = int(size_line.split(b";")[0], 16)
            while len(rest) < size + 2:
                rest += sock.recv(65536)
            body += rest[:size]
            rest = rest[size + 2:]
            if size == 0:
                return Response(status, headers, body)
    while True:
        chunk = sock.recv(65536)
        if not chunk:
            return Response(status, headers, rest)
        rest += chunk


def raw(port, request, timeout=10.0):
    """Sends `request` (bytes, sent as they are) on a new connection; returns the response."""
    with socket.create_connection(("127.0.0.1", port), timeout=timeout) as s:
        s.sendall(request)
        return read_response(s, timeout)


def request(port, method, path, body=None, headers=None, timeout=30.0):
    """A well-formed request; `path` may hold any bytes."""
    if isinstance(path, str):
        path = path.encode()
    h = {"Host": f"127.0.0.1:{port}", "Connection": "close"}
    if body is not None:
        if not isinstance(body, (bytes, bytearray)):
            body = json.dumps(body).encode()
        h["Content-Type"] = "application/json"
        h["Content-Length"] = str(len(body))
    h.update(headers or {})
    head = method.encode() + b" " + path + b" HTTP/1.1\r\n"
    for k, v in h.items():
        if v is not None:
            head += k.encode() + b": " + (v if isinstance(v, bytes) else v.encode()) + b"\r\n"
    return raw(port, head + b"\r\n" + (body or b""), timeout)


class HardeningCase(unittest.TestCase):
    def assertErrorBody(self, r, status=None):
        """The documented error body: {"error":{"code","message","field"}} with
        the code of its status, valid UTF-8."""
        if status is not None:
            self.assertEqual(r.status, status, r.body[:300])
        self.assertGreaterEqual(r.status, 400)
        if status not in (500, 503):  # a limit reached or a damaged file: the 5xx a test may ask for
            self.assertLess(r.status, 500, r.body[:300])
        self.assertTrue(r.headers.get("content-type", "").startswith("application/json"), r.headers)
        body = json.loads(r.body.decode("utf-8"))  # strict: invalid UTF-8 raises
        err = body["error"]
        self.assertEqual(set(err), {"code", "message", "field"})
        self.assertIn(err["code"], ERROR_CODES[r.status], body)
        self.assertIsInstance(err["message"], str)
        return err


class PeakMemoryCase(HardeningCase):
    """A case on one server (self.server) whose peak memory per test (VmHWM,
    reset through /proc/PID/clear_refs) must rise less than LIMIT_MB above its
    start; under a sanitizer only printed (ASan's quarantine dominates)."""

    LIMIT_MB = 100

    def setUp(self):
        with open(f"/proc/{self.server.pid()}/clear_refs", "w") as f:
            f.write("5")  # resets VmHWM to the current RSS
        self.base_kb = self.server.memory_kb("VmRSS")

    def tearDown(self):
        self.assertTrue(self.server.alive(), self.server.stderr()[-2000:])

    def assertPeakBounded(self):
        rise_mb = (self.server.memory_kb("VmHWM") - self.base_kb) / 1024
        print(f"{self.id()}: peak {rise_mb:.1f} MB above the start", file=sys.stderr)
        if not SANITIZED:
            self.assertLess(rise_mb, self.LIMIT_MB)


def parallel(n, fn):
    """Runs fn(i) on n threads; returns their results (exceptions re-raised)."""
    out = [None] * n
    errors = []

    def body(i):
        try:
            out[i] = fn(i)
        except Exception as e:  # noqa: BLE001 - collected and re-raised
            errors.append(e)

    threads = [threading.Thread(target=body, args=(i,)) for i in range(n)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    if errors:
        raise errors[0]
    return out


def percentile(values, p):
    v = sorted(values)
    return v[min(len(v) - 1, int(round(p / 100.0 * (len(v) - 1))))]


def wait_until(pred, timeout):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if pred():
            return True
        time.sleep(0.02)
    return pred()


def metric(port, name):
    """The value of the unlabelled sample `name` in the server's GET /metrics."""
    r = request(port, "GET", "/metrics")
    assert r.status == 200, r.body[:300]
    for line in r.body.decode().splitlines():
        if line.startswith(name + " "):
            return float(line.split()[1])
    raise AssertionError(name + " not in /metrics")


# How long a test waits for the server to reach a state it needs (a slot given
# back, a job's status): generous, since a sanitizer build is many times slower.
STATE_TIMEOUT_S = 120


def wait_for_status(port, path, status, timeout=STATE_TIMEOUT_S):
    """GETs `path` until the answer has `status` or `timeout` passed; returns the last answer."""
    deadline = time.monotonic() + timeout
    while True:
        r = request(port, "GET", path)
        if r.status == status or time.monotonic() > deadline:
            return r
        time.sleep(0.02)


def wait_for_metric(port, name, value, timeout=STATE_TIMEOUT_S):
    """Waits until the gauge `name` reads `value`; true if it did within `timeout`."""
    return wait_until(lambda: metric(port, name) == value, timeout)


class Download:
    """A response body counted as it arrives, not kept: its size, newlines,
    first and last bytes (for bodies of hundreds of MB)."""

    def __init__(self, status, headers):
        self.status, self.headers = status, headers
        self.size, self.lines, self.head, self.tail = 0, 0, b"", b""

    def add(self, data):
        self.size += len(data)
        self.lines += data.count(b"\n")
        if len(self.head) < 256:
            self.head += data[:256 - len(self.head)]
        self.tail = (self.tail + data)[-256:]


def start_download(port, path, headers=None):
    """Sends GET `path` and reads the response head only; returns (socket, file, status, headers)."""
    s = socket.create_connection(("127.0.0.1", port), timeout=60)
    extra = "".join(f"{k}: {v}\r\n" for k, v in (headers or {}).items())
    s.sendall(f"GET {path} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nConnection: close\r\n{extra}\r\n".encode())
    f = s.makefile("rb")
    status = int(f.readline().split()[1])
    headers = {}
    while True:
        line = f.readline().decode("latin-1").strip()
        if not line:
            break
        k, _, v = line.partition(":")
        headers[k.strip().lower()] = v.strip()
    return s, f, status, headers


def finish_download(s, f, status, headers):
    """Reads the rest of a response started by start_download (chunked or sized)."""
    d = Download(status, headers)
    try:
        if headers.get("transfer-encoding") == "chunked":
            while True:
                size = int(f.readline().split(b";")[0], 16)
                if size == 0:
                    f.readline()
                    break
                left = size
                while left:
                    data = f.read(min(left, 1 << 20))
                    if not data:
                        raise ConnectionError("the body was cut short")
                    d.add(data)
                    left -= len(data)
                f.readline()
        else:
            left = int(headers.get("content-length", "0"))
            while left:
                data = f.read(min(left, 1 << 20))
                if not data:
                    raise ConnectionError("the body was cut short")
                d.add(data)
                left -= len(data)
    finally:
        f.close()
        s.close()
    return d


def download(port, path, headers=None):
    return finish_download(*start_download(port, path, headers))


# The exit status ctest reads as "skipped" (SKIP_RETURN_CODE in CMakeLists.txt).
SKIPPED_EXIT = 77


def main():
    """unittest.main for a suite: exits 1 on a failure, SKIPPED_EXIT when every
    test of the run was skipped (so ctest shows the suite as skipped, not passed),
    0 otherwise."""
    result = unittest.main(exit=False).result
    if not result.wasSuccessful():
        sys.exit(1)
    sys.exit(SKIPPED_EXIT if result.testsRun and len(result.skipped) == result.testsRun else 0)
