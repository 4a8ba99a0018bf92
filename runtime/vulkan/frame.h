// One frame: the colour/depth target and its readback buffer, the mesh's vertex and index buffers,
// and the commands that draw into the target and copy it back.
#pragma once

#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "bindings.h"
#include "device.h"
#include "image/image.h"
#include "pipeline.h"
#include "resources.h"
#include "scene/mesh.h"

namespace fenyx::vk {

struct RenderTarget {
  DeviceImage color, depth;
  FramebufferHandle framebuffer;
  HostBuffer readback;  // width * height * 4 bytes, rows top to bottom
  uint32_t width = 0, height = 0;
};

// extraColorUsage: added to the colour image's usage (STORAGE when a post-process reads it); 0 keeps
// the image exactly as a plain draw has it.
// colorFormat: kColorFormat, or kSrgbColorFormat with a render pass made for it.
bool createRenderTarget(const VulkanDevice& gpu, VkRenderPass renderPass, uint32_t width, uint32_t height,
                        VkImageUsageFlags extraColorUsage, RenderTarget* out, std::string* error,
                        VkFormat colorFormat = kColorFormat);

// A triangle list whose every index names a vertex; checked before anything is allocated.
bool checkMesh(const Mesh& mesh, std::string* error);

struct MeshBuffers {
  HostBuffer vertices, indices;  // empty when the mesh has no triangles
  uint32_t indexCount = 0;
};

bool createMeshBuffers(const VulkanDevice& gpu, const Mesh& mesh, MeshBuffers* out, std::string* error);

// One draw of a frame: what one object binds and draws.
struct FrameDraw {
  const GraphicsPipeline* pipeline = nullptr;
  const Bindings* bindings = nullptr;
  const MeshBuffers* mesh = nullptr;
};

// One render pass: clears the target to `background` and depth 1, then records `draws` in order.
void recordFrame(VkCommandBuffer cmd, VkRenderPass renderPass, const RenderTarget& target,
                 const std::vector<FrameDraw>& draws, const std::array<float, 4>& background);

// The colour target (TRANSFER_SRC_OPTIMAL after the render pass) into the readback buffer, made
// visible to the host.
void recordReadback(VkCommandBuffer cmd, const RenderTarget& target);
// The same from another image of the target's size in TRANSFER_SRC_OPTIMAL (a post-process result).
void recordReadback(VkCommandBuffer cmd, const RenderTarget& target, VkImage image);

void copyReadback(const RenderTarget& target, Image* out);

}  // namespace fenyx::vk
