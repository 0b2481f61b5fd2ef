"""The connection attacks that the connection tests and
bench/connection_attacks.py share: unfinished header blocks, silent
connections from two addresses, slow readers of a large series, and the
/api/health latency seen beside them."""
import resource
import socket
import threading
import time

import harness

HEADER_BYTES = 16 * 1024 + 512  # over the 16 KiB header block limit
SLOW_RCVBUF = 2048


def raise_file_limit(need):
    """Lets this process hold `need` sockets (the soft limit up to the hard one)."""
    soft, hard = resource.getrlimit(resource.RLIMIT_NOFILE)
    if soft < need:
        resource.setrlimit(resource.RLIMIT_NOFILE, (min(need, hard), hard))


def connect(port, source="127.0.0.1", rcvbuf=None, timeout=10):
    s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    if rcvbuf is not None:
        s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, rcvbuf)  # before connect: the window follows it
    s.settimeout(timeout)
    s.bind((source, 0))
    s.connect(("127.0.0.1", port))
    return s


def unfinished_header_blocks(port, n=16):
    """n sockets that each sent HEADER_BYTES of header lines and no blank line."""
    line = b"X-Pad: " + b"a" * 120 + b"\r\n"
    block = b"GET /api/health HTTP/1.1\r\nHost: 127.0.0.1\r\n" + line * (HEADER_BYTES // len(line) + 1)
    out = []
    for _ in range(n):
        s = connect(port)
        try:
            s.sendall(block)
        except OSError:
            pass  # already answered and closed: the answer is still read
        out.append(s)
    return out


def silent_connections(port, per_address=512, addresses=("127.0.0.1", "127.0.0.2")):
    """per_address connections from each address that send nothing, oldest first."""
    raise_file_limit(per_address * len(addresses) + 256)
    return [connect(port, source) for source in addresses for _ in range(per_address)]


def make_long_run(port, channels=15, samples=33_000):
    """A run of the calm scenario recorded every step, `samples` long: its
    series of `channels` channels is about 12 MB of JSON, under the
    heavy-download threshold (1,000,000 points x channels); returns (run id,
    the series path of those channels)."""
    h = harness.request(port, "GET", "/api/scenarios/calm").json()["h"]
    T = round((samples - 1) * h, 6)
    r = harness.request(port, "POST", "/api/runs", timeout=300,
                        body={"scenario": "calm", "controller": "pid", "overrides": {"T": T}, "record_every": 1})
    assert r.status == 201, r.body
    run_id = r.json()["id"]
    names = [c["name"] for c in harness.request(port, "GET", f"/api/runs/{run_id}/series?max_points=2")
             .json()["channels"]][:channels]
    return run_id, f"/api/runs/{run_id}/series?channels={','.join(names)}"


def slow_readers(port, path, n=16):
    """n sockets with a 2 KB receive buffer that asked for `path` and read nothing."""
    out = []
    for _ in range(n):
        s = connect(port, rcvbuf=SLOW_RCVBUF)
        s.sendall(f"GET {path} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\n\r\n".encode())
        out.append(s)
    return out


class HealthProbe:
    """GET /api/health on fresh connections, one after another, from `source`,
    until stop(); the latencies and the failures (no answer, or not 200)."""

    def __init__(self, port, source="127.0.0.1", timeout=15):
        self.port, self.source, self.timeout = port, source, timeout
        self.latencies, self.failures = [], []
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run)
        self._thread.start()

    def _run(self):
        while not self._stop.is_set():
            t0 = time.monotonic()
            try:
                with connect(self.port, self.source, timeout=self.timeout) as s:
                    s.sendall(b"GET /api/health HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n")
                    status = harness.read_response(s, self.timeout).status
                if status != 200:
                    self.failures.append(status)
            except (OSError, ValueError) as e:  # no answer, or not HTTP
                self.failures.append(repr(e))
            self.latencies.append(time.monotonic() - t0)
            self._stop.wait(0.02)

    def stop(self):
        self._stop.set()
        self._thread.join()
        return self

    def max(self):
        return max(self.latencies) if self.latencies else float("inf")


def probe_health(port, seconds, source="127.0.0.1"):
    probe = HealthProbe(port, source)
    try:
        time.sleep(seconds)
    finally:
        probe.stop()
    return probe


def close_all(sockets):
    for s in sockets:
        try:
            s.close()
        except OSError:
            pass
