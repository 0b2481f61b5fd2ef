#!/usr/bin/env python3
"""CI for docs/api_example.py: starts `vesseltune serve` on a free port with a
temp database and a token, runs the example against it, then stops the server
with SIGTERM and expects exit status 0.
Usage: run_api_example.py PATH/TO/vesseltune PATH/TO/api_example.py"""
import os
import signal
import subprocess
import sys
import tempfile

exe, example = sys.argv[1], sys.argv[2]
with tempfile.TemporaryDirectory() as tmp:
    server = subprocess.Popen(
        [exe, "serve", "--host", "127.0.0.1", "--port", "0", "--db", os.path.join(tmp, "api.db"),
         "--token", "ci-token", "--access-log", os.path.join(tmp, "access.log")],
        stdout=subprocess.PIPE, text=True)
    try:
        line = server.stdout.readline().strip()
        if not line.startswith("listening on http://"):
            sys.exit(f"server did not start: {line!r}")
        url = line[len("listening on "):]
        example_run = subprocess.run([sys.executable, example, "--url", url, "--token", "ci-token"], timeout=600)
        print(f"api_example.py exited {example_run.returncode}")
    finally:
        server.send_signal(signal.SIGTERM)
        code = server.wait(timeout=10)
    print(f"server exited {code}")
    sys.exit(example_run.returncode or code)
