#!/usr/bin/env python3
"""The published contract: tests/api/openapi.snapshot.json is the schema as last
published (refreshed only on purpose, with --update). Both documents are
flattened into facts (routes, operations, parameters, statuses, media types,
and every field of every request, answer and event, $refs expanded) and the
test fails on any fact of the snapshot that the current docs/openapi.yaml
lacks: a removed or renamed field, route, parameter or status. Additions pass.
It first proves it can fail: a field, a status and a parameter dropped from
a copy of the current document must each be reported.
Usage: contract_snapshot_test.py SOURCE_DIR [--update]"""
import copy
import json
import os
import sys

import yaml

METHODS = ("get", "post", "put", "patch", "delete")


def resolve(doc, node):
    while isinstance(node, dict) and "$ref" in node:
        target = doc
        for key in node["$ref"].lstrip("#/").split("/"):
            target = target[key]
        node = target
    return node


def schema_facts(doc, schema, where, out, seen=()):
    """'where.field', 'where.list[]', ... for every property reachable from schema."""
    if isinstance(schema, dict) and "$ref" in schema:
        if schema["$ref"] in seen:
            return
        seen = seen + (schema["$ref"],)
    schema = resolve(doc, schema)
    if not isinstance(schema, dict):
        return
    for key in ("oneOf", "anyOf", "allOf"):
        for branch in schema.get(key, []):
            schema_facts(doc, branch, where, out, seen)
    for name, sub in schema.get("properties", {}).items():
        out.add(f"{where}.{name}")
        schema_facts(doc, sub, f"{where}.{name}", out, seen)
    if "items" in schema:
        schema_facts(doc, schema["items"], where + "[]", out, seen)
    if isinstance(schema.get("additionalProperties"), dict):
        schema_facts(doc, schema["additionalProperties"], where + "{}", out, seen)


def facts(doc):
    out = {f"api {doc['info']['title']}"}
    for path, item in doc["paths"].items():
        out.add(f"route {path}")
        shared = item.get("parameters", [])
        for method in METHODS:
            if method not in item:
                continue
            op = item[method]
            name = f"{method.upper()} {path}"
            out.add(f"operation {name}")
            if "operationId" in op:  # the generated clients' method names
                out.add(f"operationId {name} {op['operationId']}")
            for p in shared + op.get("parameters", []):
                p = resolve(doc, p)
                out.add(f"parameter {name} {p['in']}:{p['name']}")
            if "requestBody" in op:
                for media, content in resolve(doc, op["requestBody"])["content"].items():
                    out.add(f"request {name} {media}")
                    schema_facts(doc, content.get("schema", {}), f"request {name} body", out)
            for status, response in op["responses"].items():
                response = resolve(doc, response)
                out.add(f"status {name} {status}")
                for header in response.get("headers", {}):
                    out.add(f"header {name} {status} {header}")
                for media, content in response.get("content", {}).items():
                    out.add(f"response {name} {status} {media}")
                    schema_facts(doc, content.get("schema", {}), f"response {name} {status} body", out)
    return out


def removed(old, new):
    return sorted(facts(old) - facts(new))


def self_check(current):
    """The diff must see a field, a status and a parameter go."""
    mutants = {"a field": lambda d: d["components"]["schemas"]["Run"]["properties"].pop("itae_sum"),
               "a status": lambda d: d["paths"]["/api/runs/{id}"]["delete"]["responses"].pop("204"),
               "a parameter": lambda d: d["paths"]["/api/runs"]["get"]["parameters"].pop(0)}
    for what, mutate in mutants.items():
        mutant = copy.deepcopy(current)
        mutate(mutant)
        if not removed(current, mutant):
            sys.exit(f"self-check: dropping {what} went unnoticed")
    print("self-check: a dropped field, status and parameter are each reported")


def main():
    root = sys.argv[1]
    with open(os.path.join(root, "docs", "openapi.yaml")) as f:
        current = yaml.safe_load(f)
    snapshot_path = os.path.join(root, "tests", "api", "openapi.snapshot.json")
    if "--update" in sys.argv:
        with open(snapshot_path, "w") as f:
            json.dump(current, f, indent=1, sort_keys=True)
            f.write("\n")
        print(f"wrote {snapshot_path} (API {current['info']['version']})")
        return
    self_check(current)
    with open(snapshot_path) as f:
        snapshot = json.load(f)
    gone = removed(snapshot, current)
    for fact in gone:
        print("removed:", fact)
    added = len(facts(current) - facts(snapshot))
    print(f"snapshot API {snapshot['info']['version']} -> current {current['info']['version']}: "
          f"{len(facts(snapshot))} published facts, {len(gone)} removed, {added} added")
    sys.exit(1 if gone else 0)


if __name__ == "__main__":
    main()
