// separate (docs/nodes.md): one output per component of its input, read as "n.x" ... "n.w", per
// pixel on the GLSL path, the HLSL path and the CPU reference, each cell's value the component.
#include "op_cells.h"

namespace fenyx::rtest {
namespace {

class SeparateTest : public OpCellTest {};

// A cell showing output `component` of separate(in), a float filling the four channels (an int
// through to_float).
OpCell part(const std::string& type, std::vector<double> in, const std::string& component, double value,
            bool integer = false) {
  OpCell c{"separate",   {{"in", type, std::move(in)}}, {value, value, value, value}, 1, {0, 0, 0, 0},
           {1, 1, 1, 1}, type + " ." + component};
  c.output = component;
  c.toFloat = integer;
  return c;
}

TEST_F(SeparateTest, EachOutputIsItsComponent) {
  checkCells({
      part("float4", {0.1, 0.35, 0.6, 0.85}, "x", 0.1),
      part("float4", {0.1, 0.35, 0.6, 0.85}, "y", 0.35),
      part("float4", {0.1, 0.35, 0.6, 0.85}, "z", 0.6),
      part("float4", {0.1, 0.35, 0.6, 0.85}, "w", 0.85),
      part("float3", {0.2, 0.4, 0.7}, "z", 0.7),
      part("float2", {0.45, 0.9}, "y", 0.9),
      part("float", {0.3}, "x", 0.3),
      part("int3", {1, 0, 1}, "z", 1, true),
      part("int3", {1, 0, 1}, "y", 0, true),
  });
}

}  // namespace
}  // namespace fenyx::rtest
