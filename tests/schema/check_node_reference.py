#!/usr/bin/env python3
"""The node reference (docs/nodes.md) against the node library (stdlib/nodes.json) and the fenyx
binary:
  (a) docs/nodes.md is what scripts/generate_node_reference.py writes now, so an op added to the
      library without regenerating the page fails;
  (b) every public op has a category, a formula and an example (the generator's own rule, asked
      here too so that the failure names the op);
  (c) every example, wrapped in a tiny graph (a material, or a post-process for post-process ops;
      inside a light_sum for per-light ops), passes `fenyx check`; every example_value is what
      its example folds to (`fenyx compile --dump-ir`: the compiler evaluates constants in double
      precision), to float precision; and it is what fenyx draws: all valued examples are planes
      of one scene, one cell each, drawn on the CPU reference with the example's constants as
      written, and on the CPU reference, the GLSL path and the HLSL path (lavapipe), OpenGL 4.1
      and 3.3 (llvmpipe through EGL) and WebGL 2 (`fenyx export-web`, drawn by headless Chromium
      through tests/web/driver.js) with each constant turned into a parameter (a uniform, so the
      op itself is evaluated); the pixel at
      each cell's centre must equal the value within 1/255 after the affine map that brings the
      example's values into [0, 1] (identity where they are in it already); an op whose value is a
      matrix is shown by the matrix's column 0, and a matrix constant the example reads is a
      parameter too where the constants are;
  (d) the page's links into docs/formats.md name headings that exist there;
  (e) every example, its constants as parameters, compiles for glsl410, glsl330 and essl300 (or is
      refused for a stage the dialect lacks).

usage: check_node_reference.py --root SOURCE_DIR --fenyx PATH_TO_FENYX
"""
import argparse
import ctypes.util
import importlib.util
import json
import os
import re
import struct
import shutil
import subprocess
import sys
import tempfile
import zlib

CELL = 4  # pixels per cell side; the centre pixel (2, 2) is well inside the plane
EXAMPLE_ID = "reference_example"


def load_generator(root):
    spec = importlib.util.spec_from_file_location(
        "generate_node_reference", os.path.join(root, "scripts", "generate_node_reference.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def read_png_rgba(path):
    """The pixels of an 8-bit RGBA, non-interlaced PNG (what fenyx render writes), as rows of bytes."""
    with open(path, "rb") as f:
        data = f.read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, width, height = 8, b"", 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and colour == 6 and interlace == 0, "expected 8-bit RGBA, not interlaced"
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw, stride, rows, prev = zlib.decompress(idat), width * 4, [], bytearray(width * 4)
    for y in range(height):
        filt, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - 4] if i >= 4 else 0
            b = prev[i]
            c = prev[i - 4] if i >= 4 else 0
            if filt == 1:
                line[i] = (line[i] + a) & 255
            elif filt == 2:
                line[i] = (line[i] + b) & 255
            elif filt == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif filt == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return width, height, rows


def value_map(value):
    """(scale, offset) that bring every component of the value into [0, 1]: identity when they are."""
    low, high = min(0.0, min(value)), max(1.0, max(value))
    return 1.0 / (high - low), -low / (high - low)


def literal_element(value, op, nodes):
    """The element type a literal input takes: bool for true and false; for an op that takes no
    float, the integer type of the example's constant nodes (a number literal adopts it)."""
    first = value[0] if isinstance(value, list) else value
    if isinstance(first, bool):
        return "bool"
    if "float" not in op.get("types", ["float"]):
        for node in nodes.values():
            if node.get("op") == "constant" and "type" in node:
                return node["type"].rstrip("234")
    return "float"


def as_parameters(example, nodes, op):
    """The example with each constant input (a number or a list of numbers) replaced by a parameter
    node holding it, added to nodes: the GPU or CPU then computes the op, not the constant folder."""
    out = dict(example)
    inputs = {}
    for port, value in example.get("inputs", {}).items():
        if isinstance(value, (int, float)) or isinstance(value, list):
            width = 1 if not isinstance(value, list) else len(value)
            pid = "param_" + port
            element = literal_element(value, op, nodes)
            nodes[pid] = {"op": "parameter", "type": element if width == 1 else "%s%d" % (element, width),
                          "default": value}
            inputs[port] = pid
        else:
            inputs[port] = value
    if "inputs" in example:
        out["inputs"] = inputs
    return out


def example_graph(name, op, lib, parameters=False):
    """A graph whose output shows the op's example: (value * scale + offset) in the colour channels
    where an example_value is given, else the value's first component broadcast."""
    nodes = {k: dict(v) for k, v in op.get("example_nodes", {}).items()}
    if parameters:  # a matrix reaches an op from a node: its constant becomes a parameter too
        for k, v in nodes.items():
            if v.get("op") == "constant" and v.get("type") in ("float3x3", "float4x4"):
                nodes[k] = {"op": "parameter", "type": v["type"], "default": v["value"]}
    example = op["example"]
    nodes[EXAMPLE_ID] = as_parameters(example, nodes, op) if parameters else example
    result = EXAMPLE_ID
    if op.get("output") in ("matrix", "columns"):  # a matrix is shown by its column 0
        nodes["column0"] = {"op": "matrix_column", "column": 0, "inputs": {"a": result}}
        result = "column0"
    # An int, uint or bool result is shown through to_float (exact for the examples' small values).
    output = op.get("output", "")
    if output in ("bool", "bool_T", "int_A", "uint_A") or (output == "T" and "float" not in op.get("types", ["float"])):
        nodes["as_float"] = {"op": "to_float", "inputs": {"a": result}}
        result = "as_float"
    if lib.per_light(name):
        nodes["summed"] = {"op": "light_sum", "inputs": {"value": result}}
        result = "summed"
    graph = {"fenyx": 1, "name": "example_" + name, "nodes": nodes}
    if lib.derived(name, "domain") == "post_process":
        graph["kind"] = "post_process"
    if op.get("output") == "surface":
        graph["output"] = result
        return graph
    value = op.get("example_value")
    if value is None:
        nodes["first"] = {"op": "swizzle", "components": "x", "inputs": {"a": result}}
        nodes["shown"] = {"op": "swizzle", "components": "xxxx", "inputs": {"a": "first"}}
        graph["output"] = "shown"
        return graph
    scale, offset = value_map(value)
    nodes["scaled"] = {"op": "multiply", "inputs": {"a": result, "b": scale}}
    nodes["mapped"] = {"op": "add", "inputs": {"a": "scaled", "b": offset}}
    shown = {1: {"x": "mapped", "y": "mapped", "z": "mapped", "w": 1}, 2: {"x": "mapped", "z": 0, "w": 1},
             3: {"x": "mapped", "w": 1}}.get(len(value))
    if shown:
        nodes["shown"] = {"op": "combine", "inputs": shown}
        graph["output"] = "shown"
    else:
        graph["output"] = "mapped"
    return graph


def folded_constant(dump, graph_name):
    """The components of the constant that graph_name's output is after its last IR pass, from
    `fenyx compile --dump-ir` (blocks headed "; 'NAME': after PASS"), or None when it is not one."""
    block = None
    for part in dump.split("\n; '")[1:]:
        head, _, body = part.partition("\n")
        if head.startswith(graph_name + "': after "):
            block = body  # the last one wins: the IR after the last pass
    if block is None:
        return None
    insts = {}
    output = None
    for line in block.splitlines():
        if line.startswith("output %"):
            output = line.split("%", 1)[1].strip()
        elif line.startswith("%") and " = constant [" in line:
            ident, _, rest = line.partition(":")
            insts[ident[1:]] = [float(x) for x in rest.split("[", 1)[1].rstrip("]").split(",")]
    return insts.get(output)


def run(cmd, gpu=False):
    env = None
    if gpu:
        # In a sanitizer build, lavapipe leaks and is unloaded before LeakSanitizer runs, so its leaks
        # cannot be suppressed by module and would replace fenyx's exit code (as in render_tests'
        # bad_scene_test.cpp and reliability's failure_test.cpp): no leak check for Vulkan renders;
        # the CPU runs keep it. Without ASan the variable is ignored.
        env = dict(os.environ)
        env["ASAN_OPTIONS"] = (env["ASAN_OPTIONS"] + ":" if env.get("ASAN_OPTIONS") else "") + "detect_leaks=0"
    return subprocess.run(cmd, capture_output=True, text=True, env=env)


def why_no_gl():
    """Why the OpenGL paths cannot run here ("" when they can): fenyx loads libEGL at run time."""
    return "" if ctypes.util.find_library("EGL") else "no libEGL (Debian libegl1)"


def why_no_webgl(root):
    """Why WebGL 2 cannot run here ("" when it can): Chromium, Node.js and the driver's npm package."""
    if not os.path.exists(os.environ.get("FENYX_CHROMIUM", "/usr/bin/chromium")):
        return "no Chromium (Debian chromium)"
    if not shutil.which("node"):
        return "no Node.js"
    if not os.path.isdir(os.path.join(root, "tests", "web", "node_modules", "puppeteer-core")):
        return "no puppeteer-core in tests/web/node_modules (npm ci in tests/web)"
    return ""


def draw(args, root, tmp, scene_path, via, png):
    """The scene drawn by `via`: (None, rows of RGBA bytes) or (the failure, None)."""
    if via != "webgl":
        drawn = run([args.fenyx, "render", scene_path, "--via", via, "-o", png], gpu=via != "cpu")
        if drawn.returncode != 0:
            return drawn.stderr.strip()[:2000], None
        width, height, pixels = read_png_rgba(png)
        return None, (width, height, pixels)
    exported = scene_path[:-len(".scene.json")] + ".webgl.json"
    done = run([args.fenyx, "export-web", scene_path, "-o", exported])
    if done.returncode != 0:
        return "fenyx export-web: " + done.stderr.strip()[:2000], None
    out = os.path.join(tmp, "webgl_out")
    os.makedirs(out, exist_ok=True)
    driver = run(["node", os.path.join(root, "tests", "web", "driver.js"), "render",
                  os.path.join(root, "runtime", "web", "fenyx_webgl.js"), out, exported])
    name = os.path.join(out, os.path.basename(exported))
    if driver.returncode != 0 or not os.path.exists(name + ".rgba"):
        reason = open(name + ".error").read() if os.path.exists(name + ".error") else driver.stderr
        return "the browser: " + reason.strip()[:2000], None
    with open(exported) as f:
        doc = json.load(f)
    width, height = doc["width"], doc["height"]
    with open(name + ".rgba", "rb") as f:
        data = f.read()
    if len(data) != width * height * 4:
        return "the browser gave %d bytes for %dx%d" % (len(data), width, height), None
    return None, (width, height, [data[y * width * 4:(y + 1) * width * 4] for y in range(height)])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--root", required=True)
    ap.add_argument("--fenyx", required=True)
    args = ap.parse_args()
    root = os.path.abspath(args.root)
    gen = load_generator(root)
    failed = []

    def check(ok, what):
        if not ok:
            failed.append(what)
            print("FAIL: " + what, file=sys.stderr)

    with open(os.path.join(root, "stdlib", "nodes.json")) as f:
        nodes = json.load(f)

    # (a) and (b)
    up_to_date = run([sys.executable, os.path.join(root, "scripts", "generate_node_reference.py"), "--check"])
    check(up_to_date.returncode == 0, "docs/nodes.md is what scripts/generate_node_reference.py writes: " +
          up_to_date.stderr.strip())
    for line in gen.problems(nodes):
        check(False, line)
    # The page's links into docs/formats.md name headings that exist (GitHub's anchors).
    with open(os.path.join(root, "docs", "formats.md")) as f:
        anchors = {gen.anchor(line.lstrip("#").strip()) for line in f if line.startswith("#")}
    page = gen.render(nodes) if not gen.problems(nodes) else ""
    links = re.findall(r"\(formats\.md#([^)]+)\)", page)
    check(not page or len(links) >= 5, "docs/nodes.md links into docs/formats.md")
    for target in sorted(set(links)):
        check(target in anchors, "docs/nodes.md's link formats.md#%s names a heading of docs/formats.md" % target)
    # The library's public ops and the graph format's constant and parameter.
    ops = {n: op for n, op in gen.reference_ops(nodes).items() if isinstance(op.get("example"), dict)}
    check(len(ops) >= 92, "found the public ops with examples (%d)" % len(ops))
    lib = gen.Library(nodes)

    with tempfile.TemporaryDirectory() as tmp:
        # (c) every example passes `fenyx check`, all in one run (a diagnostic names its file).
        paths = {}
        for name, op in sorted(ops.items()):
            paths[name] = os.path.join(tmp, "example_%s.json" % name)
            with open(paths[name], "w") as f:
                json.dump(example_graph(name, op, lib), f)
        checked = run([args.fenyx, "check"] + list(paths.values()))
        for name, path in paths.items():
            lines = [l for l in checked.stderr.splitlines() if l.startswith(path + ":")]
            check(not lines, "the example of '%s' passes fenyx check: %s" % (name, "; ".join(lines)))
        check(checked.returncode == 0, "fenyx check of the examples exits 0 (got %d: %s)" %
              (checked.returncode, checked.stderr.strip()[:2000]))

        # (c) every example, its constants as parameters (so the op is printed, not folded), through
        # the OpenGL dialects: glslang takes each (fenyx checks them with OpenGL's rules), or the
        # dialect refuses the stage the example needs (a post-process, a geometry stage) with its
        # `target '...'` error, never an internal compiler error.
        gl_paths = {}
        for name, op in sorted(ops.items()):
            gl_paths[name] = os.path.join(tmp, "gl_%s.json" % name)
            with open(gl_paths[name], "w") as f:
                json.dump(example_graph(name, op, lib, True), f)
        for target in ("glsl410", "glsl330", "essl300"):
            gl = run([args.fenyx, "compile", "--target", target, "-o", os.path.join(tmp, "gl_" + target)] +
                     list(gl_paths.values()))
            for name, path in gl_paths.items():
                lines = [l for l in gl.stderr.splitlines() if l.startswith(path + ":")]
                bad = [l for l in lines if ("error: target '%s': " % target) not in l]
                check(not bad, "the example of '%s' compiles for %s: %s" % (name, target, "; ".join(bad)))

        valued = sorted(n for n, op in ops.items() if "example_value" in op)
        check(len(valued) >= 50, "found the examples with a value (%d)" % len(valued))

        # (c) example_value, to float precision: the examples' constants fold to one constant (the
        # compiler evaluates in double precision), read from the IR after the last pass.
        folded_paths = []
        foldable = [n for n in valued if n != "parameter"]  # a parameter is a uniform: never folded
        for name in foldable:
            folded_paths.append(os.path.join(tmp, "folded_%s.json" % name))
            with open(folded_paths[-1], "w") as f:
                json.dump(example_graph(name, ops[name], lib), f)
        compiled = run([args.fenyx, "compile", "--dump-ir", "-o", os.path.join(tmp, "folded")] + folded_paths)
        check(compiled.returncode == 0, "the valued examples compile: " + compiled.stderr.strip()[:2000])
        for name in foldable:
            folded = folded_constant(compiled.stdout, "example_" + name)
            check(folded is not None, "the example of '%s' folds to one constant" % name)
            if folded is None:
                continue
            value = ops[name]["example_value"]
            scale, offset = value_map(value)
            for ch in range(len(value)):
                got = (folded[ch] - offset) / scale
                check(abs(got - value[ch]) <= 2e-6 * max(1.0, abs(value[ch])),
                      "'%s' folded: component %d is %r, its example_value says %r" % (name, ch, got, value[ch]))

        # (c) example_value as drawn: one scene, a plane per valued example, one cell each.
        cols = 8
        rows = (len(valued) + cols - 1) // cols
        paths = [(False, "cpu"), (True, "cpu"), (True, "glsl"), (True, "hlsl")]
        drawn_by = ["cpu folded", "cpu", "glsl", "hlsl"]
        for vias, why in ((("gl410", "gl330"), why_no_gl()), (("webgl",), why_no_webgl(root))):
            if why:
                print("node reference: not drawn through %s: %s" % (", ".join(vias), why))
                continue
            paths += [(True, v) for v in vias]
            drawn_by += vias
        for parameters, via in paths:
            objects = []
            for i, name in enumerate(valued):
                material = os.path.join(tmp, "valued_%s_%d.json" % (name, parameters))
                with open(material, "w") as f:
                    json.dump(example_graph(name, ops[name], lib, parameters), f)
                c, r = i % cols, i // cols
                objects.append({"material": os.path.basename(material), "mesh": "plane",
                                "world": {"translate": [2 * c - cols + 1, rows - 1 - 2 * r, 0],
                                          "scale": [0.9, 0.9, 1]}})
            scene = {"fenyx": 1, "objects": objects, "width": cols * CELL, "height": rows * CELL,
                     "camera": {"eye": [0, 0, 5], "target": [0, 0, 0], "up": [0, 1, 0],
                                "orthographic": {"half_height": rows}},
                     "ambient": [0, 0, 0, 1], "lights": [], "background": [0, 0, 0, 0]}
            scene_path = os.path.join(tmp, "valued_%d_%s.scene.json" % (parameters, via))
            with open(scene_path, "w") as f:
                json.dump(scene, f)
            png = os.path.join(tmp, "valued_%d_%s.png" % (parameters, via))
            failure, image = draw(args, root, tmp, scene_path, via, png)
            how = "%s, %s" % (via, "as parameters" if parameters else "as constants")
            check(failure is None, "the valued examples render (%s): %s" % (how, failure))
            if failure is not None:
                continue
            width, height, pixels = image
            check((width, height) == (cols * CELL, rows * CELL), "the image has the scene's size")
            for i, name in enumerate(valued):
                value = ops[name]["example_value"]
                scale, offset = value_map(value)
                c, r = i % cols, i // cols
                pixel = pixels[r * CELL + CELL // 2][(c * CELL + CELL // 2) * 4:(c * CELL + CELL // 2) * 4 + 4]
                channels = range(3) if len(value) == 1 else range(len(value))
                for ch in channels:
                    want = value[0 if len(value) == 1 else ch] * scale + offset
                    got = pixel[ch] / 255.0
                    check(abs(got - want) <= 1.0 / 255 + 1e-9,
                          "'%s' (%s): component %d is %.6g, its example_value says %.6g (pixel %d/255, expected "
                          "%.2f/255)" % (name, how, ch, (got - offset) / scale, value[0 if len(value) == 1 else ch],
                                         pixel[ch], want * 255))

    if failed:
        print("%d failures" % len(failed), file=sys.stderr)
        return 1
    print("node reference: %d ops, %d examples checked, %d values folded and drawn %d times (%s)" %
          (len(gen.reference_ops(nodes)), len(ops), len(valued), len(drawn_by), ", ".join(drawn_by)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
