// The parts of a NAME.layout.json document (fenyx_layout 1) the renderer binds, parsed and checked
// once so that the Vulkan code never meets a malformed value: a material's layout, and a
// post-process graph's ("kind": "post_process"). Errors are one line: "layout /json/pointer: message".
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace fenyx::vk {

// A material's resources are seen by vertex and fragment stages, a post-process's by compute only.
enum StageBits : uint32_t {
  kStageVertex = 1,
  kStageFragment = 2,
  kStageCompute = 4,
  kStageTessControl = 8,
  kStageTessEvaluation = 16,
  kStageGeometry = 32
};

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
  // "" when the layout lists no tessellation stages (a displaced material has both).
  std::string tessControlEntry, tessEvaluationEntry;
  bool points = false;  // a sprite material ("sprites"): drawn from a point list
  std::vector<VertexInput> vertexInputs;
  std::vector<UniformBlock> uniformBlocks;
  std::vector<TextureBinding> textures;
  std::vector<SamplerBinding> samplers;
};

bool parseLayout(const nlohmann::ordered_json& document, MaterialLayout* out, std::string* error);

// A storage image of a post-process: "source" is the rendered colour target (read), "target" the
// image of the same size the shader writes and the draw reads back. Both are rgba8.
struct StorageImageBinding {
  std::string name;
  uint32_t binding = 0;
  uint32_t stages = 0;  // kStageCompute, or 0 when the shader does not use it
};

struct PostProcessLayout {
  std::string computeEntry;
  uint32_t localSize[3] = {1, 1, 1};  // each at least 1
  StorageImageBinding source, target;
  std::vector<UniformBlock> uniformBlocks;  // members exactly as in a material layout
};

// The target must be bound (the draw reads it back); textures and samplers must be absent or empty
// (nothing would bind them).
bool parsePostProcessLayout(const nlohmann::ordered_json& document, PostProcessLayout* out,
                            std::string* error);

}  // namespace fenyx::vk
