// Table tests of ops at chosen inputs on every path: a row of cells side by side on the plane, each
// cell one op applied to parameters (uniforms, so the compiler cannot fold the op: the GPU computes
// it), its value shown as (value + offset) * scale in the four channels. The test gives each cell's
// expected value, computed from the op's formula, and every pixel of the cell is checked against it.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "term_support.h"

namespace fenyx::rtest {

// One input of a cell's op: a parameter of `type` (float..float4, int.., uint.., bool..: a bool's
// value 1 or 0; or a float3x3 or float4x4 with its columns one after another) with `value`; an empty
// type writes the value into the graph as a literal.
struct CellInput {
  std::string port;
  std::string type;
  std::vector<double> value;
};

struct OpCell {
  std::string op;
  std::vector<CellInput> inputs;  // ports left out take the op's default
  V4 expected;                    // the op's value, its components beyond the output's width 0
  int width = 4;                  // of the op's output: a float broadcasts; float2 and float3 get zeros
  V4 offset{0, 0, 0, 0};
  V4 scale{1, 1, 1, 1};
  std::string what;  // for failure messages
  // An op whose value is a matrix shows this column of it (matrix_column), of `width` components.
  int column = -1;
  // Fields of the op's node besides its inputs (matrix_column's "column"), as JSON text.
  std::string fields = "{}";
  bool toFloat = false;  // the op gives an int, uint or bool: the cell shows to_float of it
  // Exact: the cell shows to_float(all(equal(op, equals))), which `expected` should say is 1.
  std::optional<CellInput> equals = std::nullopt;
  // A named output of the op (a node definition's): the cell shows "cN.output"; "" the first.
  std::string output = "";
};

class OpCellTest : public TermTest {
 protected:
  // Renders the cells (8 pixels square each) on GLSL, HLSL and the CPU reference and checks every
  // pixel of each against its cell's (expected + offset) * scale.
  void checkCells(const std::vector<OpCell>& cells);

  // The plane's world matrix, row by row (none: the identity). It must keep each point's x and y
  // (the cells are told apart by the world x): a transform may move z, as a shear into z does.
  std::optional<std::array<double, 16>> world_;
  // Node definition files written beside the cells' graph (name -> JSON text) and listed in its
  // "imports", for cells whose op is a definition.
  std::vector<std::pair<std::string, std::string>> imports_;
};

}  // namespace fenyx::rtest
