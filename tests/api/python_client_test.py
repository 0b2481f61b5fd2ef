#!/usr/bin/env python3
"""The generated Python client: clients/python/vesseltune_client.py must be exactly what
scripts/gen_python_client.py makes of docs/openapi.yaml (so a schema change
without a regeneration fails here), and the ```python snippet of docs/api.md,
which uses it, must run against a fresh server and print the refusal it shows.
Usage: python_client_test.py PATH/TO/vesseltune SOURCE_DIR"""
import difflib
import os
import re
import subprocess
import sys

from serve import Server


def main():
    exe, root = sys.argv[1], sys.argv[2]
    generated = subprocess.run([sys.executable, os.path.join(root, "scripts", "gen_python_client.py"),
                                os.path.join(root, "docs", "openapi.yaml"), "-"],
                               capture_output=True, text=True, check=True).stdout
    with open(os.path.join(root, "clients", "python", "vesseltune_client.py")) as f:
        committed = f.read()
    if generated != committed:
        sys.stdout.writelines(difflib.unified_diff(committed.splitlines(True), generated.splitlines(True),
                                                   "clients/python/vesseltune_client.py", "generated", n=1))
        sys.exit("clients/python/vesseltune_client.py is stale: run python3 scripts/gen_python_client.py")
    print("clients/python/vesseltune_client.py is what the generator makes of docs/openapi.yaml")

    with open(os.path.join(root, "docs", "api.md")) as f:
        snippets = re.findall(r"```python\n(.*?)```", f.read(), re.S)
    if len(snippets) != 1:
        sys.exit(f"expected one python snippet in docs/api.md, found {len(snippets)}")
    with Server(exe, "--token", "client-token") as server:
        env = dict(os.environ, VESSELTUNE_URL=server.url, VESSELTUNE_TOKEN="client-token",
                   PYTHONPATH=os.path.join(root, "clients", "python"))
        run = subprocess.run([sys.executable, "-c", snippets[0]], env=env, capture_output=True, text=True, timeout=600)
    print(run.stdout, run.stderr)
    if run.returncode != 0:
        sys.exit(f"the docs/api.md snippet exited {run.returncode}")
    for wanted in ["refused: 422 invalid_field params.kp_1", "evaluation 0 ", "best {"]:
        if wanted not in run.stdout:
            sys.exit(f"the snippet's output lacks '{wanted}'")
    print("the docs/api.md snippet ran with the generated client")


if __name__ == "__main__":
    main()
