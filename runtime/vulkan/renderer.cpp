// Context: the long-lived Vulkan objects, and draw(), which checks a request completely on the CPU
// before it allocates anything, then builds, submits and reads back one frame.
#include "renderer.h"

#include <chrono>

#include "binding_plan.h"
#include "bindings.h"
#include "device.h"
#include "frame.h"
#include "pipeline.h"
#include "post_process.h"
#include "uniforms.h"
#include "vk_check.h"

namespace fenyx::vk {

namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace

struct Context::Impl {
  // Declaration order matters: log outlives the instance (messenger user data), gpu outlives every
  // object made from its device.
  MessageLog log;
  VulkanDevice gpu;
  PipelineCacheHandle pipelineCache;
  RenderPassHandle renderPass;
  RenderPassHandle srgbRenderPass;  // for DrawRequest::srgbTarget
  CommandPoolHandle commandPool;    // frees commandBuffer with it
  FenceHandle fence;
  VkCommandBuffer commandBuffer = VK_NULL_HANDLE;
  double instanceMs = 0;
  bool deviceLost = false;

  ~Impl() {
    if (gpu.device.get() != VK_NULL_HANDLE) vkDeviceWaitIdle(gpu.device.get());
  }

  bool init(const ContextOptions& options, std::string* error);
  bool checkRequest(const DrawRequest& request, std::string* error) const;
  bool checkGeometryStage(const DrawRequest& request, const MaterialPlan& layout, std::string* error) const;
  // post is null without a post-process.
  bool drawChecked(const DrawRequest& request, const MaterialPlan& layout,
                   const std::vector<std::vector<uint8_t>>& blocks, const PostProcessPlan* post, Image* out,
                   std::string* error, Timings* timings);
};

bool Context::Impl::init(const ContextOptions& options, std::string* error) {
  Clock::time_point start = Clock::now();
  if (!createVulkanDevice(options.validation, &log, &gpu, error)) return false;
  VkDevice device = gpu.device.get();
  instanceMs = millisecondsSince(start);

  VkPipelineCacheCreateInfo cacheInfo{};
  cacheInfo.sType = VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO;
  VkPipelineCache cache = VK_NULL_HANDLE;
  if (!check(vkCreatePipelineCache(device, &cacheInfo, nullptr, &cache), "vkCreatePipelineCache", error))
    return false;
  pipelineCache = PipelineCacheHandle(device, cache);

  if (!createRenderPass(device, &renderPass, error)) return false;
  if (!createRenderPass(device, &srgbRenderPass, error, kSrgbColorFormat)) return false;

  VkCommandPoolCreateInfo poolInfo{};
  poolInfo.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
  poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  poolInfo.queueFamilyIndex = gpu.queueFamily;
  VkCommandPool pool = VK_NULL_HANDLE;
  if (!check(vkCreateCommandPool(device, &poolInfo, nullptr, &pool), "vkCreateCommandPool", error))
    return false;
  commandPool = CommandPoolHandle(device, pool);

  VkCommandBufferAllocateInfo allocInfo{};
  allocInfo.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
  allocInfo.commandPool = pool;
  allocInfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  allocInfo.commandBufferCount = 1;
  if (!check(vkAllocateCommandBuffers(device, &allocInfo, &commandBuffer), "vkAllocateCommandBuffers", error))
    return false;

  VkFenceCreateInfo fenceInfo{};
  fenceInfo.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
  VkFence rawFence = VK_NULL_HANDLE;
  if (!check(vkCreateFence(device, &fenceInfo, nullptr, &rawFence), "vkCreateFence", error)) return false;
  fence = FenceHandle(device, rawFence);
  return true;
}

bool Context::Impl::checkRequest(const DrawRequest& request, std::string* error) const {
  const uint32_t maxDimension = gpu.properties.limits.maxImageDimension2D;
  if (deviceLost) {
    *error = "the Vulkan device was lost; create a new Context";
    return false;
  }
  if (!request.spirv[Stage::Vertex] || !request.spirv[Stage::Fragment] || !request.layout || !request.mesh) {
    *error = "draw request lacks vertex SPIR-V, fragment SPIR-V, layout or mesh";
    return false;
  }
  if (request.spirv[Stage::Compute]) {
    *error = "a draw has no compute stage (a post-process's SPIR-V belongs in DrawRequest::post)";
    return false;
  }
  if (request.width == 0 || request.height == 0 || request.width > maxDimension ||
      request.height > maxDimension) {
    *error = "image size " + std::to_string(request.width) + "x" + std::to_string(request.height) +
             " is out of range: each side must be 1 to " + std::to_string(maxDimension);
    return false;
  }
  return checkMesh(*request.mesh, error);
}

bool Context::Impl::checkGeometryStage(const DrawRequest& request, const MaterialPlan& layout,
                                       std::string* error) const {
  const bool listed = layout.listed(Stage::Geometry);
  if (listed != (request.spirv[Stage::Geometry] != nullptr)) {
    *error = listed ? "the layout lists a geometry stage but the draw request has no geometry SPIR-V"
                    : "the draw request has geometry SPIR-V but the layout lists no geometry stage";
    return false;
  }
  const bool tessellated = layout.listed(Stage::TessControl);
  const bool control = request.spirv[Stage::TessControl], evaluation = request.spirv[Stage::TessEvaluation];
  if (tessellated != (control && evaluation) || (!tessellated && (control || evaluation))) {
    *error = tessellated
                 ? "the layout lists tessellation stages but the draw request lacks their SPIR-V"
                 : "the draw request has tessellation SPIR-V but the layout lists no tessellation stages";
    return false;
  }
  if (tessellated && !gpu.tessellationShader) {
    *error = "the material is tessellated (displacement) and the Vulkan device '" +
             std::string(gpu.properties.deviceName) + "' has no tessellationShader feature";
    return false;
  }
  if (layout.points != request.mesh->points) {
    *error = layout.points ? "the material draws sprites and needs a points mesh"
                           : "the mesh is a point list and the material is not a sprite material";
    return false;
  }
  if (listed && !gpu.geometryShader) {
    *error = "the material needs a geometry stage (face_normal or barycentric) and the Vulkan device '" +
             std::string(gpu.properties.deviceName) + "' has no geometryShader feature";
    return false;
  }
  return true;
}

bool Context::Impl::drawChecked(const DrawRequest& request, const MaterialPlan& layout,
                                const std::vector<std::vector<uint8_t>>& blocks, const PostProcessPlan* post,
                                Image* out, std::string* error, Timings* timings) {
  Timings t;
  t.instanceMs = instanceMs;

  Clock::time_point start = Clock::now();
  // An sRGB-encoded output draws into an _SRGB attachment (never with a post-process: see renderer.h).
  const bool srgb = request.srgbTarget && !post;
  VkRenderPass pass = srgb ? srgbRenderPass.get() : renderPass.get();
  GraphicsPipeline pipeline;
  if (!createGraphicsPipeline(gpu, pipelineCache.get(), pass, layout, request.spirv, request.width,
                              request.height, &pipeline, error))
    return false;

  // Declared after the pipeline, destroyed before it; all idle by then (every submit is waited for).
  // The post-process goes first: its descriptor set points at the colour target's view.
  RenderTarget target;
  MeshBuffers mesh;
  Bindings bindings;
  PostProcess postProcess;
  if (post && !createPostProcessPipeline(gpu, pipelineCache.get(), *post, &postProcess, error)) return false;
  t.pipelineMs = millisecondsSince(start);

  // Only a post-process reads the colour target as a storage image: a plain draw's stays as it was.
  const VkImageUsageFlags extraColorUsage = post ? VK_IMAGE_USAGE_STORAGE_BIT : 0;
  if (!createRenderTarget(gpu, pass, request.width, request.height, extraColorUsage, &target, error,
                          srgb ? kSrgbColorFormat : kColorFormat) ||
      !createMeshBuffers(gpu, *request.mesh, &mesh, error) ||
      !createBindings(gpu, layout, blocks, request.textures, pipeline.setLayout.get(), pipeline.bindings,
                      &bindings, error) ||
      (post && !createPostProcessResources(gpu, *post, target.color.view.get(), request.width, request.height,
                                           &postProcess, error)))
    return false;

  if (!beginCommands(commandBuffer, error)) return false;
  if (recordTextureUploads(commandBuffer, bindings)) {
    if (!submitAndWait(gpu, commandBuffer, fence.get(), error)) return false;
    if (!beginCommands(commandBuffer, error)) return false;
  }

  start = Clock::now();
  recordFrame(commandBuffer, pass, target, pipeline, bindings, mesh, request.background);
  if (!submitAndWait(gpu, commandBuffer, fence.get(), error)) return false;
  t.frameMs = millisecondsSince(start);

  if (post) {
    start = Clock::now();
    if (!beginCommands(commandBuffer, error)) return false;
    recordPostProcess(commandBuffer, target.color.image.get(), postProcess);
    if (!submitAndWait(gpu, commandBuffer, fence.get(), error)) return false;
    t.postMs = millisecondsSince(start);
  }

  start = Clock::now();
  if (!beginCommands(commandBuffer, error)) return false;
  recordReadback(commandBuffer, target, post ? postProcess.target.image.get() : target.color.image.get());
  if (!submitAndWait(gpu, commandBuffer, fence.get(), error)) return false;
  copyReadback(target, out);
  t.readbackMs = millisecondsSince(start);

  if (timings) *timings = t;
  return true;
}

Context::Context(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Context::~Context() = default;

std::unique_ptr<Context> Context::create(const ContextOptions& options, std::string* error) {
  std::string scratch;
  std::string* err = error ? error : &scratch;
  auto impl = std::make_unique<Impl>();
  if (!impl->init(options, err)) return nullptr;  // impl's members unwind whatever was made
  return std::unique_ptr<Context>(new Context(std::move(impl)));
}

uint32_t Context::maxImageDimension2D() const {
  return impl_->gpu.properties.limits.maxImageDimension2D;
}
std::string Context::deviceName() const {
  return impl_->gpu.properties.deviceName;
}
bool Context::validationEnabled() const {
  return impl_->gpu.validation;
}
const std::vector<std::string>& Context::validationMessages() const {
  return impl_->log.messages;
}

bool Context::draw(const DrawRequest& request, Image* out, std::string* error, Timings* timings) {
  std::string scratch;
  std::string* err = error ? error : &scratch;
  MaterialPlan layout;
  std::vector<std::vector<uint8_t>> blocks;
  PostProcessPlan post;
  if (!out) {
    *err = "draw needs an output image";
    return false;
  }
  if (!impl_->checkRequest(request, err) || !planMaterial(*request.layout, &layout, err) ||
      !impl_->checkGeometryStage(request, layout, err) ||
      !fillUniformBlocks(layout, request.uniforms, &blocks, err) ||
      !checkTextures(layout, request.textures, maxImageDimension2D(), err) ||
      (request.post &&
       !planPostProcess(impl_->gpu, *request.post, request.width, request.height, &post, err)))
    return false;

  Image result;  // *out is left untouched on failure
  if (!impl_->drawChecked(request, layout, blocks, request.post ? &post : nullptr, &result, err, timings)) {
    // A lost device reports itself through the fence; from then on every draw fails at once.
    if (vkGetFenceStatus(impl_->gpu.device.get(), impl_->fence.get()) == VK_ERROR_DEVICE_LOST)
      impl_->deviceLost = true;
    return false;
  }
  *out = std::move(result);
  return true;
}

}  // namespace fenyx::vk
