// The expression and statement printer: one walk over the IR for both languages, asking the
// dialect for every spelling. Output is deterministic and independent of node ids: temporaries
// are numbered in statement order and named after the op or stdlib node; comments name the user
// node by its position in the document.
#pragma once

#include <string>

#include "backend/decide_layout.h"
#include "dialect.h"
#include "ir/ir.h"
#include "writer.h"

namespace fenyx {

// The statements of the module's top block (light loops included) at the writer's indentation;
// returns the expression of the module's output. `function`: the module is printed as the body
// of a function of a surface point, for the tessellation evaluation stage: its leaves read the
// parameters worldPosition, worldNormal (not renormalized) and uv, and textures are sampled at
// mip level 0 (there are no derivatives outside the fragment stage).
std::string printStatements(const ir::Module& m, const Layout& layout, const Dialect& dialect, Writer& w,
                            bool function = false);

}  // namespace fenyx
