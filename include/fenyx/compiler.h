// fenyx/compiler.h: the fenyx material compiler as a C++ library.
//
// Load a material graph (formats-v1 section 1) from a file or a string, compile it with options
// (targets, lights, optimization) and get the GLSL and HLSL sources, the SPIR-V words of every
// stage, the binding layout (parsed, and as the NAME.layout.json text) and the diagnostics: the
// same bytes `fenyx compile` writes.
//
//   #include <fenyx/compiler.h>
//
//   fenyx::api::CompileResult r = fenyx::api::compileFile("materials/red.json");
//   if (!r.ok()) { std::fputs(r.formattedDiagnostics().c_str(), stderr); return 1; }
//   const fenyx::api::CompiledMaterial& m = *r.material;
//   upload(m.glsl.vertex.spirv, m.glsl.fragment.spirv);          // std::vector<uint32_t>
//   const fenyx::api::UniformBlock* b = m.layout.block("FenyxMaterial");
//   uint32_t offset = b->member("diffuseColor")->offset;          // where to write the value
//
// Link `fenyx::compiler` (CMake: find_package(fenyx CONFIG REQUIRED)) or use pkg-config `fenyx`.
// docs/embedding.md is the guide; this header is the reference.
//
// Rules of the API
// - Errors are values. A wrong input (a missing file, malformed JSON, a type error, a cycle...) is
//   reported as Status::InputError with one Diagnostic per problem, in document order; a compiler
//   bug (glslang rejecting generated code) or an exhausted resource as Status::InternalError. No
//   function of this header throws: every one is noexcept and catches what the implementation
//   might throw.
// - Thread safety: every function may be called from any number of threads at once. A Graph is
//   immutable; one Graph may be compiled concurrently from several threads, with the same or
//   different options. Results are plain values owned by the caller.
// - Determinism: the same graph and options give byte-identical sources, SPIR-V and layout text.
// - The headers need C++17; the libraries are built with C++20.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fenyx/version.h"

namespace fenyx::api {

// ---------------------------------------------------------------------------------------------
// Diagnostics

enum class Severity { Error, Warning };

struct Diagnostic {
  Severity severity = Severity::Error;
  std::string file;     // the document, as the caller named it ("<string>" by default for text)
  std::string pointer;  // RFC 6901 JSON pointer into it ("" = the whole document)
  std::string message;  // lower case, no trailing period
  // An error inside an imported node definition: file and pointer are the use's (or the import's),
  // trace the steps to the error's own place, "in node 'n' (op lib.x): lib/x.json: /nodes/m";
  // "" for every other diagnostic. formatDiagnostic prints it before the severity.
  std::string trace;
};

// "FILE: /json/pointer: error: message" (formats-v1 section 5; the pointer "" prints as "/").
std::string formatDiagnostic(const Diagnostic& d);
// One line per diagnostic, each ending in '\n'.
std::string formatDiagnostics(const std::vector<Diagnostic>& diagnostics);

// The values match the exit codes of the `fenyx` tool (formats-v1 section 4).
enum class Status { Ok = 0, InputError = 1, InternalError = 3 };

// ---------------------------------------------------------------------------------------------
// Loading

// Int..Bool4: docs/formats.md "Integer and boolean types" (a bool's default is 1 or 0); the
// matrices: "Matrices and spaces" (a default lists the columns one after another).
enum class ParameterType {
  Float,
  Float2,
  Float3,
  Float4,
  Texture2D,
  Int,
  Int2,
  Int3,
  Int4,
  Uint,
  Uint2,
  Uint3,
  Uint4,
  Bool,
  Bool2,
  Bool3,
  Bool4,
  Float3x3,
  Float4x4
};

// A texture parameter's sampler state and colour space (docs/formats.md, "Texture sampling").
enum class TextureFilter { Linear, Nearest };      // Vulkan VK_FILTER_*, D3D MIN_MAG_MIP_POINT/LINEAR
enum class TextureWrap { Repeat, Clamp, Mirror };  // REPEAT, CLAMP_TO_EDGE, MIRRORED_REPEAT
enum class ColorSpace { Linear, Srgb };            // Srgb: an _SRGB format view, decoded before filtering

// A material parameter as the graph declares it (a uniform member, or a texture and its sampler).
struct Parameter {
  std::string name;
  ParameterType type = ParameterType::Float;
  std::vector<double>
      defaultValue;            // numeric: one value per component (broadcast applied); matrices by column
  std::string defaultTexture;  // texture2d: the PNG path resolved against the graph's folder
};

// A loaded, checked material graph. Cheap to copy (it shares its immutable contents).
// A static parameter ("static": true; docs/formats.md, "Static switches and variants"): fixed at
// compile time, so not among parameters(); each value is a variant (CompileOptions::variant).
struct StaticParameter {
  std::string name;
  bool isBool = false;              // values "false", "true"; else an enum's value names
  std::vector<std::string> values;  // in order
  std::string defaultValue;
};

class Graph {
 public:
  const std::string& name() const;                   // the material's name: NAME of the output files
  const std::string& file() const;                   // as the caller named it
  const std::vector<Parameter>& parameters() const;  // in document order
  // In document order; none for a graph without static parameters. The variants are their product.
  const std::vector<StaticParameter>& staticParameters() const;

  struct Impl;  // internal
  explicit Graph(std::shared_ptr<const Impl> impl);
  const Impl& impl() const { return *impl_; }

 private:
  std::shared_ptr<const Impl> impl_;
};

struct LoadResult {
  Status status = Status::Ok;
  std::vector<Diagnostic> diagnostics;
  std::optional<Graph> graph;  // set exactly when status is Ok

  bool ok() const { return status == Status::Ok && graph.has_value(); }
  std::string formattedDiagnostics() const { return formatDiagnostics(diagnostics); }
};

// Where the files a graph names (texture defaults) may lie. By default a path must stay inside the
// graph file's folder tree, symlinks resolved (for parseGraph: the folder of `path`, the current
// directory for "<string>"); a path elsewhere is an error at its JSON pointer. Each folder here
// allows its tree too (`fenyx compile --allow-path DIR`).
struct LoadOptions {
  std::vector<std::string> allowedPaths;
  // Library folders, searched in order for an import ("imports": node definitions) that is not
  // found beside the document that lists it (`fenyx compile -L DIR`); their trees are allowed to
  // imports.
  std::vector<std::string> libraryPaths;
};

// Reads and checks a graph file (structure, references, types, cycles, per-light rules). A material
// instance file ("kind": "material_instance") loads as its base with the instance's values as the
// parameters' defaults; compiling it gives the base's files and CompiledMaterial::instance.
LoadResult loadGraph(const std::string& path) noexcept;
LoadResult loadGraph(const std::string& path, const LoadOptions& options) noexcept;

// The same from JSON text. `path` names the document in diagnostics, and its folder resolves
// relative texture paths (default: "<string>", i.e. the current directory); it is not opened.
LoadResult parseGraph(std::string_view json, const std::string& path = "<string>") noexcept;
LoadResult parseGraph(std::string_view json, const std::string& path, const LoadOptions& options) noexcept;

// ---------------------------------------------------------------------------------------------
// Options

enum class LightType { Directional = 0, Point = 1, Spot = 2 };

struct LightOptions {
  // Dynamic: the shaders loop over an array of up to maxLights lights of any type (lightCount
  // says how many are set). Static: they are specialized to exactly `staticTypes`, in that order.
  bool dynamic = true;
  uint32_t maxLights = 8;  // dynamic only: 1 to 64
  std::vector<LightType> staticTypes;

  static LightOptions Dynamic(uint32_t maxLights = 8) { return {true, maxLights, {}}; }
  static LightOptions Static(std::vector<LightType> types) { return {false, 0, std::move(types)}; }
};

struct Targets {
  bool glsl = true;  // GLSL 440 sources and their SPIR-V (glslang's GLSL front end)
  bool hlsl = true;  // HLSL sources and their SPIR-V (glslang's HLSL front end)
  // Metal Shading Language 2.1 converted by SPIRV-Cross from the GLSL path's SPIR-V (compiled for it
  // even without glsl); CompiledMaterial::msl. Needs CompileOptions::spirv (else an input error). A material
  // with a geometry or tessellation stage is an input error (docs/formats.md, "Metal (MSL)").
  bool msl = false;
  // OpenGL 4.1 core, OpenGL 3.3 core and OpenGL ES 3.0 / WebGL 2 sources (checked by glslang with
  // OpenGL's rules; no SPIR-V). docs/formats.md, "OpenGL and OpenGL ES".
  bool glsl410 = false, glsl330 = false, essl300 = false;
};

struct CompileOptions {
  Targets targets;       // at least one; a target left out has empty sources and SPIR-V
  LightOptions lights;   // default: dynamic, 8 lights (as `fenyx compile` without --scene)
  bool optimize = true;  // IR passes and spirv-opt (`--no-optimize` turns both off)
  bool spirv = true;     // false: sources and layout only (no glslang, much faster)
  // compileFile and compileString: LoadOptions::allowedPaths and libraryPaths for the graph they load.
  std::vector<std::string> allowedPaths;
  std::vector<std::string> libraryPaths;
  // The variant to build: a value for static parameters by name ("true"/"false" for a bool), the
  // others at their defaults. A name or value the graph does not have is an input error.
  std::vector<std::pair<std::string, std::string>> variant;
};

// ---------------------------------------------------------------------------------------------
// The binding layout (NAME.layout.json, formats-v1 section 3). The same for both targets.

// Int..Bool4 hold 32-bit values each (a bool as 1 or 0, as std140 and cbuffers store it).
enum class ValueType {
  Float,
  Float2,
  Float3,
  Float4,
  Float4x4,
  Uint,
  Int,
  Int2,
  Int3,
  Int4,
  Uint2,
  Uint3,
  Uint4,
  Bool,
  Bool2,
  Bool3,
  Bool4,
  Float3x3
};

struct BlockMember {
  std::string name;    // what an engine or a scene calls it (a parameter's name)
  std::string symbol;  // the identifier in the generated code
  ValueType type = ValueType::Float;
  std::string
      typeName;  // "float", "float2", "float3", "float4", "float4x4", "float3x3", "int3", "uint", "bool2"...
  uint32_t offset = 0;       // bytes from the start of the block
  uint32_t size = 0;         // bytes (arrays: arraySize * arrayStride)
  uint32_t arraySize = 0;    // 0: not an array
  uint32_t arrayStride = 0;  // arrays: bytes from one element to the next (16 for float4)
  bool rowMajor = false;     // float3x3, float4x4: true (row r, column c at offset + 16 r + 4 c)
};

struct UniformBlock {
  std::string name;  // FenyxFrame (binding 0), FenyxLights (1), FenyxMaterial (2)
  uint32_t set = 0;
  uint32_t binding = 0;
  std::string hlslRegister;               // "b0"...
  uint32_t mslBuffer = 0;                 // [[buffer(N)]]: the binding (docs/formats.md, "Metal (MSL)")
  uint32_t size = 0;                      // bytes; a multiple of 16
  bool vertex = false, fragment = false;  // the stages that declare it
  bool compute = false;                   // post-process graphs
  std::vector<BlockMember> members;       // in offset order

  const BlockMember* member(std::string_view name) const;  // nullptr when there is none
};

struct TextureBinding {
  std::string name;    // the parameter's name
  std::string symbol;  // the identifier in the generated code
  uint32_t set = 0;
  uint32_t binding = 0;      // the sampled image (a separate image and sampler, as in HLSL)
  std::string hlslRegister;  // "t3"...: the binding (docs/formats.md, "HLSL for D3D compilers")
  std::string samplerName;   // NAME_sampler
  uint32_t samplerBinding = 0;
  std::string samplerHlslRegister;          // "s4"...: the sampler's binding
  uint32_t mslTexture = 0, mslSampler = 0;  // [[texture(k)]], [[sampler(k)]]: the k-th texture
  bool fragment = false;                    // false when the optimizer removed every use
  std::string defaultPath;                  // the graph's default PNG as the layout gives it: relative to the
                                            // graph file (as written there), or ""
  std::string resolvedDefaultPath;          // compile results only: that path joined to the graph's
                                            // folder, so it opens from the current directory
  // The sampler an engine creates for it and how its texels are read (docs/formats.md, "Texture
  // sampling"); the defaults are formats-v1's: linear, repeat, no mipmaps, linear colour space.
  TextureFilter filter = TextureFilter::Linear;
  bool mipmaps = false;  // generate the full chain at upload and filter trilinearly
  TextureWrap wrapU = TextureWrap::Repeat, wrapV = TextureWrap::Repeat;
  ColorSpace colorSpace = ColorSpace::Linear;  // srgb: sample through an sRGB format (decoded to linear)
};

struct VertexInput {
  std::string name;  // position, normal, uv; tangent, color, uv1 where the material reads them
  uint32_t location = 0;
  ValueType type = ValueType::Float3;
  std::string semantic;  // HLSL: POSITION, NORMAL, TEXCOORD0
};

// How the material's fragments are blended and culled, and its depth use (docs/formats.md, "Render
// state"): what an engine sets in the pipeline that draws it.
struct RenderState {
  std::string blend = "opaque";  // opaque | masked | blend | additive
  bool premultiplied = false;    // blend: rgb already multiplied by alpha
  double alphaCutoff = 0.5;      // masked: discarded below it
  std::string cull = "none";     // none | back | front (front faces: counter-clockwise)
  bool doubleSided = false;
  bool depthTest = true;  // LESS
  bool depthWrite = true;
  // The attachment's equations where blend is blend or additive: result = src * source + dst *
  // destination, factors spelled as Vulkan's without the prefix ("src_alpha", "one_minus_src_alpha").
  std::string colorSrc = "one", colorDst = "zero", alphaSrc = "one", alphaDst = "zero";
};

struct MaterialLayout {
  std::string material;
  RenderState renderState;
  LightOptions lights;
  std::string vertexEntryPoint = "main", fragmentEntryPoint = "main";
  std::string geometryEntryPoint;                               // "" when the material has no geometry stage
  std::string computeEntryPoint;                                // post-process graphs only
  std::string tessControlEntryPoint, tessEvaluationEntryPoint;  // tessellated materials only
  bool postProcess = false;  // "kind": "post_process": one compute stage, no lights
  std::vector<VertexInput> vertexInputs;
  uint32_t mslVertexBuffer = 30;  // Metal: the buffer index of the vertex buffer behind [[stage_in]]
  std::vector<UniformBlock> uniformBlocks;
  std::vector<TextureBinding> textures;

  const UniformBlock* block(std::string_view name) const;      // nullptr when absent
  const TextureBinding* texture(std::string_view name) const;  // nullptr when absent
};

// Parses NAME.layout.json text (e.g. a file an asset pipeline shipped). On failure returns nullopt
// and a one-line *error.
std::optional<MaterialLayout> parseLayout(std::string_view json, std::string* error) noexcept;

// ---------------------------------------------------------------------------------------------
// Compiling

struct ShaderStage {
  std::string source;           // the GLSL, HLSL, OpenGL GLSL or Metal text (standalone)
  std::vector<uint32_t> spirv;  // its SPIR-V words (validated; optimized unless !optimize)
  std::string entryPoint;       // "main"; Metal: "main0" (SPIRV-Cross renames main)
  std::string sourceFile;  // what `fenyx compile` names it: NAME.vert.glsl, NAME.ps.hlsl, NAME.frag.metal...
  std::string spirvFile;   // NAME.glsl.vert.spv... ("" for Metal)
};

// The stages of one language. `geometry` is empty (no source, no file names) unless the material
// reads a per-triangle value (face_normal, barycentric): then the pipeline is vertex, geometry,
// fragment.
// A post-process graph ("kind": "post_process") has only `compute` (and vertex and fragment stay
// empty).
struct ShaderPair {
  ShaderStage vertex, fragment;
  ShaderStage geometry;
  ShaderStage compute;
  // A displaced material ("displacement" and "tessellation"): the hull / tessellation control and
  // domain / tessellation evaluation stages, between vertex and geometry (or fragment).
  ShaderStage tessControl, tessEvaluation;
};

struct OutputFile {
  std::string name;      // file name, no folder
  std::string contents;  // bytes (SPIR-V little-endian words)
};

// A material instance's values (docs/formats.md, "Material instances"): its FenyxMaterial block's
// bytes at the base layout's offsets, and NAME.instance.json (texture files relative to the current
// directory).
struct InstanceValues {
  std::string name;                    // the instance's: NAME of NAME.instance.json
  std::vector<uint8_t> materialBlock;  // the whole block; empty when the base has no numeric parameter
  std::string json;                    // NAME.instance.json
};

struct CompiledMaterial {
  std::string name;
  // A graph with static parameters: the variant built ("quality=high,use_normal_map=true"), whose
  // files are named after NAME.quality-high.use_normal_map-true; "" without.
  std::string variantKey;
  std::string fileStem;  // what its files are called after: NAME, or NAME.quality-high... for a variant
  MaterialLayout layout;
  std::string layoutJson;  // NAME.layout.json, byte-identical to what `fenyx compile --target` (the same
                           // targets) writes
  ShaderPair glsl, hlsl;
  // Targets::msl: vertex and fragment (a post-process: compute); no SPIR-V of their own.
  ShaderPair msl;
  ShaderPair glsl410, glsl330, essl300;  // sources only: their `spirv` and `spirvFile` stay empty

  // compileFile of a material instance: the base's files above (name is the base's), and these.
  std::optional<InstanceValues> instance;

  // The files `fenyx compile` would write for the targets compiled: sources, SPIR-V, Metal, layout
  // (and an instance's NAME.instance.json).
  std::vector<OutputFile> files() const;
};

struct CompileResult {
  Status status = Status::Ok;
  std::vector<Diagnostic> diagnostics;
  std::optional<CompiledMaterial> material;  // set exactly when status is Ok

  bool ok() const { return status == Status::Ok && material.has_value(); }
  std::string formattedDiagnostics() const { return formatDiagnostics(diagnostics); }
};

CompileResult compile(const Graph& graph, const CompileOptions& options = {}) noexcept;
// loadGraph + compile; the diagnostics of both.
CompileResult compileFile(const std::string& path, const CompileOptions& options = {}) noexcept;
// parseGraph + compile.
CompileResult compileString(std::string_view json, const std::string& path = "<string>",
                            const CompileOptions& options = {}) noexcept;

// Every variant of a graph with static parameters (docs/formats.md, "Static switches and
// variants"), as `fenyx compile` builds them: the product of the static parameters' values, in
// order (the first slowest), those CompileOptions::variant names pinned to its value. At most 256
// (the limit `fenyx compile` has), counted before any is built: beyond it, one input error. A graph
// without static parameters gives its one material. Each variant's files() are its own (the CLI
// shares identical ones between variants).
struct VariantsResult {
  Status status = Status::Ok;
  std::vector<Diagnostic> diagnostics;
  std::vector<CompiledMaterial> variants;  // in that order, each with its variantKey; empty on errors

  bool ok() const { return status == Status::Ok && !variants.empty(); }
  std::string formattedDiagnostics() const { return formatDiagnostics(diagnostics); }
};
VariantsResult compileVariants(const Graph& graph, const CompileOptions& options = {}) noexcept;

// "0.1.0": the library's version (FENYX_VERSION_STRING of the headers it was built with).
const char* version() noexcept;
// glslang's version, as `fenyx --version` prints it.
std::string glslangVersion() noexcept;

}  // namespace fenyx::api
