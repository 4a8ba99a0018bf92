// What both tessellation stages declare the same way.
#pragma once

#include "dialect.h"

namespace fenyx {

// Blocks and textures a tessellation stage declares (textures: only the evaluation stage's).
inline void declareTessellationResources(Writer& w, const Layout& layout, const Dialect& d, bool control) {
  for (const UniformBlock& b : layout.blocks)
    if (control ? b.tessControl : b.tessEvaluation) {
      d.declareBlock(w, b);
      w.line();
    }
  bool any = false;
  for (const TextureBinding& t : layout.textures)
    if (!control && t.tessEvaluation) {
      d.declareTexture(w, t);
      any = true;
    }
  if (any) w.line();
}

}  // namespace fenyx
