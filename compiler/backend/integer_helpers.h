// The helper functions that integer divide and mod call in the generated source: GLSL and HLSL
// leave a / 0 and -2147483648 / -1 undefined, and their % differs on negatives, so fenyx writes out
// the definitions of docs/formats.md ("Integer and boolean types"), as ir/integer_math.cpp computes
// them for the CPU reference. The text is the same in both languages.
#pragma once

#include <string>
#include <vector>

#include "dialect.h"
#include "ir/ir.h"
#include "writer.h"

namespace fenyx {

// Writes the helpers that the ops of `m` call (nothing when it divides no integers).
void declareIntegerHelpers(Writer& w, const ir::Module& m);

// The call of helper fenyx_div or fenyx_mod on a and b, given by their components (one each for a
// scalar): componentwise for a vector type.
std::string integerHelperCall(const Dialect& dialect, const char* helper, Type type,
                              const std::vector<std::string>& a, const std::vector<std::string>& b);

// Component i of a vector expression: `e.x`, with e in parentheses unless it is a name.
std::string componentOf(const std::string& e, int i);

}  // namespace fenyx
