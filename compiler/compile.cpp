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

std::optional<Material> loadMaterial(const std::string& path, DiagnosticList& diags) {
  std::optional<GraphDoc> graph = loadGraphFile(path, diags);
  if (!graph) return std::nullopt;
  std::optional<GraphTyping> typing = typeCheck(*graph, diags);
  if (!typing) return std::nullopt;
  Material m{std::move(*graph), std::move(*typing), {}};
  m.module = buildIr(m.graph, m.typing);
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
  out.layout = decideLayout(out.optimized, options.lights);
  out.layoutJson = layoutJson(out.layout, out.name);
  const PrintedSource vertGlsl = printVertexStage(out.layout, Language::Glsl);
  const PrintedSource vertHlsl = printVertexStage(out.layout, Language::Hlsl);
  const PrintedSource fragGlsl = printFragmentStage(out.optimized, out.layout, Language::Glsl);
  const PrintedSource fragHlsl = printFragmentStage(out.optimized, out.layout, Language::Hlsl);
  out.vertexGlsl = vertGlsl.text;
  out.vertexHlsl = vertHlsl.text;
  out.fragmentGlsl = fragGlsl.text;
  out.fragmentHlsl = fragHlsl.text;
  if (options.spirv) {
    struct Job {
      const PrintedSource* source;
      Stage stage;
      Language language;
      std::vector<uint32_t>* words;
    };
    const Job jobs[] = {{&vertGlsl, Stage::Vertex, Language::Glsl, &out.glslVertexSpirv},
                        {&fragGlsl, Stage::Fragment, Language::Glsl, &out.glslFragmentSpirv},
                        {&vertHlsl, Stage::Vertex, Language::Hlsl, &out.hlslVertexSpirv},
                        {&fragHlsl, Stage::Fragment, Language::Hlsl, &out.hlslFragmentSpirv}};
    for (const Job& job : jobs) {
      const SpirvResult r = job.stage == Stage::Vertex
                                ? cachedVertexSpirv(job.source->text, job.language, options.optimize)
                                : compileToSpirv(job.source->text, job.stage, job.language, options.optimize);
      if (!r.ok) {
        reportRejection(out, out.optimized, *job.source, r,
                        job.stage == Stage::Vertex ? "vertex" : "fragment", job.language, material.graph.file,
                        result.diags);
        result.status = CompileStatus::InternalError;
        continue;
      }
      *job.words = r.words;
    }
    if (result.status != CompileStatus::Ok) return result;
  }
  result.output = std::move(out);
  return result;
}

CompileResult compileFile(const std::string& path, const CompileOptions& options) {
  CompileResult result;
  std::optional<Material> material = loadMaterial(path, result.diags);
  if (!material) {
    result.status = CompileStatus::InputError;
    return result;
  }
  CompileResult compiled = compileMaterial(*material, options);
  compiled.diags.append(result.diags);
  return compiled;
}

}  // namespace fenyx
