// What the Vulkan renderer binds for one layout (layout/model.h), derived from the model once per
// draw so that the Vulkan code works on Vulkan's terms: per resource its binding and the shader
// stages that see it (VkShaderStageFlags), per vertex input the field of fenyx::Vertex it reads.
// Deriving checks what the renderer asks beyond the format (descriptor set 0 only; a post-process
// binds no texture); errors are one line, "layout /json/pointer: message", like the reader's.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "base/types.h"
#include "layout/model.h"
#include "layout/uniform_bytes.h"

namespace fenyx::vk {

using UniformMember = PackedMember;  // layout/uniform_bytes.h: where the packer writes a member

// A block as the packer takes it, with what Vulkan binds it to.
struct UniformBlock : PackedBlock {
  uint32_t binding = 0;
  uint32_t stages = 0;  // VkShaderStageFlags; 0 means the block is not bound
};

struct TextureBinding {
  std::string name;
  uint32_t binding = 0, samplerBinding = 0;
  uint32_t stages = 0;       // of the texture and its sampler
  TextureSampling sampling;  // the sampler's state, mipmaps and the image view's colour space
};

struct VertexInput {
  std::string name;  // position | normal | uv | tangent | color | uv1
  uint32_t location = 0;
  uint32_t offset = 0;      // into fenyx::Vertex
  uint32_t components = 0;  // 2, 3 or 4 floats
};

struct MaterialPlan {
  std::string entryPoints[kStageCount];  // of the stages the layout lists; "" for the others
  bool listed(Stage s) const { return !entryPoints[size_t(s)].empty(); }
  const std::string& entryPoint(Stage s) const { return entryPoints[size_t(s)]; }
  bool points = false;  // a sprite material ("sprites"): drawn from a point list
  std::vector<VertexInput> vertexInputs;
  std::vector<UniformBlock> uniformBlocks;
  std::vector<TextureBinding> textures;
  RenderState renderState;
};

bool planMaterial(const Layout& layout, MaterialPlan* out, std::string* error);

// A storage image of a post-process: "source" is the rendered colour target (read), "target" the
// image of the same size the shader writes and the draw reads back. Both are rgba8.
struct StorageImageBinding {
  std::string name;
  uint32_t binding = 0;
  uint32_t stages = 0;  // VK_SHADER_STAGE_COMPUTE_BIT, or 0 when the shader does not use it
};

struct PostProcessResources {
  std::string computeEntry;
  uint32_t localSize[3] = {1, 1, 1};  // each at least 1
  StorageImageBinding source, target;
  std::vector<UniformBlock> uniformBlocks;  // members exactly as in a material plan
};

// The target must be bound (the draw reads it back); textures must be absent (nothing would bind
// them).
bool planPostProcessResources(const Layout& layout, PostProcessResources* out, std::string* error);

}  // namespace fenyx::vk
