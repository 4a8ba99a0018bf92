// A layout's render_state (layout/render_state.h) as OpenGL state, the same as the Vulkan
// pipeline's (vulkan/pipeline.cpp): blending with its colour and alpha equations, culling with
// counter-clockwise front faces, the depth test (LESS) and depth writes.
#pragma once

#include "layout/render_state.h"

namespace fenyx::gl {

void applyRenderState(const RenderState& state);

}  // namespace fenyx::gl
