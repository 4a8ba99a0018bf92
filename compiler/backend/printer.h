// The GLSL 440 (Vulkan) and HLSL (shader model 5 style) printers, one function per stage. They live
// in backend/: one statement walk over the IR (expression_printer), one template per stage
// (*_stage.cpp) and a dialect per language (glsl_dialect, hlsl_dialect) with every spelling and
// declaration form. Output is deterministic and independent of node ids: temporaries are numbered
// in statement order and named after the op or stdlib node; comments name the user node by its
// position in the document.
#pragma once

#include <string>
#include <vector>

#include "backend/decide_layout.h"
#include "base/language.h"
#include "ir/ir.h"

namespace fenyx {

struct PrintedSource {
  std::string text;
  // For each line (0-based), the IR origin of the statement on it, or -1. Lets a glslang error
  // be mapped back to the graph node that produced the failing statement.
  std::vector<int> lineOrigins;
};

PrintedSource printVertexStage(const Layout& layout, Language language);
// Only for a post-process module (Module::postProcess): a compute stage, one invocation per pixel.
PrintedSource printComputeStage(const ir::Module& m, const Layout& layout, Language language);
// Only for a layout with tessellation enabled; `displacement` is the displacement module or null.
PrintedSource printTessControlStage(const Layout& layout, Language language);
PrintedSource printTessEvaluationStage(const ir::Module* displacement, const Layout& layout,
                                       Language language);
// Only for a layout with `geometry` set.
PrintedSource printGeometryStage(const Layout& layout, Language language);
PrintedSource printFragmentStage(const ir::Module& m, const Layout& layout, Language language);

// A float printed so that it reads back to the same float: the shortest round-trip form,
// independent of the locale, always with a decimal point or an exponent.
std::string floatLiteral(double value);

}  // namespace fenyx
