"""A `vesseltune serve` child on a free loopback port with a fresh database
in a temp folder, for the contract tests written in Python."""
import json
import os
import re
import signal
import subprocess
import tempfile
import urllib.request


class Server:
    def __init__(self, exe, *extra):
        self.dir = tempfile.TemporaryDirectory()
        self.proc = subprocess.Popen([exe, "serve", "--host", "127.0.0.1", "--port", "0", "--access-log", "off",
                                      "--db", os.path.join(self.dir.name, "api.db"), *extra],
                                     stdout=subprocess.PIPE, text=True)
        line = self.proc.stdout.readline()
        m = re.search(r"listening on (http://[^:]+:(\d+))", line)
        if not m:
            self.close()
            raise RuntimeError("the server did not start: " + line)
        self.url, self.port = m.group(1), int(m.group(2))

    def get(self, path):
        with urllib.request.urlopen(self.url + path, timeout=60) as res:
            return res.read().decode()

    def post(self, path, body, token=None):
        req = urllib.request.Request(self.url + path, data=json.dumps(body).encode(), method="POST")
        req.add_header("Content-Type", "application/json")
        if token:
            req.add_header("Authorization", "Bearer " + token)
        with urllib.request.urlopen(req, timeout=120) as res:
            return json.loads(res.read())

    def close(self):
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            self.proc.wait(timeout=20)
        self.dir.cleanup()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
