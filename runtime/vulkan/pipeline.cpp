#include "pipeline.h"

#include <set>

#include "scene/mesh.h"
#include "spirv_reflect.h"
#include "vk_check.h"

namespace fenyx::vk {

static_assert(sizeof(Vertex) == 72, "the vertex stream is fenyx::Vertex, 72 bytes interleaved");

namespace {

VkBlendFactor vkBlendFactor(BlendFactor f) {
  switch (f) {
    case BlendFactor::Zero:
      return VK_BLEND_FACTOR_ZERO;
    case BlendFactor::One:
      return VK_BLEND_FACTOR_ONE;
    case BlendFactor::SrcAlpha:
      return VK_BLEND_FACTOR_SRC_ALPHA;
    case BlendFactor::OneMinusSrcAlpha:
      return VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
  }
  return VK_BLEND_FACTOR_ONE;
}

VkFormat attributeFormat(uint32_t components) {
  return components == 2   ? VK_FORMAT_R32G32_SFLOAT
         : components == 3 ? VK_FORMAT_R32G32B32_SFLOAT
                           : VK_FORMAT_R32G32B32A32_SFLOAT;
}

// Attributes for the layout's vertex inputs that the shader reads. One it ignores is left out (Vulkan
// allows it, but validation warns); one it reads that the layout lacks is an error, not garbage.
bool vertexAttributes(const MaterialPlan& layout, const SpirvEntryPoint& shader, uint32_t maxAttributes,
                      std::vector<VkVertexInputAttributeDescription>* out, std::string* error) {
  std::set<uint32_t> provided;
  for (const VertexInput& input : layout.vertexInputs) {
    if (input.location >= maxAttributes) {
      *error = "vertex input '" + input.name + "' location " + std::to_string(input.location) +
               " exceeds the device limit of " + std::to_string(maxAttributes);
      return false;
    }
    provided.insert(input.location);
    if (shader.inputLocations.count(input.location))
      out->push_back({input.location, 0, attributeFormat(input.components), input.offset});
  }
  for (uint32_t location : shader.inputLocations) {
    if (!provided.count(location)) {
      *error = "the vertex shader reads input location " + std::to_string(location) +
               ", which no layout vertex input provides";
      return false;
    }
  }
  return true;
}

std::vector<VkDescriptorSetLayoutBinding> setBindings(const MaterialPlan& layout) {
  std::vector<VkDescriptorSetLayoutBinding> bindings;
  auto add = [&](uint32_t binding, VkDescriptorType type, uint32_t stages) {
    if (stages == 0) return;  // declared but used by no stage: nothing to bind
    bindings.push_back({binding, type, 1, stages, nullptr});
  };
  for (const UniformBlock& b : layout.uniformBlocks)
    add(b.binding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, b.stages);
  for (const TextureBinding& t : layout.textures) add(t.binding, VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE, t.stages);
  for (const TextureBinding& t : layout.textures) add(t.samplerBinding, VK_DESCRIPTOR_TYPE_SAMPLER, t.stages);
  return bindings;
}

}  // namespace

bool createShaderModule(VkDevice device, const std::vector<uint32_t>& code, ShaderModuleHandle* out,
                        std::string* error) {
  VkShaderModuleCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO;
  info.codeSize = code.size() * sizeof(uint32_t);
  info.pCode = code.data();
  VkShaderModule module = VK_NULL_HANDLE;
  if (!check(vkCreateShaderModule(device, &info, nullptr, &module), "vkCreateShaderModule", error))
    return false;
  *out = ShaderModuleHandle(device, module);
  return true;
}

bool createRenderPass(VkDevice device, RenderPassHandle* out, std::string* error, VkFormat colorFormat) {
  VkAttachmentDescription attachments[2]{};
  attachments[0].format = colorFormat;
  attachments[0].samples = VK_SAMPLE_COUNT_1_BIT;
  attachments[0].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  attachments[0].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  attachments[0].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  attachments[0].stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  attachments[0].initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  attachments[0].finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  attachments[1] = attachments[0];
  attachments[1].format = kDepthFormat;
  attachments[1].storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  attachments[1].finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;

  VkAttachmentReference color{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkAttachmentReference depth{1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &color;
  subpass.pDepthStencilAttachment = &depth;

  // In: attachment writes wait for whatever came before (uploads, an earlier draw's readback).
  // Out: the colour writes are visible to the readback copy in a later submission.
  VkSubpassDependency dependencies[2]{};
  dependencies[0].srcSubpass = VK_SUBPASS_EXTERNAL;
  dependencies[0].dstSubpass = 0;
  dependencies[0].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT |
                                 VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT |
                                 VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
  dependencies[0].dstStageMask = dependencies[0].srcStageMask;
  dependencies[0].srcAccessMask = 0;
  dependencies[0].dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT |
                                  VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
                                  VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT;
  dependencies[1].srcSubpass = 0;
  dependencies[1].dstSubpass = VK_SUBPASS_EXTERNAL;
  dependencies[1].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  dependencies[1].dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
  dependencies[1].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  dependencies[1].dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;

  VkRenderPassCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO;
  info.attachmentCount = 2;
  info.pAttachments = attachments;
  info.subpassCount = 1;
  info.pSubpasses = &subpass;
  info.dependencyCount = 2;
  info.pDependencies = dependencies;
  VkRenderPass pass = VK_NULL_HANDLE;
  if (!check(vkCreateRenderPass(device, &info, nullptr, &pass), "vkCreateRenderPass", error)) return false;
  *out = RenderPassHandle(device, pass);
  return true;
}

VkShaderStageFlagBits vulkanStage(Stage s) {
  switch (s) {
    case Stage::Vertex:
      return VK_SHADER_STAGE_VERTEX_BIT;
    case Stage::Fragment:
      return VK_SHADER_STAGE_FRAGMENT_BIT;
    case Stage::Geometry:
      return VK_SHADER_STAGE_GEOMETRY_BIT;
    case Stage::Compute:
      return VK_SHADER_STAGE_COMPUTE_BIT;
    case Stage::TessControl:
      return VK_SHADER_STAGE_TESSELLATION_CONTROL_BIT;
    case Stage::TessEvaluation:
      return VK_SHADER_STAGE_TESSELLATION_EVALUATION_BIT;
  }
  return VK_SHADER_STAGE_VERTEX_BIT;
}

bool createGraphicsPipeline(const VulkanDevice& gpu, VkPipelineCache cache, VkRenderPass renderPass,
                            const MaterialPlan& layout, const StageSpirv& spirv, uint32_t width,
                            uint32_t height, GraphicsPipeline* out, std::string* error) {
  VkDevice device = gpu.device.get();
  // The graphics stages the request brings (checkGeometryStage matched them to the layout).
  std::vector<Stage> present;
  for (Stage s : {Stage::Vertex, Stage::Fragment, Stage::Geometry, Stage::TessControl, Stage::TessEvaluation})
    if (spirv[s]) present.push_back(s);
  const bool tessellated = spirv[Stage::TessControl] && spirv[Stage::TessEvaluation];
  SpirvEntryPoint vertexEntry;
  for (Stage s : present) {
    SpirvEntryPoint entry;
    if (!reflectEntryPoint(*spirv[s], s, layout.entryPoint(s), &entry, error)) return false;
    if (s == Stage::Vertex) vertexEntry = entry;
  }
  std::vector<VkVertexInputAttributeDescription> attributes;
  if (!vertexAttributes(layout, vertexEntry, gpu.properties.limits.maxVertexInputAttributes, &attributes,
                        error))
    return false;

  out->bindings = setBindings(layout);
  VkDescriptorSetLayoutCreateInfo setInfo{};
  setInfo.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
  setInfo.bindingCount = static_cast<uint32_t>(out->bindings.size());
  setInfo.pBindings = out->bindings.data();
  VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
  if (!check(vkCreateDescriptorSetLayout(device, &setInfo, nullptr, &setLayout),
             "vkCreateDescriptorSetLayout", error))
    return false;
  out->setLayout = DescriptorSetLayoutHandle(device, setLayout);

  VkPipelineLayoutCreateInfo layoutInfo{};
  layoutInfo.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
  layoutInfo.setLayoutCount = 1;
  layoutInfo.pSetLayouts = &setLayout;
  VkPipelineLayout pipelineLayout = VK_NULL_HANDLE;
  if (!check(vkCreatePipelineLayout(device, &layoutInfo, nullptr, &pipelineLayout), "vkCreatePipelineLayout",
             error))
    return false;
  out->layout = PipelineLayoutHandle(device, pipelineLayout);

  // Modules are only needed while the pipeline is created.
  std::vector<ShaderModuleHandle> modules(present.size());
  std::vector<VkPipelineShaderStageCreateInfo> stages(present.size());
  for (size_t i = 0; i < present.size(); ++i) {
    if (!createShaderModule(device, *spirv[present[i]], &modules[i], error)) return false;
    stages[i].sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
    stages[i].stage = vulkanStage(present[i]);
    stages[i].module = modules[i].get();
    stages[i].pName = layout.entryPoint(present[i]).c_str();
  }
  // Triangle patches: the mesh's triangles, three control points each.
  VkPipelineTessellationStateCreateInfo tessellation{};
  tessellation.sType = VK_STRUCTURE_TYPE_PIPELINE_TESSELLATION_STATE_CREATE_INFO;
  tessellation.patchControlPoints = 3;

  // One interleaved fenyx::Vertex stream; attributes pick its fields.
  VkVertexInputBindingDescription binding{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX};
  VkPipelineVertexInputStateCreateInfo vertexInput{};
  vertexInput.sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO;
  vertexInput.vertexBindingDescriptionCount = 1;
  vertexInput.pVertexBindingDescriptions = &binding;
  vertexInput.vertexAttributeDescriptionCount = static_cast<uint32_t>(attributes.size());
  vertexInput.pVertexAttributeDescriptions = attributes.data();

  VkPipelineInputAssemblyStateCreateInfo assembly{};
  assembly.sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO;
  assembly.topology = tessellated     ? VK_PRIMITIVE_TOPOLOGY_PATCH_LIST
                      : layout.points ? VK_PRIMITIVE_TOPOLOGY_POINT_LIST
                                      : VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;

  VkViewport viewport{0, 0, float(width), float(height), 0, 1};
  VkRect2D scissor{{0, 0}, {width, height}};
  VkPipelineViewportStateCreateInfo viewportState{};
  viewportState.sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO;
  viewportState.viewportCount = 1;
  viewportState.pViewports = &viewport;
  viewportState.scissorCount = 1;
  viewportState.pScissors = &scissor;

  VkPipelineRasterizationStateCreateInfo raster{};
  raster.sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO;
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  const RenderState& state = layout.renderState;
  raster.cullMode = state.cull == CullMode::Back    ? VK_CULL_MODE_BACK_BIT
                    : state.cull == CullMode::Front ? VK_CULL_MODE_FRONT_BIT
                                                    : VK_CULL_MODE_NONE;
  raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  raster.lineWidth = 1.0f;

  VkPipelineMultisampleStateCreateInfo multisample{};
  multisample.sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO;
  multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;

  VkPipelineDepthStencilStateCreateInfo depth{};
  depth.sType = VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO;
  depth.depthTestEnable = state.depthTest ? VK_TRUE : VK_FALSE;
  depth.depthWriteEnable = state.depthWrite ? VK_TRUE : VK_FALSE;
  depth.depthCompareOp = VK_COMPARE_OP_LESS;

  VkPipelineColorBlendAttachmentState blendAttachment{};
  blendAttachment.blendEnable = state.blends() ? VK_TRUE : VK_FALSE;
  const BlendEquation color = state.color(), alpha = state.alpha();
  blendAttachment.srcColorBlendFactor = vkBlendFactor(color.src);
  blendAttachment.dstColorBlendFactor = vkBlendFactor(color.dst);
  blendAttachment.colorBlendOp = VK_BLEND_OP_ADD;
  blendAttachment.srcAlphaBlendFactor = vkBlendFactor(alpha.src);
  blendAttachment.dstAlphaBlendFactor = vkBlendFactor(alpha.dst);
  blendAttachment.alphaBlendOp = VK_BLEND_OP_ADD;
  blendAttachment.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                                   VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
  VkPipelineColorBlendStateCreateInfo blend{};
  blend.sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO;
  blend.attachmentCount = 1;
  blend.pAttachments = &blendAttachment;

  VkGraphicsPipelineCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO;
  info.stageCount = static_cast<uint32_t>(stages.size());
  if (tessellated) info.pTessellationState = &tessellation;
  info.pStages = stages.data();
  info.pVertexInputState = &vertexInput;
  info.pInputAssemblyState = &assembly;
  info.pViewportState = &viewportState;
  info.pRasterizationState = &raster;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = &depth;
  info.pColorBlendState = &blend;
  info.layout = pipelineLayout;
  info.renderPass = renderPass;
  info.subpass = 0;
  VkPipeline pipeline = VK_NULL_HANDLE;
  if (!check(vkCreateGraphicsPipelines(device, cache, 1, &info, nullptr, &pipeline),
             "vkCreateGraphicsPipelines", error))
    return false;
  out->pipeline = PipelineHandle(device, pipeline);
  return true;
}

}  // namespace fenyx::vk
