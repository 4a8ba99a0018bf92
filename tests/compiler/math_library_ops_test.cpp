// The math and colour ops of issue 14 in the compiler: every one compiles through glslang in GLSL and
// in HLSL at every width its generic ports take; the compounds among them type-check at each width;
// round is round-half-to-even in both languages' SPIR-V and mod never becomes HLSL's fmod; constant
// folding gives the formulas; and bad input to a new op is diagnosed at its JSON pointer.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "fenyx/compiler.h"
#include "frontend/node_library.h"
#include "frontend/type_check.h"
#include "test_support.h"

namespace fenyx::test {
namespace {

using nlohmann::ordered_json;

// The new ops whose ports are all generic (T), with their port names.
const std::vector<std::pair<std::string, std::vector<std::string>>> kGenericOps = {
    {"tan", {"a"}},
    {"asin", {"a"}},
    {"acos", {"a"}},
    {"atan", {"a"}},
    {"exp2", {"a"}},
    {"log2", {"a"}},
    {"ceil", {"a"}},
    {"round", {"a"}},
    {"trunc", {"a"}},
    {"mod", {"x", "y"}},
    {"distance", {"a", "b"}},
    {"faceforward", {"n", "i", "reference"}},
    {"inverse_lerp", {"a", "b", "x"}},
    {"remap", {"x", "inLow", "inHigh", "outLow", "outHigh"}},
};
// The colour ops at a colour width (float3 or float4); amount and pivot are floats.
std::vector<std::pair<std::string, std::vector<std::pair<std::string, std::string>>>> colorOps(
    const char* width) {
  return {
      {"luminance", {{"color", width}}},
      {"rgb_to_hsv", {{"color", width}}},
      {"hsv_to_rgb", {{"hsv", width}}},
      {"srgb_to_linear", {{"color", width}}},
      {"linear_to_srgb", {{"color", width}}},
      {"saturation", {{"color", width}, {"amount", "float"}}},
      {"contrast", {{"color", width}, {"amount", "float"}, {"pivot", "float"}}},
  };
}

const char* const kWidths[] = {"float", "float2", "float3", "float4"};

// One unlit graph that applies every op of `ops` to parameters (so nothing folds away) and adds
// their results, each widened to a float4, into the output.
std::string graphOf(
    const std::vector<std::pair<std::string, std::vector<std::pair<std::string, std::string>>>>& ops) {
  ordered_json nodes = ordered_json::object();
  std::string sum;
  for (size_t i = 0; i < ops.size(); ++i) {
    const auto& [op, ports] = ops[i];
    const std::string id = op + std::to_string(i);
    ordered_json inputs = ordered_json::object();
    for (const auto& [port, type] : ports) {
      nodes[id + "_" + port] = {{"op", "parameter"}, {"type", type}, {"default", 0.25}};
      inputs[port] = id + "_" + port;
    }
    nodes[id] = {{"op", op}, {"inputs", inputs}};
    // A float broadcasts into the sum; a wider value is padded to four components.
    const std::string& width = ports.front().second;
    std::string value = id;
    if (op == "distance" || op == "luminance" || width == "float") {
    } else if (width == "float2") {
      nodes[id + "_4"] = {{"op", "combine"}, {"inputs", {{"x", id}, {"y", {0, 0}}}}};
      value = id + "_4";
    } else if (width == "float3") {
      nodes[id + "_4"] = {{"op", "combine"}, {"inputs", {{"x", id}, {"y", 0}}}};
      value = id + "_4";
    }
    if (sum.empty()) {
      nodes["sum" + std::to_string(i)] = {{"op", "add"}, {"inputs", {{"a", value}, {"b", {0, 0, 0, 1}}}}};
    } else {
      nodes["sum" + std::to_string(i)] = {{"op", "add"}, {"inputs", {{"a", sum}, {"b", value}}}};
    }
    sum = "sum" + std::to_string(i);
  }
  return ordered_json{{"fenyx", 1}, {"name", "ops"}, {"nodes", nodes}, {"output", sum}}.dump();
}

TEST(MathLibraryOps, EveryNewOpCompilesThroughGlslangInBothLanguagesAtEveryWidth) {
  for (const char* width : kWidths) {
    SCOPED_TRACE(width);
    std::vector<std::pair<std::string, std::vector<std::pair<std::string, std::string>>>> ops;
    for (const auto& [op, ports] : kGenericOps) {
      std::vector<std::pair<std::string, std::string>> typed;
      for (const std::string& p : ports) typed.push_back({p, width});
      ops.push_back({op, typed});
    }
    // refract: i and n of this width, eta a float.
    ops.push_back({"refract", {{"i", width}, {"n", width}, {"eta", "float"}}});
    const api::CompileResult r = api::compileString(graphOf(ops), "ops.json");
    ASSERT_TRUE(r.ok()) << r.formattedDiagnostics();
    for (const api::ShaderPair* pair : {&r.material->glsl, &r.material->hlsl}) {
      EXPECT_FALSE(pair->fragment.spirv.empty());
      EXPECT_FALSE(pair->vertex.spirv.empty());
    }
  }
  // A colour op's output has its colour's width: graphOf pads a float3 result, which would not
  // type-check were it a float4.
  for (const char* width : {"float3", "float4"}) {
    SCOPED_TRACE(width);
    const api::CompileResult r = api::compileString(graphOf(colorOps(width)), "colors.json");
    ASSERT_TRUE(r.ok()) << r.formattedDiagnostics();
    EXPECT_FALSE(r.material->glsl.fragment.spirv.empty());
    EXPECT_FALSE(r.material->hlsl.fragment.spirv.empty());
  }
}

// A float3 colour stays a float3 (cross takes it), a float4 one a float4 (cross refuses it), and a
// float broadcasts to a float4.
TEST(MathLibraryOps, AColourOpKeepsTheWidthOfItsColour) {
  bool ok = false;
  checkText(R"({"fenyx": 1, "nodes": {"c": {"op": "parameter", "type": "float3"},
      "l": {"op": "srgb_to_linear", "inputs": {"color": "c"}},
      "h": {"op": "rgb_to_hsv", "inputs": {"color": "l"}},
      "x": {"op": "cross", "inputs": {"a": "h", "b": "c"}},
      "out": {"op": "combine", "inputs": {"x": "x", "w": 1}}}, "output": "out"})",
            "g.json", &ok);
  EXPECT_TRUE(ok);
  EXPECT_EQ(checkText(R"({"fenyx": 1, "nodes": {"c": {"op": "parameter", "type": "float4"},
      "l": {"op": "contrast", "inputs": {"color": "c"}},
      "x": {"op": "cross", "inputs": {"a": "l", "b": [0, 0, 1]}},
      "g": {"op": "saturation", "inputs": {"color": 0.5}},
      "out": {"op": "add", "inputs": {"a": "g", "b": "c"}}}, "output": "out"})",
                      "g.json"),
            "g.json: /nodes/x/inputs/a: error: expected float3, got float4 from node 'l'\n");
}

// A compound over T is typed anew at the width of each use: each compound of the library must
// type-check at all four (an error there would abort the compiler at the first graph using it).
TEST(MathLibraryOps, EveryCompoundTypeChecksAtEveryWidthOfItsGenericPorts) {
  const NodeLibrary& lib = NodeLibrary::builtin();
  int generic = 0;
  for (const std::string& name : lib.publicOpNames()) {
    const OpDef* op = lib.find(name);
    if (!op || op->primitive) continue;
    bool hasGeneric = false;
    for (const PortDef& p : op->inputs) hasGeneric |= p.kind == PortKind::Generic;
    if (!hasGeneric) continue;
    ++generic;
    for (Type t : {Type::Float, Type::Float2, Type::Float3, Type::Float4}) {
      DiagnosticList diags;
      EXPECT_TRUE(typeCheck(*op->body, diags, op, t).has_value()) << name << " at " << typeName(t) << ":\n"
                                                                  << diags.format();
    }
  }
  EXPECT_GE(generic, 5) << "remap, inverse_lerp, distance, faceforward and refract are compounds over T";
}

// The SPIR-V GLSL.std.450 instructions a module's OpExtInst use (their numbers).
std::vector<uint32_t> extInstructions(const std::vector<uint32_t>& words) {
  std::vector<uint32_t> found;
  for (size_t i = 5; i < words.size();) {
    const uint32_t count = words[i] >> 16, opcode = words[i] & 0xffffu;
    if (count == 0) break;
    if (opcode == 12 && count >= 5) found.push_back(words[i + 4]);  // OpExtInst type id set instruction
    i += count;
  }
  return found;
}

TEST(MathLibraryOps, RoundIsHalfToEvenAndModIsWrittenOutInBothLanguages) {
  const std::string graph =
      graphOf({{"round", {{"a", "float4"}}}, {"mod", {{"x", "float4"}, {"y", "float4"}}}});
  const api::CompileResult r = api::compileString(graph, "ops.json");
  ASSERT_TRUE(r.ok()) << r.formattedDiagnostics();
  constexpr uint32_t kRound = 1, kRoundEven = 2;  // GLSL.std.450
  for (const api::ShaderPair* pair : {&r.material->glsl, &r.material->hlsl}) {
    const std::vector<uint32_t> ext = extInstructions(pair->fragment.spirv);
    EXPECT_NE(std::find(ext.begin(), ext.end(), kRoundEven), ext.end()) << pair->fragment.source;
    EXPECT_EQ(std::find(ext.begin(), ext.end(), kRound), ext.end()) << "Round rounds halves either way";
  }
  EXPECT_NE(r.material->glsl.fragment.source.find("roundEven("), std::string::npos);
  // x - y * floor(x / y): HLSL's fmod truncates, GLSL's mod is the formula; neither is printed.
  for (const std::string* source : {&r.material->glsl.fragment.source, &r.material->hlsl.fragment.source}) {
    EXPECT_EQ(source->find("fmod"), std::string::npos) << *source;
    EXPECT_EQ(source->find("mod("), std::string::npos) << *source;
    EXPECT_NE(source->find("floor("), std::string::npos) << *source;
  }
}

// The CPU evaluators of the new primitives, through constant folding.
TEST(MathLibraryOps, NewPrimitivesFoldToTheirFormulas) {
  const std::optional<std::array<double, 4>> out = foldedOutput(R"(%0: float4 = constant [0.5, -0.5, 1.5, 2.5]
%1: float4 = round %0
%2: float4 = constant [-1.5, -0.5, 1.2, -2.7]
%3: float4 = ceil %2
%4: float4 = trunc %2
%5: float4 = add %1, %3
%6: float4 = add %5, %4
output %6
)");
  ASSERT_TRUE(out);
  // round (0, -0, 2, 2) + ceil (-1, -0, 2, -2) + trunc (-1, -0, 1, -2).
  EXPECT_DOUBLE_EQ((*out)[0], 0 - 1 - 1);
  EXPECT_DOUBLE_EQ((*out)[1], 0);
  EXPECT_DOUBLE_EQ((*out)[2], 2 + 2 + 1);
  EXPECT_DOUBLE_EQ((*out)[3], 2 - 2 - 2);
  const std::optional<std::array<double, 4>> t = foldedOutput(R"(%0: float4 = constant [0.5, 1, 0.25, 0.75]
%1: float4 = asin %0
%2: float4 = log2 %0
%3: float4 = exp2 %0
%4: float4 = atan %0
%5: float4 = add %1, %2
%6: float4 = add %5, %3
%7: float4 = add %6, %4
output %7
)");
  ASSERT_TRUE(t);
  const double in[4] = {0.5, 1, 0.25, 0.75};
  for (int k = 0; k < 4; ++k)
    EXPECT_NEAR((*t)[k], std::asin(in[k]) + std::log2(in[k]) + std::exp2(in[k]) + std::atan(in[k]), 1e-12)
        << k;
}

// Wrong input types and missing inputs of a new op: the generic checks, one line each at the port's
// pointer, exit 1, nothing written.
TEST(MathLibraryOps, BadInputToANewOpIsDiagnosedAtItsPointer) {
  TempDir dir;
  const std::string graph = R"({"fenyx": 1, "name": "bad", "nodes": {
    "p": {"op": "world_position"},
    "uv": {"op": "texcoord"},
    "m": {"op": "mod", "inputs": {"x": "p", "y": "uv"}},
    "l": {"op": "luminance", "inputs": {"color": "uv"}},
    "h": {"op": "hsv_to_rgb", "inputs": {}},
    "c": {"op": "constant", "value": [0, 0, 0, 1]}
  }, "output": "c"})";
  writeFile(dir.path() / "bad.json", graph);
  const fs::path out = dir.path() / "out";
  const ProcessResult r = fenyx({"compile", "bad.json", "-o", out.string()}, dir.path());
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  EXPECT_EQ(r.err,
            "bad.json: /nodes/m/inputs/y: error: expected float3, got float2 from node 'uv'\n"
            "bad.json: /nodes/l/inputs/color: error: expected a float3 or float4 colour, got float2 from "
            "node 'uv'\n"
            "bad.json: /nodes/h/inputs/hsv: error: missing input 'hsv' of op 'hsv_to_rgb'\n");
  EXPECT_TRUE(!fs::exists(out) || fs::is_empty(out));
}

}  // namespace
}  // namespace fenyx::test
