#include "web/webgl_scene.h"

#include <nlohmann/json.hpp>

#include "driver/compile.h"
#include "image/mip_chain.h"
#include "inputs/material_inputs.h"
#include "inputs/scene_uniforms.h"
#include "render/draw_order.h"
#include "render/scene_materials.h"
#include "scene/scene.h"
#include "vulkan/binding_plan.h"
#include "vulkan/uniforms.h"
#include "web/base64.h"

namespace fenyx {

namespace {

using nlohmann::ordered_json;

// The fields of fenyx::Vertex a vertex input reads (scene/mesh.h), as floats.
std::vector<float> attribute(const Mesh& mesh, const std::string& name, int components) {
  std::vector<float> out;
  out.reserve(mesh.vertices.size() * size_t(components));
  for (const Vertex& v : mesh.vertices) {
    const float* f = name == "position"  ? v.position
                     : name == "normal"  ? v.normal
                     : name == "uv"      ? v.uv
                     : name == "tangent" ? v.tangent
                     : name == "color"   ? v.color
                                         : v.uv1;
    out.insert(out.end(), f, f + components);
  }
  return out;
}

const char* blendFactor(BlendFactor f) {  // the WebGL constant's name
  switch (f) {
    case BlendFactor::Zero:
      return "ZERO";
    case BlendFactor::One:
      return "ONE";
    case BlendFactor::SrcAlpha:
      return "SRC_ALPHA";
    case BlendFactor::OneMinusSrcAlpha:
      break;
  }
  return "ONE_MINUS_SRC_ALPHA";
}

ordered_json renderStateJson(const RenderState& r) {
  ordered_json j = {{"cull", r.cull == CullMode::None   ? "none"
                             : r.cull == CullMode::Back ? "back"
                                                        : "front"},
                    {"depth_test", r.depthTest},
                    {"depth_write", r.depthWrite}};
  if (r.blends()) {
    const BlendEquation c = r.color(), a = r.alpha();
    j["blend"] = {blendFactor(c.src), blendFactor(c.dst), blendFactor(a.src), blendFactor(a.dst)};
  }
  return j;
}

ordered_json textureJson(const TextureBinding& t, const Image& image) {
  const TextureSampling& s = t.sampling;
  const bool srgb = s.colorSpace == ColorSpace::Srgb;
  const std::vector<Image> chain = s.mipmaps ? buildMipChain(image, srgb) : std::vector<Image>{image};
  ordered_json levels = ordered_json::array();
  for (const Image& l : chain)
    levels.push_back(
        {{"width", l.width}, {"height", l.height}, {"rgba", base64(l.rgba.data(), l.rgba.size())}});
  return {{"symbol", t.symbol},
          {"unit", t.glUnit},
          {"srgb", srgb},
          {"filter", textureFilterName(s.filter)},
          {"wrap", {textureWrapName(s.wrapU), textureWrapName(s.wrapV)}},
          {"mipmaps", s.mipmaps},
          {"levels", levels}};
}

}  // namespace

namespace {

// `text`: the scene document, or nullptr to read it from scenePath.
WebGlScene webglSceneOf(const std::string* text, const std::string& scenePath, const PathPolicy& paths) {
  WebGlScene result;
  auto fail = [&](Status s) {
    result.status = s;
    return std::move(result);
  };
  SceneLimits limits;
  limits.maxImageDimension = kWebGlMaxTextureSize;
  limits.paths = paths;
  std::optional<Scene> scene =
      text ? parseScene(*text, scenePath, result.diags, limits) : loadScene(scenePath, result.diags, limits);
  if (!scene) return fail(Status::InputError);
  std::vector<size_t> materialOf;
  std::optional<std::vector<SceneMaterial>> materials =
      loadSceneMaterials(*scene, paths, materialOf, result.diags);
  if (!materials) return fail(Status::InputError);
  if (!scene->postPath.empty()) {
    result.diags.error(
        scene->path, "/post",
        "WebGL 2 has no compute stage, so it cannot run the scene's post-process (GLSL ES 3.00 "
        "has none; render the scene with --via glsl, hlsl or cpu)");
    return fail(Status::InputError);
  }
  std::optional<std::vector<MaterialInputs>> resolved =
      resolveObjectInputs(*scene, *materials, materialOf, kWebGlMaxTextureSize, result.diags);
  if (!resolved) return fail(Status::InputError);
  std::vector<MaterialInputs> inputs = std::move(*resolved);
  CompileOptions compile;
  compile.lights.dynamic = false;
  for (const Light& l : scene->lights) compile.lights.staticTypes.push_back(l.type);
  compile.targets = {.glsl = false, .hlsl = false, .essl300 = true};
  for (SceneMaterial& m : *materials) {
    m.compiled = compileMaterial(m.material, compile);
    result.diags.append(m.compiled->diags);
    if (!m.compiled->output)
      return fail(m.compiled->status == Status::InputError ? Status::InputError : Status::InternalError);
  }
  std::vector<bool> blends;
  for (size_t m : materialOf)
    blends.push_back((*materials)[m].material.graph.renderState.value_or(RenderState{}).blends());
  ordered_json objects = ordered_json::array();
  for (size_t i : drawOrder(*scene, blends)) {
    const SceneMaterial& m = (*materials)[materialOf[i]];
    const CompiledMaterial& out = *m.compiled->output;
    const SceneObject& object = scene->objects[i];
    const std::map<std::string, std::vector<double>> values =
        sceneUniforms(out.layout, *scene, object, m.material, inputs[i], ClipSpace::OpenGl);
    std::vector<std::vector<uint8_t>> bytes;
    std::string error;
    vk::MaterialPlan plan;  // the layout's blocks as the uniform filler reads them
    if (!vk::planMaterial(out.layout, &plan, &error) ||
        !vk::fillUniformBlocks(plan, values, &bytes, &error)) {
      result.diags.error(scene->path, object.pointer, "internal error: " + error);
      return fail(Status::InternalError);
    }
    ordered_json blocks = ordered_json::array();
    for (size_t b = 0; b < plan.uniformBlocks.size(); ++b)
      blocks.push_back({{"name", plan.uniformBlocks[b].name},
                        {"binding", plan.uniformBlocks[b].binding},  // the gl_binding (the same number)
                        {"bytes", base64(bytes[b].data(), bytes[b].size())}});
    ordered_json textures = ordered_json::array();
    for (const TextureBinding& t : out.layout.textures)
      textures.push_back(textureJson(t, inputs[i].textures[t.parameter]));
    ordered_json attributes = ordered_json::array();
    for (const VertexInput& v : out.layout.vertexInputs) {
      const int n = widthOf(v.type);
      const std::vector<float> data = attribute(*object.mesh, v.name, n);
      attributes.push_back({{"name", v.name},
                            {"location", v.location},
                            {"components", n},
                            {"data", base64(data.data(), data.size() * sizeof(float))}});
    }
    const std::vector<uint32_t>& indices = object.mesh->indices;
    objects.push_back({{"material", out.name},
                       {"vertex", out.source(Stage::Vertex, Language::Essl300)},
                       {"fragment", out.source(Stage::Fragment, Language::Essl300)},
                       {"blocks", blocks},
                       {"textures", textures},
                       {"viewport_height", out.layout.readsFragCoord},
                       {"attributes", attributes},
                       {"index_count", indices.size()},
                       {"indices", base64(indices.data(), indices.size() * sizeof(uint32_t))},
                       {"render_state", renderStateJson(out.layout.state())}});
  }
  ordered_json j = {
      {"fenyx_webgl_scene", 1},
      {"width", scene->width},
      {"height", scene->height},
      {"background",
       {scene->background[0], scene->background[1], scene->background[2], scene->background[3]}},
      {"srgb_output", scene->srgbOutput},
      {"objects", objects}};
  result.json = j.dump();
  return result;
}

}  // namespace

WebGlScene webglScene(const std::string& scenePath, const PathPolicy& paths) {
  return webglSceneOf(nullptr, scenePath, paths);
}

WebGlScene webglSceneFromText(const std::string& text, const std::string& scenePath,
                              const PathPolicy& paths) {
  return webglSceneOf(&text, scenePath, paths);
}

}  // namespace fenyx
