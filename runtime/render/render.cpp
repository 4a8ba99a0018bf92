#include "render/render.h"

#include <algorithm>

#include "driver/budgets.h"
#include "driver/compile.h"
#include "image/mip_chain.h"
#include "inputs/material_inputs.h"
#include "inputs/scene_uniforms.h"
#include "reference/cpu_renderer.h"
#include "reference/post_process.h"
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
  DiagnosticList materialDiags;
  std::optional<Material> material =
      loadMaterial(scene->materialPath, materialDiags, options.paths, /*namedByDocument=*/true);
  result.diags.append(materialDiags);
  if (!material) {
    result.diags.error(scenePath, "/material", "the material '" + scene->materialPath + "' has errors");
    return fail(Status::InputError);
  }
  if (material->module.postProcess) {
    result.diags.error(
        scenePath, "/material",
        "'" + scene->materialPath + "' is a post-process graph; name it as \"post\", not as the material");
    return fail(Status::InputError);
  }
  // A sprite material draws a points mesh, and a points mesh needs one.
  const bool sprites = material->graph.spriteSize.has_value();
  if (sprites != scene->mesh.points) {
    result.diags.error(
        scenePath, "/mesh",
        sprites ? "the material '" + scene->materialPath +
                      "' draws sprites (\"sprites\"): the mesh must be {\"points\": [...]}"
                : "a points mesh is drawn by a sprite material (\"sprites\": {\"size\": S}), and '" +
                      scene->materialPath + "' is not one");
    return fail(Status::InputError);
  }
  // Tessellation multiplies the mesh: refused before either path starts on it.
  if (const std::optional<std::string> over = budgets::tessellationOverBudget(
          tessellationOf(material->graph), scene->mesh.points ? 0 : scene->mesh.indices.size() / 3)) {
    result.diags.error(scenePath, "/mesh", *over);
    return fail(Status::InputError);
  }
  std::optional<Material> post;
  if (!scene->postPath.empty()) {
    DiagnosticList postDiags;
    post = loadMaterial(scene->postPath, postDiags, options.paths, /*namedByDocument=*/true);
    result.diags.append(postDiags);
    if (!post) {
      result.diags.error(scenePath, "/post", "the post-process graph '" + scene->postPath + "' has errors");
      return fail(Status::InputError);
    }
    if (!post->module.postProcess) {
      result.diags.error(
          scenePath, "/post",
          "'" + scene->postPath + "' is a material, not a post-process graph (\"kind\": \"post_process\")");
      return fail(Status::InputError);
    }
  }
  std::optional<MaterialInputs> inputs = resolveMaterialInputs(*material, *scene, maxDimension, result.diags);
  if (!inputs) return fail(Status::InputError);

  if (options.via == RenderPath::Cpu) {
    // The CPU reference evaluates each light_sum block once per light of the scene: per pixel, the
    // work of the unrolled shader, so the same budget bounds it.
    LightConfig lights;
    lights.dynamic = false;
    lights.staticTypes.assign(scene->lights.size(), LightType::Directional);
    if (const std::optional<std::string> over = budgets::unrolledOverBudget(material->module, lights)) {
      result.diags.error(material->graph.file, "", *over);
      return fail(Status::InputError);
    }
    // The interpreter's work over the whole image: refused before the render starts (budgets.h).
    budgets::CpuRenderWork work;
    work.pixels = uint64_t(scene->width) * scene->height;
    work.fragmentInstructions = budgets::unrolledInstructionCount(material->module, scene->lights.size());
    work.postInstructions = post ? post->module.insts.size() : 0;
    if (material->displacement) {
      const uint64_t meshTriangles = scene->mesh.points ? 0 : scene->mesh.indices.size() / 3;
      work.displacedVertices =
          3 * budgets::tessellatedTriangles(tessellationOf(material->graph), meshTriangles);
      work.displacementInstructions = material->displacement->insts.size();
    }
    if (const std::optional<std::string> over = budgets::cpuRenderOverBudget(work)) {
      result.diags.error(scenePath, "", *over);
      return fail(Status::InputError);
    }
    result.image = reference::renderCpu(*scene, *material, *inputs, &result.coverage);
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
  CompileResult compiled = compileMaterial(*material, compile);
  result.diags.append(compiled.diags);
  if (!compiled.output)  // a budget refused it (input), or a compiler bug
    return fail(compiled.status == Status::InputError ? Status::InputError : Status::InternalError);
  const CompiledMaterial& out = *compiled.output;
  vk::DrawRequest request;
  const Language language = options.via == RenderPath::Glsl ? Language::Glsl : Language::Hlsl;
  for (Stage s : out.layout.stages()) request.spirv[s] = &out.spirv(s, language);
  request.layout = &out.layout;
  request.uniforms = sceneUniforms(out.layout, *scene, *material, *inputs);
  for (const TextureBinding& t : out.layout.textures)
    request.textures[t.name] = &inputs->textures[t.parameter];
  request.mesh = &scene->mesh;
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
