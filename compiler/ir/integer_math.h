// Exact 32-bit integer arithmetic for the CPU reference and the constant folder: what the GPU's
// int and uint ops compute (docs/formats.md "Integer and boolean types"). Values arrive and leave
// as the doubles of ir::Value (an int as -2^31..2^31-1, a uint as 0..2^32-1), which hold every
// 32-bit value exactly; the arithmetic itself is done on the bits, modulo 2^32.
#pragma once

#include <cstdint>

#include "base/types.h"
#include "ir/ir_eval.h"

namespace fenyx::ir {

// The op's result on int or uint operands `a` and `b` (b unused for unary ops), back as a double;
// false for an op that has no integer form here (min, max, clamp... compare exactly as doubles).
bool integerOp(Op op, Scalar scalar, double a, double b, double& out);

// `x` as a value of `to` (to_int, to_uint, to_float of any scalar of `from`).
double convertScalar(double x, Scalar from, Scalar to);
// The 32 bits of `x` (a value of `from`) read as a `to`: as_float, as_int, as_uint.
double reinterpretBits(double x, Scalar from, Scalar to);

}  // namespace fenyx::ir
