// The varyings the stages agree on, by location (layout.h: kWorldPositionVarying...), and which of
// them each stage reads or writes.
#pragma once

#include <array>

#include "backend/decide_layout.h"

namespace fenyx {

struct Varying {
  const char* glslName;
  const char* name;  // HLSL's struct member, and the parameter of a surface function
  const char* type;  // HLSL spelling
  const char* semantic;
  bool flat;  // the same value at every vertex of a triangle: not interpolated
};
inline constexpr Varying kVaryings[kVaryingCount] = {
    {"vWorldPosition", "worldPosition", "float3", "TEXCOORD0", false},
    {"vWorldNormal", "worldNormal", "float3", "TEXCOORD1", false},
    {"vUv", "uv", "float2", "TEXCOORD2", false},
    {"vFaceNormal", "faceNormal", "float3", "TEXCOORD3", true},
    {"vBarycentric", "barycentric", "float3", "TEXCOORD4", false},
    {"vWorldTangent", "worldTangent", "float4", "TEXCOORD5", false},
    {"vColor", "color", "float4", "TEXCOORD6", false},
    {"vUv1", "uv1", "float2", "TEXCOORD7", false},
};

using VaryingMask = std::array<bool, kVaryingCount>;

inline VaryingMask fragmentReads(const Layout& layout) {
  VaryingMask m{};
  for (int i = 0; i < kVaryingCount; ++i) m[size_t(i)] = layout.varyings[i];
  return m;
}

inline VaryingMask vertexWrites(const Layout& layout) {
  VaryingMask m{};
  for (int i = 0; i < kVaryingCount; ++i) m[size_t(i)] = layout.vertexWrites(i);
  return m;
}

inline VaryingMask surfaceWrites(const Layout& layout) {
  VaryingMask m{};
  for (int i = 0; i < kVaryingCount; ++i) m[size_t(i)] = layout.surfaceWrites(i);
  return m;
}

// The hull's control points: what the vertex stage writes (and the evaluation stage reads).
inline VaryingMask controlPoints(const Layout& layout) {
  VaryingMask m{};
  for (int i = 0; i < kVaryingCount; ++i) m[size_t(i)] = isVertexVarying(i) && layout.vertexWrites(i);
  return m;
}

}  // namespace fenyx
