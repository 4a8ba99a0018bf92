#!/usr/bin/env python3
"""Writes docs/nodes.md, the node reference, from the node library (stdlib/nodes.json): every op a
graph may name, grouped by its "category", with its inputs (name, type, default), output type,
"formula", "comment" and "example" (a node using the op, and "example_value", what it gives, where
its inputs are constants; of an op whose value is a matrix, its column 0). The library is the one truth: the page is never edited by hand.

A public op without a category, formula or example is an error (nothing is written, exit 1), so
that a new op cannot land without its reference entry. --check compares docs/nodes.md with what
would be written instead (exit 1 when it differs); tests/schema/check_node_reference.py runs it and
evaluates every example with the fenyx binary.

usage: python3 scripts/generate_node_reference.py [--check] [NODES_JSON] [OUT]
"""
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

# The order of the sections; a category not listed here comes after them, alphabetically.
CATEGORY_ORDER = ["graph basics", "surface inputs", "post-process inputs", "math", "vector", "colour", "texture and normals",
                  "derivatives", "noise", "matrix", "lighting", "surfaces"]

# Where docs/formats.md says more about a group's ops (headings of formats.md; the test checks that
# each exists).
MATH = "Math and colour library (`tan` ... `refract`, `luminance` ... `contrast`)"
INTEGER = "Integer and boolean types (`int`, `uint`, `bool`)"
CATEGORY_DOCS = {
    "surface inputs": ["Screen and time inputs", "Geometry stage: `face_normal` and `barycentric`",
                       "Mesh attributes: `tangent`, `color`, `uv1`, and `normal_map`"],
    "post-process inputs": ["Post-process graphs (`\"kind\": \"post_process\"`)"],
    "graph basics": ["Graph documents"],
    "math": ["Graph documents", MATH, INTEGER],
    "logic": [INTEGER],
    "integer": [INTEGER],
    "conversion": [INTEGER],
    "vector": [MATH],
    "colour": [MATH],
    "texture and normals": ["Texture sampling (`\"sampler\"`, `\"color_space\"`, `\"output_encoding\"`)",
                            "Mesh attributes: `tangent`, `color`, `uv1`, and `normal_map`"],
    "derivatives": ["Graph documents"],
    "noise": ["Noise: `value_noise`, `perlin_noise`, `cellular_noise`, `fbm`"],
    "matrix": ["Matrices and spaces"],
    "lighting": ["Light uniforms", "Lighting models: `lambert`, `blinn_phong`, `pbr_metallic_roughness`"],
    "surfaces": ["Lighting models: `lambert`, `blinn_phong`, `pbr_metallic_roughness`"],
}

# The two ops of the graph format itself (formats-v1 section 1), which the library does not hold;
# listed with the library's so that the page has every op a graph may name.
GRAPH_OPS = {
    "constant": {
        "category": "graph basics", "inputs": {}, "output": "value",
        "formula": "its field value: a number or 2 to 4 numbers (a float to float4), or true and false (bool to "
                   "bool4); with the optional field type (any scalar or vector: float, int, uint or bool), the value "
                   "as that type, a scalar broadcast; or 9 or 16 numbers, a float3x3 or float4x4 in column order "
                   "(type required)",
        "example": {"op": "constant", "type": "float3", "value": 0.5}, "example_value": [0.5, 0.5, 0.5],
    },
    "parameter": {
        "category": "graph basics", "inputs": {}, "output": "parameter",
        "formula": "a material uniform named by the node's id, of its field type (float, int, uint or bool scalars and "
                   "vectors, float3x3, float4x4 or texture2d); its field default (zeros when left out, the identity "
                   "for a matrix, whose numbers are its columns one after another; a texture2d takes a PNG path, "
                   "relative to the graph "
                   "file) unless the scene or the engine sets it",
        "example": {"op": "parameter", "type": "float2", "default": [0.25, 0.75]}, "example_value": [0.25, 0.75],
    },
}

PORT_TYPES = {
    "T": "T",
    "N": "N",
    "A": "A",
    "B": "bool, or a bool vector as wide as T",
    "color": "colour (float3 or float4)",
    "float2|float3": "float2 or float3",
    "matrix": "float3x3 or float4x4",
    "matrix|vector": "float3x3, float4x4, float3 or float4",
}
OUTPUT_TYPES = {
    "T": "T",
    "bool": "bool",
    "bool_T": "a bool as wide as T",
    "float_A": "a float as wide as its input",
    "int_A": "an int as wide as its input",
    "uint_A": "a uint as wide as its input",
    "swizzle": "float to float4: one component per letter of `components`",
    "concat": "float2 to float4: the inputs' components concatenated",
    "color": "colour: the width of the colour input",
    "mul": "a matrix times a matrix: that matrix type; a matrix times a vector: the vector's type",
    "matrix": "the type of the matrix a",
    "columns": "float3x3 (three float3 columns) or float4x4 (four float4 columns)",
    "column": "float3 of a float3x3, float4 of a float4x4",
    "components": "one output per component of its input, that input's element type",
    "surface": "surface (a graph's output)",
    "value": "the type of its value (or its field type)",
    "parameter": "its field type",
}


def public_ops(nodes):
    return {name: op for name, op in nodes["ops"].items() if not op.get("internal")}


def reference_ops(nodes):
    """What the page lists: the library's public ops and the graph format's own two."""
    return dict(public_ops(nodes), **GRAPH_OPS)


def problems(nodes):
    """What keeps the reference from being written: one line per missing or malformed field, as
    'stdlib/nodes.json: /ops/NAME/FIELD: error: ...'."""
    out = []

    def bad(name, field, message):
        out.append("stdlib/nodes.json: /ops/%s/%s: error: %s" % (name, field, message))

    for name, op in public_ops(nodes).items():
        for field in ("category", "formula"):
            if not isinstance(op.get(field), str) or not op[field].strip():
                bad(name, field, "a public op needs a '%s' (a non-empty string) for docs/nodes.md" % field)
        example = op.get("example")
        if not isinstance(example, dict) or example.get("op") != name:
            bad(name, "example", "a public op needs an 'example': a node object whose op is '%s'" % name)
        helpers = op.get("example_nodes", {})
        if not isinstance(helpers, dict) or not all(isinstance(n, dict) and "op" in n for n in helpers.values()):
            bad(name, "example_nodes", "must be an object of node objects (id -> node)")
        if "example_value" in op:
            value = op["example_value"]
            if (not isinstance(value, list) or not 1 <= len(value) <= 4 or
                    not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value)):
                bad(name, "example_value", "must be a list of 1 to 4 numbers (the example's value)")
    return out


def fmt_json(value):
    return json.dumps(value, separators=(", ", ": "))


def port_rows(op):
    rows = []
    for port, spec in op.get("inputs", {}).items():
        default = None
        if isinstance(spec, dict):
            ptype = spec.get("type", "T")
            if "default" in spec:
                d = spec["default"]
                default = ("default: the `%s` node" % d["op"] if isinstance(d, dict) and "op" in d
                           else "default `%s`" % fmt_json(d))
        else:
            ptype = spec
        optional = ptype.endswith("?")
        ptype = ptype.rstrip("?")
        if optional and default is None:
            default = "optional (left out)"
        rows.append((port, PORT_TYPES.get(ptype, ptype), default or "required"))
    return rows


class Library:
    """Properties a compound has through the ops of its body (as compiler/frontend/node_library.cpp
    derives them): its domain, whether it is per-light, fragment-only, and what mesh data it needs."""

    def __init__(self, nodes):
        self.ops = dict(nodes["ops"], **GRAPH_OPS)

    def body_ops(self, name):
        return [n["op"] for n in self.ops[name].get("nodes", {}).values() if n.get("op") in self.ops]

    def derived(self, name, field, seen=None):
        op = self.ops[name]
        if op.get(field) or op.get("primitive"):
            return op.get(field)
        seen = (seen or set()) | {name}
        for inner in self.body_ops(name):
            if inner not in seen:
                value = self.derived(inner, field, seen)
                if value:
                    return value
        return None

    def per_light(self, name):
        op = self.ops[name]
        if op.get("primitive"):
            return bool(op.get("per_light"))
        body = self.body_ops(name)
        return "light_sum" not in body and any(self.per_light(inner) for inner in body if inner != name)


def notes(lib, name):
    out = []
    domain = lib.derived(name, "domain")
    if domain == "post_process":
        out.append("post-process graphs only (`\"kind\": \"post_process\"`)")
    elif domain == "surface":
        out.append("material graphs only")
    if lib.per_light(name):
        out.append("per light: only inside a `light_sum`")
    if lib.derived(name, "fragment_only"):
        out.append("fragment stage only (not in a displacement)")
    mesh = lib.derived(name, "mesh_data")
    if mesh == "triangles":
        out.append("needs a triangle mesh (a geometry stage)")
    elif mesh == "attributes":
        out.append("reads a mesh attribute")
    if name in GRAPH_OPS:
        out.append("the graph format's own (formats-v1 section 1)")
    elif lib.ops[name].get("expanded"):
        out.append("built in: the IR builder expands it into other ops")
    elif lib.ops[name].get("primitive"):
        out.append("primitive (each backend implements it)")
    else:
        out.append("compound (a graph of other ops in stdlib/nodes.json)")
    return out


def anchor(text):
    """GitHub's anchor of a heading: lower case, spaces to hyphens, other punctuation dropped."""
    return "".join(c for c in text.lower().replace(" ", "-") if c.isalnum() or c in "-_")


def heading_link(heading):
    return "[%s](formats.md#%s)" % (heading.replace("`", "").replace("\\", ""), anchor(heading))


def render(nodes):
    ops = reference_ops(nodes)
    lib = Library(nodes)
    categories = sorted({op["category"] for op in ops.values()},
                        key=lambda c: (CATEGORY_ORDER.index(c) if c in CATEGORY_ORDER else len(CATEGORY_ORDER), c))
    lines = [
        "# fenyx node reference",
        "",
        "<!-- Generated from stdlib/nodes.json by scripts/generate_node_reference.py: do not edit. -->",
        "",
        "Every op a graph may name: the node library `stdlib/nodes.json`'s and the graph format's own "
        "`constant` and `parameter`; what the graph format says about nodes, references and fields is "
        "in formats-v1 section 1 and [formats.md](formats.md). The longer accounts of the math and colour ops and of noise (edges, "
        "precision, tolerances across the GLSL, HLSL and CPU paths) are in formats.md, "
        "%s and %s." % (heading_link(MATH), heading_link(CATEGORY_DOCS["noise"][0])),
        "",
        "Types: `T` is one type shared by all of an op's T ports and its T output, a scalar broadcasting "
        "into it: a float to float4 unless the op's \"Types\" line lists int, uint or bool (see " +
        heading_link(INTEGER) + "); `N` and "
        "`A` are any scalar or vector; a colour is a "
        "float3 or a float4 (alpha passes through unless said otherwise). Ops are componentwise over T "
        "unless said otherwise. An example's value is what the node gives with its constant inputs "
        "(tests/schema/check_node_reference.py checks every example with `fenyx check` and draws every "
        "value on the CPU reference, on the GLSL and HLSL paths, through OpenGL 4.1 and 3.3 and in WebGL 2).",
        "",
        "%d ops in %d groups:" % (len(ops), len(categories)),
        "",
    ]
    for category in categories:
        names = sorted(n for n, op in ops.items() if op["category"] == category)
        lines.append("- **%s**: %s" % (category, ", ".join("[`%s`](#%s)" % (n, anchor(n)) for n in names)))
    for category in categories:
        lines += ["", "## %s" % category[0].upper() + category[1:]]
        if category in CATEGORY_DOCS:
            lines += ["", "More in formats.md: " + ", ".join(heading_link(h) for h in CATEGORY_DOCS[category]) + "."]
        for name in sorted(n for n, op in ops.items() if op["category"] == category):
            op = ops[name]
            lines += ["", "### %s" % name, ""]
            rows = port_rows(op)
            if rows:
                lines.append("- Inputs: " + "; ".join("`%s`: %s, %s" % r for r in rows))
            else:
                lines.append("- Inputs: none")
            fields = [k for k in op["example"] if k not in ("op", "inputs", "comment", "description")]
            if fields:  # members of the node besides its inputs, as the example shows them
                lines.append("- Fields: " + ", ".join("`%s` (as in the example)" % k for k in fields))
            if "types" in op:
                lines.append("- Types: T's element is " + ", ".join(op["types"]) + " (scalars and 2 to 4 vectors)")
            output = op.get("output", "")
            lines.append("- Output: " + OUTPUT_TYPES.get(output, output))
            if "outputs" in op:  # named outputs: "n.NAME" reads one, a plain "n" the first
                lines.append("- Outputs: " + ", ".join("`%s`" % o for o in op["outputs"]) +
                             " (`\"n.%s\"` reads one; `\"n\"` the first; the example's value is the first)" % op["outputs"][-1])
            lines.append("- Formula: " + op["formula"])
            comment = op.get("comment")
            if comment and comment != op["formula"]:
                lines.append("- Notes: " + comment)
            lines.append("- Kind: " + "; ".join(notes(lib, name)))
            lines.append("- Example: `%s`" % fmt_json(op["example"]))
            helpers = op.get("example_nodes")
            if helpers:
                lines.append("- The nodes it reads: " +
                             ", ".join("`%s` = `%s`" % (k, fmt_json(v)) for k, v in helpers.items()))
            if "example_value" in op:
                lines.append("- Its value: `%s`" % fmt_json(op["example_value"]))
            else:
                lines.append("- Its value: depends on the mesh, the scene or the pixel")
    internal = sorted(n for n, op in nodes["ops"].items() if op.get("internal"))
    lines += ["", "## Internal ops", "",
              "The library's compounds use these; a graph cannot name them: %s." %
              ", ".join("`%s`" % n for n in internal), ""]
    return "\n".join(lines)


def main(argv):
    check = "--check" in argv
    args = [a for a in argv if a != "--check"]
    nodes_path = args[0] if args else os.path.join(ROOT, "stdlib", "nodes.json")
    out_path = args[1] if len(args) > 1 else os.path.join(ROOT, "docs", "nodes.md")
    with open(nodes_path) as f:
        nodes = json.load(f)
    errors = problems(nodes)
    if errors:
        for line in errors:
            print(line, file=sys.stderr)
        return 1
    text = render(nodes)
    if check:
        try:
            with open(out_path) as f:
                current = f.read()
        except OSError:
            current = None
        if current != text:
            print("%s is out of date: run python3 scripts/generate_node_reference.py" % out_path, file=sys.stderr)
            return 1
        return 0
    with open(out_path, "w") as f:
        f.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
