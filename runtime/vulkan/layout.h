// The parts of a NAME.layout.json document (fenyx_layout 1) the renderer binds, parsed and checked
// once so that the Vulkan code never meets a malformed value. Errors are one line:
// "layout /json/pointer: message".
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace fenyx::vk {

enum StageBits : uint32_t { kStageVertex = 1, kStageFragment = 2 };

enum class MemberType { Float, Float2, Float3, Float4, Float4x4, Uint };

uint32_t componentCount(MemberType type);  // values one element takes: 1..4, 16 for float4x4
uint32_t elementBytes(MemberType type);    // bytes one element occupies: 4..16, 64 for float4x4

struct UniformMember {
  std::string name;
  std::string pointer;  // JSON pointer of the member, for error messages
  MemberType type = MemberType::Float;
  uint32_t offset = 0;
  uint32_t arraySize = 0;  // 0: not an array
  uint32_t arrayStride = 0;
  bool rowMajor = false;  // float4x4 only: row r at offset + 16*r (else column c at offset + 16*c)
  uint32_t elements() const { return arraySize ? arraySize : 1; }
};

struct UniformBlock {
  std::string name;
  uint32_t binding = 0;
  uint32_t size = 0;
  uint32_t stages = 0;  // StageBits; 0 means the block is not bound
  std::vector<UniformMember> members;
};

struct TextureBinding {
  std::string name;
  uint32_t binding = 0;
  uint32_t stages = 0;
};

struct SamplerBinding {
  std::string name;
  uint32_t binding = 0;
  uint32_t stages = 0;
};

struct VertexInput {
  std::string name;  // position | normal | uv
  uint32_t location = 0;
  uint32_t offset = 0;      // into fenyx::Vertex
  uint32_t components = 0;  // 3 or 2 floats
};

struct MaterialLayout {
  std::string vertexEntry, fragmentEntry;
  std::string geometryEntry;  // "" when the layout lists no geometry stage
  std::vector<VertexInput> vertexInputs;
  std::vector<UniformBlock> uniformBlocks;
  std::vector<TextureBinding> textures;
  std::vector<SamplerBinding> samplers;
};

bool parseLayout(const nlohmann::ordered_json& document, MaterialLayout* out, std::string* error);

}  // namespace fenyx::vk
