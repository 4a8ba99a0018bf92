#include "render/render.h"

#include <algorithm>
#include <cstdint>

#include "driver/budgets.h"
#include "driver/compile.h"
#include "gl/renderer.h"
#include "image/mip_chain.h"
#include "inputs/material_inputs.h"
#include "inputs/scene_uniforms.h"
#include "reference/cpu_renderer.h"
#include "reference/post_process.h"
#include "render/draw_order.h"
#include "render/scene_materials.h"
#include "scene/scene.h"

namespace fenyx {

namespace {

constexpr uint32_t kCpuMaxImageDimension = 16384;

}  // namespace

Renderer::Renderer() = default;
Renderer::~Renderer() = default;

vk::Context* Renderer::context(bool validation, std::string& error) {
  if (!contextTried_) {
    contextTried_ = true;
    vk::ContextOptions options;
    options.validation = validation;
    context_ = vk::Context::create(options, &contextError_);
  }
  error = contextError_;
  return context_.get();
}

gl::Context* Renderer::glContext(RenderPath via, std::string& error) {
  GlSlot& slot = via == RenderPath::Gl410 ? gl410_ : gl330_;
  if (!slot.tried) {
    slot.tried = true;
    slot.context =
        gl::Context::create(via == RenderPath::Gl410 ? gl::Version::Gl410 : gl::Version::Gl330, &slot.error);
  }
  error = slot.error;
  return slot.context.get();
}

std::string Renderer::glUnavailable(RenderPath via) {
  std::string error;
  return glContext(via, error) ? std::string() : error;
}

std::vector<std::string> Renderer::validationMessages() const {
  return context_ ? context_->validationMessages() : std::vector<std::string>{};
}

bool Renderer::validationEnabled() const {
  return context_ && context_->validationEnabled();
}

namespace {

// The CPU reference's work, refused before the render starts when over the budgets (budgets.h):
// summed over the objects, each of which may cover every pixel.
std::optional<std::string> cpuOverBudget(const Scene& scene, const std::vector<SceneMaterial>& materials,
                                         const std::vector<size_t>& materialOf, const Material* post,
                                         std::string& file) {
  // The CPU reference evaluates each light_sum block once per light of the scene: per pixel, the
  // work of the unrolled shader, so the same budget bounds it.
  LightConfig lights;
  lights.dynamic = false;
  lights.staticTypes.assign(scene.lights.size(), LightType::Directional);
  for (const SceneMaterial& m : materials)
    if (const std::optional<std::string> over = budgets::unrolledOverBudget(m.material.module, lights)) {
      file = m.material.graph.file;
      return over;
    }
  file = scene.path;
  budgets::CpuRenderWork work;
  work.pixels = uint64_t(scene.width) * scene.height;
  work.postInstructions = post ? budgets::unrolledCpuWork(post->module, 0) : 0;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& object = scene.objects[i];
    const Material& material = materials[materialOf[i]].material;
    work.fragmentInstructions = budgets::saturatingAdd(
        work.fragmentInstructions, budgets::unrolledCpuWork(material.module, scene.lights.size()));
    if (material.displacement) {
      const uint64_t meshTriangles = object.mesh->points ? 0 : object.mesh->indices.size() / 3;
      work.displacedVertices = budgets::saturatingAdd(
          work.displacedVertices,
          3 * budgets::tessellatedTriangles(tessellationOf(material.graph), meshTriangles));
      // An upper bound: every displaced vertex at the costliest displacement of the scene.
      work.displacementInstructions = std::max<uint64_t>(work.displacementInstructions,
                                                         budgets::unrolledCpuWork(*material.displacement, 0));
    }
  }
  return budgets::cpuRenderOverBudget(work);
}

bool isGlPath(RenderPath via) {
  return via == RenderPath::Gl410 || via == RenderPath::Gl330;
}

// The OpenGL dialect a GL path draws with.
Language glLanguage(RenderPath via) {
  return via == RenderPath::Gl410 ? Language::Glsl410 : Language::Glsl330;
}

// A GL path compiles its dialect only (GLSL 3.30 refuses the stages it lacks at their place).
LanguageTargets glTargets(RenderPath via) {
  LanguageTargets targets;
  targets.glsl = targets.hlsl = false;
  targets[glLanguage(via)] = true;
  return targets;
}

// OpenGL 4.1 and 3.3 have no compute stage: a post-process scene is refused with the compiler's
// own diagnostic for the post-process graph (at its /kind) and, at the scene's /post, what to use.
void refuseGlPostProcess(const Scene& scene, const Material& post, RenderPath via, DiagnosticList& diags) {
  CompileOptions options;
  options.targets = glTargets(via);
  const CompileResult refused = compileMaterial(post, options);
  diags.append(refused.diags);
  diags.error(scene.path, "/post",
              std::string("the OpenGL path (--via ") + (via == RenderPath::Gl410 ? "gl410" : "gl330") +
                  ") cannot run a post-process, a compute stage: render this scene with glsl, hlsl or cpu");
}

// A GL path's frame: the dialect's sources of every stage, the same layout, uniforms and textures
// as the Vulkan request, the clip-space matrices in OpenGL's clip space.
bool drawGl(gl::Context& ctx, RenderPath via, const Scene& scene, const std::vector<SceneMaterial>& materials,
            const std::vector<size_t>& materialOf, const std::vector<MaterialInputs>& inputs,
            const std::vector<size_t>& order, RenderResult& result) {
  const Language language = glLanguage(via);
  gl::DrawRequest request;
  for (size_t k = 0; k < order.size(); ++k) {
    const size_t i = order[k];
    const SceneMaterial& m = materials[materialOf[i]];
    const CompiledMaterial& out = *m.compiled->output;
    gl::ObjectDraw& draw = k == 0 ? request : request.moreObjects.emplace_back();
    for (Stage s : out.layout.stages()) draw.sources[size_t(s)] = &out.source(s, language);
    draw.layout = &out.layout;
    draw.uniforms =
        sceneUniforms(out.layout, scene, scene.objects[i], m.material, inputs[i], ClipSpace::OpenGl);
    for (const TextureBinding& t : out.layout.textures)
      draw.textures[t.name] = &inputs[i].textures[t.parameter];
    draw.mesh = scene.objects[i].mesh.get();
  }
  request.width = scene.width;
  request.height = scene.height;
  for (int c = 0; c < 4; ++c) request.background[size_t(c)] = float(scene.background[size_t(c)]);
  request.srgbTarget = scene.srgbOutput;
  Image image;
  gl::Timings timings;
  if (!ctx.draw(request, &image, &result.deviceError, &timings)) return false;
  result.timings.instanceMs = timings.contextMs;
  result.timings.pipelineMs = timings.programMs;
  result.timings.frameMs = timings.frameMs;
  result.timings.readbackMs = timings.readbackMs;
  result.image = std::move(image);
  return true;
}

}  // namespace

RenderResult Renderer::render(const std::string& scenePath, const RenderOptions& options) {
  RenderResult result;
  auto fail = [&](Status s) {
    result.status = s;
    return std::move(result);
  };
  vk::Context* ctx = nullptr;
  gl::Context* glCtx = nullptr;
  uint32_t maxDimension = kCpuMaxImageDimension;
  if (isGlPath(options.via)) {
    glCtx = glContext(options.via, result.deviceError);
    if (!glCtx) return fail(Status::InternalError);
    maxDimension = glCtx->maxTextureSize();
  } else if (options.via != RenderPath::Cpu) {
    ctx = context(options.validation, result.deviceError);
    if (!ctx) return fail(Status::InternalError);
    maxDimension = ctx->maxImageDimension2D();
  }
  SceneLimits limits;
  limits.maxImageDimension = maxDimension;
  limits.paths = options.paths;
  std::optional<Scene> scene = loadScene(scenePath, result.diags, limits);
  if (!scene) return fail(Status::InputError);
  std::vector<size_t> materialOf;
  std::optional<std::vector<SceneMaterial>> materials =
      loadSceneMaterials(*scene, options.paths, materialOf, result.diags);
  if (!materials) return fail(Status::InputError);
  bool postFailed = false;
  std::optional<Material> post = loadPostProcess(*scene, options.paths, result.diags, postFailed);
  if (postFailed) return fail(Status::InputError);
  if (post && isGlPath(options.via)) {
    refuseGlPostProcess(*scene, *post, options.via, result.diags);
    return fail(Status::InputError);
  }
  // Every object's inputs (its parameters and textures), each object's errors reported.
  std::optional<std::vector<MaterialInputs>> resolved =
      resolveObjectInputs(*scene, *materials, materialOf, maxDimension, result.diags);
  if (!resolved) return fail(Status::InputError);
  std::vector<MaterialInputs> inputs = std::move(*resolved);
  std::vector<bool> blends;
  for (size_t m : materialOf)
    blends.push_back((*materials)[m].material.graph.renderState.value_or(RenderState{}).blends());
  const std::vector<size_t> order = drawOrder(*scene, blends);

  if (options.via == RenderPath::Cpu) {
    std::string budgetFile;
    if (const std::optional<std::string> over =
            cpuOverBudget(*scene, *materials, materialOf, post ? &*post : nullptr, budgetFile)) {
      result.diags.error(budgetFile, "", *over);
      return fail(Status::InputError);
    }
    std::vector<reference::CpuObject> objects;
    for (size_t i : order)
      objects.push_back({&scene->objects[i], &(*materials)[materialOf[i]].material, &inputs[i]});
    result.image = reference::renderCpu(*scene, objects, &result.coverage);
    if (post) result.image = reference::postProcessCpu(*result.image, *post, defaultInputs(*post).numbers);
    // With a post-process the draw and the post-process run on linear values and the 8-bit result
    // is encoded here, the same on every path (docs/formats.md, "Texture sampling").
    if (post && scene->srgbOutput) encodeSrgbBytes(*result.image);
    return result;
  }
  CompileOptions compile;
  if (options.staticLights) {
    compile.lights.dynamic = false;
    for (const Light& l : scene->lights) compile.lights.staticTypes.push_back(l.type);
  } else {
    compile.lights.maxLights = std::max<uint32_t>(kDefaultMaxLights, uint32_t(scene->lights.size()));
  }
  if (isGlPath(options.via)) compile.targets = glTargets(options.via);
  for (SceneMaterial& m : *materials) {
    m.compiled = compileMaterial(m.material, compile);
    result.diags.append(m.compiled->diags);
    if (!m.compiled->output)  // a budget refused it (input), or a compiler bug
      return fail(m.compiled->status == Status::InputError ? Status::InputError : Status::InternalError);
    ++result.compiledMaterials;
  }
  if (glCtx) {
    if (!drawGl(*glCtx, options.via, *scene, *materials, materialOf, inputs, order, result))
      return fail(Status::InternalError);
    return result;
  }
  const Language language = options.via == RenderPath::Glsl ? Language::Glsl : Language::Hlsl;
  vk::DrawRequest request;
  for (size_t k = 0; k < order.size(); ++k) {
    const size_t i = order[k];
    const SceneMaterial& m = (*materials)[materialOf[i]];
    const CompiledMaterial& out = *m.compiled->output;
    vk::ObjectDraw& draw = k == 0 ? request : request.moreObjects.emplace_back();
    for (Stage s : out.layout.stages()) draw.spirv[s] = &out.spirv(s, language);
    draw.layout = &out.layout;
    draw.uniforms = sceneUniforms(out.layout, *scene, scene->objects[i], m.material, inputs[i]);
    for (const TextureBinding& t : out.layout.textures)
      draw.textures[t.name] = &inputs[i].textures[t.parameter];
    draw.mesh = scene->objects[i].mesh.get();
  }
  request.width = scene->width;
  request.height = scene->height;
  for (int c = 0; c < 4; ++c) request.background[size_t(c)] = float(scene->background[size_t(c)]);
  request.srgbTarget = scene->srgbOutput;  // without a post-process: an _SRGB attachment
  // The post-process: its compute stage of the same language as the draw.
  std::optional<CompileResult> postCompiled;
  vk::PostProcessRequest postRequest;
  if (post) {
    postCompiled = compileMaterial(*post, CompileOptions{});
    result.diags.append(postCompiled->diags);
    if (!postCompiled->output) return fail(Status::InternalError);
    const CompiledMaterial& p = *postCompiled->output;
    postRequest.computeSpirv = &p.spirv(Stage::Compute, language);
    postRequest.layout = &p.layout;
    postRequest.uniforms = materialUniforms(p.layout, *post, defaultInputs(*post));
    request.post = &postRequest;
  }
  Image image;
  if (!ctx->draw(request, &image, &result.deviceError, &result.timings)) return fail(Status::InternalError);
  if (post && scene->srgbOutput) encodeSrgbBytes(image);  // as on the CPU path above
  result.image = std::move(image);
  return result;
}

}  // namespace fenyx
