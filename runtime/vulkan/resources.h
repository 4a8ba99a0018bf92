// Buffers, images and one-shot command submission. Buffers live in host-visible coherent memory
// and stay mapped (lavapipe's memory is all host memory anyway); images are optimal-tiled.
#pragma once

#include <vulkan/vulkan.h>

#include <string>

#include "device.h"
#include "handles.h"

namespace fenyx::vk {

struct HostBuffer {
  BufferHandle buffer;
  MemoryHandle memory;  // freeing it unmaps it
  void* mapped = nullptr;
  VkDeviceSize size = 0;
};

bool createHostBuffer(const VulkanDevice& gpu, VkDeviceSize size, VkBufferUsageFlags usage, HostBuffer* out,
                      std::string* error);

struct DeviceImage {
  ImageHandle image;
  MemoryHandle memory;
  ImageViewHandle view;
};

// `mipLevels` levels (a texture's chain; 1 for everything else), one layer; the view covers them all.
bool createDeviceImage(const VulkanDevice& gpu, uint32_t width, uint32_t height, VkFormat format,
                       VkImageUsageFlags usage, VkImageAspectFlags aspect, DeviceImage* out,
                       std::string* error, uint32_t mipLevels = 1);

// One image memory barrier covering the whole (single-layer) image: its first `mipLevels` levels.
void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from,
                  VkImageLayout to, VkPipelineStageFlags srcStage, VkAccessFlags srcAccess,
                  VkPipelineStageFlags dstStage, VkAccessFlags dstAccess, uint32_t mipLevels = 1);

// Resets and begins cmd for one submission.
bool beginCommands(VkCommandBuffer cmd, std::string* error);

// Ends cmd, submits it and waits on fence: afterwards nothing the device does is still in flight.
bool submitAndWait(const VulkanDevice& gpu, VkCommandBuffer cmd, VkFence fence, std::string* error);

}  // namespace fenyx::vk
