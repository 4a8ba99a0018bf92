// Move-only owners of Vulkan handles, so that every object is destroyed on every path, error paths
// included. Members declared later are destroyed first, which gives the right order when a struct
// lists the device before the objects made from it.
#pragma once

#include <vulkan/vulkan.h>

#include <utility>

#include "vulkan/loader.h"

namespace fenyx::vk {

// An object created from a VkDevice and destroyed with vkDestroyX(device, handle, nullptr); Destroy
// is the address of loader.h's pointer to vkDestroyX (resolved at run time).
template <typename T, auto* Destroy>
class DeviceHandle {
 public:
  DeviceHandle() = default;
  DeviceHandle(VkDevice device, T handle) : device_(device), handle_(handle) {}
  ~DeviceHandle() { reset(); }
  DeviceHandle(DeviceHandle&& other) noexcept
      : device_(other.device_), handle_(std::exchange(other.handle_, VK_NULL_HANDLE)) {}
  DeviceHandle& operator=(DeviceHandle&& other) noexcept {
    if (this != &other) {
      reset();
      device_ = other.device_;
      handle_ = std::exchange(other.handle_, VK_NULL_HANDLE);
    }
    return *this;
  }
  DeviceHandle(const DeviceHandle&) = delete;
  DeviceHandle& operator=(const DeviceHandle&) = delete;

  T get() const { return handle_; }
  explicit operator bool() const { return handle_ != VK_NULL_HANDLE; }
  void reset() {
    if (handle_ != VK_NULL_HANDLE) (*Destroy)(device_, handle_, nullptr);
    handle_ = VK_NULL_HANDLE;
  }

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  T handle_ = VK_NULL_HANDLE;
};

using BufferHandle = DeviceHandle<VkBuffer, &vkDestroyBuffer>;
using MemoryHandle = DeviceHandle<VkDeviceMemory, &vkFreeMemory>;
using ImageHandle = DeviceHandle<VkImage, &vkDestroyImage>;
using ImageViewHandle = DeviceHandle<VkImageView, &vkDestroyImageView>;
using SamplerHandle = DeviceHandle<VkSampler, &vkDestroySampler>;
using FramebufferHandle = DeviceHandle<VkFramebuffer, &vkDestroyFramebuffer>;
using RenderPassHandle = DeviceHandle<VkRenderPass, &vkDestroyRenderPass>;
using ShaderModuleHandle = DeviceHandle<VkShaderModule, &vkDestroyShaderModule>;
using DescriptorSetLayoutHandle = DeviceHandle<VkDescriptorSetLayout, &vkDestroyDescriptorSetLayout>;
using DescriptorPoolHandle = DeviceHandle<VkDescriptorPool, &vkDestroyDescriptorPool>;
using PipelineLayoutHandle = DeviceHandle<VkPipelineLayout, &vkDestroyPipelineLayout>;
using PipelineHandle = DeviceHandle<VkPipeline, &vkDestroyPipeline>;
using PipelineCacheHandle = DeviceHandle<VkPipelineCache, &vkDestroyPipelineCache>;
using CommandPoolHandle = DeviceHandle<VkCommandPool, &vkDestroyCommandPool>;
using FenceHandle = DeviceHandle<VkFence, &vkDestroyFence>;

// The instance and the device themselves: destroyed last, by whoever declares them first.
class InstanceHandle {
 public:
  InstanceHandle() = default;
  explicit InstanceHandle(VkInstance instance) : instance_(instance) {}
  ~InstanceHandle() {
    if (instance_ != VK_NULL_HANDLE) vkDestroyInstance(instance_, nullptr);
  }
  InstanceHandle(InstanceHandle&& other) noexcept
      : instance_(std::exchange(other.instance_, VK_NULL_HANDLE)) {}
  InstanceHandle& operator=(InstanceHandle&& other) noexcept {
    std::swap(instance_, other.instance_);
    return *this;
  }
  InstanceHandle(const InstanceHandle&) = delete;
  InstanceHandle& operator=(const InstanceHandle&) = delete;
  VkInstance get() const { return instance_; }

 private:
  VkInstance instance_ = VK_NULL_HANDLE;
};

class DeviceOwner {
 public:
  DeviceOwner() = default;
  explicit DeviceOwner(VkDevice device) : device_(device) {}
  ~DeviceOwner() {
    // The owner waits for idle before its children go (see Context::Impl); here they are gone.
    if (device_ != VK_NULL_HANDLE) vkDestroyDevice(device_, nullptr);
  }
  DeviceOwner(DeviceOwner&& other) noexcept : device_(std::exchange(other.device_, VK_NULL_HANDLE)) {}
  DeviceOwner& operator=(DeviceOwner&& other) noexcept {
    std::swap(device_, other.device_);
    return *this;
  }
  DeviceOwner(const DeviceOwner&) = delete;
  DeviceOwner& operator=(const DeviceOwner&) = delete;
  VkDevice get() const { return device_; }

 private:
  VkDevice device_ = VK_NULL_HANDLE;
};

}  // namespace fenyx::vk
