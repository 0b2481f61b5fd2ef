#!/usr/bin/env python3
"""Runs every curl line of docs/api.md, top to bottom, against a fresh
`vesseltune serve` (localhost:8080 becomes its port, $TOKEN its token) and
expects each to answer 2xx, or one of the statuses its trailing comment names
("# 204", "# 202, or 409 once it ended"). Prints one line per command.
Usage: docs_curl_test.py PATH/TO/vesseltune PATH/TO/docs/api.md"""
import os
import re
import subprocess
import sys
import tempfile

from serve import Server

TOKEN = "docs-token"
# Every curl of the page gets a time limit (the event stream ends with its job)
# and reports its status on a line of its own after the body.
PREAMBLE = "curl() { command curl --max-time 300 -w '\\nHTTP_STATUS %{http_code}\\n' \"$@\"; }\n"


def commands(text):
    """Each curl command with its continuation lines (a trailing backslash or an open quote)."""
    lines = text.splitlines()
    out, i = [], 0
    while i < len(lines):
        if lines[i].strip().startswith("curl "):
            cmd = lines[i]
            while cmd.rstrip().endswith("\\") or cmd.count("'") % 2 == 1:
                i += 1
                cmd += "\n" + lines[i]
            out.append(cmd.strip())
        i += 1
    return out


def expected(cmd):
    last = cmd.splitlines()[-1]
    comment = last[last.index(" # ") + 3:] if " # " in last else ""
    named = {int(s) for s in re.findall(r"\b([1-5]\d\d)\b", comment)}
    return named or set(range(200, 300))


def main():
    exe, doc = sys.argv[1], sys.argv[2]
    with open(doc) as f:
        text = f.read()
    cmds = commands(text)
    curl_lines = sum(1 for line in text.splitlines() if line.strip().startswith("curl "))
    failures = []
    with Server(exe, "--token", TOKEN) as server, tempfile.TemporaryDirectory() as work:
        env = dict(os.environ, TOKEN=TOKEN)
        for cmd in cmds:
            run = subprocess.run(["bash", "-c", PREAMBLE + cmd.replace("localhost:8080", f"127.0.0.1:{server.port}")],
                                 cwd=work, env=env, capture_output=True, text=True, timeout=600)
            m = re.findall(r"HTTP_STATUS (\d+)", run.stdout)
            status = int(m[-1]) if m else 0
            ok = run.returncode == 0 and status in expected(cmd)
            print(f"{'ok  ' if ok else 'FAIL'} {status} {cmd.splitlines()[0][:110]}")
            if not ok:
                failures.append(cmd)
                print(run.stdout[-800:], run.stderr[-400:])
    print(f"docs/api.md: {len(cmds)} curl commands run ({curl_lines} lines start with curl), {len(failures)} failed")
    sys.exit(0 if not failures and len(cmds) == curl_lines and cmds else 1)


if __name__ == "__main__":
    main()
