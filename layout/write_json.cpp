// The one writer of NAME.layout.json. Its bytes are the compiler's output (goldens and the layout
// parity tests hold them): change the order or spelling of nothing here without a format version.
#include <nlohmann/json.hpp>

#include "layout/model.h"

namespace fenyx {

std::string layoutJson(const Layout& layout, const std::string& name) {
  using nlohmann::ordered_json;
  auto stages = [](bool vertex, bool fragment, bool compute = false, bool tessControl = false,
                   bool tessEvaluation = false, bool geometry = false) {
    ordered_json s = ordered_json::array();
    if (vertex) s.push_back("vertex");
    if (tessControl) s.push_back("tessellation_control");
    if (tessEvaluation) s.push_back("tessellation_evaluation");
    if (geometry) s.push_back("geometry");
    if (fragment) s.push_back("fragment");
    if (compute) s.push_back("compute");
    return s;
  };
  ordered_json j;
  j["fenyx_layout"] = 1;
  j["kind"] = layout.postProcess ? "post_process" : "material";
  j["material"] = layout.material;
  if (!layout.staticValues.empty()) {  // a variant: nothing else is written for a material without
    j["variant"] = layout.variantKey;
    ordered_json values = ordered_json::object();
    for (const Layout::StaticValue& v : layout.staticValues)
      values[v.name] = v.isBool ? ordered_json(v.value == "true") : ordered_json(v.value);
    j["static"] = values;
  }
  if (layout.postProcess) {
    // no lights
  } else if (layout.lights.dynamic) {
    j["lights"] = {{"mode", "dynamic"}, {"max_lights", layout.lights.maxLights}};
  } else {
    ordered_json types = ordered_json::array();
    for (LightType t : layout.lights.staticTypes) types.push_back(lightTypeName(t));
    j["lights"] = {{"mode", "static"}, {"types", types}};
  }
  ordered_json stageList = ordered_json::array();
  for (Stage stage : layout.stages()) {
    const StageInfo& info = stageInfo(stage);
    ordered_json s = {{"stage", info.name}, {"entry_point", layout.entryPoint(stage)}};
    if (stage == Stage::Compute) s["local_size"] = {kPostLocalSize, kPostLocalSize, 1};
    const auto file = [&](const std::string& own) { return layout.fileName(own); };
    if (layout.targets.glsl) s["glsl"] = file(name + info.glslSource);
    if (layout.targets.hlsl) s["hlsl"] = file(name + info.hlslSource);
    if (layout.targets.glsl) s["spirv_glsl"] = file(name + info.glslSpirv);
    if (layout.targets.hlsl) s["spirv_hlsl"] = file(name + info.hlslSpirv);
    if (layout.targets.msl && info.mslSource) s["msl"] = file(name + info.mslSource);
    for (Language l : {Language::Glsl410, Language::Glsl330, Language::Essl300})
      if (layout.targets[l]) s[languageInfo(l).target] = file(sourceFileName(name, l, stage));
    stageList.push_back(s);
  }
  j["stages"] = stageList;
  if (layout.sprites) j["sprites"] = {{"primitive", "points"}, {"size", layout.spriteSize}};
  if (layout.tessellation.enabled) {
    const TessellationConfig& t = layout.tessellation;
    ordered_json tj = {{"patch", "triangles"}, {"control_points", 3}, {"partitioning", "integer"}};
    if (t.lod)
      tj["lod"] = {{"near", t.near}, {"far", t.far}, {"max", t.maxFactor}, {"min", t.minFactor}};
    else
      tj["factor"] = t.factor;
    tj["displaced"] = t.displaced;
    j["tessellation"] = tj;
  }
  if (layout.renderState) {
    const RenderState& r = *layout.renderState;
    ordered_json rj = {{"blend", blendModeName(r.blend)}};
    if (r.blend == BlendMode::Blend) rj["premultiplied"] = r.premultiplied;
    if (r.blend == BlendMode::Masked) rj["alpha_cutoff"] = r.alphaCutoff;
    if (r.blends()) {  // the attachment's equations, op add: result = src * source + dst * destination
      const BlendEquation c = r.color(), a = r.alpha();
      rj["color_blend"] = {{"src", blendFactorName(c.src)}, {"dst", blendFactorName(c.dst)}, {"op", "add"}};
      rj["alpha_blend"] = {{"src", blendFactorName(a.src)}, {"dst", blendFactorName(a.dst)}, {"op", "add"}};
    }
    rj["cull"] = cullModeName(r.cull);
    rj["front_face"] = "counter_clockwise";
    rj["double_sided"] = r.doubleSided;
    rj["depth_test"] = r.depthTest;
    rj["depth_compare"] = "less";
    rj["depth_write"] = r.depthWrite;
    j["render_state"] = rj;
  }
  ordered_json vertexInputs = ordered_json::array();
  for (const VertexInput& v : layout.vertexInputs) {
    ordered_json vj = {{"name", v.name}, {"location", v.location}, {"type", typeName(v.type)}};
    if (!v.semantic.empty()) vj["semantic"] = v.semantic;
    vertexInputs.push_back(vj);
  }
  // The msl_* fields are written only for the msl target, so no other layout changes a byte.
  const bool msl = layout.targets.msl;
  if (msl && !layout.postProcess) j["msl_vertex_buffer"] = layout.mslVertexBuffer;
  j["vertex_inputs"] = vertexInputs;
  ordered_json varyings = ordered_json::array();
  for (int i = 0; i < kVaryingCount; ++i)
    if (layout.varyings[i]) {
      ordered_json v = {{"name", varyingName(i)}, {"location", i}, {"type", varyingType(i)}};
      v["stage"] = isVertexVarying(i) ? "vertex" : "geometry";  // the stage that writes it
      if (i == kFaceNormalVarying) v["interpolation"] = "flat";
      varyings.push_back(v);
    }
  j["varyings"] = varyings;
  if (layout.geometry) {  // what the vertex stage writes for the geometry stage
    ordered_json inputs = ordered_json::array();
    for (int i = 0; i < kVaryingCount; ++i)
      if (layout.surfaceWrites(i))
        inputs.push_back({{"name", varyingName(i)}, {"location", i}, {"type", varyingType(i)}});
    j["geometry_inputs"] = inputs;
  }
  ordered_json blocks = ordered_json::array();
  for (const UniformBlock& b : layout.blocks) {
    ordered_json members = ordered_json::array();
    for (const BlockMember& m : b.members) {
      ordered_json mj = {{"name", m.name},
                         {"symbol", m.symbol},
                         {"type", typeName(m.type)},
                         {"offset", m.offset},
                         {"size", m.size}};
      if (isMatrix(m.type)) mj["matrix_layout"] = m.rowMajor ? "row_major" : "column_major";
      if (m.arraySize) {
        mj["array_size"] = m.arraySize;
        mj["array_stride"] = m.arrayStride;
      }
      members.push_back(mj);
    }
    ordered_json bj = {{"name", b.name},
                       {"set", b.set},
                       {"binding", b.binding},
                       {"hlsl_register", "b" + std::to_string(b.hlslRegister)}};
    if (msl) bj["msl_buffer"] = b.mslBuffer;
    if (layout.targets.anyGl()) bj["gl_binding"] = b.glBinding;  // only with an OpenGL target
    bj["size"] = b.size;
    bj["stages"] = stages(b.vertex, b.fragment, b.compute, b.tessControl, b.tessEvaluation, b.geometry);
    bj["members"] = members;
    blocks.push_back(bj);
  }
  j["uniform_blocks"] = blocks;
  if (layout.postProcess) {
    ordered_json images = ordered_json::array();
    for (const StorageImage& s : layout.storageImages) {
      ordered_json ij = {{"name", s.name},
                         {"symbol", s.symbol},
                         {"set", s.set},
                         {"binding", s.binding},
                         {"hlsl_register", "u" + std::to_string(s.hlslRegister)}};
      if (msl) ij["msl_texture"] = s.mslTexture;
      ij["format"] = "rgba8";
      ij["access"] = s.write ? "write" : "read";
      ij["stages"] = stages(false, false, true);
      images.push_back(ij);
    }
    j["storage_images"] = images;
  }
  ordered_json textures = ordered_json::array(), samplers = ordered_json::array();
  for (const TextureBinding& t : layout.textures) {
    ordered_json tj = {{"name", t.name},
                       {"symbol", t.symbol},
                       {"set", t.set},
                       {"binding", t.textureBinding},
                       {"hlsl_register", "t" + std::to_string(t.hlslRegister)}};
    if (msl) tj["msl_texture"] = t.mslTexture;
    if (layout.targets.anyGl()) tj["gl_unit"] = t.glUnit;
    tj["stages"] = stages(false, t.fragment, false, false, t.tessEvaluation);
    if (!t.defaultPath.empty()) tj["default"] = t.defaultPath;
    // The sampling fields beyond formats-v1's are written only when they differ from its defaults,
    // so a layout without them keeps its bytes (docs/formats.md, "Texture sampling").
    const TextureSampling& ts = t.sampling;
    if (ts.colorSpace != ColorSpace::Linear) tj["color_space"] = colorSpaceName(ts.colorSpace);
    textures.push_back(tj);
    ordered_json sampler = {
        {"name", t.name + "_sampler"}, {"symbol", t.samplerSymbol},
        {"texture", t.name},           {"set", t.set},
        {"binding", t.samplerBinding}, {"hlsl_register", "s" + std::to_string(t.samplerHlslRegister)}};
    if (msl) sampler["msl_sampler"] = t.mslSampler;
    sampler["stages"] = stages(false, t.fragment, false, false, t.tessEvaluation);
    sampler["filter"] = textureFilterName(ts.filter);
    if (ts.wrapU == ts.wrapV)
      sampler["address_mode"] = textureWrapName(ts.wrapU);
    else
      sampler["address_mode"] = {textureWrapName(ts.wrapU), textureWrapName(ts.wrapV)};
    if (ts.mipmaps) sampler["mipmaps"] = true;
    samplers.push_back(sampler);
  }
  j["textures"] = textures;
  j["samplers"] = samplers;
  if (layout.targets.essl300 && layout.readsFragCoord)  // GLSL ES flips frag_coord with it
    j["gl_uniforms"] = ordered_json::array({{{"name", "fenyxViewportHeight"},
                                             {"type", "float"},
                                             {"value", "viewport_height"},
                                             {"stages", stages(false, true)}}});
  return j.dump(2) + "\n";
}

}  // namespace fenyx
