#include "render/render.h"

#include <algorithm>
#include <cstdint>

#include "driver/budgets.h"
#include "driver/compile.h"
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

}  // namespace

RenderResult Renderer::render(const std::string& scenePath, const RenderOptions& options) {
  RenderResult result;
  auto fail = [&](Status s) {
    result.status = s;
    return std::move(result);
  };
  vk::Context* ctx = nullptr;
  uint32_t maxDimension = kCpuMaxImageDimension;
  if (options.via != RenderPath::Cpu) {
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
  // Every object's inputs (its parameters and textures), each object's errors reported.
  std::vector<MaterialInputs> inputs;
  bool inputsOk = true;
  for (size_t i = 0; i < scene->objects.size(); ++i) {
    std::optional<MaterialInputs> in = resolveMaterialInputs((*materials)[materialOf[i]].material, *scene,
                                                             scene->objects[i], maxDimension, result.diags);
    inputsOk = inputsOk && in.has_value();
    inputs.push_back(in ? std::move(*in) : MaterialInputs{});
  }
  if (!inputsOk) return fail(Status::InputError);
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
  for (SceneMaterial& m : *materials) {
    m.compiled = compileMaterial(m.material, compile);
    result.diags.append(m.compiled->diags);
    if (!m.compiled->output)  // a budget refused it (input), or a compiler bug
      return fail(m.compiled->status == Status::InputError ? Status::InputError : Status::InternalError);
    ++result.compiledMaterials;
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
