// The helper functions the matrix ops call in the generated source: HLSL has no inverse(), so a
// stage whose module inverts a matrix declares fenyx_inverse for the sizes it inverts (GLSL's
// builtin needs none). The formula is GLSL's: the adjugate over the determinant.
#pragma once

#include "dialect.h"
#include "ir/ir.h"
#include "writer.h"

namespace fenyx {

// Writes the helpers that the ops of `m` call (nothing when it inverts no matrix, or in GLSL).
void declareMatrixHelpers(Writer& w, const ir::Module& m, const Dialect& dialect);

}  // namespace fenyx
