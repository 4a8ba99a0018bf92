// Per-language spellings for the printers (MaterialX's Syntax idea): type names, literals and the
// few operations whose shape differs between GLSL and HLSL. Op names are in the op table.
#pragma once

#include <string>

#include "printer.h"
#include "types.h"

namespace fenyx {

struct Syntax {
  Language language;
  const char* float2;
  const char* float3;
  const char* float4;

  std::string typeName(Type t) const;
  std::string saturate(const std::string& x) const;
  std::string splat(Type t, const std::string& x) const;
  std::string sample(const std::string& texture, const std::string& sampler, const std::string& uv) const;
  static const Syntax& of(Language language);
};

}  // namespace fenyx
