#include "binding_plan.h"

#include <vulkan/vulkan.h>

#include <cstddef>

#include "base/stage.h"
#include "scene/mesh.h"

namespace fenyx::vk {

namespace {

bool fail(std::string* error, const std::string& pointer, const std::string& message) {
  *error = "layout " + pointer + ": " + message;
  return false;
}

std::string at(const char* list, size_t index) {
  return std::string(list) + "/" + std::to_string(index);
}

uint32_t stageFlags(bool vertex, bool fragment, bool compute, bool tessControl, bool tessEvaluation,
                    bool geometry) {
  return (vertex ? VK_SHADER_STAGE_VERTEX_BIT : 0) | (fragment ? VK_SHADER_STAGE_FRAGMENT_BIT : 0) |
         (compute ? VK_SHADER_STAGE_COMPUTE_BIT : 0) |
         (tessControl ? VK_SHADER_STAGE_TESSELLATION_CONTROL_BIT : 0) |
         (tessEvaluation ? VK_SHADER_STAGE_TESSELLATION_EVALUATION_BIT : 0) |
         (geometry ? VK_SHADER_STAGE_GEOMETRY_BIT : 0);
}

// Everything the renderer binds lives in descriptor set 0.
bool setZero(uint32_t set, uint32_t stages, const std::string& pointer, std::string* error) {
  if (stages == 0 || set == 0) return true;
  return fail(error, pointer + "/set", "only descriptor set 0 is supported, got " + std::to_string(set));
}

bool planBlocks(const Layout& layout, std::vector<UniformBlock>* out, std::string* error) {
  for (size_t i = 0; i < layout.blocks.size(); ++i) {
    const fenyx::UniformBlock& b = layout.blocks[i];
    UniformBlock block;
    static_cast<PackedBlock&>(block) = packedBlock(b, i);  // the packer's view (uniform_bytes.h)
    block.binding = b.binding;
    block.stages = stageFlags(b.vertex, b.fragment, b.compute, b.tessControl, b.tessEvaluation, b.geometry);
    if (!setZero(b.set, block.stages, at("/uniform_blocks", i), error)) return false;
    out->push_back(std::move(block));
  }
  return true;
}

}  // namespace

bool planMaterial(const Layout& layout, MaterialPlan* out, std::string* error) {
  *out = MaterialPlan{};
  // Said plainly: its compute stage would otherwise be reported as an unknown material stage.
  if (layout.postProcess)
    return fail(error, "/kind", "a post-process layout, not a material's (it belongs in DrawRequest::post)");
  for (Stage s : layout.stages()) out->entryPoints[size_t(s)] = layout.entryPoint(s);
  out->points = layout.sprites;
  out->renderState = layout.state();
  struct Field {
    const char* name;
    uint32_t offset, components;
  };
  static constexpr Field kFields[] = {{"position", offsetof(Vertex, position), 3},
                                      {"normal", offsetof(Vertex, normal), 3},
                                      {"uv", offsetof(Vertex, uv), 2},
                                      {"tangent", offsetof(Vertex, tangent), 4},
                                      {"color", offsetof(Vertex, color), 4},
                                      {"uv1", offsetof(Vertex, uv1), 2}};
  for (const fenyx::VertexInput& v : layout.vertexInputs)
    for (const Field& f : kFields)
      if (v.name == f.name) out->vertexInputs.push_back({v.name, v.location, f.offset, f.components});
  if (!planBlocks(layout, &out->uniformBlocks, error)) return false;
  for (size_t i = 0; i < layout.textures.size(); ++i) {
    const fenyx::TextureBinding& t = layout.textures[i];
    const uint32_t stages = stageFlags(false, t.fragment, false, false, t.tessEvaluation, false);
    if (!setZero(t.set, stages, at("/textures", i), error)) return false;
    out->textures.push_back({t.name, t.textureBinding, t.samplerBinding, stages, t.sampling});
  }
  return true;
}

bool planPostProcessResources(const Layout& layout, PostProcessResources* out, std::string* error) {
  *out = PostProcessResources{};
  if (!layout.postProcess)
    return fail(error, "/kind", "expected \"post_process\" (a post-process graph's layout)");
  out->computeEntry = layout.entryPoint(Stage::Compute);
  for (int k = 0; k < 3; ++k) out->localSize[k] = layout.localSize[k];
  for (size_t i = 0; i < layout.storageImages.size(); ++i) {
    const StorageImage& s = layout.storageImages[i];
    StorageImageBinding& image = s.write ? out->target : out->source;
    image = {s.name, s.binding, s.compute ? uint32_t(VK_SHADER_STAGE_COMPUTE_BIT) : 0u};
    if (!setZero(s.set, image.stages, at("/storage_images", i), error)) return false;
  }
  if (out->target.stages == 0)
    return fail(error, "/storage_images", "the 'target' storage image is used by no stage; it is the result");
  // Nothing binds a post-process texture yet: refuse one rather than leave it unbound.
  if (!layout.textures.empty())
    return fail(error, "/textures",
                "a post-process cannot bind textures (only its storage images and uniform blocks)");
  return planBlocks(layout, &out->uniformBlocks, error);
}

}  // namespace fenyx::vk
