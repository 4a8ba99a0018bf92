// A compute post-process over the rendered image (DrawRequest::post): everything about it that can
// be checked on the CPU, checked before the draw allocates anything; then its compute pipeline, its
// target image and descriptor set, and the commands that run it between the render pass and the
// readback.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <vector>

#include "binding_plan.h"
#include "bindings.h"
#include "device.h"
#include "handles.h"
#include "renderer.h"
#include "resources.h"

namespace fenyx::vk {

// A post-process request checked against the device: what the Vulkan side is built from.
struct PostProcessPlan {
  PostProcessResources layout;
  std::vector<std::vector<uint8_t>> blocks;  // parallel to layout.uniformBlocks (fillUniformBlocks)
  const std::vector<uint32_t>* spirv = nullptr;
  uint32_t groups[2] = {0, 0};  // work groups along x and y: the image size over local_size, rounded up
};

// The layout, the SPIR-V's compute entry point and work group size, the uniform values, the device's
// storage-image support and compute limits, for a width x height image. False with a one-line *error.
bool planPostProcess(const VulkanDevice& gpu, const PostProcessRequest& request, uint32_t width,
                     uint32_t height, PostProcessPlan* out, std::string* error);

struct PostProcess {
  // Declared in creation order, destroyed in reverse: the set and the images before the pipeline.
  DescriptorSetLayoutHandle setLayout;
  PipelineLayoutHandle layout;
  PipelineHandle pipeline;
  std::vector<VkDescriptorSetLayoutBinding> setBindings;  // what set 0 holds (unbound entries skipped)
  DeviceImage target;                                     // the result: rgba8, the rendered image's size
  Bindings bindings;                                      // the uniform buffers and the descriptor set
  uint32_t groups[2] = {0, 0};
};

// The descriptor set layout, pipeline layout and compute pipeline.
bool createPostProcessPipeline(const VulkanDevice& gpu, VkPipelineCache cache, const PostProcessPlan& plan,
                               PostProcess* out, std::string* error);

// The target image and the descriptor set: source (the colour target's view, which must have
// STORAGE usage) and target in GENERAL, and the uniform buffers. After createPostProcessPipeline.
bool createPostProcessResources(const VulkanDevice& gpu, const PostProcessPlan& plan, VkImageView source,
                                uint32_t width, uint32_t height, PostProcess* out, std::string* error);

// source is the colour target as the render pass left it (TRANSFER_SRC_OPTIMAL, in an earlier
// submission). Moves it to GENERAL, dispatches, and leaves post.target in TRANSFER_SRC_OPTIMAL with
// the shader's writes visible to a transfer read (recordReadback of post.target).
void recordPostProcess(VkCommandBuffer cmd, VkImage source, const PostProcess& post);

}  // namespace fenyx::vk
