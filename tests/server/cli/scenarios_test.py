#!/usr/bin/env python3
"""Scenarios as a user meets them: the served JSON Schema accepts every
docs/scenarios.md example and every built-in, and rejects bad scenarios with
the same field as the server; every ```json block of docs/scenarios.md is
posted to POST /api/scenarios over a socket and run by name; the field tables
of the doc say what the schema says; `vesseltune scenarios add|show|delete`
and --scenario NAME / FILE.json on a database.
Usage: scenarios_test.py PATH/TO/vesseltune PATH/TO/docs/scenarios.md"""
import copy
import json
import os
import re
import subprocess
import sys
import tempfile
import unittest
import urllib.error
import urllib.request

import jsonschema

from serve_helper import Server

DOC = os.path.abspath(sys.argv.pop(2) if len(sys.argv) > 2 else "docs/scenarios.md")
EXE = os.path.abspath(sys.argv.pop(1) if len(sys.argv) > 1 else "build/server/vesseltune")


def run(*args):
    env = dict(os.environ)
    env.pop("VESSELTUNE_DB", None)
    return subprocess.run([EXE, *args], capture_output=True, text=True, timeout=120, env=env)


def doc_examples():
    """The JSON of every ```json block of the doc, in order."""
    with open(DOC, encoding="utf-8") as f:
        text = f.read()
    return [json.loads(block) for block in re.findall(r"```json\n(.*?)```", text, re.S)]


def request(url, method, body=None):
    data = None if body is None else json.dumps(body).encode()
    req = urllib.request.Request(url, data=data, method=method, headers={"Content-Type": "application/json"})
    try:
        with urllib.request.urlopen(req, timeout=60) as r:
            raw = r.read()
            return r.status, json.loads(raw) if raw else None
    except urllib.error.HTTPError as e:
        return e.code, json.loads(e.read())


def as_field(path):
    """A jsonschema path as the server writes fields: scenario.reference.waypoints[3].x"""
    out = "scenario"
    for p in path:
        out += "[%d]" % p if isinstance(p, int) else "." + p
    return out


def schema_fields(validator, instance):
    """Every field a schema error points at (required and unknown keys included), leaves of anyOf/oneOf too."""
    fields = set()

    def walk(errors):
        for e in errors:
            if e.context:
                walk(e.context)
            path = list(e.absolute_path)
            if e.validator == "required":
                fields.add(as_field(path + [re.match(r"'([^']*)'", e.message).group(1)]))
            elif e.validator == "additionalProperties":
                for key in re.findall(r"'([^']*)'", e.message.split("(")[-1]):
                    fields.add(as_field(path + [key]))
            else:
                fields.add(as_field(path))

    walk(validator.iter_errors(instance))
    return fields


def builtin_body(item):
    """A listed scenario without the listing's own keys."""
    return {k: v for k, v in item.items() if k not in ("builtin", "created_at", "updated_at")}


class Scenarios(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory()
        cls.server = Server(EXE, os.path.join(cls.dir.name, "server.db"))
        with urllib.request.urlopen(cls.server.url + "/api/schemas/scenario.json", timeout=30) as r:
            assert r.headers["Content-Type"].startswith("application/schema+json")
            cls.schema = json.loads(r.read())
        jsonschema.Draft202012Validator.check_schema(cls.schema)
        cls.validator = jsonschema.Draft202012Validator(cls.schema)

    @classmethod
    def tearDownClass(cls):
        cls.server.stop()
        cls.dir.cleanup()

    def test_every_builtin_and_doc_example_validates(self):
        builtins = self.server.get("/api/scenarios")["items"]
        self.assertGreaterEqual(len(builtins), 7)
        for item in builtins:
            self.assertEqual(schema_fields(self.validator, builtin_body(item)), set(), item["name"])
        examples = doc_examples()
        self.assertGreaterEqual(len(examples), 12)
        for body in examples:
            self.assertEqual(schema_fields(self.validator, body), set(), body["name"])

    def test_doc_examples_are_accepted_and_run(self):
        kinds = set()
        for body in doc_examples():
            status, created = request(self.server.url + "/api/scenarios", "POST", body)
            self.assertEqual(status, 201, (body["name"], created))
            self.assertEqual(created["name"], body["name"])
            kinds.add(created["reference"]["kind"])
            status, run_ = request(self.server.url + "/api/runs", "POST",
                                   {"scenario": body["name"], "controller": "pid"})
            self.assertEqual(status, 201, (body["name"], run_))
            self.assertEqual(run_["scenario"], body["name"])
            self.assertEqual(run_["status"], "done", body["name"])
        self.assertEqual(kinds, {"circle", "line", "point", "lemniscate", "waypoints", "lawnmower", "table"})

    def bad_scenarios(self):
        """(body, the field both the schema and the server must name)."""
        calm = builtin_body(self.server.get("/api/scenarios/calm"))
        calm["name"] = "bad"
        way = builtin_body(self.server.get("/api/scenarios/supply-waypoints"))
        way["name"] = "bad-way"
        cases = []

        def case(base, field, change):
            body = copy.deepcopy(base)
            change(body)
            cases.append((body, field))

        case(calm, "scenario.vessel.m11", lambda b: b["vessel"].update(m11=-1))
        case(calm, "scenario.vessel.m11", lambda b: b["vessel"].pop("m11"))
        case(calm, "scenario.vessel.m99", lambda b: b["vessel"].update(m99=1))
        case(calm, "scenario.h", lambda b: b.update(h=5))
        case(calm, "scenario.T", lambda b: b.pop("T"))
        case(calm, "scenario.tau_max[1]", lambda b: b["tau_max"].__setitem__(1, -3))
        case(calm, "scenario.theta", lambda b: b.update(theta=[1, 2]))
        case(calm, "scenario.reference.rate", lambda b: b["reference"].pop("rate"))
        case(calm, "scenario.reference.kind", lambda b: b["reference"].update(kind="spiral"))
        case(way, "scenario.reference.waypoints[3].x", lambda b: b["reference"]["waypoints"][3].update(x="far"))
        case(way, "scenario.reference.speed", lambda b: b["reference"].update(speed=0))
        case(way, "scenario.disturbance.gauss_markov.seed", lambda b: b["disturbance"]["gauss_markov"].update(seed=1.5))
        case(way, "scenario.disturbance.waves.gamma", lambda b: b["disturbance"]["waves"].update(gamma=20))
        case(way, "scenario.disturbance.current.speed", lambda b: b["disturbance"]["current"].update(speed=-1))
        case(calm, "scenario.disturbance.axes", lambda b: b["disturbance"].update(axes=[]))
        case(calm, "scenario.name", lambda b: b.pop("name"))
        case({"base": "calm", "name": "patch"}, "scenario.vessel.d33q", lambda b: b.update(vessel={"d33q": -1}))
        case({"base": "calm", "name": "patch"}, "scenario.controller_vessel.m22",
             lambda b: b.update(controller_vessel={"m22": "heavy"}))
        case({"base": "calm", "name": "patch"}, "scenario.settle_time", lambda b: b.update(settle_time=-1))
        return cases

    def test_bad_scenarios_are_refused_by_schema_and_server_with_the_same_field(self):
        for body, field in self.bad_scenarios():
            self.assertIn(field, schema_fields(self.validator, body), body)
            status, err = request(self.server.url + "/api/scenarios", "POST", body)
            self.assertEqual(status, 422, (field, err))
            self.assertEqual(err["error"]["field"], field, body)
            # The same scenario inline in a run is refused with the same field.
            status, err = request(self.server.url + "/api/runs", "POST", {"scenario": body, "controller": "pid"})
            self.assertEqual((status, err["error"]["field"]), (422, field), body)

    def test_doc_tables_state_the_schemas_units_defaults_and_bounds(self):
        with open(DOC, encoding="utf-8") as f:
            text = f.read()
        rows = {}
        for m in re.finditer(r"^\| `([A-Za-z0-9_.\[\]()]+)` \|(.*)\|$", text, re.M):
            rows[m.group(1)] = [c.strip() for c in m.group(2).split("|")]
        defs = self.schema["$defs"]
        objects = {"": self.schema["properties"], "vessel.": defs["vessel"]["properties"],
                   "disturbance.gauss_markov.": defs["gauss_markov"]["properties"],
                   "disturbance.waves.": defs["waves"]["properties"],
                   "disturbance.current.": defs["current"]["properties"],
                   "disturbance.axes[].harmonics[].": defs["harmonic"]["properties"],
                   "disturbance.axes[].": defs["axis"]["properties"],
                   "reference.waypoints[].": defs["waypoint"]["properties"],
                   "reference.table[].": defs["table_row"]["properties"]}
        for branch in defs["reference"]["oneOf"]:
            objects["reference(%s)." % branch["properties"]["kind"]["const"]] = branch["properties"]
        checked = 0
        for prefix, props in objects.items():
            for key, prop in props.items():
                if "minimum" not in prop and "exclusiveMinimum" not in prop and "items" not in prop:
                    continue
                item = prop.get("items", prop)
                if "minimum" not in item and "exclusiveMinimum" not in item:
                    continue
                name = re.sub(r"\(.*?\)", "", prefix) + key  # reference(line).speed -> reference.speed
                row = rows.get(prefix + key) or rows.get(name)
                self.assertIsNotNone(row, "no row for %s%s in docs/scenarios.md" % (prefix, key))
                unit, default, bounds = row[0], row[1], row[2]
                self.assertEqual(unit, "`%s`" % prop["x-unit"] if "x-unit" in prop else "", prefix + key)
                want = json.dumps(prop["default"]) if "default" in prop else "required"
                self.assertEqual(default, want, prefix + key)
                lo = item.get("minimum", item.get("exclusiveMinimum"))
                self.assertEqual(bounds, "%s%g, %g]" % ("(" if "exclusiveMinimum" in item else "[", lo, item["maximum"]),
                                 prefix + key)
                checked += 1
        self.assertGreater(checked, 50)


class ScenariosCli(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.db = os.path.join(self.dir.name, "cli.db")
        self.file = os.path.join(self.dir.name, "boat.json")
        with open(self.file, "w") as f:
            json.dump(doc_examples()[0], f)

    def tearDown(self):
        self.dir.cleanup()

    def test_add_show_list_use_delete(self):
        p = run("scenarios", "add", self.file, "--name", "cli-boat", "--db", self.db, "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual(json.loads(p.stdout)["name"], "cli-boat")
        p = run("scenarios", "add", self.file, "--name", "cli-boat", "--db", self.db, "--json")
        self.assertNotEqual(p.returncode, 0)
        self.assertEqual(json.loads(p.stderr)["error"]["code"], "conflict")
        p = run("scenarios", "show", "cli-boat", "--db", self.db, "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        shown = json.loads(p.stdout)
        self.assertEqual((shown["builtin"], shown["vessel"]["m11"]), (False, 60))
        p = run("scenarios", "--db", self.db, "--json")
        names = [s["name"] for s in json.loads(p.stdout)["items"]]
        self.assertEqual(names[-1], "cli-boat")
        self.assertIn("calm", names)
        # By name and by file, where a command takes a scenario.
        for scenario in ("cli-boat", self.file):
            p = run("simulate", "--scenario", scenario, "--controller", "pid", "--db", self.db, "--json")
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertEqual(json.loads(p.stdout)["scenario"], "cli-boat" if scenario == "cli-boat" else "doc-circle")
        p = run("scenarios", "delete", "calm", "--db", self.db, "--json")
        self.assertEqual(json.loads(p.stderr)["error"]["code"], "forbidden")
        self.assertEqual(run("scenarios", "delete", "cli-boat", "--db", self.db).returncode, 0)
        p = run("scenarios", "show", "cli-boat", "--db", self.db, "--json")
        self.assertEqual(json.loads(p.stderr)["error"]["code"], "not_found")

    def test_bad_file_names_the_full_path(self):
        body = doc_examples()[0]
        body["vessel"]["m11"] = "heavy"
        with open(self.file, "w") as f:
            json.dump(body, f)
        p = run("scenarios", "add", self.file, "--db", self.db, "--json")
        self.assertNotEqual(p.returncode, 0)
        self.assertEqual(json.loads(p.stderr)["error"]["field"], "scenario.vessel.m11")

    def test_against_a_server(self):
        server = Server(EXE, os.path.join(self.dir.name, "srv.db"))
        try:
            p = run("scenarios", "add", self.file, "--server", server.url, "--json")
            self.assertEqual(p.returncode, 0, p.stderr)
            p = run("scenarios", "show", "doc-circle", "--server", server.url, "--json")
            self.assertEqual(json.loads(p.stdout)["builtin"], False)
            self.assertEqual(run("scenarios", "delete", "doc-circle", "--server", server.url).returncode, 0)
            self.assertEqual(server.get("/api/scenarios")["items"][-1]["builtin"], True)
        finally:
            server.stop()


if __name__ == "__main__":
    unittest.main()
