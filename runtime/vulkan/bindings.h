// What descriptor set 0 points at for one draw: uniform buffers holding the filled blocks, the
// layout's textures (uploaded through staging buffers) and its samplers.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "binding_plan.h"
#include "device.h"
#include "handles.h"
#include "image/image.h"
#include "resources.h"

namespace fenyx::vk {

using TextureMap = std::map<std::string, const Image*>;

// Before anything is allocated: every bound layout texture is given, well-formed and within the
// device's limits, and every given texture is one the layout declares.
bool checkTextures(const MaterialPlan& layout, const TextureMap& textures, uint32_t maxDimension,
                   std::string* error);

struct UploadedTexture {
  DeviceImage image;
  HostBuffer staging;  // kept until the upload has been waited for
  uint32_t width = 0, height = 0;
  std::vector<VkBufferImageCopy> levels;  // one copy from the staging buffer per mip level
};

struct Bindings {
  std::vector<HostBuffer> uniformBuffers;  // parallel to layout.uniformBlocks (empty for unbound blocks)
  std::vector<UploadedTexture> textures;   // parallel to layout.textures
  std::vector<SamplerHandle> samplers;     // parallel to layout.textures: each one's sampler
  DescriptorPoolHandle pool;               // frees the set with it
  VkDescriptorSet set = VK_NULL_HANDLE;    // null when the layout binds nothing
};

// blockBytes is parallel to layout.uniformBlocks (see fillUniformBlocks).
bool createBindings(const VulkanDevice& gpu, const MaterialPlan& layout,
                    const std::vector<std::vector<uint8_t>>& blockBytes, const TextureMap& textures,
                    VkDescriptorSetLayout setLayout,
                    const std::vector<VkDescriptorSetLayoutBinding>& setBindings, Bindings* out,
                    std::string* error);

// Records staging -> image copies leaving every texture SHADER_READ_ONLY_OPTIMAL for fragment and
// vertex shaders. False when there is nothing to upload.
bool recordTextureUploads(VkCommandBuffer cmd, const Bindings& bindings);

}  // namespace fenyx::vk
