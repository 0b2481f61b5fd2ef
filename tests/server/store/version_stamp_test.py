#!/usr/bin/env python3
"""The version stamp is taken at build time (cmake/version.cmake, run by the
target vesseltune_version at every build): in a scratch git repository it
follows each new commit and the dirty state without re-running cmake, the
header is rewritten only when the text changes (so nothing recompiles), a
given version wins, and without .git or git the project's version stands in.
The built binary answers, in its health check, the version its build wrote.

Usage: version_stamp_test.py CMAKE VERSION_CMAKE HEADER VESSELTUNE"""
import json
import os
import re
import subprocess
import sys
import tempfile
import time
import unittest
import urllib.request

CMAKE, SCRIPT, HEADER, EXE = sys.argv[1:5]


def stamp(source, output, forced="", env=None):
    subprocess.run([CMAKE, f"-DSOURCE_DIR={source}", f"-DOUTPUT={output}", "-DFALLBACK=0.1.0",
                    f"-DFORCED={forced}", "-P", SCRIPT], check=True, env=env)
    with open(output) as f:
        m = re.search(r'#define VESSELTUNE_VERSION "(.*)"', f.read())
    assert m, "the header defines VESSELTUNE_VERSION"
    return m.group(1)


def git(repo, *args):
    return subprocess.run(["git", "-C", repo, *args], check=True, capture_output=True, text=True).stdout.strip()


class VersionStamp(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.repo = os.path.join(self.dir.name, "repo")
        self.header = os.path.join(self.dir.name, "out", "vesseltune_version.h")
        os.makedirs(self.repo)
        git(self.repo, "init", "-q")
        git(self.repo, "config", "user.email", "t@example.com")
        git(self.repo, "config", "user.name", "t")
        self.commit("one")

    def tearDown(self):
        self.dir.cleanup()

    def commit(self, text):
        with open(os.path.join(self.repo, "file.txt"), "w") as f:
            f.write(text)
        git(self.repo, "add", "file.txt")
        git(self.repo, "commit", "-qm", text)

    def test_follows_every_commit_and_rewrites_only_on_change(self):
        first = stamp(self.repo, self.header)
        self.assertEqual(first, git(self.repo, "describe", "--always", "--dirty", "--tags"))
        written = os.stat(self.header).st_mtime_ns
        time.sleep(0.05)
        self.assertEqual(stamp(self.repo, self.header), first)
        self.assertEqual(os.stat(self.header).st_mtime_ns, written, "an unchanged version leaves the header alone")

        self.commit("two")  # a new commit, no configure step in between
        second = stamp(self.repo, self.header)
        self.assertNotEqual(second, first)
        self.assertEqual(second, git(self.repo, "describe", "--always", "--dirty", "--tags"))

        git(self.repo, "tag", "v9.1")
        self.assertEqual(stamp(self.repo, self.header), "v9.1")
        with open(os.path.join(self.repo, "file.txt"), "a") as f:
            f.write("edit")
        self.assertEqual(stamp(self.repo, self.header), "v9.1-dirty")

    def test_a_given_version_wins_and_no_git_falls_back(self):
        self.assertEqual(stamp(self.repo, self.header, forced="1.2.3-image"), "1.2.3-image")
        bare = os.path.join(self.dir.name, "no-git")
        os.makedirs(bare)
        env = dict(os.environ, GIT_CEILING_DIRECTORIES=self.dir.name)  # no repository above the folder either
        self.assertEqual(stamp(bare, self.header, env=env), "0.1.0")
        self.assertEqual(stamp(bare, self.header, forced="v2", env=env), "v2")

    def test_the_binary_answers_what_its_build_wrote(self):
        with open(HEADER) as f:
            built = re.search(r'#define VESSELTUNE_VERSION "(.*)"', f.read()).group(1)
        proc = subprocess.Popen([EXE, "serve", "--port", "0", "--db", os.path.join(self.dir.name, "v.db"),
                                 "--access-log", "off"], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
        try:
            line = proc.stdout.readline().decode()
            port = int(re.search(r"listening on http://[^:]+:(\d+)", line).group(1))
            with urllib.request.urlopen(f"http://127.0.0.1:{port}/api/health", timeout=10) as r:
                self.assertEqual(json.load(r)["version"], built.replace('\\"', '"'))
        finally:
            proc.terminate()
            proc.wait(10)
            proc.stdout.close()


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
