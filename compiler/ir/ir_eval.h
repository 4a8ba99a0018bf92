// Evaluation of one primitive op on known operand values, in double precision. Constant folding
// uses it, and so does the CPU reference renderer's interpreter; the GLSL and HLSL printers do not.
#pragma once

#include <array>

#include "ir/ir.h"

namespace fenyx::ir {

// A value of any scalar or vector type: floats in double precision, an int or uint as its exact
// value (-2^31..2^31-1, 0..2^32-1), a bool as 1 or 0.
struct Value {
  std::array<double, kMaxValueComponents> v{};  // a matrix's columns one after another
};

// Evaluates a pure op (everything but leaves, Sample and LightSum) whose operands are `args`
// (in the instruction's argument order). Returns false for ops that are not pure.
bool evaluate(const Inst& inst, const Value* args, const Module& m, Value& out);

// Whether `evaluate` can compute this op from its operands alone.
bool isPure(Op op);

}  // namespace fenyx::ir
