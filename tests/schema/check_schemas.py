#!/usr/bin/env python3
"""The JSON Schemas of schemas/ against the documents fenyx ships: every example graph and scene
validates, every malformed document in tests/schema/invalid/ does not (and `fenyx check` rejects
each malformed graph too, so the schema is never stricter than the compiler on them), and
schemas/graph.schema.json is what schemas/generate_graph_schema.py makes of stdlib/nodes.json.

usage: check_schemas.py --root SOURCE_DIR [--fenyx PATH_TO_FENYX]
"""
import argparse
import glob
import json
import os
import subprocess
import sys
import tempfile

try:
    import jsonschema
except ImportError:
    print("check_schemas: python3-jsonschema is missing (scripts/install-deps.sh installs it)", file=sys.stderr)
    sys.exit(1)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--root", required=True)
    ap.add_argument("--fenyx")
    args = ap.parse_args()
    root = os.path.abspath(args.root)
    passed, failed = 0, []

    def check(ok, what):
        nonlocal passed
        if ok:
            passed += 1
        else:
            failed.append(what)
            print("FAIL: " + what, file=sys.stderr)

    def load(path):
        with open(path) as f:
            return json.load(f)

    graph_schema = load(os.path.join(root, "schemas", "graph.schema.json"))
    scene_schema = load(os.path.join(root, "schemas", "scene.schema.json"))
    node_schema = load(os.path.join(root, "schemas", "node.schema.json"))
    instance_schema = load(os.path.join(root, "schemas", "material_instance.schema.json"))
    values_schema = load(os.path.join(root, "schemas", "instance_values.schema.json"))
    for name, schema in (("graph", graph_schema), ("scene", scene_schema), ("node", node_schema),
                         ("material_instance", instance_schema), ("instance_values", values_schema)):
        try:
            jsonschema.Draft7Validator.check_schema(schema)
            check(True, name)
        except jsonschema.exceptions.SchemaError as e:
            check(False, "%s.schema.json is not a valid draft-07 schema: %s" % (name, e.message))
    graph_validator = jsonschema.Draft7Validator(graph_schema)
    scene_validator = jsonschema.Draft7Validator(scene_schema)
    node_validator = jsonschema.Draft7Validator(node_schema)
    instance_validator = jsonschema.Draft7Validator(instance_schema)
    values_validator = jsonschema.Draft7Validator(values_schema)

    gen = subprocess.run([sys.executable, os.path.join(root, "schemas", "generate_graph_schema.py"), "--check"],
                         capture_output=True, text=True)
    check(gen.returncode == 0, "schemas/graph.schema.json matches stdlib/nodes.json: " + gen.stderr.strip())

    graphs, scenes, definitions, example_instances = [], [], [], []
    for pattern in ("graphs/*.json", "graphs/*/*.json", "examples/**/*.json"):
        for path in sorted(glob.glob(os.path.join(root, pattern), recursive=True)):
            if os.sep + "build" in path[len(root):]:
                continue
            if path.endswith(".scene.json"):
                scenes.append(path)
            else:
                doc = load(path)
                if isinstance(doc, dict) and doc.get("kind") == "node":
                    definitions.append(path)
                elif isinstance(doc, dict) and doc.get("kind") == "material_instance":
                    example_instances.append(path)
                elif isinstance(doc, dict) and "nodes" in doc:
                    graphs.append(path)
    check(len(graphs) >= 4 and len(scenes) >= 4, "found the example graphs and scenes")
    check(len(definitions) >= 1, "found the example node definitions")
    check(len(example_instances) >= 1, "found the example material instances (graphs/instances/)")
    for path, validator in ([(g, graph_validator) for g in graphs] + [(s, scene_validator) for s in scenes] +
                            [(d, node_validator) for d in definitions] +
                            [(i, instance_validator) for i in example_instances]):
        errors = sorted(validator.iter_errors(load(path)), key=lambda e: list(e.path))
        check(not errors, "%s validates%s" % (os.path.relpath(path, root),
                                             "" if not errors else ": " + "; ".join(e.message for e in errors[:3])))

    # Material instances: each in tests/schema/instances/ validates, and what `fenyx compile` writes
    # for it validates against the values schema.
    instances = sorted(glob.glob(os.path.join(root, "tests", "schema", "instances", "*.json")))
    check(len(instances) >= 1, "found the material instances")
    for path in instances:
        errors = list(instance_validator.iter_errors(load(path)))
        check(not errors, "%s validates%s" % (os.path.relpath(path, root),
                                             "" if not errors else ": " + "; ".join(e.message for e in errors[:3])))
        if args.fenyx:
            with tempfile.TemporaryDirectory() as out:
                r = subprocess.run([args.fenyx, "compile", path, "-o", out, "--target", "glsl",
                                    "--allow-path", os.path.join(root, "graphs")], capture_output=True, text=True)
                check(r.returncode == 0, "%s compiles: %s" % (os.path.basename(path), r.stderr.strip()))
                for written in glob.glob(os.path.join(out, "*.instance.json")):
                    errors = list(values_validator.iter_errors(load(written)))
                    check(not errors, "%s validates%s" % (os.path.basename(written),
                                                         "" if not errors else ": " + errors[0].message))

    invalid = sorted(glob.glob(os.path.join(root, "tests", "schema", "invalid", "*.json")))
    check(len(invalid) >= 20, "found the malformed documents")
    for path in invalid:
        name = os.path.basename(path)
        validator = (graph_validator if name.startswith("graph-") else
                     node_validator if name.startswith("node-") else
                     instance_validator if name.startswith("instance-") else scene_validator)
        check(not validator.is_valid(load(path)), "%s is rejected by the schema" % name)
        if args.fenyx and name.startswith(("graph-", "node-", "instance-")):
            r = subprocess.run([args.fenyx, "check", path], capture_output=True, text=True)
            check(r.returncode == 1, "%s is rejected by fenyx check (exit %d)" % (name, r.returncode))

    # Static parameters: a graph with them validates, and the NAME.variants.json fenyx writes for it
    # validates against schemas/variants.schema.json.
    variants_schema = load(os.path.join(root, "schemas", "variants.schema.json"))
    jsonschema.Draft7Validator.check_schema(variants_schema)
    switched = os.path.join(root, "tests", "schema", "variants", "switched.json")
    errors = list(graph_validator.iter_errors(load(switched)))
    check(not errors, "tests/schema/variants/switched.json validates" + "".join("; " + e.message for e in errors[:3]))
    if args.fenyx:
        with tempfile.TemporaryDirectory() as out:
            r = subprocess.run([args.fenyx, "compile", switched, "-o", out, "--target", "glsl"],
                               capture_output=True, text=True)
            check(r.returncode == 0, "fenyx compile switched.json: " + r.stderr.strip())
            if r.returncode == 0:
                index = load(os.path.join(out, "switched.variants.json"))
                errors = list(jsonschema.Draft7Validator(variants_schema).iter_errors(index))
                check(not errors and len(index["variants"]) == 4,
                      "switched.variants.json validates" + "".join("; " + e.message for e in errors[:3]))
    print("%d passed, %d failed" % (passed, len(failed)))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
