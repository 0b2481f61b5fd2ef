"""`vesseltune serve` on a free loopback port with its own database, for the
CLI tests that compare a command with the API or run it against a server."""
import json
import re
import subprocess
import time
import urllib.error
import urllib.request


class Server:
    """`vesseltune serve` on a free loopback port with its own database."""

    def __init__(self, exe, db):
        self.proc = subprocess.Popen([exe, "serve", "--host", "127.0.0.1", "--port", "0", "--db", db,
                                      "--access-log", "off"],
                                     stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
        line = self.proc.stdout.readline()
        m = re.search(r"http://127\.0\.0\.1:\d+", line)
        if not m:
            self.proc.kill()
            raise RuntimeError("server did not start: %r" % line)
        self.url = m.group(0)

    def get(self, path):
        with urllib.request.urlopen(self.url + path, timeout=30) as r:
            return json.loads(r.read())

    def wait_for(self, path, pred, timeout=600):
        """GET `path` until pred(answer) holds; returns the last answer. The
        deadline is generous (a sanitizer build is many times slower): the
        caller asserts the state it needs on what comes back."""
        deadline = time.monotonic() + timeout
        while True:
            answer = self.get(path)
            if pred(answer) or time.monotonic() > deadline:
                return answer
            time.sleep(0.05)

    def post(self, path, body):
        req = urllib.request.Request(self.url + path, data=json.dumps(body).encode(), method="POST",
                                     headers={"Content-Type": "application/json"})
        try:
            with urllib.request.urlopen(req, timeout=30) as r:
                return r.status, json.loads(r.read())
        except urllib.error.HTTPError as e:
            return e.code, json.loads(e.read())

    def stop(self):
        self.proc.terminate()
        self.proc.wait(timeout=10)
        self.proc.stdout.close()
