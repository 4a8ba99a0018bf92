#include "bindings.h"

#include <cstring>

#include "image/mip_chain.h"
#include "vk_check.h"

namespace fenyx::vk {

namespace {

VkSamplerAddressMode addressMode(TextureWrap w) {
  return w == TextureWrap::Clamp    ? VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE
         : w == TextureWrap::Mirror ? VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT
                                    : VK_SAMPLER_ADDRESS_MODE_REPEAT;
}

// The texture's sampler (docs/formats.md, "Texture sampling"); the defaults are formats-v1's
// linear, repeat, mip level 0 only. With mipmaps: trilinear (mipmapMode linear) over the chain.
bool createSampler(VkDevice device, const TextureSampling& s, uint32_t levels, SamplerHandle* out,
                   std::string* error) {
  VkSamplerCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO;
  const VkFilter filter = s.filter == TextureFilter::Nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
  info.magFilter = filter;
  info.minFilter = filter;
  info.mipmapMode = s.mipmaps ? VK_SAMPLER_MIPMAP_MODE_LINEAR : VK_SAMPLER_MIPMAP_MODE_NEAREST;
  info.addressModeU = addressMode(s.wrapU);
  info.addressModeV = addressMode(s.wrapV);
  info.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
  info.anisotropyEnable = VK_FALSE;
  info.maxAnisotropy = 1.0f;
  info.minLod = 0.0f;
  info.maxLod = s.mipmaps ? float(levels) : 0.0f;
  info.unnormalizedCoordinates = VK_FALSE;
  VkSampler sampler = VK_NULL_HANDLE;
  if (!check(vkCreateSampler(device, &info, nullptr, &sampler), "vkCreateSampler", error)) return false;
  *out = SamplerHandle(device, sampler);
  return true;
}

// The image in an sRGB format when its colour space is srgb (the sampler decodes texels to linear
// before filtering, as hardware does), with the whole mip chain (image/mip_chain.h, the one the CPU
// reference builds) when the sampler has mipmaps.
bool uploadTexture(const VulkanDevice& gpu, const Image& image, const TextureSampling& s,
                   UploadedTexture* out, std::string* error) {
  const bool srgb = s.colorSpace == ColorSpace::Srgb;
  const std::vector<Image> chain = s.mipmaps ? buildMipChain(image, srgb) : std::vector<Image>{image};
  VkDeviceSize bytes = 0;
  for (const Image& level : chain) bytes += level.rgba.size();
  if (!createDeviceImage(gpu, image.width, image.height,
                         srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM,
                         VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                         VK_IMAGE_ASPECT_COLOR_BIT, &out->image, error, uint32_t(chain.size())) ||
      !createHostBuffer(gpu, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, &out->staging, error))
    return false;
  VkDeviceSize offset = 0;
  for (uint32_t level = 0; level < chain.size(); ++level) {
    const Image& l = chain[level];
    std::memcpy(static_cast<uint8_t*>(out->staging.mapped) + offset, l.rgba.data(), l.rgba.size());
    VkBufferImageCopy region{};
    region.bufferOffset = offset;
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1};
    region.imageExtent = {l.width, l.height, 1};
    out->levels.push_back(region);
    offset += l.rgba.size();
  }
  out->width = image.width;
  out->height = image.height;
  return true;
}

bool createDescriptorSet(VkDevice device, VkDescriptorSetLayout setLayout,
                         const std::vector<VkDescriptorSetLayoutBinding>& setBindings, Bindings* out,
                         std::string* error) {
  std::map<VkDescriptorType, uint32_t> counts;
  for (const VkDescriptorSetLayoutBinding& b : setBindings) counts[b.descriptorType] += b.descriptorCount;
  std::vector<VkDescriptorPoolSize> sizes;
  for (const auto& [type, count] : counts) sizes.push_back({type, count});
  VkDescriptorPoolCreateInfo poolInfo{};
  poolInfo.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
  poolInfo.maxSets = 1;
  poolInfo.poolSizeCount = static_cast<uint32_t>(sizes.size());
  poolInfo.pPoolSizes = sizes.data();
  VkDescriptorPool pool = VK_NULL_HANDLE;
  if (!check(vkCreateDescriptorPool(device, &poolInfo, nullptr, &pool), "vkCreateDescriptorPool", error))
    return false;
  out->pool = DescriptorPoolHandle(device, pool);
  VkDescriptorSetAllocateInfo allocInfo{};
  allocInfo.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
  allocInfo.descriptorPool = pool;
  allocInfo.descriptorSetCount = 1;
  allocInfo.pSetLayouts = &setLayout;
  return check(vkAllocateDescriptorSets(device, &allocInfo, &out->set), "vkAllocateDescriptorSets", error);
}

void writeDescriptors(VkDevice device, const MaterialPlan& layout, const Bindings& b) {
  // Reserved up front: the writes keep pointers into these vectors.
  std::vector<VkDescriptorBufferInfo> buffers;
  std::vector<VkDescriptorImageInfo> images;
  buffers.reserve(layout.uniformBlocks.size());
  images.reserve(2 * layout.textures.size());
  std::vector<VkWriteDescriptorSet> writes;
  auto write = [&](uint32_t binding, VkDescriptorType type, const VkDescriptorBufferInfo* buffer,
                   const VkDescriptorImageInfo* image) {
    VkWriteDescriptorSet w{};
    w.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
    w.dstSet = b.set;
    w.dstBinding = binding;
    w.descriptorCount = 1;
    w.descriptorType = type;
    w.pBufferInfo = buffer;
    w.pImageInfo = image;
    writes.push_back(w);
  };
  for (size_t i = 0; i < layout.uniformBlocks.size(); ++i) {
    if (layout.uniformBlocks[i].stages == 0) continue;
    buffers.push_back({b.uniformBuffers[i].buffer.get(), 0, VK_WHOLE_SIZE});
    write(layout.uniformBlocks[i].binding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, &buffers.back(), nullptr);
  }
  for (size_t i = 0; i < layout.textures.size(); ++i) {
    if (layout.textures[i].stages == 0) continue;
    images.push_back(
        {VK_NULL_HANDLE, b.textures[i].image.view.get(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
    write(layout.textures[i].binding, VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE, nullptr, &images.back());
  }
  for (size_t i = 0; i < layout.textures.size(); ++i) {
    if (layout.textures[i].stages == 0) continue;
    images.push_back({b.samplers[i].get(), VK_NULL_HANDLE, VK_IMAGE_LAYOUT_UNDEFINED});
    write(layout.textures[i].samplerBinding, VK_DESCRIPTOR_TYPE_SAMPLER, nullptr, &images.back());
  }
  vkUpdateDescriptorSets(device, static_cast<uint32_t>(writes.size()), writes.data(), 0, nullptr);
}

}  // namespace

bool checkTextures(const MaterialPlan& layout, const TextureMap& textures, uint32_t maxDimension,
                   std::string* error) {
  for (const auto& [name, image] : textures) {
    bool declared = false;
    for (const TextureBinding& t : layout.textures) declared = declared || t.name == name;
    if (!declared) {
      *error = "texture '" + name + "' matches no texture of the layout";
      return false;
    }
  }
  for (const TextureBinding& t : layout.textures) {
    if (t.stages == 0) continue;
    auto it = textures.find(t.name);
    if (it == textures.end() || it->second == nullptr) {
      *error = "texture '" + t.name + "' is not given";
      return false;
    }
    const Image& image = *it->second;
    if (image.width == 0 || image.height == 0 || image.width > maxDimension || image.height > maxDimension) {
      *error = "texture '" + t.name + "' is " + std::to_string(image.width) + "x" +
               std::to_string(image.height) + "; each side must be 1 to " + std::to_string(maxDimension);
      return false;
    }
    if (image.rgba.size() != size_t(image.width) * image.height * 4) {
      *error = "texture '" + t.name + "' holds " + std::to_string(image.rgba.size()) +
               " bytes, not width*height*4";
      return false;
    }
  }
  return true;
}

bool createBindings(const VulkanDevice& gpu, const MaterialPlan& layout,
                    const std::vector<std::vector<uint8_t>>& blockBytes, const TextureMap& textures,
                    VkDescriptorSetLayout setLayout,
                    const std::vector<VkDescriptorSetLayoutBinding>& setBindings, Bindings* out,
                    std::string* error) {
  VkDevice device = gpu.device.get();
  out->uniformBuffers.resize(layout.uniformBlocks.size());
  for (size_t i = 0; i < layout.uniformBlocks.size(); ++i) {
    const UniformBlock& block = layout.uniformBlocks[i];
    if (block.stages == 0) continue;
    if (block.size > gpu.properties.limits.maxUniformBufferRange) {
      *error = "uniform block '" + block.name + "' is " + std::to_string(block.size) +
               " bytes, over the device limit of " +
               std::to_string(gpu.properties.limits.maxUniformBufferRange);
      return false;
    }
    if (!createHostBuffer(gpu, block.size, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, &out->uniformBuffers[i],
                          error))
      return false;
    std::memcpy(out->uniformBuffers[i].mapped, blockBytes[i].data(), block.size);
  }
  out->textures.resize(layout.textures.size());
  for (size_t i = 0; i < layout.textures.size(); ++i) {
    if (layout.textures[i].stages == 0) continue;
    if (!uploadTexture(gpu, *textures.at(layout.textures[i].name), layout.textures[i].sampling,
                       &out->textures[i], error))
      return false;
  }
  out->samplers.resize(layout.textures.size());
  for (size_t i = 0; i < layout.textures.size(); ++i) {
    if (layout.textures[i].stages == 0) continue;
    if (!createSampler(device, layout.textures[i].sampling, uint32_t(out->textures[i].levels.size()),
                       &out->samplers[i], error))
      return false;
  }
  if (setBindings.empty()) return true;
  if (!createDescriptorSet(device, setLayout, setBindings, out, error)) return false;
  writeDescriptors(device, layout, *out);
  return true;
}

bool recordTextureUploads(VkCommandBuffer cmd, const Bindings& bindings) {
  bool any = false;
  for (const UploadedTexture& t : bindings.textures) {
    if (!t.image.image) continue;
    any = true;
    VkImage image = t.image.image.get();
    const uint32_t levels = uint32_t(t.levels.size());
    imageBarrier(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0,
                 VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT, levels);
    vkCmdCopyBufferToImage(cmd, t.staging.buffer.get(), image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, levels,
                           t.levels.data());
    imageBarrier(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                 VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT,
                 VK_ACCESS_TRANSFER_WRITE_BIT,
                 VK_PIPELINE_STAGE_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT,
                 VK_ACCESS_SHADER_READ_BIT, levels);
  }
  return any;
}

}  // namespace fenyx::vk
