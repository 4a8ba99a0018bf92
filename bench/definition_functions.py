#!/usr/bin/env python3
"""Issue 15 item 4: a node definition used several times, inlined (what fenyx emits) against emitted
as one function called at each use. Generates the two forms of a fragment shader as fenyx's
printer shapes them (one statement per node, temporaries per use): a 16-statement body (the size of
studio.brick) used N times on different inputs. Compiles each with glslangValidator and optimizes
it with fenyx's own spirv-opt pass list (compiler/spirv/spirv.cpp kPasses), and prints the source
size, the instructions glslang and spirv-opt execute (valgrind cachegrind's I refs: the host is
shared, so counts, not times) and the optimized module's instruction count.

usage: python3 bench/definition_functions.py [--uses 1,8,32]   (needs glslang-tools, spirv-tools, valgrind)
"""
import argparse
import os
import re
import subprocess
import tempfile

PASSES = ["--eliminate-local-single-block", "--eliminate-local-single-store", "--inline-entry-points-exhaustive",
          "--redundancy-elimination", "--convert-local-access-chains", "--eliminate-dead-code-aggressive",
          "--ssa-rewrite", "--eliminate-dead-code-aggressive", "--simplify-instructions",
          "--eliminate-dead-code-aggressive", "--redundancy-elimination", "--merge-blocks"]


def body(p, a, s):
    """The definition's 16 statements, temporaries prefixed `p`; returns them and the result."""
    return [
        f"vec3 {p}0 = {a} * {s};",
        f"vec3 {p}1 = fract({p}0);",
        f"float {p}2 = dot({p}1, vec3(0.2126, 0.7152, 0.0722));",
        f"vec3 {p}3 = mix({p}1, vec3({p}2), 0.5);",
        f"vec3 {p}4 = step(vec3(0.5), {p}3);",
        f"vec3 {p}5 = {p}4 * 0.8 + 0.1;",
        f"float {p}6 = sin({p}2 * 6.2831853);",
        f"vec3 {p}7 = {p}5 + vec3({p}6) * 0.05;",
        f"vec3 {p}8 = clamp({p}7, 0.0, 1.0);",
        f"vec3 {p}9 = pow({p}8, vec3(2.2));",
        f"float {p}10 = length({p}9);",
        f"vec3 {p}11 = {p}9 / max({p}10, 1e-4);",
        f"vec3 {p}12 = mix({p}9, {p}11, 0.25);",
        f"vec3 {p}13 = abs({p}12 - vec3(0.5));",
        f"float {p}14 = max({p}13.x, max({p}13.y, {p}13.z));",
        f"vec3 {p}15 = {p}12 * (1.0 - {p}14);",
    ], f"{p}15"


def shader(uses, functions):
    out = ["#version 450", "layout(location = 0) in vec2 vUv;", "layout(location = 0) out vec4 fragColor;"]
    if functions:
        lines, result = body("t", "a", "s")
        out += ["vec3 brick(vec3 a, float s) {"] + ["  " + l for l in lines] + [f"  return {result};", "}"]
    out.append("void main() {")
    acc = "vec3(0.0)"
    for i in range(uses):
        a, s = f"vec3(vUv * {i + 1}.0, 0.5)", f"{1.0 + 0.1 * i}"
        if functions:
            out.append(f"  vec3 u{i} = brick({a}, {s});")
            result = f"u{i}"
        else:
            lines, result = body(f"u{i}_", a, s)
            out += ["  " + l for l in lines]
        out.append(f"  vec3 acc{i} = {acc} + {result};")
        acc = f"acc{i}"
    out += [f"  fragColor = vec4({acc} / {uses}.0, 1.0);", "}"]
    return "\n".join(out) + "\n"


def instructions_executed(cmd):
    r = subprocess.run(["valgrind", "--tool=cachegrind", "--cache-sim=no", "--cachegrind-out-file=/dev/null"] + cmd,
                       capture_output=True, text=True, check=True)
    return int(re.search(r"I\s+refs:\s+([\d,]+)", r.stderr).group(1).replace(",", ""))


def module_instructions(spv):
    text = subprocess.run(["spirv-dis", spv], capture_output=True, text=True, check=True).stdout
    return sum(1 for line in text.splitlines() if re.match(r"\s*(%\S+ = )?Op", line))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--uses", default="1,8,32")
    args = ap.parse_args()
    print("%5s %-8s %8s %14s %14s %12s" % ("uses", "form", "source", "glslang Ir", "spirv-opt Ir", "optimized"))
    with tempfile.TemporaryDirectory() as tmp:
        for uses in [int(u) for u in args.uses.split(",")]:
            for form in ("inline", "function"):
                src, spv, opt = (os.path.join(tmp, f"{form}{uses}.{e}") for e in ("frag", "spv", "opt.spv"))
                with open(src, "w") as f:
                    f.write(shader(uses, form == "function"))
                glslang = instructions_executed(["glslangValidator", "-V", src, "-o", spv])
                spirv_opt = instructions_executed(["spirv-opt"] + PASSES + [spv, "-o", opt])
                print("%5d %-8s %7d B %14d %14d %12d" % (uses, form, os.path.getsize(src), glslang, spirv_opt,
                                                          module_instructions(opt)))


if __name__ == "__main__":
    main()
