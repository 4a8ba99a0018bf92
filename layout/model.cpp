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
    return surfaceWrites(varying);  // the other attributes: interpolated over the patch as they are
  }
  return surfaceWrites(varying);
}

bool Layout::surfaceWrites(int varying) const {
  if (!isVertexVarying(varying)) return false;
  if (sprites) return varying == kWorldPositionVarying;  // the point; the geometry stage makes the rest
  const bool forFaceNormal = varying == kWorldPositionVarying || varying == kWorldNormalVarying;
  return varyings[varying] || (forFaceNormal && varyings[kFaceNormalVarying]);
}

const std::vector<VertexInput>& meshAttributes() {
  static const std::vector<VertexInput> kAttributes = {
      {"position", 0, Type::Float3, "POSITION"}, {"normal", 1, Type::Float3, "NORMAL"},
      {"uv", 2, Type::Float2, "TEXCOORD0"},      {"tangent", 3, Type::Float4, "TANGENT"},
      {"color", 4, Type::Float4, "COLOR0"},      {"uv1", 5, Type::Float2, "TEXCOORD1"}};
  return kAttributes;
}

int varyingOfAttribute(const std::string& attribute) {
  if (attribute == "normal") return kWorldNormalVarying;
  if (attribute == "uv") return kUvVarying;
  if (attribute == "tangent") return kWorldTangentVarying;
  if (attribute == "color") return kColorVarying;
  if (attribute == "uv1") return kUv1Varying;
  return -1;
}

std::vector<VertexInput> meshVertexInputs(const Layout& layout) {
  std::vector<VertexInput> inputs;
  for (const VertexInput& a : meshAttributes()) {
    const int varying = varyingOfAttribute(a.name);
    if (a.location <= 2 || layout.vertexWrites(varying)) inputs.push_back(a);
  }
  return inputs;
}

const char* varyingName(int varying) {
  static const char* const kNames[kVaryingCount] = {"worldPosition", "worldNormal",  "uv",    "faceNormal",
                                                    "barycentric",   "worldTangent", "color", "uv1"};
  return kNames[varying];
}

const char* varyingType(int varying) {
  static const char* const kTypes[kVaryingCount] = {"float3", "float3", "float2", "float3",
                                                    "float3", "float4", "float4", "float2"};
  return kTypes[varying];
}

std::string Layout::fileName(const std::string& own) const {
  const auto it = sharedFiles.find(own);
  return it == sharedFiles.end() ? own : it->second;
}

}  // namespace fenyx
