#include "compile.h"

#include <map>
#include <mutex>

#include "build_ir.h"
#include "passes/passes.h"
#include "printer.h"
#include "spirv.h"

namespace fenyx {

namespace {

// The vertex stage is the same for every material: compile each (source, language) once per
// process, however many materials a batch has.
const SpirvResult& cachedVertexSpirv(const std::string& source, Language language, bool optimize) {
  static std::mutex mutex;
  static std::map<std::tuple<std::string, int, bool>, std::shared_ptr<SpirvResult>> cache;
  std::shared_ptr<SpirvResult> entry;
  {
    std::lock_guard<std::mutex> lock(mutex);
    auto& slot = cache[{source, int(language), optimize}];
    if (!slot)
      slot = std::make_shared<SpirvResult>(compileToSpirv(source, Stage::Vertex, language, optimize));
    entry = slot;
  }
  return *entry;
}

const char* languageName(Language l) {
  return l == Language::Glsl ? "GLSL" : "HLSL";
}

// glslang rejecting generated code is a compiler bug; name the graph node whose statement failed.
void reportRejection(const CompiledMaterial& out, const ir::Module& m, const PrintedSource& printed,
                     const SpirvResult& r, const char* stage, Language language, const std::string& file,
                     DiagnosticList& diags) {
  std::string pointer;
  if (r.errorLine >= 1 && size_t(r.errorLine) <= printed.lineOrigins.size()) {
    const int origin = printed.lineOrigins[size_t(r.errorLine) - 1];
    if (origin >= 0) pointer = m.origins[size_t(origin)].pointer;
  }
  std::string first = r.log.substr(0, r.log.find('\n'));
  diags.error(file, pointer,
              std::string("internal compiler error: the generated ") + languageName(language) + " " + stage +
                  " stage of '" + out.name + "' does not compile: " + first);
}

}  // namespace

std::vector<StageCode> stageCode(CompiledMaterial& m) {
  std::vector<StageCode> out;
  for (Language language : {Language::Glsl, Language::Hlsl}) {
    const bool glsl = language == Language::Glsl;
    for (Stage stage : m.layout.stages()) {
      switch (stage) {
        case Stage::Vertex:
          out.push_back({stage, language, glsl ? &m.vertexGlsl : &m.vertexHlsl,
                         glsl ? &m.glslVertexSpirv : &m.hlslVertexSpirv});
          break;
        case Stage::Geometry:
          out.push_back({stage, language, glsl ? &m.geometryGlsl : &m.geometryHlsl,
                         glsl ? &m.glslGeometrySpirv : &m.hlslGeometrySpirv});
          break;
        case Stage::Fragment:
          out.push_back({stage, language, glsl ? &m.fragmentGlsl : &m.fragmentHlsl,
                         glsl ? &m.glslFragmentSpirv : &m.hlslFragmentSpirv});
          break;
        case Stage::Compute:
          out.push_back({stage, language, glsl ? &m.computeGlsl : &m.computeHlsl,
                         glsl ? &m.glslComputeSpirv : &m.hlslComputeSpirv});
          break;
        case Stage::TessControl:
          out.push_back({stage, language, glsl ? &m.tessControlGlsl : &m.tessControlHlsl,
                         glsl ? &m.glslTessControlSpirv : &m.hlslTessControlSpirv});
          break;
        case Stage::TessEvaluation:
          out.push_back({stage, language, glsl ? &m.tessEvaluationGlsl : &m.tessEvaluationHlsl,
                         glsl ? &m.glslTessEvaluationSpirv : &m.hlslTessEvaluationSpirv});
          break;
      }
    }
  }
  return out;
}

std::vector<StageCode> stageCode(const CompiledMaterial& m) {
  return stageCode(const_cast<CompiledMaterial&>(m));
}

TessellationConfig tessellationOf(const GraphDoc& graph) {
  TessellationConfig c;
  if (!graph.tessellation) return c;
  const TessellationDoc& t = *graph.tessellation;
  c.enabled = true;
  c.lod = t.lod;
  c.factor = t.factor;
  c.near = t.near;
  c.far = t.far;
  c.maxFactor = t.maxFactor;
  c.minFactor = t.minFactor;
  return c;
}

std::optional<Material> loadMaterial(const std::string& path, DiagnosticList& diags, const PathPolicy& paths,
                                     bool namedByDocument) {
  GraphLimits limits;
  limits.paths = paths;
  limits.quoteInvalidText = !namedByDocument;
  std::optional<GraphDoc> graph = loadGraphFile(path, diags, NodeLibrary::builtin(), limits);
  if (!graph) return std::nullopt;
  std::optional<GraphTyping> typing = typeCheck(*graph, diags);
  if (!typing) return std::nullopt;
  return makeMaterial(std::move(*graph), std::move(*typing));
}

Material makeMaterial(GraphDoc graph, GraphTyping typing) {
  Material m{std::move(graph), std::move(typing), {}, std::nullopt};
  m.module = buildIr(m.graph, m.typing);
  if (m.graph.displacement) {
    // The same nodes with the displacement as the output: its own module, evaluated per vertex of
    // the tessellated surface (parameters keep their indices: both modules list all of them).
    GraphDoc displaced = m.graph;
    displaced.output = *m.graph.displacement;
    m.displacement = buildIr(displaced, m.typing);
  }
  return m;
}

CompileResult compileMaterial(const Material& material, const CompileOptions& options) {
  CompileResult result;
  CompiledMaterial out;
  out.name = material.graph.name;
  passes::PipelineOptions pipeline;
  pipeline.optimize = options.optimize;
  pipeline.staticLights = !options.lights.dynamic;
  pipeline.lightTypes = options.lights.staticTypes;
  out.optimized = passes::runPipeline(material.module, pipeline);
  if (material.displacement)
    out.optimizedDisplacement = passes::runPipeline(*material.displacement, pipeline);
  out.layout = decideLayout(out.optimized, options.lights,
                            out.optimizedDisplacement ? &*out.optimizedDisplacement : nullptr,
                            tessellationOf(material.graph), material.graph.spriteSize.value_or(0));
  out.layoutJson = layoutJson(out.layout, out.name);
  // The printed sources (with their line origins, for error mapping), parallel to stageCode(out).
  std::vector<PrintedSource> printed;
  std::vector<StageCode> code = stageCode(out);
  for (const StageCode& c : code) {
    switch (c.stage) {
      case Stage::Vertex:
        printed.push_back(printVertexStage(out.layout, c.language));
        break;
      case Stage::Geometry:
        printed.push_back(printGeometryStage(out.layout, c.language));
        break;
      case Stage::Compute:
        printed.push_back(printComputeStage(out.optimized, out.layout, c.language));
        break;
      case Stage::TessControl:
        printed.push_back(printTessControlStage(out.layout, c.language));
        break;
      case Stage::TessEvaluation:
        printed.push_back(printTessEvaluationStage(
            out.optimizedDisplacement ? &*out.optimizedDisplacement : nullptr, out.layout, c.language));
        break;
      default:
        printed.push_back(printFragmentStage(out.optimized, out.layout, c.language));
        break;
    }
    *c.source = printed.back().text;
  }
  if (options.spirv) {
    for (size_t i = 0; i < code.size(); ++i) {
      const StageCode& c = code[i];
      const SpirvResult r = c.stage == Stage::Vertex
                                ? cachedVertexSpirv(*c.source, c.language, options.optimize)
                                : compileToSpirv(*c.source, c.stage, c.language, options.optimize);
      if (!r.ok) {
        const ir::Module& printedModule = c.stage == Stage::TessEvaluation && out.optimizedDisplacement
                                              ? *out.optimizedDisplacement
                                              : out.optimized;
        reportRejection(out, printedModule, printed[i], r, stageInfo(c.stage).name, c.language,
                        material.graph.file, result.diags);
        result.status = CompileStatus::InternalError;
        continue;
      }
      *c.spirv = r.words;
    }
    if (result.status != CompileStatus::Ok) return result;
  }
  result.output = std::move(out);
  return result;
}

CompileResult compileFile(const std::string& path, const CompileOptions& options) {
  CompileResult result;
  std::optional<Material> material = loadMaterial(path, result.diags, options.paths);
  if (!material) {
    result.status = CompileStatus::InputError;
    return result;
  }
  CompileResult compiled = compileMaterial(*material, options);
  compiled.diags.append(result.diags);
  return compiled;
}

}  // namespace fenyx
