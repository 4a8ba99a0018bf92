#include "syntax.h"

namespace fenyx {

namespace {
const Syntax kGlsl{Language::Glsl, "vec2", "vec3", "vec4"};
const Syntax kHlsl{Language::Hlsl, "float2", "float3", "float4"};
}  // namespace

const Syntax& Syntax::of(Language language) {
  return language == Language::Glsl ? kGlsl : kHlsl;
}

std::string Syntax::typeName(Type t) const {
  switch (t) {
    case Type::Float:
      return "float";
    case Type::Float2:
      return float2;
    case Type::Float3:
      return float3;
    case Type::Float4:
      return float4;
    case Type::Bool:
      return "bool";
    default:
      return "float4";
  }
}

std::string Syntax::saturate(const std::string& x) const {
  return language == Language::Glsl ? "clamp(" + x + ", 0.0, 1.0)" : "saturate(" + x + ")";
}

std::string Syntax::splat(Type t, const std::string& x) const {
  return language == Language::Glsl ? typeName(t) + "(" + x + ")" : "((" + typeName(t) + ")" + x + ")";
}

std::string Syntax::sample(const std::string& texture, const std::string& sampler,
                           const std::string& uv) const {
  if (language == Language::Glsl) return "texture(sampler2D(" + texture + ", " + sampler + "), " + uv + ")";
  return texture + ".Sample(" + sampler + ", " + uv + ")";
}

}  // namespace fenyx
