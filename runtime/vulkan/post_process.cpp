#include "post_process.h"

#include "pipeline.h"
#include "spirv_reflect.h"
#include "uniforms.h"
#include "vk_check.h"

namespace fenyx::vk {

namespace {

std::string size3(const uint32_t* size) {
  return std::to_string(size[0]) + "x" + std::to_string(size[1]) + "x" + std::to_string(size[2]);
}

// The layout's work group size, which the dispatch is counted in, must be one the device can run
// and the one the shader declares: another would leave pixels unwritten.
bool checkWorkGroup(const VulkanDevice& gpu, const PostProcessResources& layout, const SpirvEntryPoint& entry,
                    std::string* error) {
  const uint32_t* local = layout.localSize;
  const VkPhysicalDeviceLimits& limits = gpu.properties.limits;
  uint64_t invocations = uint64_t(local[0]) * local[1] * local[2];
  if (local[0] > limits.maxComputeWorkGroupSize[0] || local[1] > limits.maxComputeWorkGroupSize[1] ||
      local[2] > limits.maxComputeWorkGroupSize[2] || invocations > limits.maxComputeWorkGroupInvocations) {
    *error = "the post-process work group " + size3(local) + " exceeds the device limits (" +
             size3(limits.maxComputeWorkGroupSize) + ", " +
             std::to_string(limits.maxComputeWorkGroupInvocations) + " invocations)";
    return false;
  }
  if (entry.localSize != std::array<uint32_t, 3>{0, 0, 0} &&
      (entry.localSize[0] != local[0] || entry.localSize[1] != local[1] || entry.localSize[2] != local[2])) {
    *error = "the compute shader's work group is " + size3(entry.localSize.data()) +
             " but the layout's local_size is " + size3(local);
    return false;
  }
  return true;
}

// One invocation per pixel: the shader returns early for those past the edge.
bool countGroups(const VulkanDevice& gpu, const PostProcessResources& layout, uint32_t width, uint32_t height,
                 uint32_t* groups, std::string* error) {
  const uint32_t* maxCount = gpu.properties.limits.maxComputeWorkGroupCount;
  groups[0] = (width + layout.localSize[0] - 1) / layout.localSize[0];
  groups[1] = (height + layout.localSize[1] - 1) / layout.localSize[1];
  if (groups[0] > maxCount[0] || groups[1] > maxCount[1]) {
    *error = "a " + std::to_string(width) + "x" + std::to_string(height) + " post-process needs " +
             std::to_string(groups[0]) + "x" + std::to_string(groups[1]) +
             " work groups, over the device limit of " + std::to_string(maxCount[0]) + "x" +
             std::to_string(maxCount[1]);
    return false;
  }
  return true;
}

std::vector<VkDescriptorSetLayoutBinding> setBindings(const PostProcessResources& layout) {
  std::vector<VkDescriptorSetLayoutBinding> bindings;
  auto add = [&](uint32_t binding, VkDescriptorType type, uint32_t stages) {
    if (stages == 0) return;  // declared but used by no stage: nothing to bind
    bindings.push_back({binding, type, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
  };
  add(layout.source.binding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, layout.source.stages);
  add(layout.target.binding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, layout.target.stages);
  for (const UniformBlock& b : layout.uniformBlocks)
    add(b.binding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, b.stages);
  return bindings;
}

}  // namespace

bool planPostProcess(const VulkanDevice& gpu, const PostProcessRequest& request, uint32_t width,
                     uint32_t height, PostProcessPlan* out, std::string* error) {
  if (!request.computeSpirv || !request.layout) {
    *error = "post-process request lacks compute SPIR-V or layout";
    return false;
  }
  if (!gpu.computeQueue || !gpu.storageColor) {
    *error = "the Vulkan device '" + std::string(gpu.properties.deviceName) +
             (gpu.computeQueue ? "' cannot use R8G8B8A8_UNORM as a storage image"
                               : "' has no queue that runs both graphics and compute") +
             ", which a post-process needs";
    return false;
  }
  SpirvEntryPoint entry;
  if (!planPostProcessResources(*request.layout, &out->layout, error) ||
      !fillUniformBlocks(out->layout.uniformBlocks, request.uniforms, &out->blocks, error) ||
      !reflectEntryPoint(*request.computeSpirv, Stage::Compute, out->layout.computeEntry, &entry, error) ||
      !checkWorkGroup(gpu, out->layout, entry, error) ||
      !countGroups(gpu, out->layout, width, height, out->groups, error))
    return false;
  out->spirv = request.computeSpirv;
  return true;
}

bool createPostProcessPipeline(const VulkanDevice& gpu, VkPipelineCache cache, const PostProcessPlan& plan,
                               PostProcess* out, std::string* error) {
  VkDevice device = gpu.device.get();
  out->setBindings = setBindings(plan.layout);
  VkDescriptorSetLayoutCreateInfo setInfo{};
  setInfo.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
  setInfo.bindingCount = static_cast<uint32_t>(out->setBindings.size());
  setInfo.pBindings = out->setBindings.data();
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

  ShaderModuleHandle module;  // only needed while the pipeline is created
  if (!createShaderModule(device, *plan.spirv, &module, error)) return false;
  VkComputePipelineCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO;
  info.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
  info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  info.stage.module = module.get();
  info.stage.pName = plan.layout.computeEntry.c_str();
  info.layout = pipelineLayout;
  VkPipeline pipeline = VK_NULL_HANDLE;
  if (!check(vkCreateComputePipelines(device, cache, 1, &info, nullptr, &pipeline),
             "vkCreateComputePipelines", error))
    return false;
  out->pipeline = PipelineHandle(device, pipeline);
  out->groups[0] = plan.groups[0];
  out->groups[1] = plan.groups[1];
  return true;
}

bool createPostProcessResources(const VulkanDevice& gpu, const PostProcessPlan& plan, VkImageView source,
                                uint32_t width, uint32_t height, PostProcess* out, std::string* error) {
  if (!createDeviceImage(gpu, width, height, kColorFormat,
                         VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                         VK_IMAGE_ASPECT_COLOR_BIT, &out->target, error))
    return false;
  // createBindings makes the uniform buffers, the pool (sized from every binding, the storage images
  // included) and the set, and writes the buffers; the storage images are written here.
  MaterialPlan blocksOnly;
  blocksOnly.uniformBlocks = plan.layout.uniformBlocks;
  if (!createBindings(gpu, blocksOnly, plan.blocks, {}, out->setLayout.get(), out->setBindings,
                      &out->bindings, error))
    return false;
  const StorageImageBinding* images[2] = {&plan.layout.source, &plan.layout.target};
  const VkImageView views[2] = {source, out->target.view.get()};
  VkDescriptorImageInfo infos[2]{};
  VkWriteDescriptorSet writes[2]{};
  uint32_t count = 0;
  for (int i = 0; i < 2; ++i) {
    if (images[i]->stages == 0) continue;
    infos[count] = {VK_NULL_HANDLE, views[i], VK_IMAGE_LAYOUT_GENERAL};
    VkWriteDescriptorSet& w = writes[count];
    w.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
    w.dstSet = out->bindings.set;
    w.dstBinding = images[i]->binding;
    w.descriptorCount = 1;
    w.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    w.pImageInfo = &infos[count];
    ++count;
  }
  vkUpdateDescriptorSets(gpu.device.get(), count, writes, 0, nullptr);
  return true;
}

void recordPostProcess(VkCommandBuffer cmd, VkImage source, const PostProcess& post) {
  // The source stage mask chains onto the render pass's external dependency (colour output ->
  // transfer), so the rendered pixels are visible to the shader's reads.
  imageBarrier(
      cmd, source, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_GENERAL,
      VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
      VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT);
  VkImage target = post.target.image.get();
  imageBarrier(cmd, target, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL,
               VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
               VK_ACCESS_SHADER_WRITE_BIT);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, post.pipeline.get());
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, post.layout.get(), 0, 1, &post.bindings.set, 0,
                          nullptr);
  vkCmdDispatch(cmd, post.groups[0], post.groups[1], 1);
  imageBarrier(cmd, target, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_GENERAL,
               VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
               VK_ACCESS_SHADER_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT);
}

}  // namespace fenyx::vk
