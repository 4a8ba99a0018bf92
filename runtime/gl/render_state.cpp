#include "gl/render_state.h"

#include "gl/loader.h"

namespace fenyx::gl {

namespace {

GLenum blendFactor(BlendFactor f) {
  switch (f) {
    case BlendFactor::Zero:
      return GL_ZERO;
    case BlendFactor::One:
      return GL_ONE;
    case BlendFactor::SrcAlpha:
      return GL_SRC_ALPHA;
    case BlendFactor::OneMinusSrcAlpha:
      return GL_ONE_MINUS_SRC_ALPHA;
  }
  return GL_ONE;
}

}  // namespace

void applyRenderState(const RenderState& state) {
  if (state.blends()) {
    const BlendEquation color = state.color(), alpha = state.alpha();
    glEnable(GL_BLEND);
    glBlendFuncSeparate(blendFactor(color.src), blendFactor(color.dst), blendFactor(alpha.src),
                        blendFactor(alpha.dst));
    glBlendEquation(GL_FUNC_ADD);
  } else {
    glDisable(GL_BLEND);
  }
  // The layout's counter_clockwise front faces: with the clip-space flip render.cpp applies, a
  // triangle counter-clockwise in Vulkan's y-down framebuffer is counter-clockwise in GL's y-up one.
  glFrontFace(GL_CCW);
  if (state.cull == CullMode::None) {
    glDisable(GL_CULL_FACE);
  } else {
    glEnable(GL_CULL_FACE);
    glCullFace(state.cull == CullMode::Back ? GL_BACK : GL_FRONT);
  }
  if (state.depthTest)
    glEnable(GL_DEPTH_TEST);
  else
    glDisable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(state.depthWrite ? GL_TRUE : GL_FALSE);
}

}  // namespace fenyx::gl
