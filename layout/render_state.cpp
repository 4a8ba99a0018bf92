#include "layout/render_state.h"

namespace fenyx {

BlendEquation RenderState::color() const {
  switch (blend) {
    case BlendMode::Blend:
      return {premultiplied ? BlendFactor::One : BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha};
    case BlendMode::Additive:
      return {BlendFactor::SrcAlpha, BlendFactor::One};
    default:
      return {};
  }
}

BlendEquation RenderState::alpha() const {
  switch (blend) {
    case BlendMode::Blend:  // coverage accumulates: a + dst_a (1 - a)
      return {BlendFactor::One, BlendFactor::OneMinusSrcAlpha};
    case BlendMode::Additive:  // light adds colour, not coverage
      return {BlendFactor::Zero, BlendFactor::One};
    default:
      return {};
  }
}

std::string_view blendModeName(BlendMode b) {
  switch (b) {
    case BlendMode::Opaque:
      return "opaque";
    case BlendMode::Masked:
      return "masked";
    case BlendMode::Blend:
      return "blend";
    case BlendMode::Additive:
      return "additive";
  }
  return "opaque";
}

std::string_view cullModeName(CullMode c) {
  switch (c) {
    case CullMode::None:
      return "none";
    case CullMode::Back:
      return "back";
    case CullMode::Front:
      return "front";
  }
  return "none";
}

std::string_view blendFactorName(BlendFactor f) {
  switch (f) {
    case BlendFactor::Zero:
      return "zero";
    case BlendFactor::One:
      return "one";
    case BlendFactor::SrcAlpha:
      return "src_alpha";
    case BlendFactor::OneMinusSrcAlpha:
      return "one_minus_src_alpha";
  }
  return "one";
}

std::optional<BlendMode> parseBlendMode(std::string_view name) {
  for (BlendMode b : {BlendMode::Opaque, BlendMode::Masked, BlendMode::Blend, BlendMode::Additive})
    if (blendModeName(b) == name) return b;
  return std::nullopt;
}

std::optional<CullMode> parseCullMode(std::string_view name) {
  for (CullMode c : {CullMode::None, CullMode::Back, CullMode::Front})
    if (cullModeName(c) == name) return c;
  return std::nullopt;
}

}  // namespace fenyx
