#include "layout/model.h"

namespace fenyx {

const UniformBlock* Layout::block(const std::string& name) const {
  for (const UniformBlock& b : blocks)
    if (b.name == name) return &b;
  return nullptr;
}

std::vector<Stage> Layout::stages() const {
  if (postProcess) return {Stage::Compute};
  std::vector<Stage> s{Stage::Vertex};
  if (tessellation.enabled) s.insert(s.end(), {Stage::TessControl, Stage::TessEvaluation});
  if (geometry) s.push_back(Stage::Geometry);
  s.push_back(Stage::Fragment);
  return s;
}

bool Layout::vertexWrites(int varying) const {
  if (tessellation.enabled) {
    if (varying == kWorldPositionVarying) return true;
    if (varying == kWorldNormalVarying) return tessellation.displaced || surfaceWrites(varying);
    if (varying == kUvVarying) return tessellation.displacementReadsUv || surfaceWrites(varying);
    return false;
  }
  return surfaceWrites(varying);
}

bool Layout::surfaceWrites(int varying) const {
  if (varying > kUvVarying) return false;
  if (sprites) return varying == kWorldPositionVarying;  // the point; the geometry stage makes the rest
  const bool forFaceNormal = varying == kWorldPositionVarying || varying == kWorldNormalVarying;
  return varyings[varying] || (forFaceNormal && varyings[kFaceNormalVarying]);
}

std::vector<VertexInput> meshVertexInputs() {
  return {{"position", 0, Type::Float3, "POSITION"},
          {"normal", 1, Type::Float3, "NORMAL"},
          {"uv", 2, Type::Float2, "TEXCOORD0"}};
}

const char* varyingName(int varying) {
  static const char* const kNames[kVaryingCount] = {"worldPosition", "worldNormal", "uv", "faceNormal",
                                                    "barycentric"};
  return kNames[varying];
}

const char* varyingType(int varying) {
  return varying == kUvVarying ? "float2" : "float3";
}

}  // namespace fenyx
