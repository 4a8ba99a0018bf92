// The binding layout of a compiled material or post-process: every resource its shaders declare.
// The compiler decides it (compiler/backend/decide_layout.h: decideLayout); layoutJson writes it as
// NAME.layout.json and readLayoutJson (layout/read_json.h) reads that file back, so every part of
// fenyx that needs a layout takes this one type. Every member starts on a 16-byte boundary, where
// std140 and HLSL cbuffer packing agree.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "base/language.h"
#include "base/lights.h"
#include "base/stage.h"
#include "base/texture_sampling.h"
#include "base/types.h"
#include "layout/render_state.h"

namespace fenyx {

struct BlockMember {
  std::string name;         // what an engine or a scene calls it (a parameter's name)
  std::string symbol;       // the identifier in the generated code
  Type type = Type::Float;  // Float..Float4, Float3x3, Float4x4 or Uint
  // A matrix: row r at offset + 16 * r (fenyx writes every matrix so); else column c at 16 * c, the
  // default of GLSL and HLSL, which a layout written by hand may ask for.
  bool rowMajor = true;
  uint32_t offset = 0;
  uint32_t size = 0;
  uint32_t arraySize = 0;  // 0: not an array
  uint32_t arrayStride = 0;
};

struct UniformBlock {
  std::string name;
  uint32_t set = 0;
  uint32_t binding = 0;
  uint32_t hlslRegister = 0;  // b<N>
  uint32_t mslBuffer = 0;     // [[buffer(N)]] (docs/formats.md, "Metal (MSL)")
  uint32_t glBinding = 0;     // the OpenGL uniform block binding point (the binding: 0, 1, 2)
  uint32_t size = 0;
  std::vector<BlockMember> members;
  bool vertex = false, fragment = false;             // the stages that declare it
  bool compute = false;                              // post-process graphs
  bool tessControl = false, tessEvaluation = false;  // displaced materials
  bool geometry = false;                             // sprite materials
};

// A post-process's images: the rendered image it reads and the one it writes (rgba8 storage images).
struct StorageImage {
  std::string name, symbol;
  uint32_t set = 0, binding = 0;
  uint32_t hlslRegister = 0;  // u<N>
  bool write = false;         // false: read only ("source"); true: "target", the result
  bool compute = true;        // the compute stage declares it (its "stages")
  uint32_t mslTexture = 0;    // [[texture(N)]]
};

// The compute stage's workgroup: 8 x 8 pixels.
inline constexpr uint32_t kPostLocalSize = 8;

struct TextureBinding {
  std::string name;  // the parameter's name
  std::string symbol, samplerSymbol;
  uint32_t set = 0, textureBinding = 0, samplerBinding = 0;
  uint32_t hlslRegister = 0;                // t<N>
  uint32_t samplerHlslRegister = 0;         // s<N>
  uint32_t mslTexture = 0, mslSampler = 0;  // [[texture(N)]], [[sampler(N)]]
  uint32_t glUnit = 0;                      // the OpenGL texture unit: the texture's index in the list
  uint32_t parameter = 0;  // index into Module::parameters (the compiler's; not in layout.json)
  std::string defaultPath;
  bool fragment = false;
  bool tessEvaluation = false;  // the displacement samples it
  TextureSampling sampling;     // the sampler's state and the texture's colour space
};

// A displaced material's tessellation (graph_document.h: TessellationDoc).
struct TessellationConfig {
  bool enabled = false;
  bool lod = false;
  double factor = 1;
  double near = 1, far = 10, maxFactor = 16, minFactor = 1;
  bool displaced = false;            // a displacement graph moves the surface (else: tessellation only)
  bool displacementReadsUv = false;  // the compiler's; not in layout.json
};

struct LightConfig {
  bool dynamic = true;
  uint32_t maxLights = kDefaultMaxLights;  // dynamic
  std::vector<LightType> staticTypes;      // static: the scene's light types, in order
  uint32_t arraySize() const { return dynamic ? maxLights : uint32_t(staticTypes.size()); }
};

// Varying locations (the compiler's ir::Varying, checked equal in compiler/backend/decide_layout.h).
inline constexpr int kWorldPositionVarying = 0, kWorldNormalVarying = 1, kUvVarying = 2,
                     kFaceNormalVarying = 3, kBarycentricVarying = 4, kWorldTangentVarying = 5,
                     kColorVarying = 6, kUv1Varying = 7, kVaryingCount = 8;

// Whether the vertex stage writes a varying from a mesh attribute (and tessellation interpolates it and
// a geometry stage passes it on), rather than a geometry stage computing it per triangle.
constexpr bool isVertexVarying(int varying) {
  return varying != kFaceNormalVarying && varying != kBarycentricVarying;
}

// One attribute the vertex stage reads: a field of the mesh's vertex (meshAttributes(): position,
// normal, uv, tangent, color, uv1) at a location. fenyx's own layouts list meshVertexInputs() (below);
// one written by hand may list any of them, in any order, at any locations.
struct VertexInput {
  std::string name;
  uint32_t location = 0;
  Type type = Type::Float3;
  std::string semantic;  // HLSL; "" when the layout gives none
};

// The languages a compile writes (`fenyx compile --target`): each one's sources (and SPIR-V for
// the Vulkan languages), and the layout's stages list the files of those only. msl: Metal source
// converted by SPIRV-Cross from the GLSL path's SPIR-V (compiler/spirv/msl.h), and the layout's
// msl_* indices; it is no printed language, so it has no Language of its own.
// The fields are in the order of the API's fenyx::Targets (include/fenyx/compiler.h); set them by
// name (`{.glsl = false, .essl300 = true}`), never by position.
struct LanguageTargets {
  bool glsl = true, hlsl = true;
  bool msl = false;
  bool glsl410 = false, glsl330 = false, essl300 = false;  // OpenGL and OpenGL ES sources

  bool& operator[](Language l) {
    bool* slots[kLanguageCount] = {&glsl, &hlsl, &glsl410, &glsl330, &essl300};
    return *slots[int(l)];
  }
  bool operator[](Language l) const {
    const bool chosen[kLanguageCount] = {glsl, hlsl, glsl410, glsl330, essl300};
    return chosen[int(l)];
  }
  bool any() const { return glsl || hlsl || glsl410 || glsl330 || essl300 || msl; }
  // Whether an OpenGL or OpenGL ES dialect is chosen (the layout's gl_ fields).
  bool anyGl() const { return glsl410 || glsl330 || essl300; }
};

// The Metal buffer index of the engine's vertex buffer (the MTLVertexDescriptor's layout that
// feeds [[stage_in]]): far above the uniform blocks' 0-2, so the two can never collide.
inline constexpr uint32_t kMslVertexBuffer = 30;

struct Layout {
  std::string material;
  LanguageTargets targets;  // the compiler's; written as the stages' file names
  // Each stage's entry point: kEntryPoint unless a layout written by hand names another.
  std::string entryPoints[kStageCount] = {kEntryPoint, kEntryPoint, kEntryPoint,
                                          kEntryPoint, kEntryPoint, kEntryPoint};
  const std::string& entryPoint(Stage s) const { return entryPoints[size_t(s)]; }
  std::vector<VertexInput> vertexInputs;        // none for a post-process
  uint32_t mslVertexBuffer = kMslVertexBuffer;  // the msl target's [[stage_in]] buffer
  LightConfig lights;
  std::vector<UniformBlock> blocks;  // frame, lights, material (those that exist)
  // The varyings the fragment stage reads, by location: world position, world normal, uv (written
  // by the vertex stage), face normal and barycentric coordinates (by the geometry stage).
  bool varyings[kVaryingCount] = {};  // by location
  // A geometry stage runs between vertex and fragment when the material reads a per-triangle value.
  bool geometry = false;
  // What the stage before the geometry or fragment stage (vertex, or tessellation evaluation)
  // writes: what the next stage reads, so no output goes unconsumed. The geometry stage needs world
  // positions and normals for the face normal.
  bool surfaceWrites(int varying) const;
  // What the vertex stage writes: surfaceWrites, or with tessellation what the evaluation stage
  // reads to interpolate and displace the patch: positions always, normals for the displacement
  // or the fragment stage, uvs for either.
  bool vertexWrites(int varying) const;
  // The stages in pipeline order.
  std::vector<Stage> stages() const;
  std::vector<TextureBinding> textures;
  TessellationConfig tessellation;  // tessellation control and evaluation stages after the vertex stage
  // A sprite material: the geometry stage expands each point of a points mesh into a square of
  // spriteSize world units facing the camera.
  bool sprites = false;
  double spriteSize = 0;
  // The material's blending, culling and depth state; absent (not in layout.json): the defaults.
  std::optional<RenderState> renderState;
  RenderState state() const { return renderState.value_or(RenderState{}); }
  // The fragment stage reads frag_coord: GLSL ES needs the render target's height to flip it
  // (the layout's gl_uniforms when essl300 is a target).
  bool readsFragCoord = false;
  // A post-process graph: one compute stage, no varyings, no frame or light blocks.
  bool postProcess = false;
  std::vector<StorageImage> storageImages;
  // Its workgroup: kPostLocalSize x kPostLocalSize x 1 in what fenyx writes, each at least 1.
  uint32_t localSize[3] = {kPostLocalSize, kPostLocalSize, 1};

  // A variant of a material with static parameters (docs/formats.md, "Static switches and
  // variants"): its key and each static parameter's value ("static" in layout.json; none without).
  struct StaticValue {
    std::string name, value;
    bool isBool = false;  // written as true or false, an enum's value as its name
  };
  std::string variantKey;
  std::vector<StaticValue> staticValues;
  // The stage files this variant shares with an earlier variant whose module is the same bytes: by
  // the name the file would have had, the name of the one written (the stages list that one).
  std::map<std::string, std::string> sharedFiles;
  std::string fileName(const std::string& own) const;

  const UniformBlock* block(const std::string& name) const;
};

// Names of the fixed blocks.
inline constexpr const char* kFrameBlock = "FenyxFrame";
inline constexpr const char* kLightsBlock = "FenyxLights";
inline constexpr const char* kMaterialBlock = "FenyxMaterial";

// Every attribute a mesh supplies, at the location fenyx gives it: position (0, float3), normal (1,
// float3), uv (2, float2), tangent (3, float4), color (4, float4), uv1 (5, float2).
const std::vector<VertexInput>& meshAttributes();

// A material's vertex inputs as fenyx writes them (a post-process has none): position, normal and uv
// always, as every material had them before the others existed; tangent, color and uv1 where the
// layout's varyings say the material reads them.
std::vector<VertexInput> meshVertexInputs(const Layout& layout);

// The varying a vertex attribute feeds; -1 for position.
int varyingOfAttribute(const std::string& attribute);

// The name and type of a varying location in layout.json.
const char* varyingName(int varying);
const char* varyingType(int varying);

// NAME.layout.json (formats-v1 section 3); `name` is what the stage files are called after.
std::string layoutJson(const Layout& layout, const std::string& name);

}  // namespace fenyx
