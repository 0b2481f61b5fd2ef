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

    def test_services_and_volumes(self):
        self.assertEqual(set(self.c["services"]), {"server", "proxy", "nightly"})
        self.assertEqual(set(self.c["volumes"]), {"vesseltune-data", "vesseltune-backup"})

    def test_only_the_proxy_publishes_a_port(self):
        s, p = self.c["services"]["server"], self.c["services"]["proxy"]
        self.assertNotIn("ports", s)
        self.assertTrue(any(str(port).endswith(":8080") for port in p["ports"]), p["ports"])
        self.assertEqual(p["depends_on"]["server"]["condition"], "service_healthy")
        self.assertEqual(p["build"]["target"], "proxy")

    def test_server_volume_restart_healthcheck(self):
        s = self.c["services"]["server"]
        self.assertIn("vesseltune-data:/data", s["volumes"])
        self.assertIn("vesseltune-backup:/backup", s["volumes"])
        self.assertEqual(s["restart"], "unless-stopped")
        test = s["healthcheck"]["test"]
        self.assertEqual(test[0], "CMD")
        self.assertIn("health", test)
        self.assertTrue(any(t.endswith("/api/health") for t in test))
        self.assertEqual(s["build"]["dockerfile"], "docker/Dockerfile")
        self.assertEqual(s["build"]["target"], "runtime")
        self.assertEqual(s["build"]["args"]["VESSELTUNE_VERSION"], "${VESSELTUNE_VERSION}")

    def test_every_container_is_read_only_without_capabilities(self):
        for name, service in self.c["services"].items():
            self.assertIs(service.get("read_only"), True, name)
            self.assertEqual(service.get("cap_drop"), ["ALL"], name)

    def test_token_is_interpolated_so_every_compose_reads_it(self):
        # env_file with path/required needs Compose 2.24+; podman-compose 1.0.3 fails on it.
        for name in ("server", "nightly"):
            service = self.c["services"][name]
            self.assertNotIn("env_file", service)
            self.assertEqual(service["environment"]["VESSELTUNE_TOKEN"], "${VESSELTUNE_TOKEN}")
        self.assertIn("VESSELTUNE_TOKEN=", read("docker", "vesseltune.env.example"))
        self.assertIn("VESSELTUNE_HOSTS=", read("docker", "vesseltune.env.example"))
        # podman-compose 1.0.3 substitutes ${NAME:-default} only for a non-empty
        # default: ${NAME:-} stays in place, literally, even with NAME set.
        def strings(node):
            if isinstance(node, dict):
                for v in node.values():
                    yield from strings(v)
            elif isinstance(node, list):
                for v in node:
                    yield from strings(v)
            elif isinstance(node, str):
                yield node
        self.assertEqual([v for v in strings(self.c) if ":-}" in v], [])

    def test_server_answers_to_its_service_name_and_the_public_names(self):
        cmd = self.c["services"]["server"]["command"]
        self.assertEqual(cmd[0], "serve")
        self.assertEqual(cmd[cmd.index("--allowed-hosts") + 1], "server,${VESSELTUNE_HOSTS}")
        self.assertEqual(cmd[cmd.index("--db") + 1], "/data/vesseltune.db")
        for token_file in ("docker/.env", "docker/vesseltune.env"):
            ignored = subprocess.run(["git", "-C", ROOT, "check-ignore", "-q", token_file])
            self.assertEqual(ignored.returncode, 0, token_file + " must be git-ignored")

    def test_nightly_submits_over_the_api_and_waits_for_a_healthy_server(self):
        n = self.c["services"]["nightly"]
        self.assertEqual(n["depends_on"]["server"]["condition"], "service_healthy")
        self.assertEqual(n["healthcheck"]["test"], ["NONE"])  # not the server's probe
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
        self.stages = dict((m.group(1), m.group(0)) for m in
                           re.finditer(r"(?ms)^FROM \S+ AS (\w+)\n.*?(?=^FROM |\Z)", self.text))

    def test_stages_on_bookworm_runtime_last(self):
        self.assertEqual(list(self.stages), ["build", "proxy", "runtime"])  # the last is the default target
        self.assertTrue(self.stages["build"].startswith("FROM debian:bookworm AS build"))
        for name in ("proxy", "runtime"):
            self.assertTrue(self.stages[name].startswith("FROM debian:bookworm-slim AS " + name))

    def test_build_stage_runs_the_readme_scripts_and_a_smoke_check(self):
        build = self.stages["build"]
        self.assertIn("./scripts/setup", build)
        self.assertIn("./scripts/build", build)
        self.assertIn("./scripts/smoke-check", build)
        self.assertIn("cmake --install", build)
        self.assertIn("--mount=type=cache,target=/root/.ccache", build)
        self.assertIn("-DVESSELTUNE_VERSION=${VESSELTUNE_VERSION}", build)
        # The suite runs in CI, not in the image: a build without a browser cannot run it.
        self.assertNotIn("ctest", build)
        # The README's quick start and CI run the same scripts.
        readme = read("README.md")
        self.assertIn("./scripts/run", readme)
        self.assertIn("./scripts/test", readme)
        self.assertIn("./scripts/build", read("scripts", "test"))
        self.assertIn("./scripts/setup", read("scripts", "build"))
        self.assertIn("./scripts/test", read(".ci", "run"))

    def test_runtime_stage_is_small_non_root_and_healthchecked(self):
        rt = self.stages["runtime"]
        self.assertIn("COPY --from=build /opt/vesseltune /opt/vesseltune", rt)
        self.assertNotIn("build-essential", rt)
        user = re.search(r"(?m)^USER (\S+)", rt)
        self.assertIsNotNone(user)
        self.assertNotIn(user.group(1), ("root", "0"))
        self.assertRegex(rt, r"(?m)^EXPOSE 8080$")
        self.assertRegex(rt, r"HEALTHCHECK .*\n?.*vesseltune\", \"health\", \"--url\", \"http://127.0.0.1:8080/api/health\"")
        self.assertIn('"--host", "0.0.0.0"', rt)
        self.assertIn("/data/vesseltune.db", rt)

    def test_proxy_stage_is_debians_nginx_with_the_projects_config(self):
        px = self.stages["proxy"]
        self.assertRegex(px, r"apt-get install -y --no-install-recommends nginx\b")
        self.assertIn("COPY docker/proxy/nginx.conf /etc/nginx/nginx.conf", px)
        self.assertIn("COPY --from=build /opt/vesseltune/share/vesseltune/web", px)
        self.assertRegex(px, r"(?m)^USER www-data$")

    def mpi_only(self, ldd):
        """The image is built without Open MPI (VESSELTUNE_NO_MPI=1), this
        binary perhaps with it: libmpi and what only it brings in are not the
        image's (a library the binary also needs directly still counts)."""
        if "VESSELTUNE_NO_MPI=1" not in read("docker", "Dockerfile"):
            return set()
        mpi = [line.split() for line in ldd.splitlines() if line.split()[0].startswith("libmpi.so")]
        if not mpi:
            return set()
        needed = set(re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]",
                                subprocess.run(["readelf", "-d", BINARY], capture_output=True, text=True).stdout))
        closure = subprocess.run(["ldd", mpi[0][2]], capture_output=True, text=True).stdout
        return {line.split()[0] for line in closure.splitlines() if "=>" in line} - needed | {mpi[0][0]}

    @unittest.skipUnless(BINARY, "needs the built binary's path")
    def test_runtime_stage_installs_every_library_the_binary_links(self):
        rt = self.stages["runtime"]
        installed = set(re.findall(r"\b(lib[\w.+-]+|zlib1g|tzdata)\b", rt.split("apt-get install", 1)[1].split("&&", 1)[0]))
        ldd = subprocess.run(["ldd", BINARY], capture_output=True, text=True, check=True).stdout
        libs = [line.split()[0] for line in ldd.splitlines() if "=>" in line]
        self.assertTrue(libs)
        for lib in libs:
            if lib in self.mpi_only(ldd):
                continue
            owner = subprocess.run(["dpkg", "-S", "*/" + lib], capture_output=True, text=True)
            self.assertEqual(owner.returncode, 0, "no Debian package owns " + lib)
            packages = {entry.split(":")[0] for entry in owner.stdout.splitlines()}
            self.assertTrue(packages & (installed | BASE_PACKAGES),
                            "%s (package %s) is not installed in the runtime stage" % (lib, ", ".join(sorted(packages))))

    @unittest.skipUnless(BINARY, "needs the built binary's path")
    def test_runtime_stage_installs_no_library_the_binary_does_not_link(self):
        rt = self.stages["runtime"]
        installed = set(re.findall(r"\b(lib[\w.+-]+|zlib1g)\b", rt.split("apt-get install", 1)[1].split("&&", 1)[0]))
        ldd = subprocess.run(["ldd", BINARY], capture_output=True, text=True, check=True).stdout
        owners = set()
        for line in ldd.splitlines():
            if "=>" not in line:
                continue
            owner = subprocess.run(["dpkg", "-S", "*/" + line.split()[0]], capture_output=True, text=True)
            owners |= {entry.split(":")[0] for entry in owner.stdout.splitlines()}
        self.assertEqual(installed - owners, set(), "installed in the runtime stage but not linked by the binary")


if __name__ == "__main__":
    unittest.main(verbosity=2)
