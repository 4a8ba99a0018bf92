// A material's fixed-function state: how its fragments are blended into the image, which faces are
// culled, and how it uses the depth buffer. The compiler reads it from the graph's "render_state",
// layout.json carries it (with the blend factors spelled out, so an engine builds the same pipeline
// without knowing fenyx's names), the Vulkan runtime applies it and the CPU reference follows it.
#pragma once

#include <optional>
#include <string_view>

namespace fenyx {

enum class BlendMode {
  Opaque,    // written as it is
  Masked,    // discarded where alpha < alphaCutoff, else written as it is
  Blend,     // over what is there: straight (rgb * a + dst * (1 - a)) or premultiplied (rgb + dst * (1 - a))
  Additive,  // rgb * a added to what is there; the image's alpha kept
};
enum class CullMode { None, Back, Front };

// A Vulkan blend factor, as layout.json names them (VkBlendFactor without the prefix, lower case).
enum class BlendFactor { Zero, One, SrcAlpha, OneMinusSrcAlpha };

struct BlendEquation {
  BlendFactor src = BlendFactor::One, dst = BlendFactor::Zero;  // result = src * source + dst * destination
};

struct RenderState {
  BlendMode blend = BlendMode::Opaque;
  bool premultiplied = false;  // BlendMode::Blend: the shader's rgb is already multiplied by alpha
  double alphaCutoff = 0.5;    // BlendMode::Masked
  CullMode cull = CullMode::None;
  bool doubleSided = false;  // back faces lit with the normal (and tangent frame) turned around
  bool depthTest = true;     // compare LESS against the depth buffer
  bool depthWrite = true;    // default: true for opaque and masked, false for blend and additive

  bool blends() const { return blend == BlendMode::Blend || blend == BlendMode::Additive; }
  // Sets the blend mode and the depth write that goes with it by default (false where it blends).
  void setBlend(BlendMode b) {
    blend = b;
    depthWrite = !blends();
  }
  // The colour and alpha equations of the attachment; meaningful where blends().
  BlendEquation color() const;
  BlendEquation alpha() const;
};

std::string_view blendModeName(BlendMode b);
std::string_view cullModeName(CullMode c);
std::string_view blendFactorName(BlendFactor f);
std::optional<BlendMode> parseBlendMode(std::string_view name);
std::optional<CullMode> parseCullMode(std::string_view name);

}  // namespace fenyx
