// The helper functions that the noise ops call in the generated source, declared once per stage
// ahead of the code that calls them: only those the stage's module uses, in one fixed order (each
// after the helpers it calls), the same text for GLSL and HLSL but for the vector type names.
#pragma once

#include "dialect.h"
#include "ir/ir.h"
#include "writer.h"

namespace fenyx {

// Writes the helpers that the ops of `m` call (nothing when it has no noise op).
void declareNoiseHelpers(Writer& w, const ir::Module& m, const Dialect& dialect);

}  // namespace fenyx
