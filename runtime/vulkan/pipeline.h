// The render pass every draw shares and the per-material graphics pipeline: descriptor set 0 from
// the layout, vertex attributes from its vertex inputs, the fixed state fenyx renders with.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <vector>

#include "binding_plan.h"
#include "device.h"
#include "handles.h"
#include "renderer.h"

namespace fenyx::vk {

constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_UNORM;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

// Colour cleared and left in TRANSFER_SRC_OPTIMAL for readback; depth cleared to 1 and discarded.
bool createRenderPass(VkDevice device, RenderPassHandle* out, std::string* error,
                      VkFormat colorFormat = kColorFormat);
// The colour format of an sRGB-encoded output (DrawRequest::srgbTarget).
constexpr VkFormat kSrgbColorFormat = VK_FORMAT_R8G8B8A8_SRGB;

struct GraphicsPipeline {
  DescriptorSetLayoutHandle setLayout;
  PipelineLayoutHandle layout;
  PipelineHandle pipeline;
  std::vector<VkDescriptorSetLayoutBinding> bindings;  // what set 0 holds (stages 0 skipped)
};

bool createShaderModule(VkDevice device, const std::vector<uint32_t>& code, ShaderModuleHandle* out,
                        std::string* error);

// The stages are those the request brings: vertex and fragment, and geometry or tessellation where
// the layout lists them.
bool createGraphicsPipeline(const VulkanDevice& gpu, VkPipelineCache cache, VkRenderPass renderPass,
                            const MaterialPlan& layout, const StageSpirv& spirv, uint32_t width,
                            uint32_t height, GraphicsPipeline* out, std::string* error);

}  // namespace fenyx::vk
