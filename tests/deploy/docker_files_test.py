#!/usr/bin/env python3
"""Checks docker/compose.yaml and docker/Dockerfile without a Docker engine:
the compose file parses and names the services, volume, ports and
healthchecks expected, and the Dockerfile's build stage runs the README's
scripts (so the image's build steps cannot drift from CI's).
Usage: docker_files_test.py REPO_ROOT"""
import json
import os
import re
import subprocess
import sys
import unittest

import yaml

ROOT = sys.argv.pop(1) if len(sys.argv) > 1 else "."
BINARY = sys.argv.pop(1) if len(sys.argv) > 1 else None
# Packages every Debian image has (Essential or required by the base system).
BASE_PACKAGES = {"libc6", "libgcc-s1"}


def read(*parts):
    with open(os.path.join(ROOT, *parts)) as f:
        return f.read()


class Compose(unittest.TestCase):
    def setUp(self):
        self.c = yaml.safe_load(read("docker", "compose.yaml"))

    def test_services_and_volume(self):
        self.assertEqual(set(self.c["services"]), {"server", "nightly"})
        self.assertIn("vesseltune-data", self.c["volumes"])

    def test_server_port_volume_restart_healthcheck(self):
        s = self.c["services"]["server"]
        self.assertTrue(any(str(p).endswith(":8080") for p in s["ports"]), s["ports"])
        self.assertIn("vesseltune-data:/data", s["volumes"])
        self.assertEqual(s["restart"], "unless-stopped")
        test = s["healthcheck"]["test"]
        self.assertEqual(test[0], "CMD")
        self.assertIn("health", test)
        self.assertTrue(any("/api/health" in t for t in test))
        self.assertEqual(s["build"]["dockerfile"], "docker/Dockerfile")

    def test_token_comes_from_an_env_file(self):
        for name in ("server", "nightly"):
            files = self.c["services"][name]["env_file"]
            self.assertEqual(files[0]["path"], "vesseltune.env")
        self.assertIn("VESSELTUNE_TOKEN=", read("docker", "vesseltune.env.example"))

    def test_nightly_submits_over_the_api_and_waits_for_a_healthy_server(self):
        n = self.c["services"]["nightly"]
        self.assertEqual(n["depends_on"]["server"]["condition"], "service_healthy")
        ep = n["entrypoint"]
        self.assertIn("nightly", ep)
        self.assertEqual(ep[ep.index("--server") + 1], "http://server:8080")
        spec_path = ep[ep.index("--spec") + 1]
        self.assertTrue(spec_path.startswith("/nightly/"))
        self.assertIn("./nightly:/nightly:ro", n["volumes"])
        self.assertIn("NIGHTLY_AT", n["environment"])
        self.assertNotIn("vesseltune-data:/data", n.get("volumes", []))  # only the server writes the database
        spec = json.loads(read("docker", "nightly", os.path.basename(spec_path)))
        self.assertEqual(spec["controller"], "tlc")
        self.assertEqual(set(spec["scenarios"]), {"paper-case1", "paper-case2"})


class Dockerfile(unittest.TestCase):
    def setUp(self):
        self.text = read("docker", "Dockerfile")
        self.stages = re.split(r"(?m)^FROM ", self.text)[1:]

    def test_two_stages_on_bookworm(self):
        self.assertEqual(len(self.stages), 2)
        self.assertTrue(self.stages[0].startswith("debian:bookworm AS build"))
        self.assertTrue(self.stages[1].startswith("debian:bookworm"))

    def test_build_stage_runs_the_readme_scripts_and_the_unit_tests(self):
        build = self.stages[0]
        self.assertIn("./scripts/setup", build)
        self.assertIn("./scripts/build", build)
        self.assertIn("ctest", build)
        self.assertIn("cmake --install", build)
        # The README's quick start and CI run the same scripts.
        readme = read("README.md")
        self.assertIn("./scripts/run", readme)
        self.assertIn("./scripts/test", readme)
        self.assertIn("./scripts/build", read("scripts", "test"))
        self.assertIn("./scripts/setup", read("scripts", "build"))
        self.assertIn("./scripts/test", read(".ci", "run"))

    def test_runtime_stage_is_small_non_root_and_healthchecked(self):
        rt = self.stages[1]
        self.assertIn("COPY --from=build /opt/vesseltune /opt/vesseltune", rt)
        self.assertNotIn("build-essential", rt)
        user = re.search(r"(?m)^USER (\S+)", rt)
        self.assertIsNotNone(user)
        self.assertNotIn(user.group(1), ("root", "0"))
        self.assertRegex(rt, r"(?m)^EXPOSE 8080$")
        self.assertRegex(rt, r"HEALTHCHECK .*\n?.*vesseltune\", \"health\"")
        self.assertIn('"--host", "0.0.0.0"', rt)
        self.assertIn("/data/vesseltune.db", rt)


    @unittest.skipUnless(BINARY, "needs the built binary's path")
    def test_runtime_stage_installs_every_library_the_binary_links(self):
        rt = self.stages[1]
        installed = set(re.findall(r"\b(lib[\w.+-]+|zlib1g|tzdata)\b", rt.split("apt-get install", 1)[1].split("&&", 1)[0]))
        ldd = subprocess.run(["ldd", BINARY], capture_output=True, text=True, check=True).stdout
        libs = [line.split()[0] for line in ldd.splitlines() if "=>" in line]
        self.assertTrue(libs)
        for lib in libs:
            owner = subprocess.run(["dpkg", "-S", "*/" + lib], capture_output=True, text=True)
            self.assertEqual(owner.returncode, 0, "no Debian package owns " + lib)
            packages = {entry.split(":")[0] for entry in owner.stdout.splitlines()}
            self.assertTrue(packages & (installed | BASE_PACKAGES),
                            "%s (package %s) is not installed in the runtime stage" % (lib, ", ".join(sorted(packages))))


if __name__ == "__main__":
    unittest.main(verbosity=2)
