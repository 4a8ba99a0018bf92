// Instance, validation messenger, the lavapipe physical device and a logical device with one
// graphics queue: everything a Context needs before it can draw.
#pragma once

#include <vulkan/vulkan.h>

#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "handles.h"

namespace fenyx::vk {

// Where the debug messenger writes; it must outlive the instance (the messenger's user data).
struct MessageLog {
  std::mutex mutex;  // the layer may call back from whichever thread makes a Vulkan call
  std::vector<std::string> messages;
};

class MessengerHandle {
 public:
  MessengerHandle() = default;
  MessengerHandle(VkInstance instance, VkDebugUtilsMessengerEXT messenger);
  ~MessengerHandle();
  MessengerHandle(MessengerHandle&& other) noexcept { swap(other); }
  MessengerHandle& operator=(MessengerHandle&& other) noexcept {
    swap(other);
    return *this;
  }
  MessengerHandle(const MessengerHandle&) = delete;
  MessengerHandle& operator=(const MessengerHandle&) = delete;

 private:
  void swap(MessengerHandle& other) noexcept {
    std::swap(instance_, other.instance_);
    std::swap(messenger_, other.messenger_);
  }
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
};

struct VulkanDevice {
  // Declaration order is destruction order reversed: device, then messenger, then instance.
  InstanceHandle instance;
  MessengerHandle messenger;
  DeviceOwner device;
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties properties{};
  VkPhysicalDeviceMemoryProperties memory{};
  VkQueue queue = VK_NULL_HANDLE;
  uint32_t queueFamily = 0;
  bool validation = false;
  bool geometryShader = false;      // the feature, enabled where the device has it
  bool tessellationShader = false;  // likewise
  // What a post-process needs: the queue runs compute work, and R8G8B8A8_UNORM optimal-tiled
  // images can be storage images (the colour target and the post-process target).
  bool computeQueue = false;
  bool storageColor = false;
};

// Fills *out, or returns false with a one-line *error. log receives validation messages.
bool createVulkanDevice(bool wantValidation, MessageLog* log, VulkanDevice* out, std::string* error);

}  // namespace fenyx::vk
