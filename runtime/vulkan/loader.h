// The Vulkan commands the renderer calls, as pointers resolved at run time from the Vulkan loader
// (libvulkan.so.1), which is opened the first time a device is created. So the fenyx library and
// CLI do not link the loader: `fenyx compile` and `fenyx check` start and work on a machine with no
// Vulkan packages at all, and only a GPU render needs them (formats-v1 section 3, exit 3 otherwise).
//
// The pointers live in fenyx::vk, so the renderer's unqualified vkX(...) calls name them (the
// renderer is compiled with VK_NO_PROTOTYPES: no call can bind to the loader's symbols directly).
#pragma once

#include <vulkan/vulkan.h>

#include <string>

// Every command fenyx calls that the loader exports (Vulkan 1.0 and 1.1 core). Extension commands
// (debug utils) are fetched per instance with vkGetInstanceProcAddr.
#define FENYX_VK_COMMANDS(X)                  \
  X(vkGetInstanceProcAddr)                    \
  X(vkEnumerateInstanceVersion)               \
  X(vkEnumerateInstanceLayerProperties)       \
  X(vkEnumerateInstanceExtensionProperties)   \
  X(vkCreateInstance)                         \
  X(vkDestroyInstance)                        \
  X(vkEnumeratePhysicalDevices)               \
  X(vkEnumerateDeviceExtensionProperties)     \
  X(vkGetPhysicalDeviceProperties)            \
  X(vkGetPhysicalDeviceFeatures)              \
  X(vkGetPhysicalDeviceProperties2)           \
  X(vkGetPhysicalDeviceMemoryProperties)      \
  X(vkGetPhysicalDeviceFormatProperties)      \
  X(vkGetPhysicalDeviceQueueFamilyProperties) \
  X(vkCreateDevice)                           \
  X(vkDestroyDevice)                          \
  X(vkDeviceWaitIdle)                         \
  X(vkGetDeviceQueue)                         \
  X(vkQueueSubmit)                            \
  X(vkAllocateMemory)                         \
  X(vkFreeMemory)                             \
  X(vkMapMemory)                              \
  X(vkCreateBuffer)                           \
  X(vkDestroyBuffer)                          \
  X(vkGetBufferMemoryRequirements)            \
  X(vkBindBufferMemory)                       \
  X(vkCreateImage)                            \
  X(vkDestroyImage)                           \
  X(vkGetImageMemoryRequirements)             \
  X(vkBindImageMemory)                        \
  X(vkCreateImageView)                        \
  X(vkDestroyImageView)                       \
  X(vkCreateSampler)                          \
  X(vkDestroySampler)                         \
  X(vkCreateShaderModule)                     \
  X(vkDestroyShaderModule)                    \
  X(vkCreatePipelineCache)                    \
  X(vkDestroyPipelineCache)                   \
  X(vkCreatePipelineLayout)                   \
  X(vkDestroyPipelineLayout)                  \
  X(vkCreateGraphicsPipelines)                \
  X(vkCreateComputePipelines)                 \
  X(vkDestroyPipeline)                        \
  X(vkCreateRenderPass)                       \
  X(vkDestroyRenderPass)                      \
  X(vkCreateFramebuffer)                      \
  X(vkDestroyFramebuffer)                     \
  X(vkCreateDescriptorSetLayout)              \
  X(vkDestroyDescriptorSetLayout)             \
  X(vkCreateDescriptorPool)                   \
  X(vkDestroyDescriptorPool)                  \
  X(vkAllocateDescriptorSets)                 \
  X(vkUpdateDescriptorSets)                   \
  X(vkCreateCommandPool)                      \
  X(vkDestroyCommandPool)                     \
  X(vkAllocateCommandBuffers)                 \
  X(vkBeginCommandBuffer)                     \
  X(vkEndCommandBuffer)                       \
  X(vkResetCommandBuffer)                     \
  X(vkCreateFence)                            \
  X(vkDestroyFence)                           \
  X(vkWaitForFences)                          \
  X(vkResetFences)                            \
  X(vkGetFenceStatus)                         \
  X(vkCmdBeginRenderPass)                     \
  X(vkCmdEndRenderPass)                       \
  X(vkCmdBindPipeline)                        \
  X(vkCmdBindDescriptorSets)                  \
  X(vkCmdBindVertexBuffers)                   \
  X(vkCmdBindIndexBuffer)                     \
  X(vkCmdDrawIndexed)                         \
  X(vkCmdDispatch)                            \
  X(vkCmdPipelineBarrier)                     \
  X(vkCmdCopyBufferToImage)                   \
  X(vkCmdCopyImageToBuffer)

namespace fenyx::vk {

#define FENYX_VK_DECLARE(name) extern PFN_##name name;
FENYX_VK_COMMANDS(FENYX_VK_DECLARE)
#undef FENYX_VK_DECLARE

// The environment variable that names the loader library instead of libvulkan.so.1 (a path or a
// soname); the failure tests point it at a file that does not exist.
inline constexpr const char* kLoaderVariable = "FENYX_VULKAN_LOADER";

// Opens the loader and resolves every command above, once per process (thread-safe; the library
// stays loaded until exit). False with *error, a sentence naming the library, when the loader is
// missing or lacks a command; every later call gives the same answer.
bool loadVulkan(std::string* error);

}  // namespace fenyx::vk
