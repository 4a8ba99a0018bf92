// The render pass every draw shares and the per-material graphics pipeline: descriptor set 0 from
// the layout, vertex attributes from its vertex inputs, the fixed state fenyx renders with.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <vector>

#include "device.h"
#include "handles.h"
#include "layout.h"

namespace fenyx::vk {

constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_UNORM;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

// Colour cleared and left in TRANSFER_SRC_OPTIMAL for readback; depth cleared to 1 and discarded.
bool createRenderPass(VkDevice device, RenderPassHandle* out, std::string* error);

struct GraphicsPipeline {
  DescriptorSetLayoutHandle setLayout;
  PipelineLayoutHandle layout;
  PipelineHandle pipeline;
  std::vector<VkDescriptorSetLayoutBinding> bindings;  // what set 0 holds (stages 0 skipped)
};

bool createShaderModule(VkDevice device, const std::vector<uint32_t>& code, ShaderModuleHandle* out,
                        std::string* error);

// The stages beyond vertex and fragment, each null when the layout lists none.
struct OptionalStages {
  const std::vector<uint32_t>* geometry = nullptr;
  const std::vector<uint32_t>* tessControl = nullptr;
  const std::vector<uint32_t>* tessEvaluation = nullptr;
};

bool createGraphicsPipeline(const VulkanDevice& gpu, VkPipelineCache cache, VkRenderPass renderPass,
                            const MaterialLayout& layout, const std::vector<uint32_t>& vertexSpirv,
                            const std::vector<uint32_t>& fragmentSpirv, const OptionalStages& optional,
                            uint32_t width, uint32_t height, GraphicsPipeline* out, std::string* error);

}  // namespace fenyx::vk
