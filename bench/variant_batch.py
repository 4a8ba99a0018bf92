#!/usr/bin/env python3
"""The batch cost of a material with 8 variants against 8 separate materials (issue 15): one graph
with three static bools, each choosing between two branches of the seed's Phong inputs, compiled by
one `fenyx compile` (every variant), against the same 8 combinations written as 8 graphs without
static parameters, compiled by one `fenyx compile` of all 8. Both write the same 8 x 4 modules;
prints the median wall and CPU time of ROUNDS runs of each, and the parallelism probe.

With --many N (issue 17, target 6), instead: one graph with N static bools, each adding a tint of
its own to the diffuse colour (so every one of the 2^N variants is a distinct fragment module, with a
layout of its own), compiled whole against the same graph pinned to one variant (--variant each=false).

usage: python3 bench/variant_batch.py [--fenyx build/fenyx] [--rounds 5] [--jobs 2] [--many N]
"""
import argparse
import itertools
import json
import os
import resource
import statistics
import subprocess
import tempfile
import time

BRANCHES = {  # static parameter -> (node read when false, node read when true)
    "tinted": ("plainColor", "tintColor"),
    "glossy": ("matte", "gloss"),
    "bright": ("dim", "lit"),
}


def graph(choice):
    """The material: with choice None, static switches; else those switches resolved to one branch."""
    nodes = {
        "plainColor": {"op": "parameter", "type": "float4", "default": [0.8, 0.8, 0.8, 1]},
        "tintColor": {"op": "parameter", "type": "float4", "default": [0.8, 0.3, 0.2, 1]},
        "matte": {"op": "constant", "value": 4},
        "gloss": {"op": "constant", "value": 64},
        "dim": {"op": "constant", "value": [0.05, 0.05, 0.05, 1]},
        "lit": {"op": "constant", "value": [0.2, 0.2, 0.2, 1]},
    }
    picked = {}
    for name, (off, on) in BRANCHES.items():
        if choice is None:
            nodes[name] = {"op": "parameter", "type": "bool", "static": True, "default": False}
            nodes[name + "Pick"] = {"op": "static_switch", "inputs": {"switch": name, "false": off, "true": on}}
            picked[name] = name + "Pick"
        else:
            picked[name] = on if choice[name] else off
    nodes["surface"] = {"op": "phong", "inputs": {
        "ambientColor": picked["bright"], "diffuseColor": picked["tinted"],
        "specularColor": [0.5, 0.5, 0.5, 1], "specularPower": picked["glossy"]}}
    return {"fenyx": 1, "nodes": nodes, "output": "surface"}


def many_graph(n):
    """N static bools; bool k multiplies the diffuse colour so far by a tint parameter of its own."""
    nodes = {"c0": {"op": "parameter", "type": "float4", "default": [0.8, 0.8, 0.8, 1]}}
    for k in range(1, n + 1):
        nodes["b%d" % k] = {"op": "parameter", "type": "bool", "static": True, "default": False}
        nodes["tint%d" % k] = {"op": "parameter", "type": "float4", "default": [1 - 0.05 * k, 1, 1 - 0.03 * k, 1]}
        nodes["on%d" % k] = {"op": "multiply", "inputs": {"a": "c%d" % (k - 1), "b": "tint%d" % k}}
        nodes["c%d" % k] = {"op": "static_switch",
                            "inputs": {"switch": "b%d" % k, "false": "c%d" % (k - 1), "true": "on%d" % k}}
    nodes["surface"] = {"op": "phong", "inputs": {
        "ambientColor": [0.05, 0.05, 0.05, 1], "diffuseColor": "c%d" % n,
        "specularColor": [0.5, 0.5, 0.5, 1], "specularPower": 32}}
    return {"fenyx": 1, "nodes": nodes, "output": "surface"}


def timed(cmd):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, capture_output=True)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def probe():
    """Two CPU-bound processes at once against one: how many cores this run really has."""
    spin = ["python3", "-c", "sum(i * i for i in range(6000000))"]
    t0 = time.perf_counter()
    subprocess.run(spin, check=True)
    one = time.perf_counter() - t0
    t0 = time.perf_counter()
    procs = [subprocess.Popen(spin) for _ in range(2)]
    for p in procs:
        p.wait()
    two = time.perf_counter() - t0
    return 2 * one / two


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--fenyx", default="build/fenyx")
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--many", type=int, default=0, help="static bools of the one graph (target 6: 6)")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        variant = os.path.join(tmp, "variant.json")
        with open(variant, "w") as f:
            json.dump(graph(None), f)
        separate = []
        for values in itertools.product([False, True], repeat=len(BRANCHES)):
            choice = dict(zip(BRANCHES, values))
            path = os.path.join(tmp, "m_" + "".join("1" if v else "0" for v in values) + ".json")
            with open(path, "w") as f:
                json.dump(graph(choice), f)
            separate.append(path)
        runs = {"one material, 8 variants": [args.fenyx, "compile", variant, "-j", str(args.jobs)],
                "8 separate materials": [args.fenyx, "compile", "-j", str(args.jobs)] + separate}
        if args.many:
            many = os.path.join(tmp, "many.json")
            with open(many, "w") as f:
                json.dump(many_graph(args.many), f)
            pins = []
            for k in range(1, args.many + 1):
                pins += ["--variant", "b%d=false" % k]
            runs = {"one variant": [args.fenyx, "compile", many, "-j", str(args.jobs)] + pins,
                    "%d variants" % 2 ** args.many: [args.fenyx, "compile", many, "-j", str(args.jobs)]}
        print("parallelism probe: %.2f, load average %.2f" % (probe(), os.getloadavg()[0]))
        medians = []
        for k, (what, cmd) in enumerate(runs.items()):
            walls, cpus = [], []
            for r in range(args.rounds):
                out = os.path.join(tmp, "out_%d_%d" % (k, r))
                wall, cpu = timed(cmd + ["-o", out])
                walls.append(wall)
                cpus.append(cpu)
                modules = len([n for n in os.listdir(out) if n.endswith(".spv")])
            print("%-26s wall %.3f s, CPU %.3f s (median of %d), %d .spv files" %
                  (what, statistics.median(walls), statistics.median(cpus), args.rounds, modules))
            medians.append((statistics.median(walls), statistics.median(cpus)))
        print("second / first: %.2fx wall, %.2fx CPU" % (medians[1][0] / medians[0][0], medians[1][1] / medians[0][1]))


if __name__ == "__main__":
    main()
