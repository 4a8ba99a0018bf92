#include "resources.h"

#include <cstdint>

#include "vk_check.h"

namespace fenyx::vk {

namespace {

bool findMemoryType(const VkPhysicalDeviceMemoryProperties& memory, uint32_t typeBits,
                    VkMemoryPropertyFlags want, uint32_t* out) {
  for (uint32_t i = 0; i < memory.memoryTypeCount; ++i) {
    if ((typeBits & (1u << i)) && (memory.memoryTypes[i].propertyFlags & want) == want) {
      *out = i;
      return true;
    }
  }
  return false;
}

bool allocate(const VulkanDevice& gpu, const VkMemoryRequirements& requirements, VkMemoryPropertyFlags want,
              VkMemoryPropertyFlags fallback, MemoryHandle* out, std::string* error) {
  uint32_t type = 0;
  if (!findMemoryType(gpu.memory, requirements.memoryTypeBits, want, &type) &&
      !findMemoryType(gpu.memory, requirements.memoryTypeBits, fallback, &type)) {
    *error = "no Vulkan memory type fits a " + std::to_string(requirements.size) + "-byte allocation";
    return false;
  }
  VkMemoryAllocateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
  info.allocationSize = requirements.size;
  info.memoryTypeIndex = type;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  if (!check(vkAllocateMemory(gpu.device.get(), &info, nullptr, &memory), "vkAllocateMemory", error)) {
    *error += " (" + std::to_string(requirements.size) + " bytes)";
    return false;
  }
  *out = MemoryHandle(gpu.device.get(), memory);
  return true;
}

}  // namespace

bool createHostBuffer(const VulkanDevice& gpu, VkDeviceSize size, VkBufferUsageFlags usage, HostBuffer* out,
                      std::string* error) {
  VkDevice device = gpu.device.get();
  VkBufferCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
  info.size = size;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkBuffer buffer = VK_NULL_HANDLE;
  if (!check(vkCreateBuffer(device, &info, nullptr, &buffer), "vkCreateBuffer", error)) return false;
  out->buffer = BufferHandle(device, buffer);
  VkMemoryRequirements requirements{};
  vkGetBufferMemoryRequirements(device, buffer, &requirements);
  const VkMemoryPropertyFlags hostCoherent =
      VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  if (!allocate(gpu, requirements, hostCoherent, hostCoherent, &out->memory, error)) return false;
  if (!check(vkBindBufferMemory(device, buffer, out->memory.get(), 0), "vkBindBufferMemory", error))
    return false;
  if (!check(vkMapMemory(device, out->memory.get(), 0, VK_WHOLE_SIZE, 0, &out->mapped), "vkMapMemory", error))
    return false;
  out->size = size;
  return true;
}

bool createDeviceImage(const VulkanDevice& gpu, uint32_t width, uint32_t height, VkFormat format,
                       VkImageUsageFlags usage, VkImageAspectFlags aspect, DeviceImage* out,
                       std::string* error, uint32_t mipLevels) {
  VkDevice device = gpu.device.get();
  VkImageCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO;
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = format;
  info.extent = {width, height, 1};
  info.mipLevels = mipLevels;
  info.arrayLayers = 1;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkImage image = VK_NULL_HANDLE;
  if (!check(vkCreateImage(device, &info, nullptr, &image), "vkCreateImage", error)) return false;
  out->image = ImageHandle(device, image);
  VkMemoryRequirements requirements{};
  vkGetImageMemoryRequirements(device, image, &requirements);
  if (!allocate(gpu, requirements, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, 0, &out->memory, error)) return false;
  if (!check(vkBindImageMemory(device, image, out->memory.get(), 0), "vkBindImageMemory", error))
    return false;

  VkImageViewCreateInfo viewInfo{};
  viewInfo.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
  viewInfo.image = image;
  viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
  viewInfo.format = format;
  viewInfo.subresourceRange = {aspect, 0, mipLevels, 0, 1};
  VkImageView view = VK_NULL_HANDLE;
  if (!check(vkCreateImageView(device, &viewInfo, nullptr, &view), "vkCreateImageView", error)) return false;
  out->view = ImageViewHandle(device, view);
  return true;
}

void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from,
                  VkImageLayout to, VkPipelineStageFlags srcStage, VkAccessFlags srcAccess,
                  VkPipelineStageFlags dstStage, VkAccessFlags dstAccess, uint32_t mipLevels) {
  VkImageMemoryBarrier barrier{};
  barrier.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER;
  barrier.srcAccessMask = srcAccess;
  barrier.dstAccessMask = dstAccess;
  barrier.oldLayout = from;
  barrier.newLayout = to;
  barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.image = image;
  barrier.subresourceRange = {aspect, 0, mipLevels, 0, 1};
  vkCmdPipelineBarrier(cmd, srcStage, dstStage, 0, 0, nullptr, 0, nullptr, 1, &barrier);
}

bool beginCommands(VkCommandBuffer cmd, std::string* error) {
  if (!check(vkResetCommandBuffer(cmd, 0), "vkResetCommandBuffer", error)) return false;
  VkCommandBufferBeginInfo info{};
  info.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
  info.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  return check(vkBeginCommandBuffer(cmd, &info), "vkBeginCommandBuffer", error);
}

bool submitAndWait(const VulkanDevice& gpu, VkCommandBuffer cmd, VkFence fence, std::string* error) {
  VkDevice device = gpu.device.get();
  if (!check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer", error)) return false;
  if (!check(vkResetFences(device, 1, &fence), "vkResetFences", error)) return false;
  VkSubmitInfo submit{};
  submit.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cmd;
  if (!check(vkQueueSubmit(gpu.queue, 1, &submit, fence), "vkQueueSubmit", error)) return false;
  return check(vkWaitForFences(device, 1, &fence, VK_TRUE, UINT64_MAX), "vkWaitForFences", error);
}

}  // namespace fenyx::vk
