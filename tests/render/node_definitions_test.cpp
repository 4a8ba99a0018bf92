// User node definitions (docs/formats.md "Node definitions and imports") on the GLSL path, the
// HLSL path and the CPU reference: a definition's outputs, each named, its inputs' defaults, a
// generic ("T") input at two widths and a definition that uses another, every value expected from
// the definition's formula.
#include "op_cells.h"

namespace fenyx::rtest {
namespace {

// mylib.tint: color * amount (amount 0.5 by default), and the luminance of that.
constexpr const char* kTint = R"({"fenyx": 1, "kind": "node", "library": "mylib", "name": "tint",
  "inputs": {"color": "float3", "amount": {"type": "float", "default": 0.5}},
  "outputs": {"color": "float3", "luma": "float"},
  "nodes": {
    "scaled": {"op": "multiply", "inputs": {"a": "$color", "b": "$amount"}},
    "luma": {"op": "dot", "inputs": {"a": "scaled", "b": [0.2126, 0.7152, 0.0722]}}
  },
  "results": {"color": "scaled", "luma": "luma"}})";

// mylib.halve: x / 2 at any float T.
constexpr const char* kHalve = R"({"fenyx": 1, "kind": "node", "library": "mylib", "name": "halve",
  "inputs": {"x": "T"}, "outputs": {"half": "T"},
  "nodes": {"h": {"op": "multiply", "inputs": {"a": "$x", "b": 0.5}}}, "results": {"half": "h"}})";

// other.quarter: halve(halve(x)), through its own import of halve.json.
constexpr const char* kQuarter = R"({"fenyx": 1, "kind": "node", "library": "other", "name": "quarter",
  "imports": ["halve.json"], "inputs": {"x": "float"}, "outputs": {"q": "float"},
  "nodes": {"a": {"op": "mylib.halve", "inputs": {"x": "$x"}}, "b": {"op": "mylib.halve", "inputs": {"x": "a"}}},
  "results": {"q": "b"}})";

constexpr V3 kLumaWeights = {0.2126, 0.7152, 0.0722};

class NodeDefinitionsTest : public OpCellTest {
 protected:
  NodeDefinitionsTest() {
    imports_ = {{"tint.json", kTint}, {"halve.json", kHalve}, {"quarter.json", kQuarter}};
  }
};

// A float output fills the four channels.
V4 broadcast(double v) {
  return {v, v, v, v};
}

CellInput param(const std::string& port, std::vector<double> value) {
  const char* types[] = {"", "float", "float2", "float3", "float4"};
  return {port, types[value.size()], std::move(value)};
}

TEST_F(NodeDefinitionsTest, OutputsDefaultsGenericsAndNestedDefinitions) {
  const V3 color{0.8, 0.4, 0.2};
  const V3 scaled = scale(color, 0.75), halfScaled = scale(color, 0.5);
  OpCell luma{"mylib.tint",
              {param("color", {color[0], color[1], color[2]})},
              broadcast(dot3(halfScaled, kLumaWeights)),
              1,
              {0, 0, 0, 0},
              {1, 1, 1, 1},
              "the luma output, amount by default"};
  luma.output = "luma";
  checkCells({
      OpCell{"mylib.tint",
             {param("color", {color[0], color[1], color[2]}), param("amount", {0.75})},
             {scaled[0], scaled[1], scaled[2], 0},
             3,
             {0, 0, 0, 0},
             {1, 1, 1, 1},
             "the first output, color * 0.75"},
      OpCell{"mylib.tint",
             {param("color", {color[0], color[1], color[2]})},
             {halfScaled[0], halfScaled[1], halfScaled[2], 0},
             3,
             {0, 0, 0, 0},
             {1, 1, 1, 1},
             "amount left out: its default 0.5"},
      luma,
      OpCell{"mylib.halve", {param("x", {0.6})}, broadcast(0.3), 1, {0, 0, 0, 0}, {1, 1, 1, 1}, "T = float"},
      OpCell{"mylib.halve",
             {param("x", {0.6, 0.2})},
             {0.3, 0.1, 0, 0},
             2,
             {0, 0, 0, 0},
             {1, 1, 1, 1},
             "T = float2"},
      OpCell{"other.quarter",
             {param("x", {0.8})},
             broadcast(0.2),
             1,
             {0, 0, 0, 0},
             {1, 1, 1, 1},
             "a definition using another"},
  });
}

}  // namespace
}  // namespace fenyx::rtest
