// The int, uint and bool types of issue 14 in the compiler (docs/formats.md "Integer and boolean
// types"): the typing rules (literals adopt an integer T, nothing else converts), every error at its
// JSON pointer, parameters in the layout with their sizes, constant folding on the 32 bits, and the
// helpers that define integer division in the generated source of both languages.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "fenyx/compiler.h"
#include "test_support.h"

namespace fenyx::test {
namespace {

// A graph of `nodes` (JSON members) whose output is `out` widened to a float4 by to_float.
std::string graph(const std::string& nodes, const std::string& out = "out") {
  return R"({"fenyx": 1, "name": "g", "nodes": {)" + nodes + "}, \"output\": \"" + out + "\"}";
}

std::string errorsOf(const std::string& nodes, const std::string& out = "out") {
  bool ok = true;
  const std::string text = checkText(graph(nodes, out), "g.json", &ok);
  EXPECT_FALSE(ok) << nodes;
  return text;
}

TEST(IntegerTypeChecks, WellTypedGraphsCompileThroughGlslangInBothLanguages) {
  const std::string nodes = R"(
      "i": {"op": "parameter", "type": "int3", "default": [1, -2, 3]},
      "u": {"op": "parameter", "type": "uint2", "default": 7},
      "b": {"op": "parameter", "type": "bool4", "default": [true, false, true, false]},
      "k": {"op": "constant", "type": "int", "value": -2147483648},
      "sum": {"op": "add", "inputs": {"a": "i", "b": 5}},
      "q": {"op": "divide", "inputs": {"a": "sum", "b": "k"}},
      "m": {"op": "mod", "inputs": {"x": "u", "y": 3}},
      "md": {"op": "mod", "inputs": {"x": "q", "y": "i"}},
      "ud": {"op": "divide", "inputs": {"a": "m", "b": "u"}},
      "sh": {"op": "shift_left", "inputs": {"a": "ud", "n": 40}},
      "x": {"op": "bit_xor", "inputs": {"a": "md", "b": -1}},
      "n": {"op": "bit_not", "inputs": {"a": "x"}},
      "lt": {"op": "less", "inputs": {"a": "n", "b": 0}},
      "pick": {"op": "select", "inputs": {"condition": "lt", "a": "n", "b": "i"}},
      "nb": {"op": "not", "inputs": {"a": "b"}},
      "both": {"op": "and", "inputs": {"a": "nb", "b": true}},
      "either": {"op": "or", "inputs": {"a": "both", "b": "b"}},
      "any": {"op": "any", "inputs": {"a": "either"}},
      "f": {"op": "to_float", "inputs": {"a": "pick"}},
      "fu": {"op": "to_float", "inputs": {"a": "sh"}},
      "bits": {"op": "as_uint", "inputs": {"a": "f"}},
      "back": {"op": "as_float", "inputs": {"a": "bits"}},
      "ia": {"op": "as_int", "inputs": {"a": "bits"}},
      "ti": {"op": "to_int", "inputs": {"a": "back"}},
      "eq": {"op": "equal", "inputs": {"a": "ti", "b": "ia"}},
      "all": {"op": "all", "inputs": {"a": "eq"}},
      "flag": {"op": "to_float", "inputs": {"a": "all"}},
      "fany": {"op": "to_float", "inputs": {"a": "any"}},
      "v": {"op": "combine", "inputs": {"x": "back", "y": "flag"}},
      "w": {"op": "add", "inputs": {"a": "v", "b": "fany"}},
      "fu0": {"op": "swizzle", "components": "x", "inputs": {"a": "fu"}},
      "out": {"op": "add", "inputs": {"a": "w", "b": "fu0"}})";
  const api::CompileResult r = api::compileString(graph(nodes), "g.json");
  ASSERT_TRUE(r.ok()) << r.formattedDiagnostics();
  const std::string& glsl = r.material->glsl.fragment.source;
  const std::string& hlsl = r.material->hlsl.fragment.source;
  for (const std::string* s : {&glsl, &hlsl}) {
    // The helpers that define division, declared once each, and the masked shift.
    EXPECT_NE(s->find("int fenyx_div(int a, int b)"), std::string::npos) << *s;
    EXPECT_NE(s->find("uint fenyx_div(uint a, uint b)"), std::string::npos) << *s;
    EXPECT_NE(s->find("int fenyx_mod(int a, int b)"), std::string::npos) << *s;
    EXPECT_NE(s->find("uint fenyx_mod(uint a, uint b)"), std::string::npos) << *s;
    EXPECT_NE(s->find("& 31u)"), std::string::npos) << *s;
    EXPECT_NE(s->find("(-2147483647 - 1)"), std::string::npos) << "the minimum int has no literal";
  }
  EXPECT_NE(glsl.find("lessThan("), std::string::npos) << glsl;
  EXPECT_NE(glsl.find("bvec4(uvec4("), std::string::npos) << glsl;
  EXPECT_NE(glsl.find("floatBitsToUint("), std::string::npos) << glsl;
  EXPECT_NE(hlsl.find("asuint("), std::string::npos) << hlsl;
  EXPECT_FALSE(r.material->glsl.fragment.spirv.empty());
  EXPECT_FALSE(r.material->hlsl.fragment.spirv.empty());
  // The layout: each member on a 16-byte boundary with the size of its type.
  std::map<std::string, std::pair<std::string, uint32_t>> members;
  for (const api::UniformBlock& b : r.material->layout.uniformBlocks)
    for (const api::BlockMember& m : b.members) members[m.name] = {m.typeName, m.size};
  EXPECT_EQ(members["i"], std::make_pair(std::string("int3"), 12u));
  EXPECT_EQ(members["u"], std::make_pair(std::string("uint2"), 8u));
  EXPECT_EQ(members["b"], std::make_pair(std::string("bool4"), 16u)) << "a bool takes 4 bytes";
}

TEST(IntegerTypeChecks, NothingConvertsImplicitlyAndEveryErrorIsAtItsPointer) {
  const std::string intParam = R"("i": {"op": "parameter", "type": "int3"}, )";
  const std::string tail = R"(, "out": {"op": "constant", "type": "float4", "value": 0})";
  struct Case {
    std::string nodes, expected;
  };
  const std::vector<Case> cases = {
      {intParam + R"("s": {"op": "add", "inputs": {"a": "i", "b": [0.5, 1, 2]}})",
       "g.json: /nodes/s/inputs/b: error: expected int3, got 0.5 (constant): a number is an int only when it "
       "is "
       "whole and within -2147483648 to 2147483647\n"},
      {intParam + R"("s": {"op": "add", "inputs": {"a": "i", "b": 1.5}})",
       "g.json: /nodes/s/inputs/b: error: expected int, got 1.5 (constant): a number is an int only when it "
       "is "
       "whole and within -2147483648 to 2147483647\n"},
      {intParam + R"("s": {"op": "add", "inputs": {"a": "i", "b": 2147483648}})",
       "g.json: /nodes/s/inputs/b: error: expected int, got 2147483648 (constant): a number is an int only "
       "when "
       "it is whole and within -2147483648 to 2147483647\n"},
      {R"("u": {"op": "parameter", "type": "uint"}, "s": {"op": "subtract", "inputs": {"a": "u", "b": -1}})",
       "g.json: /nodes/s/inputs/b: error: expected uint, got -1 (constant): a number is a uint only when it "
       "is "
       "whole and within 0 to 4294967295\n"},
      {intParam + R"("s": {"op": "sin", "inputs": {"a": "i"}})",
       "g.json: /nodes/s/inputs/a: error: 'sin' takes float values, got int3 from node 'i'\n"},
      {R"("p": {"op": "parameter", "type": "float2"}, "s": {"op": "bit_and", "inputs": {"a": "p", "b": 1}})",
       "g.json: /nodes/s/inputs/a: error: 'bit_and' takes int or uint values, got float2 from node 'p'\n"},
      {intParam +
           R"("u": {"op": "parameter", "type": "uint3"}, "s": {"op": "add", "inputs": {"a": "i", "b": "u"}})",
       "g.json: /nodes/s/inputs/b: error: expected int3, got uint3 from node 'u'\n"},
      {R"("b": {"op": "parameter", "type": "bool"}, "s": {"op": "add", "inputs": {"a": "b", "b": true}})",
       "g.json: /nodes/s/inputs/a: error: 'add' takes float, int or uint values, got bool from node 'b'\n"},
      {R"("s": {"op": "and", "inputs": {"a": true, "b": 1}})",
       "g.json: /nodes/s/inputs/b: error: expected bool, got a number (constant): write true or false\n"},
      {intParam +
           R"("c": {"op": "parameter", "type": "bool2"}, "s": {"op": "select", "inputs": {"condition": "c", "a": "i", "b": 0}})",
       "g.json: /nodes/s/inputs/condition: error: expected bool or bool3, got bool2 from node 'c'\n"},
      {intParam +
           R"("f": {"op": "parameter", "type": "float"}, "s": {"op": "combine", "inputs": {"x": "i", "y": "f"}})",
       "g.json: /nodes/s/inputs/y: error: combine's inputs share one element type: expected int components, "
       "got "
       "float from node 'f'\n"},
      {R"("p": {"op": "parameter", "type": "int2", "default": [1, 1.5]})",
       "g.json: /nodes/p/default/1: error: expected a whole number from -2147483648 to 2147483647 for int2, "
       "got "
       "1.5\n"},
      {R"("p": {"op": "parameter", "type": "uint", "default": -1})",
       "g.json: /nodes/p/default: error: expected a whole number from 0 to 4294967295 for uint, got -1\n"},
      {R"("p": {"op": "parameter", "type": "bool", "default": 1})",
       "g.json: /nodes/p/default: error: expected true or false for bool, got a number\n"},
      {R"("p": {"op": "parameter", "type": "float2", "default": [true, false]})",
       "g.json: /nodes/p/default: error: expected a number for float2, got a boolean\n"},
      {R"("c": {"op": "constant", "type": "uint3", "value": [1, 2]})",
       "g.json: /nodes/c/value: error: expected 3 numbers for uint3, got 2\n"},
      {R"("c": {"op": "constant", "value": [true, 1]})",
       "g.json: /nodes/c/value/1: error: expected true or false (the array's first element is a boolean), "
       "got "
       "number\n"},
  };
  for (const Case& c : cases) EXPECT_EQ(errorsOf(c.nodes + tail), c.expected) << c.nodes;
}

TEST(IntegerTypeChecks, ConstantsFoldOnThe32Bits) {
  const std::optional<std::array<double, 4>> out =
      foldedOutput(R"(%0: int4 = constant [2147483647, -2147483648, 7, -7]
%1: int4 = constant [1, -1, 0, 2]
%2: int4 = add %0, %1
%3: int4 = divide %0, %1
%4: int4 = mod %0, %1
%5: int4 = add %2, %3
%6: int4 = add %5, %4
output %6
)");
  ASSERT_TRUE(out);
  // add: (-2147483648, 2147483647, 7, -5); divide: (2147483647, -2147483648, 7, -3);
  // mod: (0, 0, 7, 1). Their sum, wrapped: (-1 + 0, -1 + 0, 21, -7).
  const double expected[4] = {-1, -1, 21, -7};
  for (int k = 0; k < 4; ++k) EXPECT_EQ((*out)[k], expected[k]) << k;
}

}  // namespace
}  // namespace fenyx::test
