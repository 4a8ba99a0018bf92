// The public library API (include/fenyx/compiler.h) over the internal compiler (compile.h).
// Everything here converts: internal diagnostics to public ones, the layout model to public structs,
// and every exception an internal part might throw into a Status::InternalError value.
#include <algorithm>
#include <cstdint>
#include <exception>
#include <new>

#include "base/diagnostics.h"
#include "driver/budgets.h"
#include "driver/compile.h"
#include "driver/instance.h"
#include "fenyx/compiler.h"
#include "frontend/build_ir.h"
#include "layout/read_json.h"
#include "spirv/msl.h"
#include "spirv/spirv.h"

namespace fenyx::api {

// The public header stands alone, so it spells the light types and statuses again: they must agree.
static_assert(int(Status::Ok) == int(::fenyx::Status::Ok) &&
              int(Status::InputError) == int(::fenyx::Status::InputError) &&
              int(Status::InternalError) == int(::fenyx::Status::InternalError));
static_assert(int(LightType::Directional) == lightTypeCode(::fenyx::LightType::Directional) &&
              int(LightType::Point) == lightTypeCode(::fenyx::LightType::Point) &&
              int(LightType::Spot) == lightTypeCode(::fenyx::LightType::Spot));

struct Graph::Impl {
  ::fenyx::Material material;  // at the static parameters' defaults; an instance's: its base, the
                               // instance's values as the defaults
  std::vector<Parameter> parameters;
  std::optional<::fenyx::MaterialInstance> instance;  // a material instance (its material moved out)
  // With static parameters: the graph before it was specialized, for the other variants.
  std::optional<::fenyx::GraphDoc> unspecialized;
  std::optional<::fenyx::GraphTyping> typing;
  std::vector<StaticParameter> staticParameters;
};

namespace {

std::vector<Diagnostic> convert(const ::fenyx::DiagnosticList& list) {
  std::vector<Diagnostic> out;
  out.reserve(list.all().size());
  for (const ::fenyx::Diagnostic& d : list.all())
    out.push_back({d.severity == ::fenyx::Severity::Error ? Severity::Error : Severity::Warning, d.file,
                   d.pointer, d.message, d.trace});
  return out;
}

Diagnostic internalError(const std::string& file, const std::string& message) {
  return {Severity::Error, file, "", "internal compiler error: " + message, {}};
}

// Runs f, turning anything it throws into an InternalError result.
template <class Result, class F>
Result guarded(const std::string& file, F&& f) noexcept {
  try {
    return f();
  } catch (const std::bad_alloc&) {
    Result r;
    r.status = Status::InternalError;
    r.diagnostics.push_back({Severity::Error, file, "", "out of memory", {}});
    return r;
  } catch (const std::exception& e) {
    Result r;
    r.status = Status::InternalError;
    r.diagnostics.push_back(internalError(file, e.what()));
    return r;
  } catch (...) {
    Result r;
    r.status = Status::InternalError;
    r.diagnostics.push_back(internalError(file, "unknown exception"));
    return r;
  }
}

ParameterType parameterType(::fenyx::Type t) {
  using ::fenyx::Scalar;
  if (t == ::fenyx::Type::Texture2D) return ParameterType::Texture2D;
  if (t == ::fenyx::Type::Float3x3) return ParameterType::Float3x3;
  if (t == ::fenyx::Type::Float4x4) return ParameterType::Float4x4;
  const int n = std::max(1, ::fenyx::widthOf(t));
  switch (::fenyx::scalarOf(t)) {
    case Scalar::Int:
      return ParameterType(int(ParameterType::Int) + n - 1);
    case Scalar::Uint:
      return ParameterType(int(ParameterType::Uint) + n - 1);
    case Scalar::Bool:
      return ParameterType(int(ParameterType::Bool) + n - 1);
    default:
      return n == 1 ? ParameterType::Float : ParameterType(int(ParameterType::Float2) + n - 2);
  }
}

LoadResult failedLoad(::fenyx::DiagnosticList& diags) {
  LoadResult result;
  result.status = Status::InputError;
  result.diagnostics = convert(diags);
  return result;
}

// The public graph of a loaded material (an instance's: its base with the instance's values).
LoadResult publicGraph(std::shared_ptr<Graph::Impl> impl, ::fenyx::DiagnosticList& diags) {
  LoadResult result;
  const ::fenyx::Material& described = impl->instance ? impl->instance->material : impl->material;
  for (const ::fenyx::ir::Parameter& p : described.module.parameters) {
    Parameter out;
    out.name = p.name;
    out.type = parameterType(p.type);
    if (p.type == ::fenyx::Type::Texture2D) {
      out.defaultTexture = p.textureDefault;
    } else {
      const int n = ::fenyx::valueComponents(p.type);
      for (int i = 0; i < n; ++i) out.defaultValue.push_back(p.defaultValue.v[size_t(i)]);
    }
    impl->parameters.push_back(std::move(out));
  }
  result.graph.emplace(std::shared_ptr<const Graph::Impl>(std::move(impl)));
  result.diagnostics = convert(diags);
  return result;
}

LoadResult makeLoadResult(std::optional<::fenyx::GraphDoc> doc, ::fenyx::DiagnosticList& diags) {
  std::optional<::fenyx::GraphTyping> typing;
  if (doc) typing = ::fenyx::typeCheck(*doc, diags);
  if (!doc || !typing) return failedLoad(diags);
  auto impl = std::make_shared<Graph::Impl>();
  for (const ::fenyx::StaticAxis& a : ::fenyx::staticAxes(*doc))
    impl->staticParameters.push_back({a.name, a.isBool, a.values, a.values[size_t(a.defaultIndex)]});
  if (!impl->staticParameters.empty()) {
    impl->unspecialized = *doc;
    impl->typing = *typing;
  }
  impl->material = ::fenyx::makeMaterial(std::move(*doc), std::move(*typing));
  return publicGraph(std::move(impl), diags);
}

LoadResult loadInstance(const std::string& path, const ::fenyx::PathPolicy& paths) {
  ::fenyx::DiagnosticList diags;
  std::optional<::fenyx::MaterialInstance> instance = ::fenyx::loadMaterialInstance(path, diags, paths);
  if (!instance) return failedLoad(diags);
  auto impl = std::make_shared<Graph::Impl>();
  impl->material = std::move(instance->base);  // compiled as it is: the base's own files
  instance->base = {};
  impl->instance = std::move(instance);
  return publicGraph(std::move(impl), diags);
}

// The public API's member type of a layout's (the enumerators up to Uint are in the same order:
// checked below; the others are mapped).
ValueType valueType(::fenyx::Type t) {
  if (int(t) <= int(::fenyx::Type::Uint)) return ValueType(int(t));  // Float..Uint in the same order
  if (t == ::fenyx::Type::Float3x3) return ValueType::Float3x3;
  const int n = std::max(1, ::fenyx::widthOf(t));
  switch (::fenyx::scalarOf(t)) {
    case ::fenyx::Scalar::Int:
      return ValueType(int(ValueType::Int) + n - 1);
    case ::fenyx::Scalar::Uint:
      return ValueType(int(ValueType::Uint2) + n - 2);
    case ::fenyx::Scalar::Bool:
      return ValueType(int(ValueType::Bool) + n - 1);
    default:
      return ValueType::Float;
  }
}
static_assert(int(ValueType::Float4x4) == int(::fenyx::Type::Float4x4) &&
              int(ValueType::Uint) == int(::fenyx::Type::Uint) &&
              int(ValueType::Float) == int(::fenyx::Type::Float));

// The model (layout/model.h) as the public structs: what layout.json says, in the API's types.
MaterialLayout publicLayout(const ::fenyx::Layout& layout) {
  MaterialLayout out;
  out.material = layout.material;
  out.postProcess = layout.postProcess;
  if (layout.postProcess) {
    // no lights: a post-process has none
  } else if (layout.lights.dynamic) {
    out.lights = LightOptions::Dynamic(layout.lights.maxLights);
  } else {
    std::vector<LightType> types;
    for (::fenyx::LightType t : layout.lights.staticTypes) types.push_back(LightType(int(t)));  // codes agree
    out.lights = LightOptions::Static(std::move(types));
  }
  for (::fenyx::Stage stage : layout.stages())
    (stage == ::fenyx::Stage::Vertex           ? out.vertexEntryPoint
     : stage == ::fenyx::Stage::Geometry       ? out.geometryEntryPoint
     : stage == ::fenyx::Stage::Compute        ? out.computeEntryPoint
     : stage == ::fenyx::Stage::TessControl    ? out.tessControlEntryPoint
     : stage == ::fenyx::Stage::TessEvaluation ? out.tessEvaluationEntryPoint
                                               : out.fragmentEntryPoint) = layout.entryPoint(stage);
  for (const ::fenyx::VertexInput& v : layout.vertexInputs)
    out.vertexInputs.push_back({v.name, v.location, valueType(v.type), v.semantic});
  out.mslVertexBuffer = layout.mslVertexBuffer;
  const ::fenyx::RenderState state = layout.state();
  RenderState& rs = out.renderState;
  rs.blend = std::string(blendModeName(state.blend));
  rs.premultiplied = state.premultiplied;
  rs.alphaCutoff = state.alphaCutoff;
  rs.cull = std::string(cullModeName(state.cull));
  rs.doubleSided = state.doubleSided;
  rs.depthTest = state.depthTest;
  rs.depthWrite = state.depthWrite;
  rs.colorSrc = std::string(blendFactorName(state.color().src));
  rs.colorDst = std::string(blendFactorName(state.color().dst));
  rs.alphaSrc = std::string(blendFactorName(state.alpha().src));
  rs.alphaDst = std::string(blendFactorName(state.alpha().dst));
  for (const ::fenyx::UniformBlock& b : layout.blocks) {
    UniformBlock block;
    block.name = b.name;
    block.set = b.set;
    block.binding = b.binding;
    block.hlslRegister = "b" + std::to_string(b.hlslRegister);
    block.mslBuffer = b.mslBuffer;
    block.size = b.size;
    // Displaced and sprite materials' other stages: MaterialLayout does not list them per block.
    block.vertex = b.vertex;
    block.fragment = b.fragment;
    block.compute = b.compute;
    for (const ::fenyx::BlockMember& m : b.members) {
      BlockMember member;
      member.name = m.name;
      member.symbol = m.symbol;
      member.type = valueType(m.type);
      member.typeName = std::string(typeName(m.type));
      member.offset = m.offset;
      member.size = m.size;
      member.arraySize = m.arraySize;
      member.arrayStride = m.arrayStride;
      member.rowMajor = isMatrix(m.type) && m.rowMajor;
      block.members.push_back(std::move(member));
    }
    out.uniformBlocks.push_back(std::move(block));
  }
  for (const ::fenyx::TextureBinding& t : layout.textures) {
    TextureBinding tex;
    tex.name = t.name;
    tex.symbol = t.symbol;
    tex.set = t.set;
    tex.binding = t.textureBinding;
    tex.hlslRegister = "t" + std::to_string(t.hlslRegister);
    tex.samplerName = t.name + "_sampler";
    tex.samplerBinding = t.samplerBinding;
    tex.samplerHlslRegister = "s" + std::to_string(t.samplerHlslRegister);
    tex.mslTexture = t.mslTexture;
    tex.mslSampler = t.mslSampler;
    tex.fragment = t.fragment;
    tex.defaultPath = t.defaultPath;
    tex.filter =
        t.sampling.filter == ::fenyx::TextureFilter::Nearest ? TextureFilter::Nearest : TextureFilter::Linear;
    tex.mipmaps = t.sampling.mipmaps;
    auto wrap = [](::fenyx::TextureWrap w) {
      return w == ::fenyx::TextureWrap::Clamp    ? TextureWrap::Clamp
             : w == ::fenyx::TextureWrap::Mirror ? TextureWrap::Mirror
                                                 : TextureWrap::Repeat;
    };
    tex.wrapU = wrap(t.sampling.wrapU);
    tex.wrapV = wrap(t.sampling.wrapV);
    tex.colorSpace =
        t.sampling.colorSpace == ::fenyx::ColorSpace::Srgb ? ColorSpace::Srgb : ColorSpace::Linear;
    out.textures.push_back(std::move(tex));
  }
  return out;
}

std::string spirvBytes(const std::vector<uint32_t>& words) {
  return std::string(reinterpret_cast<const char*>(words.data()), words.size() * sizeof(uint32_t));
}

CompileResult compileGraph(const Graph& graph, const CompileOptions& options) {
  const Graph::Impl& impl = graph.impl();
  const std::string& file = impl.material.graph.file;
  CompileResult result;
  auto inputError = [&](const std::string& message) {
    result.status = Status::InputError;
    result.diagnostics.push_back({Severity::Error, file, "", message, {}});
    return result;
  };
  // Another variant than the defaults: the graph specialized to it.
  std::optional<::fenyx::Material> variant;
  if (!options.variant.empty()) {
    std::vector<::fenyx::StaticPin> pins;
    for (const auto& [name, value] : options.variant) pins.push_back({name, value});
    ::fenyx::DiagnosticList diags;
    const ::fenyx::GraphDoc& unspecialized = impl.unspecialized ? *impl.unspecialized : impl.material.graph;
    if (!::fenyx::enumerateVariants(unspecialized, pins, UINT64_MAX, diags, "CompileOptions::variant")) {
      result.status = Status::InputError;
      result.diagnostics = convert(diags);
      return result;
    }
    ::fenyx::StaticChoice choice = impl.material.variant;
    for (auto& [name, value] : choice)
      for (const auto& [pinned, to] : options.variant)
        if (pinned == name) value = to;
    // The pins passed, yet there is no unspecialized graph: a material instance, whose base is
    // kept at its defaults (the instance fills one layout).
    if (!impl.unspecialized || !impl.typing)
      return inputError("CompileOptions::variant: a material instance is compiled at its base's defaults");
    variant = ::fenyx::makeMaterial(*impl.unspecialized, *impl.typing, choice);
  }
  const ::fenyx::Material& material = variant ? *variant : impl.material;
  const Targets& t = options.targets;
  if (!t.glsl && !t.hlsl && !t.glsl410 && !t.glsl330 && !t.essl300 && !t.msl)
    return inputError("no target selected (" + ::fenyx::languageTargetList() + ")");
  if (t.msl && !options.spirv)  // the Metal is converted from the SPIR-V
    return inputError("the msl target needs SPIR-V (CompileOptions::spirv)");
  if (options.lights.dynamic && (options.lights.maxLights < 1 || options.lights.maxLights > kMaxLights))
    return inputError("the dynamic light array takes 1 to " + std::to_string(kMaxLights) + " lights, not " +
                      std::to_string(options.lights.maxLights));
  if (!options.lights.dynamic && options.lights.staticTypes.size() > kMaxLights)
    return inputError("at most " + std::to_string(kMaxLights) + " static lights, got " +
                      std::to_string(options.lights.staticTypes.size()));

  ::fenyx::CompileOptions internal;
  internal.optimize = options.optimize;
  internal.lights.dynamic = options.lights.dynamic;
  internal.lights.maxLights = options.lights.dynamic ? options.lights.maxLights : kDefaultMaxLights;
  for (LightType t : options.lights.staticTypes)
    internal.lights.staticTypes.push_back(::fenyx::LightType(int(t)));  // codes agree (below)
  // Only the targets' stages are printed and compiled, and the layout lists only their files.
  internal.targets = {.glsl = t.glsl,
                      .hlsl = t.hlsl,
                      .msl = t.msl,
                      .glsl410 = t.glsl410,
                      .glsl330 = t.glsl330,
                      .essl300 = t.essl300};
  internal.spirv = options.spirv;
  ::fenyx::CompileResult compiled = ::fenyx::compileMaterial(material, internal);
  result.diagnostics = convert(compiled.diags);
  if (compiled.status != ::fenyx::Status::Ok || !compiled.output) {
    result.status =
        compiled.status == ::fenyx::Status::InputError ? Status::InputError : Status::InternalError;
    if (result.diagnostics.empty()) result.diagnostics.push_back(internalError(file, "compilation failed"));
    return result;
  }
  ::fenyx::CompiledMaterial& m = *compiled.output;

  CompiledMaterial out;
  out.name = m.name;
  out.variantKey = m.layout.variantKey;
  out.fileStem = m.fileStem;
  out.layoutJson = m.layoutJson;
  out.layout = publicLayout(m.layout);
  for (TextureBinding& t : out.layout.textures)
    for (const ::fenyx::ir::Parameter& p : material.module.parameters)
      if (p.name == t.name) t.resolvedDefaultPath = p.textureDefault;
  for (::fenyx::StageOutput& c : m.stages) {
    ShaderPair* pairs[::fenyx::kLanguageCount] = {&out.glsl, &out.hlsl, &out.glsl410, &out.glsl330,
                                                  &out.essl300};
    ShaderPair& pair = *pairs[int(c.language)];
    ShaderStage& stage = c.stage == ::fenyx::Stage::Vertex           ? pair.vertex
                         : c.stage == ::fenyx::Stage::Geometry       ? pair.geometry
                         : c.stage == ::fenyx::Stage::Compute        ? pair.compute
                         : c.stage == ::fenyx::Stage::TessControl    ? pair.tessControl
                         : c.stage == ::fenyx::Stage::TessEvaluation ? pair.tessEvaluation
                                                                     : pair.fragment;
    stage.source = std::move(c.source);
    stage.spirv = std::move(c.spirv);
    stage.entryPoint = c.stage == ::fenyx::Stage::Vertex           ? out.layout.vertexEntryPoint
                       : c.stage == ::fenyx::Stage::Geometry       ? out.layout.geometryEntryPoint
                       : c.stage == ::fenyx::Stage::Compute        ? out.layout.computeEntryPoint
                       : c.stage == ::fenyx::Stage::TessControl    ? out.layout.tessControlEntryPoint
                       : c.stage == ::fenyx::Stage::TessEvaluation ? out.layout.tessEvaluationEntryPoint
                                                                   : out.layout.fragmentEntryPoint;
    stage.sourceFile = ::fenyx::sourceFileName(m.fileStem, c.language, c.stage);
    stage.spirvFile = ::fenyx::spirvFileName(m.fileStem, c.language, c.stage);
  }
  for (::fenyx::MetalStage& s : m.metal) {
    ShaderStage& stage = s.stage == ::fenyx::Stage::Compute  ? out.msl.compute
                         : s.stage == ::fenyx::Stage::Vertex ? out.msl.vertex
                                                             : out.msl.fragment;
    stage.source = std::move(s.source);
    stage.entryPoint = ::fenyx::kMslEntryPoint;
    stage.sourceFile = m.fileStem + ::fenyx::stageInfo(s.stage).mslSource;
  }
  if (const std::optional<::fenyx::MaterialInstance>& instance = graph.impl().instance) {
    // Texture files relative to the current directory: the caller decides where the file goes.
    out.instance = InstanceValues{instance->name, ::fenyx::instanceMaterialBlock(*instance, m.layout),
                                  ::fenyx::instanceValuesJson(*instance, m.layout, m.name, ".")};
  }
  result.material = std::move(out);
  return result;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

std::string formatDiagnostic(const Diagnostic& d) {
  ::fenyx::Diagnostic internal;
  internal.severity = d.severity == Severity::Error ? ::fenyx::Severity::Error : ::fenyx::Severity::Warning;
  internal.file = d.file;
  internal.pointer = d.pointer;
  internal.message = d.message;
  internal.trace = d.trace;
  return ::fenyx::formatDiagnostic(internal);
}

std::string formatDiagnostics(const std::vector<Diagnostic>& diagnostics) {
  std::string out;
  for (const Diagnostic& d : diagnostics) out += formatDiagnostic(d) + "\n";
  return out;
}

Graph::Graph(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
const std::string& Graph::name() const {
  return impl_->material.graph.name;
}
const std::string& Graph::file() const {
  return impl_->material.graph.file;
}
const std::vector<Parameter>& Graph::parameters() const {
  return impl_->parameters;
}

const std::vector<StaticParameter>& Graph::staticParameters() const {
  return impl_->staticParameters;
}

LoadResult loadGraph(const std::string& path) noexcept {
  return loadGraph(path, LoadOptions{});
}

LoadResult loadGraph(const std::string& path, const LoadOptions& options) noexcept {
  return guarded<LoadResult>(path, [&] {
    ::fenyx::DiagnosticList diags;
    ::fenyx::GraphLimits limits;
    limits.paths.allowedDirs = options.allowedPaths;
    limits.paths.libraryDirs = options.libraryPaths;
    if (::fenyx::isMaterialInstanceFile(path)) return loadInstance(path, limits.paths);
    std::optional<::fenyx::GraphDoc> doc =
        ::fenyx::loadGraphFile(path, diags, ::fenyx::NodeLibrary::builtin(), limits);
    return makeLoadResult(std::move(doc), diags);
  });
}

LoadResult parseGraph(std::string_view json, const std::string& path) noexcept {
  return parseGraph(json, path, LoadOptions{});
}

LoadResult parseGraph(std::string_view json, const std::string& path, const LoadOptions& options) noexcept {
  return guarded<LoadResult>(path, [&] {
    ::fenyx::DiagnosticList diags;
    ::fenyx::GraphLimits limits;
    limits.paths.allowedDirs = options.allowedPaths;
    limits.paths.libraryDirs = options.libraryPaths;
    std::optional<::fenyx::GraphDoc> doc =
        ::fenyx::parseGraph(std::string(json), path, diags, ::fenyx::NodeLibrary::builtin(), limits);
    return makeLoadResult(std::move(doc), diags);
  });
}

const BlockMember* UniformBlock::member(std::string_view n) const {
  for (const BlockMember& m : members)
    if (m.name == n) return &m;
  return nullptr;
}

const UniformBlock* MaterialLayout::block(std::string_view n) const {
  for (const UniformBlock& b : uniformBlocks)
    if (b.name == n) return &b;
  return nullptr;
}

const TextureBinding* MaterialLayout::texture(std::string_view n) const {
  for (const TextureBinding& t : textures)
    if (t.name == n) return &t;
  return nullptr;
}

std::optional<MaterialLayout> parseLayout(std::string_view json, std::string* error) noexcept {
  try {
    ::fenyx::LayoutReadResult read = ::fenyx::readLayoutJson(json);
    if (!read.layout) {
      if (error) *error = read.error;
      return std::nullopt;
    }
    return publicLayout(*read.layout);
  } catch (...) {  // out of memory
    return std::nullopt;
  }
}

std::vector<OutputFile> CompiledMaterial::files() const {
  std::vector<OutputFile> out;
  for (const ShaderPair* pair : {&glsl, &hlsl, &glsl410, &glsl330, &essl300}) {
    for (const ShaderStage* s : {&pair->vertex, &pair->tessControl, &pair->tessEvaluation, &pair->geometry,
                                 &pair->fragment, &pair->compute})
      if (!s->sourceFile.empty()) out.push_back({s->sourceFile, s->source});
  }
  for (const ShaderPair* pair : {&glsl, &hlsl}) {
    for (const ShaderStage* s : {&pair->vertex, &pair->tessControl, &pair->tessEvaluation, &pair->geometry,
                                 &pair->fragment, &pair->compute})
      if (!s->spirvFile.empty() && !s->spirv.empty()) out.push_back({s->spirvFile, spirvBytes(s->spirv)});
  }
  for (const ShaderStage* s : {&msl.vertex, &msl.fragment, &msl.compute})
    if (!s->sourceFile.empty()) out.push_back({s->sourceFile, s->source});
  out.push_back({fileStem + ".layout.json", layoutJson});
  if (instance) out.push_back({instance->name + ".instance.json", instance->json});
  return out;
}

CompileResult compile(const Graph& graph, const CompileOptions& options) noexcept {
  std::string file;
  try {
    file = graph.file();
  } catch (...) {
  }
  return guarded<CompileResult>(file, [&] { return compileGraph(graph, options); });
}

namespace {

// A loaded graph compiled, the load's diagnostics (warnings) first; a failed load as it is.
CompileResult compileLoaded(LoadResult loaded, const CompileOptions& options) {
  if (!loaded.ok()) {
    CompileResult r;
    r.status = loaded.status;
    r.diagnostics = std::move(loaded.diagnostics);
    return r;
  }
  CompileResult r = compile(*loaded.graph, options);
  r.diagnostics.insert(r.diagnostics.begin(), loaded.diagnostics.begin(), loaded.diagnostics.end());
  return r;
}

}  // namespace

CompileResult compileFile(const std::string& path, const CompileOptions& options) noexcept {
  return guarded<CompileResult>(path, [&] {
    return compileLoaded(loadGraph(path, LoadOptions{options.allowedPaths, options.libraryPaths}), options);
  });
}

CompileResult compileString(std::string_view json, const std::string& path,
                            const CompileOptions& options) noexcept {
  return guarded<CompileResult>(path, [&] {
    return compileLoaded(parseGraph(json, path, LoadOptions{options.allowedPaths, options.libraryPaths}),
                         options);
  });
}

VariantsResult compileVariants(const Graph& graph, const CompileOptions& options) noexcept {
  std::string file;
  try {
    file = graph.file();
  } catch (...) {
  }
  return guarded<VariantsResult>(file, [&] {
    VariantsResult result;
    const Graph::Impl& impl = graph.impl();
    const ::fenyx::GraphDoc& unspecialized = impl.unspecialized ? *impl.unspecialized : impl.material.graph;
    std::vector<::fenyx::StaticPin> pins;
    for (const auto& [name, value] : options.variant) pins.push_back({name, value});
    ::fenyx::DiagnosticList diags;
    const std::optional<std::vector<::fenyx::StaticChoice>> choices = ::fenyx::enumerateVariants(
        unspecialized, pins, ::fenyx::budgets::kMaxVariants, diags, "CompileOptions::variant");
    if (!choices) {
      result.status = Status::InputError;
      result.diagnostics = convert(diags);
      return result;
    }
    for (const ::fenyx::StaticChoice& choice : *choices) {
      CompileOptions one = options;
      one.variant = choice;
      CompileResult r = compileGraph(graph, one);
      result.diagnostics.insert(result.diagnostics.end(), r.diagnostics.begin(), r.diagnostics.end());
      if (!r.ok()) {
        result.status = r.status;
        result.variants.clear();
        return result;
      }
      result.variants.push_back(std::move(*r.material));
    }
    return result;
  });
}

const char* version() noexcept {
  return FENYX_VERSION_STRING;
}

std::string glslangVersion() noexcept {
  try {
    return ::fenyx::glslangVersion();
  } catch (...) {
    return {};
  }
}

}  // namespace fenyx::api
