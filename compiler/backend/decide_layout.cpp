#include "backend/decide_layout.h"

#include "ir/op_table.h"

namespace fenyx {

namespace {

uint32_t typeSize(Type type) {
  return uint32_t(memberBytes(type));
}

uint32_t alignUp(uint32_t v, uint32_t a) {
  return (v + a - 1) / a * a;
}

// Appends members one after another, each on a 16-byte boundary.
class BlockBuilder {
 public:
  explicit BlockBuilder(UniformBlock& b) : block_(b) {}
  void add(const std::string& name, const std::string& symbol, Type type, uint32_t arraySize = 0) {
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
      if (ir::opInfo(inst.op).reads == ir::Reads::Frame) displacementReadsFrame = true;
      if (inst.op == ir::Op::Uv) layout.tessellation.displacementReadsUv = true;
    }
  // The frame values only some materials read, each a member only where one of them does.
  bool readsViewportSize = false, readsCameraForward = false, readsTime = false;
  bool readsWorldInverse = false, readsView = false, readsViewInverse = false;  // transform's steps
  for (const ir::Module* module : {&m, displacement})
    if (module)
      for (const ir::Inst& inst : module->insts) {
        readsViewportSize |= inst.op == ir::Op::ViewportSize;
        readsCameraForward |= inst.op == ir::Op::CameraForward;
        readsTime |= inst.op == ir::Op::Time;
        readsWorldInverse |= inst.op == ir::Op::FrameWorldInverse;
        readsView |= inst.op == ir::Op::FrameView;
        readsViewInverse |= inst.op == ir::Op::FrameViewInverse;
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
  if (!m.postProcess) layout.vertexInputs = meshVertexInputs(layout);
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
      mb.add(m.parameters[i].name, parameterSymbol(m.parameters[i].name), m.parameters[i].type);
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
  fb.add("world", "world", Type::Float4x4);
  fb.add("worldViewProjection", "worldViewProjection", Type::Float4x4);
  fb.add("normalMatrix", "normalMatrix", Type::Float4x4);
  fb.add("eyePosition", "eyePosition", Type::Float3);
  fb.add("ambientLight", "ambientLight", Type::Float4);
  if (tessellation.enabled || layout.sprites) fb.add("viewProjection", "viewProjection", Type::Float4x4);
  if (layout.sprites) {  // the camera's axes in world space, for squares that face it
    fb.add("cameraRight", "cameraRight", Type::Float3);
    fb.add("cameraUp", "cameraUp", Type::Float3);
    frame.geometry = true;
  }
  if (readsViewportSize) fb.add("viewportSize", "viewportSize", Type::Float2);
  if (readsCameraForward) fb.add("cameraForward", "cameraForward", Type::Float3);
  if (readsTime) fb.add("time", "time", Type::Float);
  if (readsWorldInverse) fb.add("worldInverse", "worldInverse", Type::Float4x4);
  if (readsView) fb.add("view", "view", Type::Float4x4);
  if (readsViewInverse) fb.add("viewInverse", "viewInverse", Type::Float4x4);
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
    b.add("lightCount", "lightCount", Type::Uint);
    for (const char* member : {"lightPosition", "lightDirection", "lightDiffuse", "lightSpecular",
                               "lightAttenuation", "lightParams"})
      b.add(member, member, Type::Float4, count);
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
      // Registers are the bindings (glslang's default HLSL mapping): no attribute needed.
      t.hlslRegister = t.textureBinding;
      t.samplerHlslRegister = t.samplerBinding;
      t.glUnit = textureIndex;  // OpenGL numbers texture units on their own
      t.parameter = uint32_t(i);
      t.defaultPath = p.textureDefaultAsWritten;  // relative to the graph: the same from any directory
      t.sampling = p.sampling;
      t.fragment = parameterUsed[i];
      t.tessEvaluation = displacementUses[i];
      layout.textures.push_back(t);
      ++textureIndex;
      continue;
    }
    mb.add(p.name, parameterSymbol(p.name), p.type);
    material.fragment |= parameterUsed[i];
    material.tessEvaluation |= displacementUses[i];
  }
  if (!material.members.empty()) layout.blocks.push_back(material);
  for (UniformBlock& b : layout.blocks) b.glBinding = b.binding;  // OpenGL's block binding points
  for (const ir::Inst& inst : m.insts) layout.readsFragCoord |= inst.op == ir::Op::FragCoord;
  return layout;
}

}  // namespace fenyx
