#!/usr/bin/env python3
"""Writes schemas/graph.schema.json from the node library (stdlib/nodes.json), so that the schema an
editor validates and completes graphs with lists exactly the ops, ports and fields the compiler
accepts, and schemas/node.schema.json, the schema of node definitions ("kind": "node"), whose
bodies are node tables of the same ops. tests/schema checks that the checked-in schemas are what
this script writes.

usage: python3 schemas/generate_graph_schema.py [--check] [NODES_JSON] [OUT [NODE_OUT]]
"""
import copy
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

IDENTIFIER = "^[A-Za-z_][A-Za-z0-9_]*$"
# A node definition's op: LIBRARY.NAME (docs/formats.md, "Node definitions and imports").
QUALIFIED = "^[A-Za-z_][A-Za-z0-9_]*\\.[A-Za-z_][A-Za-z0-9_]*$"
NUMERIC = ["float", "float2", "float3", "float4"]
WIDTH = {"float": 1, "float2": 2, "float3": 3, "float4": 4}
# The integer and boolean types (docs/formats.md "Integer and boolean types"): parameters and
# constants may have them; their values are whole numbers or booleans.
INTEGER = [s + w for s in ("int", "uint") for w in ("", "2", "3", "4")]
BOOLEAN = ["bool" + w for w in ("", "2", "3", "4")]
VALUE_TYPES = NUMERIC + INTEGER + BOOLEAN
# Matrices (docs/formats.md, "Matrices and spaces"): their numbers, in column order; a matrix port
# takes a node reference only (no constant broadcasts into a matrix).
MATRIX = {"float3x3": 9, "float4x4": 16}


def width_of(t):
    return int(t[-1]) if t[-1].isdigit() else 1

# Hover help for the ops of formats-v1 section 1 (the library's own comments are added after).
HELP = {
    "parameter": "a material uniform named by its id (a texture2d takes a PNG path, relative to the graph file)",
    "constant": "a constant value",
    "static_switch": "the input named after the value of its 'switch', a static parameter, chosen at compile "
                     "time: the other branches are left out of that variant (docs/formats.md, \"Static switches and "
                     "variants\")",
    "texcoord": "the mesh's uv0 (float2)",
    "world_position": "the world-space position (float3)",
    "world_normal": "the interpolated world-space normal, normalized (float3)",
    "view_direction": "normalize(eyePosition - worldPos) (float3)",
    "eye_position": "the camera position (float3)",
    "ambient_light": "the scene's ambient light (float4)",
    "add": "a + b", "subtract": "a - b", "multiply": "a * b (componentwise)", "divide": "a / b",
    "min": "min(a, b)", "max": "max(a, b)", "pow": "pow(a, b)",
    "negate": "-a", "abs": "abs(a)", "saturate": "clamp(a, 0, 1)", "normalize": "a / length(a)",
    "sqrt": "sqrt(a)", "sin": "sin(a)", "cos": "cos(a)", "floor": "floor(a)", "fract": "a - floor(a)",
    "dot": "dot(a, b) (float)", "length": "length(a) (float)", "cross": "cross(a, b) (float3)",
    "reflect": "reflect(i, n)", "clamp": "clamp(x, low, high)", "lerp": "a + (b - a) * t",
    "smoothstep": "smoothstep(low, high, x)", "step": "x < edge ? 0 : 1",
    "swizzle": "1 to 4 components of a, as letters of xyzw or of rgba",
    "combine": "the inputs present (x, y, z, w), concatenated into 2 to 4 components",
    "sample": "texture sampled at uv (float4); linear filtering, repeat",
    "light_sum": "the sum of value over every light of the scene",
    "to_light": "per light: the unit vector to the light (only inside a light_sum)",
    "light_diffuse": "per light: its diffuse colour (only inside a light_sum)",
    "light_specular": "per light: its specular colour (only inside a light_sum)",
    "light_factor": "per light: spot cone factor times distance attenuation, 1 for a directional light",
    "phong": "ambient + Lambert diffuse + Phong specular over every light (a surface)",
    "unlit": "a surface of one colour",
}


def value_schema(port_type):
    """The JSON a port of this type takes: a constant of the right width (a scalar broadcasts) or a
    node reference."""
    ref = {"$ref": "#/definitions/reference"}
    if port_type in WIDTH:
        w = WIDTH[port_type]
        if w == 1:
            return {"anyOf": [{"type": "number"}, ref]}
        return {"anyOf": [{"type": "number"}, {"$ref": "#/definitions/vector%d" % w}, ref]}
    if port_type == "texture2d":
        return ref
    if port_type == "color":  # a float3 or float4 colour, or a float that broadcasts
        return {"anyOf": [{"type": "number"}, {"$ref": "#/definitions/vector3"},
                          {"$ref": "#/definitions/vector4"}, ref]}
    if port_type in ("matrix", "matrix|vector"):  # a matrix op's operand: a matrix is never a constant
        if port_type == "matrix":
            return ref
        return {"anyOf": [{"$ref": "#/definitions/vector3"}, {"$ref": "#/definitions/vector4"}, ref]}
    if port_type == "float2|float3":  # a noise op's point: 2D or 3D, no scalar broadcast
        return {"anyOf": [{"$ref": "#/definitions/vector2"}, {"$ref": "#/definitions/vector3"}, ref]}
    return {"$ref": "#/definitions/value"}  # T, N, A, B: any scalar or vector


def port_spec(spec):
    """(type, required) of a port of nodes.json: "T", "N?", "float3" or {type, default}."""
    if isinstance(spec, dict):
        return spec.get("type", "T"), "default" not in spec
    optional = spec.endswith("?")
    return spec.rstrip("?"), not optional


def op_schema(name, op):
    inputs, required = {}, []
    for port, spec in op.get("inputs", {}).items():
        ptype, req = port_spec(spec)
        s = dict(value_schema(ptype))
        if ptype == "color":
            kind = "float3 or float4 colour"
        elif ptype == "matrix":
            kind = "float3x3 or float4x4"
        elif ptype == "matrix|vector":
            kind = "float3x3, float4x4, float3 or float4"
        else:
            kind = ptype if ptype in WIDTH or ptype in ("texture2d", "float2|float3") else "numeric"
        s["description"] = "%s input '%s'%s" % (kind,
                                               port, "" if req else " (optional)")
        inputs[port] = s
        if req:
            required.append(port)
    props = {"op": {"const": name}, "comment": {}, "description": {}}
    inputs_schema = {"type": "object", "properties": inputs, "additionalProperties": False}
    if required:
        inputs_schema["required"] = required
    if name == "combine":
        inputs_schema["minProperties"] = 1
    props["inputs"] = inputs_schema
    schema = {"type": "object", "properties": props, "additionalProperties": False}
    if required:
        schema["required"] = ["op", "inputs"]
    if name == "swizzle":
        props["components"] = {"type": "string", "pattern": "^([xyzw]{1,4}|[rgba]{1,4})$",
                               "description": "1 to 4 letters, all of xyzw or all of rgba"}
        schema["required"] = ["op", "inputs", "components"]
    if name == "fbm":
        props["octaves"] = {"type": "integer", "minimum": 1, "maximum": 8,
                            "description": "how many octaves of the noise are summed (1 to 8)"}
        props["noise"] = {"enum": ["value", "perlin", "cellular"], "description": "the noise that is summed"}
        schema["required"] = ["op", "inputs", "octaves", "noise"]
    if name == "matrix_column":
        props["column"] = {"type": "integer", "minimum": 0, "maximum": 3,
                           "description": "which column (from 0; below 3 for a float3x3)"}
        schema["required"] = ["op", "inputs", "column"]
    if name == "transform":
        spaces = {"enum": ["object", "world", "view", "tangent"]}
        props["from"] = dict(spaces, description="the space `in` is in")
        props["to"] = dict(spaces, description="the space of the result")
        props["kind"] = {"enum": ["point", "vector", "normal"],
                         "description": "what `in` is: a point, a vector (keeps its length), or a normal "
                                        "(by the inverse transpose, renormalized)"}
        schema["required"] = ["op", "inputs", "from", "to", "kind"]
    return schema


def typed_value(t):
    """The JSON a parameter default or a constant value of type t takes (a scalar broadcasts)."""
    w = width_of(t)
    if t in BOOLEAN:
        item = {"type": "boolean"}
    elif t in INTEGER:
        item = {"type": "integer", "minimum": -2147483648 if t.startswith("int") else 0,
                "maximum": 2147483647 if t.startswith("int") else 4294967295}
    else:
        item = {"type": "number"}
    if w == 1:
        return item
    return {"anyOf": [item, {"type": "array", "items": item, "minItems": w, "maxItems": w}]}


def matrix_value(t):
    n = MATRIX[t]
    return {"type": "array", "items": {"type": "number"}, "minItems": n, "maxItems": n,
            "description": "%d numbers: the columns one after another" % n}


def parameter_schema():
    defaults = []
    for t in VALUE_TYPES:
        defaults.append({"if": {"properties": {"type": {"const": t}}},
                         "then": {"properties": {"default": typed_value(t)}}})
    for t in MATRIX:
        defaults.append({"if": {"properties": {"type": {"const": t}}},
                         "then": {"properties": {"default": matrix_value(t)}}})
    defaults.append({"if": {"properties": {"type": {"const": "texture2d"}}},
                     "then": {"properties": {"default": {"type": "string", "minLength": 1,
                                                         "description": "a PNG path, relative to the graph file"}}}})
    # "sampler" and "color_space" belong to texture2d parameters only (docs/formats.md, "Texture sampling").
    defaults.append({"if": {"properties": {"type": {"enum": VALUE_TYPES + list(MATRIX) + ["enum"]}}},
                     "then": {"not": {"anyOf": [{"required": ["sampler"]}, {"required": ["color_space"]}]}}})
    # Static parameters (docs/formats.md, "Static switches and variants"): a bool, or an enum of its
    # "values"; "values" belongs to the enum only.
    defaults.append({"if": {"properties": {"type": {"const": "enum"}}, "required": ["type"]},
                     "then": {"properties": {"static": {"const": True},
                                             "default": {"type": "string", "pattern": IDENTIFIER}},
                              "required": ["static", "values"]},
                     "else": {"not": {"required": ["values"]}}})
    defaults.append({"if": {"properties": {"static": {"const": True}}, "required": ["static"]},
                     "then": {"properties": {"type": {"enum": ["bool", "enum"]}}}})
    wrap = {"enum": ["repeat", "clamp", "mirror"]}
    return {
        "type": "object",
        "properties": {
            "op": {"const": "parameter"},
            "type": {"enum": VALUE_TYPES + list(MATRIX) + ["texture2d", "enum"],
                     "description": "the parameter's type (enum: a static parameter's named values)"},
            "static": {"type": "boolean",
                       "description": "fixed at compile time (a bool or an enum): each value is a variant, chosen "
                                      "between by static_switch nodes"},
            "values": {"type": "array", "items": {"type": "string", "pattern": IDENTIFIER, "not": {"const": "switch"}},
                       "minItems": 1, "maxItems": 256, "uniqueItems": True,
                       "description": "a static enum's values, in order (at most 256, the variant limit; "
                                      "not 'switch', a static_switch's selector input)"},
            "default": {"description": "the default value: numbers for a numeric type (whole ones for int and "
                                       "uint; a matrix's columns one after another, the identity when left out), "
                                       "true or false for bool, a PNG path for texture2d"},
            "sampler": {
                "type": "object",
                "description": "texture2d only: how it is sampled (default: linear, no mipmaps, repeat)",
                "properties": {
                    "filter": {"enum": ["nearest", "linear"], "description": "texel filter (default linear)"},
                    "mipmaps": {"type": "boolean",
                                "description": "generate the mip chain at upload and filter trilinearly "
                                               "(default false: level 0 only)"},
                    "wrap": {"anyOf": [wrap, {"type": "array", "items": wrap, "minItems": 2, "maxItems": 2}],
                             "description": "address mode for u and v, or a pair [u, v] (default repeat)"},
                },
                "additionalProperties": False,
            },
            "color_space": {"enum": ["linear", "srgb"],
                            "description": "texture2d only: srgb texels are decoded to linear before filtering "
                                           "(default linear: read as they are)"},
            "comment": {}, "description": {},
        },
        "required": ["op", "type"],
        "additionalProperties": False,
        "allOf": defaults,
    }


def constant_schema():
    typed = [{"if": {"properties": {"type": {"const": t}}, "required": ["type"]},
              "then": {"properties": {"value": typed_value(t)}}} for t in INTEGER + BOOLEAN]
    return {
        "type": "object",
        "properties": {
            "op": {"const": "constant"},
            "value": {"anyOf": [{"type": "number"}, {"$ref": "#/definitions/vector"}, {"type": "boolean"},
                                {"$ref": "#/definitions/booleans"}, matrix_value("float3x3"),
                                matrix_value("float4x4")]},
            "type": {"enum": VALUE_TYPES + list(MATRIX),
                     "description": "optional: the constant's type (a scalar value broadcasts to a vector); "
                                    "required for a matrix"},
            "comment": {}, "description": {},
        },
        "required": ["op", "value"],
        "additionalProperties": False,
        "allOf": typed + [{"if": {"properties": {"type": {"const": t}}, "required": ["type"]},
                              "then": {"properties": {"value": matrix_value(t)}}} for t in MATRIX] +
                 [{"if": {"properties": {"value": {"type": "array", "minItems": 5}}, "required": ["value"]},
                   "then": {"required": ["type"]}}],
    }


def static_switch_schema():
    return {
        "type": "object",
        "properties": {
            "op": {"const": "static_switch"},
            "inputs": {"type": "object", "propertyNames": {"pattern": IDENTIFIER},
                       "properties": {"switch": {"$ref": "#/definitions/reference"}},
                       "additionalProperties": {"$ref": "#/definitions/value"}, "required": ["switch"],
                       "description": "switch: a static parameter; then one branch per value of it, named after "
                                      "the value (a bool's true and false), all of one type"},
            "comment": {}, "description": {},
        },
        "required": ["op", "inputs"],
        "additionalProperties": False,
    }


def build(nodes):
    ops = {name: op for name, op in nodes["ops"].items() if not op.get("internal")}
    names = ["parameter", "constant", "static_switch"] + sorted(ops)
    definitions = {
        "identifier": {"type": "string", "pattern": IDENTIFIER},
        "reference": {"type": "string", "pattern": "^[A-Za-z_][A-Za-z0-9_]*(\\.[A-Za-z_][A-Za-z0-9_]*)?$",
                      "description": "a node id ('id') or a node's named output ('id.out'; a node definition's "
                                     "use: 'id.OUTPUT')"},
        "vector": {"type": "array", "items": {"type": "number"}, "minItems": 2, "maxItems": 4},
        "vector2": {"type": "array", "items": {"type": "number"}, "minItems": 2, "maxItems": 2},
        "vector3": {"type": "array", "items": {"type": "number"}, "minItems": 3, "maxItems": 3},
        "vector4": {"type": "array", "items": {"type": "number"}, "minItems": 4, "maxItems": 4},
        "booleans": {"type": "array", "items": {"type": "boolean"}, "minItems": 2, "maxItems": 4},
        "imports": {"type": "array", "items": {"type": "string", "minLength": 1},
                    "description": "node definition files used by this document, relative to it (else to each "
                                   "library folder, -L, in order)"},
        "value": {"anyOf": [{"type": "number"}, {"$ref": "#/definitions/vector"}, {"type": "boolean"},
                            {"$ref": "#/definitions/booleans"}, {"$ref": "#/definitions/reference"}],
                  "description": "a number, an array of 2 to 4 numbers, true or false (or 2 to 4 of them), or a "
                                 "node reference"},
        "op.parameter": parameter_schema(),
        "op.constant": constant_schema(),
        "op.static_switch": static_switch_schema(),
    }
    branches = []
    for name in names:
        if name in ops:
            s = op_schema(name, ops[name])
            definitions["op." + name] = s
        help_text = HELP.get(name, "")
        # The op's comment; where neither HELP nor a comment says anything, the formula of the node
        # reference (docs/nodes.md).
        op = ops.get(name, {})
        text = op.get("comment") or (None if help_text else op.get("formula"))
        if text and text not in help_text:
            help_text = (help_text + "; " if help_text else "") + text
        if help_text:
            definitions["op." + name]["description"] = help_text
        branches.append({"if": {"properties": {"op": {"const": name}}, "required": ["op"]},
                         "then": {"$ref": "#/definitions/op." + name}})
    definitions["op.definition"] = {
        "type": "object",
        "description": "a use of a node definition the document imports (LIBRARY.NAME): its inputs by name",
        "properties": {"op": {"type": "string"},
                       "inputs": {"type": "object", "propertyNames": {"pattern": IDENTIFIER},
                                  "additionalProperties": {"$ref": "#/definitions/value"}},
                       "comment": {}, "description": {}},
        "additionalProperties": False,
    }
    branches.append({"if": {"properties": {"op": {"type": "string", "pattern": QUALIFIED}}, "required": ["op"]},
                     "then": {"$ref": "#/definitions/op.definition"}})
    definitions["node"] = {
        "type": "object",
        "properties": {"op": {"anyOf": [{"enum": names}, {"type": "string", "pattern": QUALIFIED}],
                              "description": "the node's operation: a stdlib op, or LIBRARY.NAME of an imported "
                                             "node definition"}},
        "required": ["op"],
        "allOf": branches,
    }
    return {
        "$schema": "http://json-schema.org/draft-07/schema#",
        "$id": "urn:fenyx:schema:graph:1",
        "title": "fenyx material graph",
        "description": "A fenyx material graph (formats-v1 section 1). Generated from stdlib/nodes.json by "
                       "schemas/generate_graph_schema.py: do not edit.",
        "type": "object",
        "properties": {
            "fenyx": {"const": 1, "description": "the format version: the integer 1"},
            "name": {"type": "string", "pattern": IDENTIFIER,
                     "description": "the material's name (default: the file's stem); names the output files"},
            "kind": {"enum": ["material", "post_process"],
                     "description": "material (default): shades a surface; post_process: shades each pixel of "
                                    "the rendered image in a compute stage"},
            "imports": {"$ref": "#/definitions/imports"},
            "nodes": {"type": "object", "propertyNames": {"pattern": IDENTIFIER},
                      "additionalProperties": {"$ref": "#/definitions/node"},
                      "description": "node id -> node"},
            "output": {"$ref": "#/definitions/reference",
                       "description": "the result: a surface, or a float4 colour (treated as unlit)"},
            "displacement": {"$ref": "#/definitions/reference",
                             "description": "a float node: moves the surface along its normal on the tessellated "
                                            "mesh (needs 'tessellation')"},
            "tessellation": {
                "description": "how finely the mesh's triangles are tessellated: one factor, or per edge "
                               "from its distance to the eye (integer partitioning)",
                "oneOf": [
                    {"type": "object", "properties": {"factor": {"type": "number", "minimum": 1, "maximum": 64}},
                     "required": ["factor"], "additionalProperties": False},
                    {"type": "object", "properties": {"lod": {
                        "type": "object",
                        "properties": {"near": {"type": "number", "minimum": 0},
                                       "far": {"type": "number", "minimum": 0},
                                       "max": {"type": "number", "minimum": 1, "maximum": 64},
                                       "min": {"type": "number", "minimum": 1, "maximum": 64}},
                        "additionalProperties": False}},
                     "required": ["lod"], "additionalProperties": False}]},
            "sprites": {"type": "object", "properties": {"size": {"type": "number", "exclusiveMinimum": 0}},
                        "required": ["size"], "additionalProperties": False,
                        "description": "a particle material: each point of a points mesh drawn as a camera-facing "
                                       "square of `size` world units whose uv covers it"},
            "render_state": {
                "type": "object",
                "properties": {
                    "blend": {"enum": ["opaque", "masked", "blend", "additive"]},
                    "premultiplied": {"type": "boolean", "description": "blend only: rgb already multiplied by alpha"},
                    "alpha_cutoff": {"type": "number", "minimum": 0, "maximum": 1,
                                     "description": "masked only: discarded below it (default 0.5)"},
                    "cull": {"enum": ["none", "back", "front"]},
                    "double_sided": {"type": "boolean"},
                    "depth_test": {"type": "boolean"},
                    "depth_write": {"type": "boolean",
                                    "description": "default: true for opaque and masked, false for blend and additive"},
                },
                "additionalProperties": False,
                "description": "blending, culling and depth (docs/formats.md, \"Render state\")"},
            "comment": {}, "description": {},
        },
        "required": ["fenyx", "nodes", "output"],
        "additionalProperties": False,
        "definitions": definitions,
    }


# A type of a node definition's input or output: a type name, or "T" (its generic type).
PORT_TYPES = ["T"] + VALUE_TYPES + list(MATRIX) + ["texture2d", "surface"]


def build_node_schema(graph_schema):
    """The node definition schema: the graph schema's definitions (a body is a node table of the
    same ops), with references that may also name an input ("$x")."""
    definitions = copy.deepcopy(graph_schema["definitions"])
    # Static parameters and their switches belong to the material, as parameters do.
    del definitions["op.static_switch"]
    node = definitions["node"]
    node["properties"]["op"]["anyOf"][0]["enum"].remove("static_switch")
    node["allOf"] = [b for b in node["allOf"] if b["if"]["properties"]["op"].get("const") != "static_switch"]
    definitions["reference"] = {
        "type": "string", "pattern": "^([A-Za-z_][A-Za-z0-9_]*(\\.[A-Za-z_][A-Za-z0-9_]*)?|\\$[A-Za-z_][A-Za-z0-9_]*)$",
        "description": "a body node ('id'), its named output ('id.OUTPUT') or an input of the definition ('$x')"}
    port = {"anyOf": [
        {"enum": PORT_TYPES},
        {"type": "object", "properties": {
            "type": {"enum": PORT_TYPES},
            "default": {"anyOf": [{"type": "number"}, {"$ref": "#/definitions/vector"}, {"type": "boolean"},
                                  {"$ref": "#/definitions/booleans"},
                                  {"type": "object", "properties": {"op": {"type": "string"}}, "required": ["op"],
                                   "additionalProperties": False}],
                        "description": "a constant, or {\"op\": NAME}: a stdlib op without inputs"},
            "comment": {}, "description": {}},
         "required": ["type"], "additionalProperties": False}]}
    return {
        "$schema": "http://json-schema.org/draft-07/schema#",
        "$id": "urn:fenyx:schema:node:1",
        "title": "fenyx node definition",
        "description": "A node definition (docs/formats.md, \"Node definitions and imports\"): typed inputs, named "
                       "typed outputs and a body of nodes, used by a graph that imports it as \"op\": "
                       "\"LIBRARY.NAME\". Generated by schemas/generate_graph_schema.py: do not edit.",
        "type": "object",
        "properties": {
            "fenyx": {"const": 1, "description": "the format version: the integer 1"},
            "kind": {"const": "node"},
            "library": {"type": "string", "pattern": IDENTIFIER, "description": "the namespace: LIBRARY of LIBRARY.NAME"},
            "name": {"type": "string", "pattern": IDENTIFIER, "description": "NAME of LIBRARY.NAME"},
            "imports": {"$ref": "#/definitions/imports"},
            "inputs": {"type": "object", "propertyNames": {"pattern": IDENTIFIER}, "additionalProperties": port,
                       "description": "input name -> type, or {\"type\", \"default\"}; the body reads it as \"$name\""},
            "outputs": {"type": "object", "propertyNames": {"pattern": IDENTIFIER},
                        "additionalProperties": {"enum": PORT_TYPES}, "minProperties": 1,
                        "description": "output name -> type; a plain reference to a use reads the first"},
            "nodes": {"type": "object", "propertyNames": {"pattern": IDENTIFIER},
                      "additionalProperties": {"$ref": "#/definitions/node"}, "description": "the body"},
            "results": {"type": "object", "propertyNames": {"pattern": IDENTIFIER},
                        "additionalProperties": {"$ref": "#/definitions/reference"},
                        "description": "output name -> its value: a body node or an input"},
            "comment": {}, "description": {},
        },
        "required": ["fenyx", "kind", "library", "name", "outputs", "nodes", "results"],
        "additionalProperties": False,
        "definitions": definitions,
    }


def main(argv):
    check = "--check" in argv
    args = [a for a in argv if a != "--check"]
    nodes_path = args[0] if args else os.path.join(ROOT, "stdlib", "nodes.json")
    out_path = args[1] if len(args) > 1 else os.path.join(HERE, "graph.schema.json")
    node_out_path = args[2] if len(args) > 2 else os.path.join(HERE, "node.schema.json")
    with open(nodes_path) as f:
        nodes = json.load(f)
    graph = build(nodes)
    outputs = [(out_path, json.dumps(graph, indent=2) + "\n"),
               (node_out_path, json.dumps(build_node_schema(graph), indent=2) + "\n")]
    for path, text in outputs:
        if check:
            with open(path) as f:
                if f.read() != text:
                    print("%s is out of date: run python3 schemas/generate_graph_schema.py" % path, file=sys.stderr)
                    return 1
        else:
            with open(path, "w") as f:
                f.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
