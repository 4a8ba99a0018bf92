// The loader and the type checker on malformed graphs: each case is a document and the exact
// diagnostic lines (`FILE: /json/pointer: error: message`, formats-v1 section 5) it must produce.
// Every case must fail to load, never crash, and report each independent error once, in document
// order; the valid cases at the end must load with no diagnostic at all.
#include <gtest/gtest.h>

#include "test_support.h"

namespace fenyx::test {
namespace {

struct Case {
  const char* name;
  std::string graph;
  std::string expected;  // the diagnostics, one line each; "" = the graph is valid
};

// A valid wrapper around a node table: {"fenyx": 1, "nodes": {NODES}, "output": "OUT"}.
std::string graphWith(const std::string& nodes, const std::string& output) {
  return R"({"fenyx": 1, "nodes": {)" + nodes + R"(}, "output": ")" + output + R"("})";
}

std::string nested(int depth) {
  return graphWith(R"("c": {"op": "constant", "value": )" + std::string(size_t(depth), '[') +
                       std::string(size_t(depth), ']') + "}",
                   "c");
}

const std::vector<Case>& cases() {
  static const std::vector<Case> kCases = {
      // --- The document itself.
      {"InvalidJson", R"({"fenyx": 1, "nodes": {)",
       "bad.json: /nodes: error: invalid JSON at line 1, column 24: syntax error while parsing object key - "
       "unexpected end "
       "of input; expected string literal\n"},
      {"InvalidJsonSecondLine", "{\"fenyx\": 1,\n  \"nodes\": {,}}",
       "bad.json: /nodes: error: invalid JSON at line 2, column 13: syntax error while parsing object key - "
       "unexpected ','; "
       "expected string literal\n"},
      {"TrailingGarbage", graphWith(R"("c": {"op": "constant", "value": [1, 1, 1, 1]})", "c") + " x",
       "bad.json: /: error: invalid JSON at line 1, column 88: syntax error while parsing value - invalid "
       "literal; last "
       "read: '\"c\"} x'; expected end of input\n"},
      {"EmptyDocument", "", "bad.json: /: error: the document is empty\n"},
      {"WhitespaceOnly", " \n\t\n", "bad.json: /: error: the document is empty\n"},
      {"TopLevelArray", "[1, 2]", "bad.json: /: error: expected a graph object, got array\n"},
      {"TopLevelString", "\"graph\"", "bad.json: /: error: expected a graph object, got string\n"},
      {"TopLevelNull", "null", "bad.json: /: error: expected a graph object, got null\n"},
      {"DuplicateKey",
       R"({"fenyx": 1, "nodes": {"c": {"op": "texcoord"}, "c": {"op": "texcoord"}}, "output": "c"})",
       "bad.json: /nodes/c: error: duplicate key 'c'\n"},
      {"DuplicateTopLevelKey", R"({"fenyx": 1, "fenyx": 1})",
       "bad.json: /fenyx: error: duplicate key 'fenyx'\n"},
      {"DuplicateInputKey", graphWith(R"("c": {"op": "add", "inputs": {"a": 1, "a": 2}})", "c"),
       "bad.json: /nodes/c/inputs/a: error: duplicate key 'a'\n"},
      {"NestingDeeperThan64", nested(70),
       "bad.json: "
       "/nodes/c/value/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/"
       "0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0: error: nesting is deeper than 64 levels\n"},
      // 64 levels (the root object, nodes, the node and 61 arrays) parse; the error is the value's.
      {"NestingOf64IsParsed", nested(61),
       "bad.json: /nodes/c/value: error: expected an array of 2 to 4 numbers, got 1 element\n"},
      {"MissingFenyx", R"({"nodes": {"c": {"op": "constant", "value": [1, 1, 1, 1]}}, "output": "c"})",
       "bad.json: /fenyx: error: missing 'fenyx': 1 (the format version)\n"},
      {"FenyxTwo",
       R"({"fenyx": 2, "nodes": {"c": {"op": "constant", "value": [1, 1, 1, 1]}}, "output": "c"})",
       "bad.json: /fenyx: error: unsupported format version (expected the integer 1)\n"},
      {"FenyxString",
       R"({"fenyx": "1", "nodes": {"c": {"op": "constant", "value": [1, 1, 1, 1]}}, "output": "c"})",
       "bad.json: /fenyx: error: unsupported format version (expected the integer 1)\n"},
      {"FenyxFraction",
       R"({"fenyx": 1.5, "nodes": {"c": {"op": "constant", "value": [1, 1, 1, 1]}}, "output": "c"})",
       "bad.json: /fenyx: error: unsupported format version (expected the integer 1)\n"},
      {"NameNotAnIdentifier",
       R"({"fenyx": 1, "name": "my material", "nodes": {"c": {"op": "constant", "value": [1, 1, 1, 1]}}, "output": "c"})",
       "bad.json: /name: error: name 'my material' is not an identifier ([A-Za-z_][A-Za-z0-9_]*)\n"},
      {"NameStartsWithDigit",
       R"({"fenyx": 1, "name": "2d", "nodes": {"c": {"op": "constant", "value": [1, 1, 1, 1]}}, "output": "c"})",
       "bad.json: /name: error: name '2d' is not an identifier ([A-Za-z_][A-Za-z0-9_]*)\n"},
      {"NameNumber",
       R"({"fenyx": 1, "name": 5, "nodes": {"c": {"op": "constant", "value": [1, 1, 1, 1]}}, "output": "c"})",
       "bad.json: /name: error: expected a string, got number\n"},
      {"UnknownTopLevelField",
       R"({"fenyx": 1, "extra": 3, "nodes": {"c": {"op": "constant", "value": [1, 1, 1, 1]}}, "output": "c"})",
       "bad.json: /extra: error: unknown field 'extra' (fields: fenyx, name, kind, imports, nodes, "
       "output, displacement, tessellation, sprites, render_state, comment, "
       "description)\n"},
      // A missing node table is one error: the output's reference is not reported on top of it.
      {"MissingNodes", R"({"fenyx": 1, "output": "c"})", "bad.json: /nodes: error: missing 'nodes'\n"},
      {"MissingOutput", R"({"fenyx": 1, "nodes": {"c": {"op": "constant", "value": [1, 1, 1, 1]}}})",
       "bad.json: /output: error: missing 'output' (a reference to a surface or a float4 node)\n"},
      {"MissingEverything", "{}",
       "bad.json: /fenyx: error: missing 'fenyx': 1 (the format version)\n"
       "bad.json: /nodes: error: missing 'nodes'\n"
       "bad.json: /output: error: missing 'output' (a reference to a surface or a float4 node)\n"},
      // --- Node ids, ops, ports and fields. A node with an error of its own is not reported again
      // as "unknown node" where it is read.
      {"NodeIdStartsWithDigit", graphWith(R"("1c": {"op": "texcoord"})", "1c"),
       "bad.json: /nodes/1c: error: node id '1c' is not an identifier ([A-Za-z_][A-Za-z0-9_]*)\n"},
      {"NodeIdWithSlashAndTilde", graphWith(R"("a/b": {"op": "texcoord"}, "a~b": {"op": "texcoord"})", "a/b"),
       "bad.json: /nodes/a~1b: error: node id 'a/b' is not an identifier ([A-Za-z_][A-Za-z0-9_]*)\n"
       "bad.json: /nodes/a~0b: error: node id 'a~b' is not an identifier ([A-Za-z_][A-Za-z0-9_]*)\n"},
      {"NodeIdEmpty", graphWith(R"("": {"op": "texcoord"})", ""),
       "bad.json: /nodes/: error: node id '' is not an identifier ([A-Za-z_][A-Za-z0-9_]*)\n"},
      {"NodeIdTooLong",
       graphWith("\"" + std::string(300, 'n') + R"(": {"op": "texcoord"})", std::string(300, 'n')),
       "bad.json: /nodes/" + std::string(300, 'n') +
           ": error: node id is longer than 256 characters\n"
           "bad.json: /output: error: expected a surface or a float4, got float2 from node '" +
           std::string(300, 'n') + "'\n"},
      {"MissingOp", graphWith(R"("p": {"text": 1})", "p"),
       "bad.json: /nodes/p/op: error: node needs an 'op'\n"},
      {"UnknownOp", graphWith(R"("c": {"op": "blend"})", "c"),
       "bad.json: /nodes/c/op: error: unknown op 'blend'\n"},
      {"InternalOpLightField", graphWith(R"("c": {"op": "light_field", "field": "diffuse"})", "c"),
       "bad.json: /nodes/c/op: error: unknown op 'light_field'\n"},
      {"SelectWithoutCondition", graphWith(R"("c": {"op": "select", "inputs": {"a": 1, "b": 2}})", "c"),
       "bad.json: /nodes/c/inputs/condition: error: missing input 'condition' of op 'select'\n"},
      {"InternalOpInterpolatedNormal", graphWith(R"("c": {"op": "interpolated_normal"})", "c"),
       "bad.json: /nodes/c/op: error: unknown op 'interpolated_normal'\n"},
      {"AComparisonIsNoColour",
       graphWith(
           R"("a": {"op": "less_equal", "inputs": {"a": 1, "b": 2}}, "b": {"op": "equal", "inputs": {"a": 1, "b": 2}})",
           "a"),
       "bad.json: /output: error: expected a surface or a float4, got bool from node 'a'\n"},
      {"UnknownInputPort", graphWith(R"("c": {"op": "add", "inputs": {"a": 1, "c": 2}})", "c"),
       "bad.json: /nodes/c/inputs/c: error: unknown input 'c' for op 'add' (inputs: a, b)\n"},
      {"InputOnAnOpWithoutInputs", graphWith(R"("c": {"op": "texcoord", "inputs": {"a": 1}})", "c"),
       "bad.json: /nodes/c/inputs/a: error: unknown input 'a' for op 'texcoord' (inputs: none)\n"},
      {"InputOnAParameter",
       graphWith(R"("p": {"op": "parameter", "type": "float4", "inputs": {"a": 1}})", "p"),
       "bad.json: /nodes/p/inputs/a: error: unknown input 'a' for op 'parameter' (inputs: none)\n"},
      {"UnknownField", graphWith(R"("c": {"op": "add", "value": 3, "inputs": {"a": 1, "b": 2}})", "c"),
       "bad.json: /nodes/c/value: error: unknown field 'value' for op 'add'\n"},
      {"UnknownFieldOfParameter", graphWith(R"("p": {"op": "parameter", "type": "float4", "value": 1})", "p"),
       "bad.json: /nodes/p/value: error: unknown field 'value' for op 'parameter' (fields: type, default, "
       "sampler, color_space, static, values)\n"},
      {"MissingRequiredInput", graphWith(R"("c": {"op": "add", "inputs": {"a": [1, 1, 1, 1]}})", "c"),
       "bad.json: /nodes/c/inputs/b: error: missing input 'b' of op 'add'\n"},
      {"MissingEveryInput", graphWith(R"("c": {"op": "clamp"})", "c"),
       "bad.json: /nodes/c/inputs/x: error: missing input 'x' of op 'clamp'\n"
       "bad.json: /nodes/c/inputs/low: error: missing input 'low' of op 'clamp'\n"
       "bad.json: /nodes/c/inputs/high: error: missing input 'high' of op 'clamp'\n"},
      {"ParameterWithoutType", graphWith(R"("p": {"op": "parameter"})", "p"),
       "bad.json: /nodes/p/type: error: parameter needs a 'type' (float, float2-4, int, int2-4, uint, "
       "uint2-4, bool, bool2-4, float3x3, float4x4 or texture2d)\n"},
      {"ParameterOfTypeSurface", graphWith(R"("p": {"op": "parameter", "type": "surface"})", "p"),
       "bad.json: /nodes/p/type: error: unknown parameter type 'surface' (expected float, float2-4, int, "
       "int2-4, uint, uint2-4, bool, bool2-4, float3x3, float4x4 or texture2d)\n"},
      {"ParameterOfUnknownType", graphWith(R"("p": {"op": "parameter", "type": "vec4"})", "p"),
       "bad.json: /nodes/p/type: error: unknown parameter type 'vec4' (expected float, float2-4, int, "
       "int2-4, uint, uint2-4, bool, bool2-4, float3x3, float4x4 or texture2d)\n"},
      {"ParameterDefaultWidth",
       graphWith(R"("p": {"op": "parameter", "type": "float3", "default": [1, 2]})", "p"),
       "bad.json: /nodes/p/default: error: expected 3 numbers for float3, got 2\n"},
      {"TextureDefaultEmpty",
       graphWith(R"("t": {"op": "parameter", "type": "texture2d", "default": ""})", "t"),
       "bad.json: /nodes/t/default: error: the texture path is empty\n"},
      {"ConstantWithoutValue", graphWith(R"("c": {"op": "constant"})", "c"),
       "bad.json: /nodes/c/value: error: constant needs a 'value'\n"},
      {"ConstantTypeAndValueDisagree",
       graphWith(R"("c": {"op": "constant", "type": "float4", "value": [1, 1]})", "c"),
       "bad.json: /nodes/c/value: error: expected 4 numbers for float4, got 2\n"},
      {"ConstantOfTypeTexture", graphWith(R"("c": {"op": "constant", "type": "texture2d", "value": 1})", "c"),
       "bad.json: /nodes/c/type: error: constant type must be one of float, float2-4, int, int2-4, uint, "
       "uint2-4, bool, bool2-4, float3x3, float4x4\n"},
      // --- Types (section 1: a scalar broadcasts; every other mismatch names both types).
      {"TypeMismatchSpecExample",
       graphWith(
           R"("n": {"op": "world_normal"}, "surface": {"op": "phong", "inputs": {"diffuseColor": "n"}})",
           "surface"),
       "bad.json: /nodes/surface/inputs/diffuseColor: error: expected float4, got float3 from node 'n'\n"},
      {"TypeMismatchConstant", graphWith(R"("s": {"op": "phong", "inputs": {"normal": [0, 0, 1, 0]}})", "s"),
       "bad.json: /nodes/s/inputs/normal: error: expected float3, got float4 (constant)\n"},
      {"GenericWidthMismatch",
       graphWith(
           R"("uv": {"op": "texcoord"}, "n": {"op": "world_normal"}, "s": {"op": "add", "inputs": {"a": "n", "b": "uv"}})",
           "s"),
       "bad.json: /nodes/s/inputs/b: error: expected float3, got float2 from node 'uv'\n"},
      {"GenericWidthMismatchOfConstants",
       graphWith(R"("m": {"op": "lerp", "inputs": {"a": [1, 2], "b": [1, 2, 3], "t": 0.5}})", "m"),
       "bad.json: /nodes/m/inputs/b: error: expected float2, got float3 (constant)\n"},
      {"CrossNeedsFloat3", graphWith(R"("c": {"op": "cross", "inputs": {"a": [1, 0], "b": [0, 1, 0]}})", "c"),
       "bad.json: /nodes/c/inputs/a: error: expected float3, got float2 (constant)\n"},
      {"SampleUvFloat3",
       graphWith(
           R"("t": {"op": "parameter", "type": "texture2d"}, "s": {"op": "sample", "inputs": {"texture": "t", "uv": [0, 0, 0]}})",
           "s"),
       "bad.json: /nodes/s/inputs/uv: error: expected float2, got float3 (constant)\n"},
      {"SampleOfANumber",
       graphWith(R"("s": {"op": "sample", "inputs": {"texture": [1, 1, 1, 1], "uv": [0, 0]}})", "s"),
       "bad.json: /nodes/s/inputs/texture: error: expected texture2d, got float4 (constant)\n"},
      {"SampleOfAFloat", graphWith(R"("s": {"op": "sample", "inputs": {"texture": 1, "uv": [0, 0]}})", "s"),
       "bad.json: /nodes/s/inputs/texture: error: expected texture2d, got float (constant)\n"},
      {"TextureIntoNumericPort",
       graphWith(
           R"("t": {"op": "parameter", "type": "texture2d", "default": "x.png"}, "c": {"op": "add", "inputs": {"a": "t", "b": [1, 1, 1, 1]}})",
           "c"),
       "bad.json: /nodes/c/inputs/a: error: expected a numeric value, got texture2d from node 't'\n"},
      {"TextureIntoConcretePort",
       graphWith(
           R"("t": {"op": "parameter", "type": "texture2d"}, "s": {"op": "unlit", "inputs": {"color": "t"}})",
           "s"),
       "bad.json: /nodes/s/inputs/color: error: expected float4, got texture2d from node 't'\n"},
      {"TextureIntoSwizzle",
       graphWith(
           R"("t": {"op": "parameter", "type": "texture2d"}, "s": {"op": "swizzle", "components": "x", "inputs": {"a": "t"}})",
           "s"),
       "bad.json: /nodes/s/inputs/a: error: expected a numeric value, got texture2d from node 't'\n"},
      {"SurfaceIntoNumericPort",
       graphWith(R"("s": {"op": "phong"}, "c": {"op": "multiply", "inputs": {"a": "s", "b": 2}})", "c"),
       "bad.json: /nodes/c/inputs/a: error: expected a numeric value, got surface from node 's'\n"},
      {"SurfaceIntoSurfacePort",
       graphWith(R"("s": {"op": "phong"}, "u": {"op": "unlit", "inputs": {"color": "s"}})", "u"),
       "bad.json: /nodes/u/inputs/color: error: expected float4, got surface from node 's'\n"},
      {"OutputFloat3", graphWith(R"("n": {"op": "world_normal"})", "n"),
       "bad.json: /output: error: expected a surface or a float4, got float3 from node 'n'\n"},
      {"OutputFloat", graphWith(R"("c": {"op": "constant", "value": 1})", "c"),
       "bad.json: /output: error: expected a surface or a float4, got float from node 'c'\n"},
      {"OutputTexture",
       graphWith(R"("t": {"op": "parameter", "type": "texture2d", "default": "x.png"})", "t"),
       "bad.json: /output: error: expected a surface or a float4, got texture2d from node 't'\n"},
      // A type error upstream is reported once, not again at every reader.
      {"TypeErrorReportedOnce",
       graphWith(
           R"("uv": {"op": "texcoord"}, "bad": {"op": "add", "inputs": {"a": "uv", "b": [1, 2, 3]}}, "use": {"op": "multiply", "inputs": {"a": "bad", "b": 2}}, "o": {"op": "combine", "inputs": {"x": "use", "y": [0, 1]}})",
           "o"),
       "bad.json: /nodes/bad/inputs/b: error: expected float2, got float3 (constant)\n"},
      // --- Swizzle and combine.
      {"SwizzleInvalidLetter",
       graphWith(
           R"("uv": {"op": "texcoord"}, "s": {"op": "swizzle", "components": "xq", "inputs": {"a": "uv"}})",
           "s"),
       "bad.json: /nodes/s/components: error: invalid components 'xq' (1 to 4 letters, all of xyzw or all of "
       "rgba)\n"},
      {"SwizzleMixedSets",
       graphWith(
           R"("uv": {"op": "texcoord"}, "s": {"op": "swizzle", "components": "xg", "inputs": {"a": "uv"}})",
           "s"),
       "bad.json: /nodes/s/components: error: invalid components 'xg' (1 to 4 letters, all of xyzw or all of "
       "rgba)\n"},
      // separate's outputs are the input's components: one past its width is an error at the
      // reference (each one), a name it has not at the reference too.
      {"SeparateComponentPastTheInput",
       graphWith(
           R"("uv": {"op": "texcoord"}, "s": {"op": "separate", "inputs": {"in": "uv"}}, "c": {"op": "combine", "inputs": {"x": "s.z", "y": "s.y", "z": "s.w", "w": 1}})",
           "c"),
       "bad.json: /nodes/c/inputs/x: error: node 's' separates a float2: it has no output 'z'\n"
       "bad.json: /nodes/c/inputs/z: error: node 's' separates a float2: it has no output 'w'\n"},
      {"SeparateUnknownOutput",
       graphWith(
           R"("uv": {"op": "texcoord"}, "s": {"op": "separate", "inputs": {"in": "uv"}}, "c": {"op": "combine", "inputs": {"x": "s.r", "w": 1}})",
           "c"),
       "bad.json: /nodes/c/inputs/x: error: node 's' has no output 'r' (outputs: x, y, z, w)\n"},
      {"SwizzleTooLong",
       graphWith(
           R"("uv": {"op": "texcoord"}, "s": {"op": "swizzle", "components": "xyzwx", "inputs": {"a": "uv"}})",
           "s"),
       "bad.json: /nodes/s/components: error: invalid components 'xyzwx' (1 to 4 letters, all of xyzw or all "
       "of rgba)\n"},
      {"SwizzleEmpty",
       graphWith(
           R"("uv": {"op": "texcoord"}, "s": {"op": "swizzle", "components": "", "inputs": {"a": "uv"}})",
           "s"),
       "bad.json: /nodes/s/components: error: invalid components '' (1 to 4 letters, all of xyzw or all of "
       "rgba)\n"},
      {"SwizzleUpperCase",
       graphWith(
           R"("uv": {"op": "texcoord"}, "s": {"op": "swizzle", "components": "XY", "inputs": {"a": "uv"}})",
           "s"),
       "bad.json: /nodes/s/components: error: invalid components 'XY' (1 to 4 letters, all of xyzw or all of "
       "rgba)\n"},
      {"SwizzleMissingComponents",
       graphWith(R"("uv": {"op": "texcoord"}, "s": {"op": "swizzle", "inputs": {"a": "uv"}})", "s"),
       "bad.json: /nodes/s/components: error: swizzle needs 'components' (1 to 4 letters of xyzw or of "
       "rgba)\n"},
      {"SwizzleComponentsNumber",
       graphWith(R"("c": {"op": "swizzle", "components": 3, "inputs": {"a": [1, 2]}})", "c"),
       "bad.json: /nodes/c/components: error: expected a string, got number\n"},
      {"SwizzleOutOfRange",
       graphWith(
           R"("uv": {"op": "texcoord"}, "s": {"op": "swizzle", "components": "xyzx", "inputs": {"a": "uv"}})",
           "s"),
       "bad.json: /nodes/s/components: error: component 'z' is out of range for float2\n"},
      {"SwizzleOutOfRangeRgba",
       graphWith(
           R"("n": {"op": "world_normal"}, "s": {"op": "swizzle", "components": "rgba", "inputs": {"a": "n"}})",
           "s"),
       "bad.json: /nodes/s/components: error: component 'a' is out of range for float3\n"},
      {"SwizzleOfAScalarY",
       graphWith(R"("s": {"op": "swizzle", "components": "xy", "inputs": {"a": 1}})", "s"),
       "bad.json: /nodes/s/components: error: component 'y' is out of range for float\n"},
      {"CombineTooWide",
       graphWith(
           R"("n": {"op": "world_normal"}, "c": {"op": "combine", "inputs": {"x": "n", "y": [1, 1], "w": 1}})",
           "c"),
       "bad.json: /nodes/c: error: combine makes 6 components; it needs 2 to 4\n"},
      {"CombineOneComponent",
       graphWith(
           R"("c": {"op": "combine", "inputs": {"x": 1}}, "o": {"op": "combine", "inputs": {"x": "c", "y": [1, 1, 1]}})",
           "o"),
       "bad.json: /nodes/c: error: combine makes 1 component; it needs 2 to 4\n"},
      {"CombineNothing", graphWith(R"("c": {"op": "combine"})", "c"),
       "bad.json: /nodes/c: error: combine needs at least one of the inputs x, y, z, w\n"},
      {"CombineOfATexture",
       graphWith(
           R"("t": {"op": "parameter", "type": "texture2d"}, "c": {"op": "combine", "inputs": {"x": "t", "y": 1}})",
           "c"),
       "bad.json: /nodes/c/inputs/x: error: expected a numeric value, got texture2d from node 't'\n"},
      // --- References.
      {"UnknownNode", graphWith(R"("c": {"op": "add", "inputs": {"a": "nope", "b": 1}})", "c"),
       "bad.json: /nodes/c/inputs/a: error: unknown node 'nope'\n"},
      {"UnknownNamedOutput",
       graphWith(R"("n": {"op": "world_normal"}, "c": {"op": "add", "inputs": {"a": "n.foo", "b": 1}})", "c"),
       "bad.json: /nodes/c/inputs/a: error: node 'n' has no output 'foo' (outputs: out)\n"},
      {"UnknownNodeWithOutput", graphWith(R"("c": {"op": "add", "inputs": {"a": "nope.out", "b": 1}})", "c"),
       "bad.json: /nodes/c/inputs/a: error: unknown node 'nope'\n"},
      {"EmptyReference", graphWith(R"("c": {"op": "add", "inputs": {"a": "", "b": [1, 1, 1, 1]}})", "c"),
       "bad.json: /nodes/c/inputs/a: error: unknown node ''\n"},
      {"OutputUnknownNode", graphWith(R"("c": {"op": "constant", "value": [1, 1, 1, 1]})", "d"),
       "bad.json: /output: error: unknown node 'd'\n"},
      {"OutputUnknownNamedOutput", graphWith(R"("c": {"op": "constant", "value": [1, 1, 1, 1]})", "c.color"),
       "bad.json: /output: error: node 'c' has no output 'color' (outputs: out)\n"},
      {"OutputNotAString",
       R"({"fenyx": 1, "nodes": {"c": {"op": "constant", "value": [1, 1, 1, 1]}}, "output": ["c"]})",
       "bad.json: /output: error: expected a node reference, got array\n"},
      // --- Cycles: each named once, in data-flow order, starting at its first node in the document.
      {"Cycle",
       graphWith(
           R"("a": {"op": "add", "inputs": {"a": "c", "b": 1}}, "b": {"op": "add", "inputs": {"a": "a", "b": 1}}, "c": {"op": "add", "inputs": {"a": "b", "b": 1}}, "o": {"op": "combine", "inputs": {"x": "c", "y": [1, 1, 1]}})",
           "o"),
       "bad.json: /nodes/a: error: cycle: 'a' -> 'b' -> 'c' -> 'a'\n"},
      {"CycleListedOutOfOrder",
       graphWith(
           R"("z": {"op": "negate", "inputs": {"a": "x"}}, "y": {"op": "negate", "inputs": {"a": "z"}}, "x": {"op": "negate", "inputs": {"a": "y"}})",
           "x"),
       "bad.json: /nodes/z: error: cycle: 'z' -> 'y' -> 'x' -> 'z'\n"},
      {"SelfLoop", graphWith(R"("a": {"op": "negate", "inputs": {"a": "a"}})", "a"),
       "bad.json: /nodes/a: error: cycle: 'a' -> 'a'\n"},
      {"TwoIndependentCycles",
       graphWith(
           R"("a": {"op": "negate", "inputs": {"a": "b"}}, "b": {"op": "negate", "inputs": {"a": "a"}}, "x": {"op": "negate", "inputs": {"a": "y"}}, "y": {"op": "negate", "inputs": {"a": "x"}}, "s": {"op": "add", "inputs": {"a": "a", "b": "x"}}, "o": {"op": "combine", "inputs": {"x": "s", "y": [1, 1, 1]}})",
           "o"),
       "bad.json: /nodes/a: error: cycle: 'a' -> 'b' -> 'a'\n"
       "bad.json: /nodes/x: error: cycle: 'x' -> 'y' -> 'x'\n"},
      // A node downstream of a cycle is not a cycle of its own.
      {"CycleWithATail",
       graphWith(
           R"("t": {"op": "negate", "inputs": {"a": "a"}}, "a": {"op": "negate", "inputs": {"a": "b"}}, "b": {"op": "add", "inputs": {"a": "a", "b": "t"}})",
           "t"),
       "bad.json: /nodes/a: error: cycle: 'a' -> 'b' -> 'a'\n"},
      // --- Per-light ops outside a light_sum.
      {"ToLightIntoTheOutput",
       graphWith(R"("l": {"op": "to_light"}, "c": {"op": "combine", "inputs": {"x": "l", "w": 1}})", "c"),
       "bad.json: /nodes/l: error: 'to_light' is a per-light op: it can only be used inside a light_sum\n"},
      {"LightDiffuseAsTheOutput", graphWith(R"("d": {"op": "light_diffuse"})", "d"),
       "bad.json: /nodes/d: error: 'light_diffuse' is a per-light op: it can only be used inside a "
       "light_sum\n"},
      {"PerLightBothInsideAndOutside",
       graphWith(
           R"("f": {"op": "light_factor"}, "s": {"op": "light_sum", "inputs": {"value": "f"}}, "m": {"op": "multiply", "inputs": {"a": "s", "b": "f"}}, "o": {"op": "combine", "inputs": {"x": "m", "y": [0, 0, 1]}})",
           "o"),
       "bad.json: /nodes/f: error: 'light_factor' is a per-light op: it can only be used inside a "
       "light_sum\n"},
      {"TwoPerLightOpsOutside",
       graphWith(
           R"("d": {"op": "light_diffuse"}, "sp": {"op": "light_specular"}, "m": {"op": "add", "inputs": {"a": "d", "b": "sp"}})",
           "m"),
       "bad.json: /nodes/d: error: 'light_diffuse' is a per-light op: it can only be used inside a "
       "light_sum\n"
       "bad.json: /nodes/sp: error: 'light_specular' is a per-light op: it can only be used inside a "
       "light_sum\n"},
      // --- Numbers (printed as written in the document).
      {"NumberTooLargeForFloat", graphWith(R"("c": {"op": "constant", "value": [1e39, 1, 1, 1]})", "c"),
       "bad.json: /nodes/c/value/0: error: number 1e39 is out of range for float\n"},
      {"NegativeNumberTooLargeForFloat",
       graphWith(R"("c": {"op": "add", "inputs": {"a": [1, 1, 1, 1], "b": -3.5e38}})", "c"),
       "bad.json: /nodes/c/inputs/b: error: number -3.5e38 is out of range for float\n"},
      {"NumberOverflowingDouble", graphWith(R"("c": {"op": "constant", "value": 1e400})", "c"),
       "bad.json: /nodes/c/value: error: invalid JSON at line 1, column 61: number overflow parsing "
       "'1e400'\n"},
      {"ParameterDefaultTooLarge",
       graphWith(
           R"("p": {"op": "parameter", "type": "float", "default": 1e39}, "o": {"op": "combine", "inputs": {"x": "p", "y": [0, 0, 1]}})",
           "o"),
       "bad.json: /nodes/p/default: error: number 1e39 is out of range for float\n"},
      {"NumberAsStringInput",
       graphWith(R"("c": {"op": "add", "inputs": {"a": [1, 1, 1, 1], "b": "2"}})", "c"),
       "bad.json: /nodes/c/inputs/b: error: expected a number or a node reference, got the string '2' (write "
       "numbers "
       "without quotes)\n"},
      {"NegativeNumberAsStringInput",
       graphWith(R"("c": {"op": "add", "inputs": {"a": [1, 1, 1, 1], "b": "-0.5e1"}})", "c"),
       "bad.json: /nodes/c/inputs/b: error: expected a number or a node reference, got the string '-0.5e1' "
       "(write "
       "numbers without quotes)\n"},
      {"NumbersAsStringsInAVector", graphWith(R"("c": {"op": "constant", "value": ["1", 2, "3", 4]})", "c"),
       "bad.json: /nodes/c/value/0: error: expected a number, got string\n"
       "bad.json: /nodes/c/value/2: error: expected a number, got string\n"},
      {"ParameterDefaultString",
       graphWith(R"("p": {"op": "parameter", "type": "float4", "default": "1"})", "p"),
       "bad.json: /nodes/p/default: error: expected a number or an array of 2 to 4 numbers, got string\n"},
      {"VectorOfOne", graphWith(R"("c": {"op": "constant", "value": [1]})", "c"),
       "bad.json: /nodes/c/value: error: expected an array of 2 to 4 numbers, got 1 element\n"},
      {"VectorOfFive", graphWith(R"("c": {"op": "constant", "value": [1, 2, 3, 4, 5]})", "c"),
       "bad.json: /nodes/c/value: error: expected an array of 2 to 4 numbers, got 5 elements\n"},
      {"VectorEmpty", graphWith(R"("c": {"op": "add", "inputs": {"a": [], "b": 1}})", "c"),
       "bad.json: /nodes/c/inputs/a: error: expected an array of 2 to 4 numbers, got 0 elements\n"},
      // --- Wrong JSON types everywhere.
      {"NodesArray", R"({"fenyx": 1, "nodes": [], "output": "c"})",
       "bad.json: /nodes: error: expected an object of nodes, got array\n"},
      {"NodesString", R"({"fenyx": 1, "nodes": "c", "output": "c"})",
       "bad.json: /nodes: error: expected an object of nodes, got string\n"},
      {"NodeArray", graphWith(R"("c": [])", "c"),
       "bad.json: /nodes/c: error: expected a node object, got array\n"},
      {"NodeString", graphWith(R"("c": "texcoord")", "c"),
       "bad.json: /nodes/c: error: expected a node object, got string\n"},
      {"InputsArray", graphWith(R"("c": {"op": "add", "inputs": [1, 2]})", "c"),
       "bad.json: /nodes/c/inputs: error: expected an object of inputs, got array\n"},
      {"OpNumber", graphWith(R"("c": {"op": 5})", "c"),
       "bad.json: /nodes/c/op: error: expected a string, got number\n"},
      {"OpNull", graphWith(R"("c": {"op": null})", "c"),
       "bad.json: /nodes/c/op: error: expected a string, got null\n"},
      {"InputObjectAndNull", graphWith(R"("c": {"op": "add", "inputs": {"a": {"x": 1}, "b": null}})", "c"),
       "bad.json: /nodes/c/inputs/a: error: expected a number, an array of 2 to 4 numbers or a node "
       "reference, got object\n"
       "bad.json: /nodes/c/inputs/b: error: expected a number, an array of 2 to 4 numbers or a node "
       "reference, got null\n"},
      {"InputBoolean", graphWith(R"("c": {"op": "add", "inputs": {"a": true, "b": 1}})", "c"),
       "bad.json: /nodes/c/inputs/a: error: 'add' takes float, int or uint values, got bool (constant)\n"},
      {"ParameterTypeArray", graphWith(R"("c": {"op": "parameter", "type": ["float"]})", "c"),
       "bad.json: /nodes/c/type: error: expected a string, got array\n"},
      {"VectorOfArrays", graphWith(R"("c": {"op": "constant", "value": [[1], 2]})", "c"),
       "bad.json: /nodes/c/value/0: error: expected a number, got array\n"},
      {"VectorOfObjects", graphWith(R"("c": {"op": "constant", "value": [{"x": 1}, 2]})", "c"),
       "bad.json: /nodes/c/value/0: error: expected a number, got object\n"},
      {"ConstantBoolean", graphWith(R"("c": {"op": "constant", "value": true})", "c"),
       "bad.json: /output: error: expected a surface or a float4, got bool from node 'c'\n"},
      {"ConstantObject", graphWith(R"("c": {"op": "constant", "value": {"r": 1}})", "c"),
       "bad.json: /nodes/c/value: error: expected a number or an array of 2 to 4 numbers, got object\n"},
      {"TextureDefaultNumber",
       graphWith(R"("p": {"op": "parameter", "type": "texture2d", "default": 3})", "p"),
       "bad.json: /nodes/p/default: error: expected a string, got number\n"},
      // --- Several independent errors: all of them, in document order (load errors first: a document
      // with load errors is not type-checked).
      {"SeveralLoadErrors",
       graphWith(
           R"("a": {"op": "blend"}, "b": {"op": "add", "inputs": {"a": 1, "q": 2}}, "c": {"op": "constant", "value": 1e39}, "d": {"op": "add", "inputs": {"a": "b", "b": "c"}}, "o": {"op": "add", "inputs": {"a": "d", "b": "zz"}})",
           "o"),
       "bad.json: /nodes/a/op: error: unknown op 'blend'\n"
       "bad.json: /nodes/b/inputs/q: error: unknown input 'q' for op 'add' (inputs: a, b)\n"
       "bad.json: /nodes/c/value: error: number 1e39 is out of range for float\n"
       "bad.json: /nodes/o/inputs/b: error: unknown node 'zz'\n"},
      {"SeveralTypeErrors",
       graphWith(
           R"("n": {"op": "world_normal"}, "s": {"op": "phong", "inputs": {"diffuseColor": "n"}}, "u": {"op": "sample", "inputs": {"uv": [0, 0]}}, "m": {"op": "add", "inputs": {"a": [1, 2], "b": [1, 2, 3]}}, "w": {"op": "swizzle", "components": "w", "inputs": {"a": "n"}})",
           "s"),
       "bad.json: /nodes/s/inputs/diffuseColor: error: expected float4, got float3 from node 'n'\n"
       "bad.json: /nodes/u/inputs/texture: error: missing input 'texture' of op 'sample'\n"
       "bad.json: /nodes/m/inputs/b: error: expected float2, got float3 (constant)\n"
       "bad.json: /nodes/w/components: error: component 'w' is out of range for float3\n"},
      // Document order, not topological order: the reader comes first in the file.
      {"TypeErrorsInDocumentOrder",
       graphWith(
           R"("late": {"op": "add", "inputs": {"a": "early", "b": [1, 2, 3]}}, "early": {"op": "add", "inputs": {"a": [1, 2], "b": [1, 2, 3, 4]}}, "o": {"op": "unlit", "inputs": {"color": [1, 2]}})",
           "o"),
       "bad.json: /nodes/early/inputs/b: error: expected float2, got float4 (constant)\n"
       "bad.json: /nodes/o/inputs/color: error: expected float4, got float2 (constant)\n"},
      {"TopLevelAndNodeErrors",
       R"({"fenyx": 2, "name": "a b", "extra": 1, "nodes": {"c": {"op": "nope"}}, "output": "c"})",
       "bad.json: /fenyx: error: unsupported format version (expected the integer 1)\n"
       "bad.json: /name: error: name 'a b' is not an identifier ([A-Za-z_][A-Za-z0-9_]*)\n"
       "bad.json: /extra: error: unknown field 'extra' (fields: fenyx, name, kind, imports, nodes, "
       "output, displacement, tessellation, sprites, render_state, comment, "
       "description)\n"
       "bad.json: /nodes/c/op: error: unknown op 'nope'\n"},
      // Load errors and type errors of one document come in one run, in document order; what reads
      // a node with errors ('b' reads 'a') is not reported again.
      {"LoadAndTypeErrorsInOneRun",
       graphWith(
           R"("m": {"op": "add", "inputs": {"a": [1, 2], "b": [1, 2, 3]}}, "a": {"op": "blend"}, "b": {"op": "add", "inputs": {"a": "a", "b": [1, 2, 3]}}, "u": {"op": "sample", "inputs": {"uv": "zz"}}, "o": {"op": "unlit", "inputs": {"color": [1, 2]}})",
           "o"),
       "bad.json: /nodes/m/inputs/b: error: expected float2, got float3 (constant)\n"
       "bad.json: /nodes/a/op: error: unknown op 'blend'\n"
       "bad.json: /nodes/u/inputs/uv: error: unknown node 'zz'\n"
       "bad.json: /nodes/u/inputs/texture: error: missing input 'texture' of op 'sample'\n"
       "bad.json: /nodes/o/inputs/color: error: expected float4, got float2 (constant)\n"},
      // A node that reads a node with errors, or misses an input, still has its other inputs checked
      // (a node's errors in the order of its op's ports).
      {"TypeErrorBesideAnInputWithErrors",
       graphWith(
           R"("c": {"op": "constant", "value": [1, 0, 0]}, "x": {"op": "blend"}, "s": {"op": "phong", "inputs": {"diffuseColor": "c", "specularPower": "x"}})",
           "s"),
       "bad.json: /nodes/x/op: error: unknown op 'blend'\n"
       "bad.json: /nodes/s/inputs/diffuseColor: error: expected float4, got float3 from node 'c'\n"},
      {"TypeErrorBesideAMissingInput",
       graphWith(
           R"("u": {"op": "sample", "inputs": {"uv": [0, 0, 0]}}, "o": {"op": "unlit", "inputs": {"color": "u"}})",
           "o"),
       "bad.json: /nodes/u/inputs/texture: error: missing input 'texture' of op 'sample'\n"
       "bad.json: /nodes/u/inputs/uv: error: expected float2, got float3 (constant)\n"},
      {"LoadErrorsAndACycle",
       R"({"fenyx": 1, "extra": true, "nodes": {"p": {"op": "add", "inputs": {"a": "q", "b": 1}}, "q": {"op": "add", "inputs": {"a": "p", "b": 1}}}, "output": "p"})",
       "bad.json: /extra: error: unknown field 'extra' (fields: fenyx, name, kind, imports, nodes, "
       "output, displacement, tessellation, sprites, render_state, comment, "
       "description)\n"
       "bad.json: /nodes/p: error: cycle: 'p' -> 'q' -> 'p'\n"},
  };
  return kCases;
}

class Diagnostics : public ::testing::TestWithParam<Case> {};

TEST_P(Diagnostics, ExactLines) {
  const Case& c = GetParam();
  bool ok = true;
  const std::string actual = checkText(c.graph, "bad.json", &ok);
  EXPECT_FALSE(ok) << "the graph loaded";
  EXPECT_EQ(actual, c.expected);
  // Each line has the prescribed shape.
  size_t start = 0;
  while (start < actual.size()) {
    const size_t end = actual.find('\n', start);
    ASSERT_NE(end, std::string::npos);
    const std::string line = actual.substr(start, end - start);
    EXPECT_EQ(line.rfind("bad.json: /", 0), 0u) << line;
    EXPECT_NE(line.find(": error: "), std::string::npos) << line;
    start = end + 1;
  }
}

INSTANTIATE_TEST_SUITE_P(Table, Diagnostics, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return std::string(info.param.name);
                         });

// Graphs that must load: the rules' allowed sides.
struct ValidCase {
  const char* name;
  std::string graph;
};

class ValidGraphs : public ::testing::TestWithParam<ValidCase> {};

TEST_P(ValidGraphs, LoadWithoutDiagnostics) {
  bool ok = false;
  EXPECT_EQ(checkText(GetParam().graph, "good.json", &ok), "");
  EXPECT_TRUE(ok);
}

INSTANTIATE_TEST_SUITE_P(
    Table, ValidGraphs,
    ::testing::Values(
        ValidCase{
            "BroadcastFloatIntoFloat3",
            graphWith(
                R"("f": {"op": "parameter", "type": "float", "default": 1}, "n": {"op": "world_normal"}, "s": {"op": "add", "inputs": {"a": "n", "b": "f"}}, "c": {"op": "combine", "inputs": {"x": "s", "w": 1}})",
                "c")},
        ValidCase{"BroadcastFloatIntoConcreteFloat4",
                  graphWith(R"("s": {"op": "phong", "inputs": {"diffuseColor": 0.5}})", "s")},
        ValidCase{"BroadcastScalarFirst",
                  graphWith(R"("s": {"op": "lerp", "inputs": {"a": 0, "b": [1, 1, 1, 1], "t": 0.5}})", "s")},
        ValidCase{"Float4OutputIsUnlit", graphWith(R"("c": {"op": "constant", "value": [1, 0, 0, 1]})", "c")},
        ValidCase{"NamedDefaultOutput",
                  graphWith(R"("c": {"op": "constant", "value": [1, 0, 0, 1]})", "c.out")},
        ValidCase{
            "SwizzleRgbaAndRepeat",
            graphWith(
                R"("c": {"op": "constant", "value": [1, 0, 0, 1]}, "s": {"op": "swizzle", "components": "abgr", "inputs": {"a": "c"}}, "t": {"op": "swizzle", "components": "xxxx", "inputs": {"a": 1}}, "u": {"op": "add", "inputs": {"a": "s", "b": "t"}})",
                "u")},
        ValidCase{
            "CombineScalarsAndVectors",
            graphWith(
                R"("uv": {"op": "texcoord"}, "c": {"op": "combine", "inputs": {"x": "uv", "z": 0, "w": 1}})",
                "c")},
        ValidCase{"ConstantTypeBroadcast",
                  graphWith(R"("c": {"op": "constant", "type": "float4", "value": 0.5})", "c")},
        ValidCase{"NumbersAtTheFloatLimit",
                  graphWith(R"("c": {"op": "constant", "value": [3.4e38, -3.4e38, 1e-50, -0.0]})", "c")},
        ValidCase{
            "CommentsAndDescriptions",
            R"({"fenyx": 1, "comment": "x", "description": {"any": ["json"]}, "nodes": {"c": {"op": "constant", "value": [1, 1, 1, 1], "comment": 3}}, "output": "c"})"},
        ValidCase{
            "LightSumOfPerLightOps",
            graphWith(
                R"("l": {"op": "to_light"}, "f": {"op": "light_factor"}, "d": {"op": "light_diffuse"}, "m": {"op": "multiply", "inputs": {"a": "d", "b": "f"}}, "k": {"op": "dot", "inputs": {"a": "l", "b": [0, 0, 1]}}, "v": {"op": "multiply", "inputs": {"a": "m", "b": "k"}}, "s": {"op": "light_sum", "inputs": {"value": "v"}})",
                "s")},
        ValidCase{"LightSumOfANonPerLightValue",
                  graphWith(R"("s": {"op": "light_sum", "inputs": {"value": [1, 1, 1, 1]}})", "s")},
        ValidCase{
            "NestedLightSums",
            graphWith(
                R"("d": {"op": "light_diffuse"}, "s": {"op": "light_sum", "inputs": {"value": "d"}}, "m": {"op": "multiply", "inputs": {"a": "s", "b": "d"}}, "t": {"op": "light_sum", "inputs": {"value": "m"}})",
                "t")},
        ValidCase{"Utf8BomIsAccepted",
                  "\xEF\xBB\xBF" + graphWith(R"("c": {"op": "constant", "value": [1, 1, 1, 1]})", "c")},
        ValidCase{
            "UnusedNodesAreChecked",
            graphWith(
                R"("u": {"op": "sin", "inputs": {"a": 1}}, "c": {"op": "constant", "value": [1, 1, 1, 1]})",
                "c")}),
    [](const ::testing::TestParamInfo<ValidCase>& info) { return std::string(info.param.name); });

// Through the file loader: what only a file can get wrong.
TEST(DiagnosticsFiles, MissingFile) {
  TempDir dir;
  DiagnosticList diags;
  const std::string path = (dir / "absent.json").string();
  EXPECT_FALSE(loadMaterial(path, diags));
  EXPECT_EQ(diags.format(), path + ": /: error: no such file\n");
}

TEST(DiagnosticsFiles, Directory) {
  TempDir dir;
  DiagnosticList diags;
  EXPECT_FALSE(loadMaterial(dir.path().string(), diags));
  EXPECT_EQ(diags.format(), dir.path().string() + ": /: error: not a regular file\n");
}

TEST(DiagnosticsFiles, EmptyFile) {
  TempDir dir;
  writeFile(dir / "empty.json", "");
  DiagnosticList diags;
  EXPECT_FALSE(loadMaterial((dir / "empty.json").string(), diags));
  EXPECT_EQ(diags.format(), (dir / "empty.json").string() + ": /: error: the document is empty\n");
}

TEST(DiagnosticsFiles, TypeErrorThroughLoadMaterial) {
  TempDir dir;
  const std::string path = (dir / "bad.json").string();
  writeFile(
      path,
      graphWith(R"("n": {"op": "world_normal"}, "surface": {"op": "phong", "inputs": {"diffuseColor": "n"}})",
                "surface"));
  DiagnosticList diags;
  EXPECT_FALSE(loadMaterial(path, diags));
  EXPECT_EQ(
      diags.format(),
      path + ": /nodes/surface/inputs/diffuseColor: error: expected float4, got float3 from node 'n'\n");
  // compileFile reports the same, as an input error.
  const CompileResult r = compileFile(path, {});
  EXPECT_EQ(r.status, Status::InputError);
  EXPECT_FALSE(r.output);
  EXPECT_EQ(r.diags.format(), diags.format());
}

// The default name is the file's stem made an identifier.
TEST(DiagnosticsFiles, DefaultNameFromTheStem) {
  TempDir dir;
  const std::string body = graphWith(R"("c": {"op": "constant", "value": [1, 1, 1, 1]})", "c");
  for (const auto& [file, name] : std::vector<std::pair<std::string, std::string>>{
           {"plain.json", "plain"}, {"my-material v2.json", "my_material_v2"}, {"2d.json", "_2d"}}) {
    writeFile(dir / file, body);
    DiagnosticList diags;
    std::optional<Material> m = loadMaterial((dir / file).string(), diags);
    ASSERT_TRUE(m) << diags.format();
    EXPECT_EQ(m->graph.name, name);
  }
}

// Inputs no graph should contain still get diagnostics, never a crash.
TEST(DiagnosticsRobustness, NoCrashOnOddInputs) {
  const std::vector<std::string> inputs = {
      std::string("\0\0\0", 3),
      "\xFF\xFE{}",
      "{\"fenyx\": 1, \"name\": \"\\u0000\", \"nodes\": {}, \"output\": \"x\"}",
      "{\"fenyx\": 1, \"nodes\": {\"\\ud800\": {\"op\": \"texcoord\"}}, \"output\": \"x\"}",
      graphWith(R"("c": {"op": "constant", "value": -1e400})", "c"),
      graphWith(R"("c": {"op": "constant", "value": 123456789012345678901234567890})", "c"),
      std::string(100000, '['),
      std::string(100000, '{'),
      "{\"fenyx\": 1, \"nodes\": {\"c\": {\"op\": \"add\", \"inputs\": {\"a\": \"c.out.out\", \"b\": "
      "\"...\"}}}, \"output\": \".\"}",
  };
  for (const std::string& text : inputs) {
    bool ok = true;
    const std::string diags = checkText(text, "odd.json", &ok);
    EXPECT_FALSE(ok) << text.substr(0, 80);
    EXPECT_NE(diags, "") << text.substr(0, 80);
  }
}

// Section 5: one line per diagnostic, whatever the user wrote. Control characters in ids, keys
// and strings (JSON escapes) must not break a line or reach the terminal raw.
TEST(DiagnosticsRobustness, ControlCharactersStayOnOneLine) {
  const std::vector<std::string> inputs = {
      graphWith(R"("a\nb": {"op": "texcoord"})", "a\nb"),
      graphWith(R"("c": {"op": "texcoord", "x\ry": 1})", "c"),
      graphWith(R"("c": {"op": "blend\u001b[31m"})", "c"),
      graphWith(R"("c": {"op": "add", "inputs": {"a": "no\u0000pe", "b": 1}})", "c"),
      R"({"fenyx": 1, "name": "a\tb", "nodes": {"c": {"op": "constant", "value": [1, 1, 1, 1]}}, "output": "c"})",
      R"({"fenyx": 1, "name": "a\u0000b\n", "nodes": {"c\n": {"op": "x\n"}}, "output": "\n"})",
  };
  for (const std::string& text : inputs) {
    DiagnosticList diags;
    bool ok = false;
    if (std::optional<GraphDoc> g = parseGraph(text, "bad.json", diags))
      ok = typeCheck(*g, diags).has_value();
    EXPECT_FALSE(ok) << text;
    const std::string out = diags.format();
    ASSERT_FALSE(out.empty()) << text;
    size_t lines = 0;
    for (char c : out) {
      if (c == '\n') ++lines;
      EXPECT_FALSE(static_cast<unsigned char>(c) < 0x20 && c != '\n') << "raw control character in: " << out;
    }
    EXPECT_EQ(lines, diags.all().size()) << out;
  }
}

}  // namespace
}  // namespace fenyx::test
