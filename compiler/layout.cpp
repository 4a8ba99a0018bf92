#include "layout.h"

#include <nlohmann/json.hpp>

#include "op_table.h"

namespace fenyx {

namespace {

uint32_t typeSize(const std::string& type) {
  if (type == "float" || type == "uint") return 4;
  if (type == "float2") return 8;
  if (type == "float3") return 12;
  if (type == "float4") return 16;
  return 64;  // float4x4
}

uint32_t alignUp(uint32_t v, uint32_t a) {
  return (v + a - 1) / a * a;
}

// Appends members one after another, each on a 16-byte boundary.
class BlockBuilder {
 public:
  explicit BlockBuilder(UniformBlock& b) : block_(b) {}
  void add(const std::string& name, const std::string& symbol, const std::string& type,
           uint32_t arraySize = 0) {
    BlockMember m;
    m.name = name;
    m.symbol = symbol;
    m.type = type;
    m.offset = next_;
    m.arraySize = arraySize;
    if (arraySize) {
      m.arrayStride = alignUp(typeSize(type), 16);
      m.size = m.arrayStride * arraySize;
    } else {
      m.size = typeSize(type);
    }
    next_ = alignUp(m.offset + m.size, 16);
    block_.members.push_back(m);
    block_.size = next_;
  }

 private:
  UniformBlock& block_;
  uint32_t next_ = 0;
};

}  // namespace

const UniformBlock* Layout::block(const std::string& name) const {
  for (const UniformBlock& b : blocks)
    if (b.name == name) return &b;
  return nullptr;
}

const StageInfo& stageInfo(Stage stage) {
  static const StageInfo kInfo[] = {
      {"vertex", ".vert.glsl", ".vs.hlsl", ".glsl.vert.spv", ".hlsl.vert.spv"},
      {"fragment", ".frag.glsl", ".ps.hlsl", ".glsl.frag.spv", ".hlsl.frag.spv"},
      {"geometry", ".geom.glsl", ".gs.hlsl", ".glsl.geom.spv", ".hlsl.geom.spv"},
      {"compute", ".comp.glsl", ".cs.hlsl", ".glsl.comp.spv", ".hlsl.comp.spv"},
      {"tessellation_control", ".tesc.glsl", ".hs.hlsl", ".glsl.tesc.spv", ".hlsl.tesc.spv"},
      {"tessellation_evaluation", ".tese.glsl", ".ds.hlsl", ".glsl.tese.spv", ".hlsl.tese.spv"},
  };
  return kInfo[size_t(stage)];
}

std::vector<Stage> Layout::stages() const {
  if (postProcess) return {Stage::Compute};
  std::vector<Stage> s{Stage::Vertex};
  if (tessellation.enabled) s.insert(s.end(), {Stage::TessControl, Stage::TessEvaluation});
  if (geometry) s.push_back(Stage::Geometry);
  s.push_back(Stage::Fragment);
  return s;
}

bool Layout::vertexWrites(int varying) const {
  if (tessellation.enabled) {
    if (varying == kWorldPositionVarying) return true;
    if (varying == kWorldNormalVarying) return tessellation.displaced || surfaceWrites(varying);
    if (varying == kUvVarying) return tessellation.displacementReadsUv || surfaceWrites(varying);
    return false;
  }
  return surfaceWrites(varying);
}

bool Layout::surfaceWrites(int varying) const {
  if (varying > kUvVarying) return false;
  if (sprites) return varying == kWorldPositionVarying;  // the point; the geometry stage makes the rest
  const bool forFaceNormal = varying == kWorldPositionVarying || varying == kWorldNormalVarying;
  return varyings[varying] || (forFaceNormal && varyings[kFaceNormalVarying]);
}

std::string parameterSymbol(const std::string& name) {
  return "p_" + name;
}

LightFieldSlot lightFieldSlot(uint32_t field) {
  const LightFieldInfo& info = lightFields()[field];
  return {info.member, info.swizzle};
}

Layout decideLayout(const ir::Module& m, const LightConfig& lights, const ir::Module* displacement,
                    const TessellationConfig& tessellation, double spriteSize) {
  Layout layout;
  layout.sprites = spriteSize > 0;
  layout.spriteSize = spriteSize;
  layout.geometry = layout.sprites;
  layout.material = m.name;
  layout.lights = lights;
  layout.tessellation = tessellation;
  layout.tessellation.displaced = displacement != nullptr;
  // What the displacement (evaluated in the tessellation evaluation stage) reads.
  std::vector<bool> displacementUses(m.parameters.size(), false);
  bool displacementReadsFrame = false;
  if (displacement)
    for (const ir::Inst& inst : displacement->insts) {
      if (inst.op == ir::Op::Parameter || inst.op == ir::Op::Texture) displacementUses[inst.index] = true;
      if (inst.op == ir::Op::EyePosition) displacementReadsFrame = true;
      if (inst.op == ir::Op::Uv) layout.tessellation.displacementReadsUv = true;
    }
  bool usesFrame = false, usesLights = false;
  std::vector<bool> parameterUsed(m.parameters.size(), false);
  for (const ir::Inst& inst : m.insts) {
    const ir::OpInfo& info = ir::opInfo(inst.op);
    switch (info.reads) {
      case ir::Reads::Frame:
        usesFrame = true;
        break;
      case ir::Reads::Lights:
        usesLights = true;
        break;
      case ir::Reads::Parameter:
        parameterUsed[inst.index] = true;
        break;
      case ir::Reads::Varying:
        layout.varyings[int(info.varying)] = true;
        layout.geometry |= ir::fromGeometryStage(info.varying);
        break;
      default:
        break;
    }
  }
  if (m.postProcess) {
    // set 0, bindings 0 and 1: the rendered image and the image written; binding 2: the parameters.
    layout.postProcess = true;
    layout.storageImages = {{"source", "sourceImage", 0, 0, 0, false},
                            {"target", "targetImage", 0, 1, 1, true}};
    UniformBlock material;
    material.name = kMaterialBlock;
    material.binding = 2;
    material.hlslRegister = 2;
    BlockBuilder mb(material);
    for (size_t i = 0; i < m.parameters.size(); ++i) {
      mb.add(m.parameters[i].name, parameterSymbol(m.parameters[i].name),
             std::string(typeName(m.parameters[i].type)));
      material.compute |= parameterUsed[i];
    }
    if (!material.members.empty()) layout.blocks.push_back(material);
    return layout;
  }
  // set 0, binding 0: per-draw transforms and scene values (vertex; fragment where it reads them).
  UniformBlock frame;
  frame.name = kFrameBlock;
  frame.binding = 0;
  frame.hlslRegister = 0;
  frame.vertex = true;
  frame.fragment = usesFrame;
  // Tessellated: the control stage reads eyePosition (LOD), the evaluation stage projects the
  // displaced points with viewProjection (world space to clip space).
  frame.tessControl = tessellation.enabled && tessellation.lod;
  frame.tessEvaluation = tessellation.enabled;
  (void)displacementReadsFrame;
  BlockBuilder fb(frame);
  fb.add("world", "world", "float4x4");
  fb.add("worldViewProjection", "worldViewProjection", "float4x4");
  fb.add("normalMatrix", "normalMatrix", "float4x4");
  fb.add("eyePosition", "eyePosition", "float3");
  fb.add("ambientLight", "ambientLight", "float4");
  if (tessellation.enabled || layout.sprites) fb.add("viewProjection", "viewProjection", "float4x4");
  if (layout.sprites) {  // the camera's axes in world space, for squares that face it
    fb.add("cameraRight", "cameraRight", "float3");
    fb.add("cameraUp", "cameraUp", "float3");
    frame.geometry = true;
  }
  layout.blocks.push_back(frame);
  // binding 1: the lights, as parallel float4 arrays (one stride for every field in both languages).
  const uint32_t count = lights.arraySize();
  if (count > 0 && usesLights) {
    UniformBlock lb;
    lb.name = kLightsBlock;
    lb.binding = 1;
    lb.hlslRegister = 1;
    lb.fragment = true;
    BlockBuilder b(lb);
    b.add("lightCount", "lightCount", "uint");
    for (const char* member : {"lightPosition", "lightDirection", "lightDiffuse", "lightSpecular",
                               "lightAttenuation", "lightParams"})
      b.add(member, member, "float4", count);
    layout.blocks.push_back(lb);
  }
  // binding 2: numeric parameters in document order; every parameter is listed even when the
  // optimizer removed its last use, so the interface does not change with the graph's insides.
  UniformBlock material;
  material.name = kMaterialBlock;
  material.binding = 2;
  material.hlslRegister = 2;
  BlockBuilder mb(material);
  uint32_t textureIndex = 0;
  for (size_t i = 0; i < m.parameters.size(); ++i) {
    const ir::Parameter& p = m.parameters[i];
    if (p.type == Type::Texture2D) {
      TextureBinding t;
      t.name = p.name;
      t.symbol = parameterSymbol(p.name);
      t.samplerSymbol = "s_" + p.name;  // its own prefix: no parameter symbol (p_...) can equal it
      t.textureBinding = 3 + 2 * textureIndex;
      t.samplerBinding = 4 + 2 * textureIndex;
      t.hlslRegister = textureIndex;
      t.parameter = uint32_t(i);
      t.defaultPath = p.textureDefaultAsWritten;  // relative to the graph: the same from any directory
      t.fragment = parameterUsed[i];
      t.tessEvaluation = displacementUses[i];
      layout.textures.push_back(t);
      ++textureIndex;
      continue;
    }
    mb.add(p.name, parameterSymbol(p.name), std::string(typeName(p.type)));
    material.fragment |= parameterUsed[i];
    material.tessEvaluation |= displacementUses[i];
  }
  if (!material.members.empty()) layout.blocks.push_back(material);
  return layout;
}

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
  if (layout.postProcess) {
    // no lights
  } else if (layout.lights.dynamic) {
    j["lights"] = {{"mode", "dynamic"}, {"max_lights", layout.lights.maxLights}};
  } else {
    ordered_json types = ordered_json::array();
    for (int t : layout.lights.staticTypes)
      types.push_back(t == 0 ? "directional" : t == 1 ? "point" : "spot");
    j["lights"] = {{"mode", "static"}, {"types", types}};
  }
  ordered_json stageList = ordered_json::array();
  for (Stage stage : layout.stages()) {
    const StageInfo& info = stageInfo(stage);
    ordered_json s = {{"stage", info.name}, {"entry_point", "main"}};
    if (stage == Stage::Compute) s["local_size"] = {kPostLocalSize, kPostLocalSize, 1};
    s["glsl"] = name + info.glslSource;
    s["hlsl"] = name + info.hlslSource;
    s["spirv_glsl"] = name + info.glslSpirv;
    s["spirv_hlsl"] = name + info.hlslSpirv;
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
  j["vertex_inputs"] =
      layout.postProcess
          ? ordered_json::array()
          : ordered_json::array(
                {{{"name", "position"}, {"location", 0}, {"type", "float3"}, {"semantic", "POSITION"}},
                 {{"name", "normal"}, {"location", 1}, {"type", "float3"}, {"semantic", "NORMAL"}},
                 {{"name", "uv"}, {"location", 2}, {"type", "float2"}, {"semantic", "TEXCOORD0"}}});
  ordered_json varyings = ordered_json::array();
  const char* varyingNames[] = {"worldPosition", "worldNormal", "uv", "faceNormal", "barycentric"};
  const char* varyingTypes[] = {"float3", "float3", "float2", "float3", "float3"};
  for (int i = 0; i < kVaryingCount; ++i)
    if (layout.varyings[i]) {
      ordered_json v = {{"name", varyingNames[i]}, {"location", i}, {"type", varyingTypes[i]}};
      v["stage"] = i >= kFaceNormalVarying ? "geometry" : "vertex";  // the stage that writes it
      if (i == kFaceNormalVarying) v["interpolation"] = "flat";
      varyings.push_back(v);
    }
  j["varyings"] = varyings;
  if (layout.geometry) {  // what the vertex stage writes for the geometry stage
    ordered_json inputs = ordered_json::array();
    for (int i = 0; i <= kUvVarying; ++i)
      if (layout.surfaceWrites(i))
        inputs.push_back({{"name", varyingNames[i]}, {"location", i}, {"type", varyingTypes[i]}});
    j["geometry_inputs"] = inputs;
  }
  ordered_json blocks = ordered_json::array();
  for (const UniformBlock& b : layout.blocks) {
    ordered_json members = ordered_json::array();
    for (const BlockMember& m : b.members) {
      ordered_json mj = {
          {"name", m.name}, {"symbol", m.symbol}, {"type", m.type}, {"offset", m.offset}, {"size", m.size}};
      if (m.type == "float4x4") mj["matrix_layout"] = "row_major";
      if (m.arraySize) {
        mj["array_size"] = m.arraySize;
        mj["array_stride"] = m.arrayStride;
      }
      members.push_back(mj);
    }
    blocks.push_back(
        {{"name", b.name},
         {"set", b.set},
         {"binding", b.binding},
         {"hlsl_register", "b" + std::to_string(b.hlslRegister)},
         {"size", b.size},
         {"stages", stages(b.vertex, b.fragment, b.compute, b.tessControl, b.tessEvaluation, b.geometry)},
         {"members", members}});
  }
  j["uniform_blocks"] = blocks;
  if (layout.postProcess) {
    ordered_json images = ordered_json::array();
    for (const StorageImage& s : layout.storageImages)
      images.push_back({{"name", s.name},
                        {"symbol", s.symbol},
                        {"set", s.set},
                        {"binding", s.binding},
                        {"hlsl_register", "u" + std::to_string(s.hlslRegister)},
                        {"format", "rgba8"},
                        {"access", s.write ? "write" : "read"},
                        {"stages", stages(false, false, true)}});
    j["storage_images"] = images;
  }
  ordered_json textures = ordered_json::array(), samplers = ordered_json::array();
  for (const TextureBinding& t : layout.textures) {
    ordered_json tj = {{"name", t.name},
                       {"symbol", t.symbol},
                       {"set", t.set},
                       {"binding", t.textureBinding},
                       {"hlsl_register", "t" + std::to_string(t.hlslRegister)},
                       {"stages", stages(false, t.fragment, false, false, t.tessEvaluation)}};
    if (!t.defaultPath.empty()) tj["default"] = t.defaultPath;
    textures.push_back(tj);
    samplers.push_back({{"name", t.name + "_sampler"},
                        {"symbol", t.samplerSymbol},
                        {"texture", t.name},
                        {"set", t.set},
                        {"binding", t.samplerBinding},
                        {"hlsl_register", "s" + std::to_string(t.hlslRegister)},
                        {"stages", stages(false, t.fragment, false, false, t.tessEvaluation)},
                        {"filter", "linear"},
                        {"address_mode", "repeat"}});
  }
  j["textures"] = textures;
  j["samplers"] = samplers;
  return j.dump(2) + "\n";
}

}  // namespace fenyx
