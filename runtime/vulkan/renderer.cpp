// Context: the long-lived Vulkan objects, and draw(), which checks a request completely on the CPU
// before it allocates anything, then builds, submits and reads back one frame of its objects.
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

// An object of the frame after its checks: the request's part and what the CPU made of it.
struct PlannedObject {
  const ObjectDraw* draw = nullptr;
  MaterialPlan plan;
  std::vector<std::vector<uint8_t>> blocks;  // parallel to plan.uniformBlocks
};

// Whether two objects draw with the same pipeline: the same layout and the same SPIR-V objects.
bool samePipeline(const ObjectDraw& a, const ObjectDraw& b) {
  return a.layout == b.layout && a.spirv.code == b.spirv.code;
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
  bool checkFrame(const DrawRequest& request, std::string* error) const;
  bool checkObject(const ObjectDraw& object, std::string* error) const;
  bool checkGeometryStage(const ObjectDraw& object, const MaterialPlan& layout, std::string* error) const;
  bool planObject(const ObjectDraw& object, PlannedObject* out, std::string* error) const;
  // post is null without a post-process.
  bool drawChecked(const DrawRequest& request, const std::vector<PlannedObject>& objects,
                   const PostProcessPlan* post, Image* out, std::string* error, Timings* timings);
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

bool Context::Impl::checkFrame(const DrawRequest& request, std::string* error) const {
  const uint32_t maxDimension = gpu.properties.limits.maxImageDimension2D;
  if (deviceLost) {
    *error = "the Vulkan device was lost; create a new Context";
    return false;
  }
  if (request.width == 0 || request.height == 0 || request.width > maxDimension ||
      request.height > maxDimension) {
    *error = "image size " + std::to_string(request.width) + "x" + std::to_string(request.height) +
             " is out of range: each side must be 1 to " + std::to_string(maxDimension);
    return false;
  }
  return true;
}

bool Context::Impl::checkObject(const ObjectDraw& object, std::string* error) const {
  if (!object.spirv[Stage::Vertex] || !object.spirv[Stage::Fragment] || !object.layout || !object.mesh) {
    *error = "draw request lacks vertex SPIR-V, fragment SPIR-V, layout or mesh";
    return false;
  }
  if (object.spirv[Stage::Compute]) {
    *error = "a draw has no compute stage (a post-process's SPIR-V belongs in DrawRequest::post)";
    return false;
  }
  return checkMesh(*object.mesh, error);
}

bool Context::Impl::planObject(const ObjectDraw& object, PlannedObject* out, std::string* error) const {
  out->draw = &object;
  return checkObject(object, error) && planMaterial(*object.layout, &out->plan, error) &&
         checkGeometryStage(object, out->plan, error) &&
         fillUniformBlocks(out->plan, object.uniforms, &out->blocks, error) &&
         checkTextures(out->plan, object.textures, gpu.properties.limits.maxImageDimension2D, error);
}

bool Context::Impl::checkGeometryStage(const ObjectDraw& request, const MaterialPlan& layout,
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

bool Context::Impl::drawChecked(const DrawRequest& request, const std::vector<PlannedObject>& objects,
                                const PostProcessPlan* post, Image* out, std::string* error,
                                Timings* timings) {
  Timings t;
  t.instanceMs = instanceMs;

  Clock::time_point start = Clock::now();
  // An sRGB-encoded output draws into an _SRGB attachment (never with a post-process: see renderer.h).
  const bool srgb = request.srgbTarget && !post;
  VkRenderPass pass = srgb ? srgbRenderPass.get() : renderPass.get();
  // One pipeline per distinct material of the frame; pipelineOf[i] is object i's.
  std::vector<GraphicsPipeline> pipelines;
  std::vector<size_t> pipelineOf;
  pipelines.reserve(objects.size());
  for (size_t i = 0; i < objects.size(); ++i) {
    size_t same = 0;
    while (same < i && !samePipeline(*objects[same].draw, *objects[i].draw)) ++same;
    if (same < i) {
      pipelineOf.push_back(pipelineOf[same]);
      continue;
    }
    pipelineOf.push_back(pipelines.size());
    if (!createGraphicsPipeline(gpu, pipelineCache.get(), pass, objects[i].plan, objects[i].draw->spirv,
                                request.width, request.height, &pipelines.emplace_back(), error))
      return false;
  }

  // Declared after the pipelines, destroyed before them; all idle by then (every submit is waited
  // for). The post-process goes first: its descriptor set points at the colour target's view.
  RenderTarget target;
  std::vector<MeshBuffers> meshes;
  std::vector<Bindings> bindings;
  PostProcess postProcess;
  if (post && !createPostProcessPipeline(gpu, pipelineCache.get(), *post, &postProcess, error)) return false;
  t.pipelineMs = millisecondsSince(start);

  // Only a post-process reads the colour target as a storage image: a plain draw's stays as it was.
  const VkImageUsageFlags extraColorUsage = post ? VK_IMAGE_USAGE_STORAGE_BIT : 0;
  if (!createRenderTarget(gpu, pass, request.width, request.height, extraColorUsage, &target, error,
                          srgb ? kSrgbColorFormat : kColorFormat) ||
      (post && !createPostProcessResources(gpu, *post, target.color.view.get(), request.width, request.height,
                                           &postProcess, error)))
    return false;
  // Buffers once per distinct mesh, bindings once per object (each has its own inputs).
  std::vector<size_t> meshOf;
  meshes.reserve(objects.size());
  bindings.reserve(objects.size());
  for (size_t i = 0; i < objects.size(); ++i) {
    const ObjectDraw& draw = *objects[i].draw;
    size_t same = 0;
    while (same < i && objects[same].draw->mesh != draw.mesh) ++same;
    if (same < i) {
      meshOf.push_back(meshOf[same]);
    } else {
      meshOf.push_back(meshes.size());
      if (!createMeshBuffers(gpu, *draw.mesh, &meshes.emplace_back(), error)) return false;
    }
    const GraphicsPipeline& pipeline = pipelines[pipelineOf[i]];
    if (!createBindings(gpu, objects[i].plan, objects[i].blocks, draw.textures, pipeline.setLayout.get(),
                        pipeline.bindings, &bindings.emplace_back(), error))
      return false;
  }

  if (!beginCommands(commandBuffer, error)) return false;
  bool uploads = false;
  for (const Bindings& b : bindings) uploads = recordTextureUploads(commandBuffer, b) || uploads;
  if (uploads) {
    if (!submitAndWait(gpu, commandBuffer, fence.get(), error)) return false;
    if (!beginCommands(commandBuffer, error)) return false;
  }

  start = Clock::now();
  std::vector<FrameDraw> draws;
  for (size_t i = 0; i < objects.size(); ++i)
    draws.push_back(FrameDraw{&pipelines[pipelineOf[i]], &bindings[i], &meshes[meshOf[i]]});
  recordFrame(commandBuffer, pass, target, draws, request.background);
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
  if (!out) {
    *err = "draw needs an output image";
    return false;
  }
  if (!impl_->checkFrame(request, err)) return false;
  std::vector<PlannedObject> objects(1 + request.moreObjects.size());
  for (size_t i = 0; i < objects.size(); ++i) {
    const ObjectDraw& object = i == 0 ? request : request.moreObjects[i - 1];
    if (!impl_->planObject(object, &objects[i], err)) {
      // A frame of several objects says which one is wrong.
      if (objects.size() > 1) *err = "object " + std::to_string(i) + ": " + *err;
      return false;
    }
  }
  PostProcessPlan post;
  if (request.post && !planPostProcess(impl_->gpu, *request.post, request.width, request.height, &post, err))
    return false;

  Image result;  // *out is left untouched on failure
  if (!impl_->drawChecked(request, objects, request.post ? &post : nullptr, &result, err, timings)) {
    // A lost device reports itself through the fence; from then on every draw fails at once.
    if (vkGetFenceStatus(impl_->gpu.device.get(), impl_->fence.get()) == VK_ERROR_DEVICE_LOST)
      impl_->deviceLost = true;
    return false;
  }
  *out = std::move(result);
  return true;
}

}  // namespace fenyx::vk
