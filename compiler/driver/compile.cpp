#include "driver/compile.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "backend/printer.h"
#include "driver/budgets.h"
#include "frontend/build_ir.h"
#include "ir/op_table.h"
#include "passes/passes.h"
#include "spirv/msl.h"
#include "spirv/spirv.h"

namespace fenyx {

namespace {

// Where the material asks for a stage `language` lacks, as a diagnostic at the graph place that
// asked for it; false when it has none (docs/formats.md, "OpenGL and OpenGL ES").
bool reportMissingStages(const Material& material, const CompiledMaterial& out, Language language,
                         DiagnosticList& diags) {
  const LanguageInfo& info = languageInfo(language);
  const std::string& file = material.graph.file;
  const std::string target = std::string("target '") + info.target + "': ";
  if (out.layout.postProcess && !info.compute) {
    diags.error(file, "/kind",
                target + "a post-process is a compute stage, which " + info.title +
                    " does not have (compute shaders need GLSL 4.30 or ES 3.10)");
    return true;
  }
  if (out.layout.tessellation.enabled && !info.tessellation) {
    diags.error(file, "/tessellation",
                target + info.title + " has no tessellation stages (they need GLSL 4.00; use glsl410)");
    return true;
  }
  if (out.layout.geometry && !info.geometry) {
    // The place that asked for the stage: sprites, or the first node reading a per-triangle value.
    std::string pointer = out.layout.sprites ? "/sprites" : "";
    for (const ir::Inst& inst : out.optimized.insts) {
      const ir::OpInfo& op = ir::opInfo(inst.op);
      if (pointer.empty() && op.reads == ir::Reads::Varying && ir::fromGeometryStage(op.varying) &&
          inst.origin < out.optimized.origins.size())
        pointer = out.optimized.origins[inst.origin].pointer;
    }
    const std::string needs = out.layout.sprites ? "sprites need" : "a per-triangle value needs";
    diags.error(file, pointer,
                target + needs +
                    (language == Language::Glsl330
                         ? " a geometry stage, which fenyx writes for GLSL 4.10 only (GLSL 3.30 cannot "
                           "give varyings the locations that link it to the other stages; use glsl410)"
                         : std::string(" a geometry stage, which ") + info.title + " does not have"));
    return true;
  }
  return false;
}

PrintedSource printStage(const CompiledMaterial& out, Stage stage, Language language) {
  switch (stage) {
    case Stage::Vertex:
      return printVertexStage(out.layout, language);
    case Stage::Geometry:
      return printGeometryStage(out.layout, language);
    case Stage::Compute:
      return printComputeStage(out.optimized, out.layout, language);
    case Stage::TessControl:
      return printTessControlStage(out.layout, language);
    case Stage::TessEvaluation:
      return printTessEvaluationStage(out.optimizedDisplacement ? &*out.optimizedDisplacement : nullptr,
                                      out.layout, language);
    case Stage::Fragment:
      break;
  }
  return printFragmentStage(out.optimized, out.layout, language);
}

}  // namespace

const StageOutput* CompiledMaterial::find(Stage stage, Language language) const {
  for (const StageOutput& s : stages)
    if (s.stage == stage && s.language == language) return &s;
  return nullptr;
}

StageOutput* CompiledMaterial::find(Stage stage, Language language) {
  for (StageOutput& s : stages)
    if (s.stage == stage && s.language == language) return &s;
  return nullptr;
}

const std::string& CompiledMaterial::source(Stage stage, Language language) const {
  static const std::string kNone;
  const StageOutput* s = find(stage, language);
  return s ? s->source : kNone;
}

const std::vector<uint32_t>& CompiledMaterial::spirv(Stage stage, Language language) const {
  static const std::vector<uint32_t> kNone;
  const StageOutput* s = find(stage, language);
  return s ? s->spirv : kNone;
}

void reportRejection(const CompiledMaterial& m, const StageOutput& stage, const SpirvResult& rejected,
                     const std::string& file, DiagnosticList& diags) {
  const ir::Module& printed =
      stage.printsDisplacement && m.optimizedDisplacement ? *m.optimizedDisplacement : m.optimized;
  std::string pointer, trace;
  if (rejected.errorLine >= 1 && size_t(rejected.errorLine) <= stage.lineOrigins.size()) {
    const int origin = stage.lineOrigins[size_t(rejected.errorLine) - 1];
    if (origin >= 0 && size_t(origin) < printed.origins.size()) {
      pointer = printed.origins[size_t(origin)].pointer;
      trace = printed.origins[size_t(origin)].trace;  // inside a node definition: its file and node too
    }
  }
  const std::string first = rejected.log.substr(0, rejected.log.find('\n'));
  diags.error(file, pointer,
              std::string("internal compiler error: the generated ") + languageInfo(stage.language).title +
                  " " + stageInfo(stage.stage).name + " stage of '" + m.name + "' does not compile: " + first,
              trace);
}

bool compileStagesToSpirv(CompiledMaterial& m, std::optional<Language> language, bool optimize,
                          const std::string& file, DiagnosticList& diags) {
  std::vector<StageOutput*> chosen;
  std::vector<StageRequest> requests;
  for (StageOutput& s : m.stages)
    if (!language || s.language == *language) {
      chosen.push_back(&s);
      requests.push_back({&s.source, s.stage, s.language});
    }
  // The vertex stage, the same for every material, is compiled once per process (StageMemo).
  std::vector<SpirvResult> results = compileAllToSpirv(requests, optimize);
  bool ok = true;
  for (size_t i = 0; i < chosen.size(); ++i) {
    if (!results[i].ok) {
      reportRejection(m, *chosen[i], results[i], file, diags);
      ok = false;
      continue;
    }
    chosen[i]->spirv = std::move(results[i].words);
  }
  return ok;
}

bool checkMslStages(const CompiledMaterial& m, const std::string& file, const GraphDoc& graph,
                    DiagnosticList& diags) {
  const char* kWhy = " (docs/formats.md, \"Metal (MSL)\")";
  bool ok = true;
  if (m.layout.sprites) {
    diags.error(file, "/sprites",
                std::string("the msl target cannot compile sprites: they are drawn by a geometry stage, and "
                            "Metal has no geometry stage") +
                    kWhy);
    ok = false;
  } else if (m.layout.geometry) {
    // The first node whose per-triangle value asked for the geometry stage.
    std::string pointer, op = "a per-triangle value";
    for (const ir::Inst& inst : m.optimized.insts) {
      const ir::OpInfo& info = ir::opInfo(inst.op);
      if (info.reads != ir::Reads::Varying || !ir::fromGeometryStage(info.varying)) continue;
      if (inst.origin < m.optimized.origins.size()) {
        pointer = m.optimized.origins[inst.origin].pointer;
        op = "'" + m.optimized.origins[inst.origin].op + "'";
      }
      break;
    }
    diags.error(file, pointer,
                "the msl target cannot compile this material: " + op +
                    " is computed per triangle by a geometry stage, and Metal has no geometry stage" + kWhy);
    ok = false;
  }
  if (m.layout.tessellation.enabled) {
    diags.error(file, graph.tessellation ? graph.tessellation->pointer : "/tessellation",
                std::string("the msl target cannot compile a tessellated material: Metal tessellates from a "
                            "compute kernel that writes the factors and a post-tessellation vertex function, "
                            "which fenyx's tessellation control and evaluation stages are not") +
                    kWhy);
    ok = false;
  }
  return ok;
}

bool convertToMsl(CompiledMaterial& m, const std::string& file, DiagnosticList& diags) {
  if (!m.layout.targets.msl) return true;
  bool ok = true;
  for (const StageOutput& s : m.stages) {
    if (s.language != Language::Glsl) continue;
    const MslResult r = spirvToMsl(s.spirv, s.stage, m.layout);
    if (!r.ok) {
      // As reportRejection: a compiler bug, at the graph's root (SPIRV-Cross names no source line).
      diags.error(file, "",
                  std::string("internal compiler error: SPIRV-Cross cannot convert the GLSL ") +
                      stageInfo(s.stage).name + " stage of '" + m.name +
                      "' to MSL: " + r.error.substr(0, r.error.find('\n')));
      ok = false;
      continue;
    }
    m.metal.push_back({s.stage, r.source});
  }
  if (!m.layout.targets.glsl)
    std::erase_if(m.stages, [](const StageOutput& s) { return s.language == Language::Glsl; });
  return ok;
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
                                     bool namedByDocument, const std::optional<StaticChoice>& variant) {
  GraphLimits limits;
  limits.paths = paths;
  limits.quoteInvalidText = !namedByDocument;
  std::optional<GraphDoc> graph = loadGraphFile(path, diags, NodeLibrary::builtin(), limits);
  if (!graph) return std::nullopt;
  std::optional<GraphTyping> typing = typeCheck(*graph, diags);
  if (!typing) return std::nullopt;
  Material material = makeMaterial(std::move(*graph), std::move(*typing), variant);
  std::optional<std::string> over = budgets::irOverBudget(material.module);
  if (!over && material.displacement) over = budgets::irOverBudget(*material.displacement);
  if (over) {
    diags.error(path, "", *over);
    return std::nullopt;
  }
  return material;
}

Material makeMaterial(GraphDoc graph, GraphTyping typing, const std::optional<StaticChoice>& variant) {
  std::vector<StaticAxis> axes = staticAxes(graph);
  StaticChoice choice;
  if (!axes.empty()) {
    choice = variant ? *variant : defaultChoice(graph);
    std::vector<char> kept;
    graph = specializeGraph(graph, choice, kept);
    // The specialized graph is part of one that type-checked, every switch replaced by a branch of
    // the switch's own type: an error now is a compiler bug.
    DiagnosticList diags;
    std::optional<GraphTyping> specialized = typeCheck(graph, diags);
    if (!specialized) {
      std::fprintf(stderr, "fenyx: internal error: variant '%s' of '%s' does not type-check:\n%s",
                   variantKey(choice).c_str(), graph.file.c_str(), diags.format().c_str());
      std::abort();
    }
    typing = std::move(*specialized);
    std::erase_if(typing.order, [&](int i) { return !kept[size_t(i)]; });  // not built: no IR, no uniform
  }
  Material m{std::move(graph), std::move(typing), {}, std::nullopt, std::move(choice), std::move(axes)};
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
  if (const std::optional<std::string> over = budgets::unrolledOverBudget(material.module, options.lights)) {
    result.diags.error(material.graph.file, "", *over);  // checked before anything is unrolled
    result.status = Status::InputError;
    return result;
  }
  CompiledMaterial out;
  out.name = material.graph.name;
  out.fileStem = variantStem(out.name, material.variant);
  out.inputFiles = material.graph.importedFiles;
  for (const ir::Parameter& p : material.module.parameters)
    if (!p.textureDefault.empty()) out.inputFiles.push_back(p.textureDefault);
  passes::PipelineOptions pipeline;
  pipeline.optimize = options.optimize;
  pipeline.staticLights = !options.lights.dynamic;
  pipeline.lightTypes = options.lights.staticTypes;
  const std::vector<std::string> passNames =
      options.passes ? *options.passes : passes::defaultPassNames(pipeline);
  if (const std::string why = passes::checkPassList(passNames, pipeline); !why.empty()) {
    result.diags.error(material.graph.file, "", why);
    result.status = Status::InputError;
    return result;
  }
  // Each module's IR as built and after each pass, headed by what it is, as SPIRV-Tools' --print-all.
  auto dumping = [&](const std::string& what, const ir::Module& built) -> passes::PassObserver {
    if (!options.dumpIr) return nullptr;
    result.irDump += "; " + what + ": as built\n" + ir::dump(built);
    return [&result, what](std::string_view pass, const ir::Module& m) {
      result.irDump += "; " + what + ": after " + std::string(pass) + "\n" + ir::dump(m);
    };
  };
  out.optimized =
      passes::runPasses(material.module, passNames, pipeline, dumping("'" + out.name + "'", material.module));
  if (material.displacement) {
    auto observer = dumping("'" + out.name + "' displacement", *material.displacement);
    out.optimizedDisplacement = passes::runPasses(*material.displacement, passNames, pipeline, observer);
  }
  out.layout = decideLayout(out.optimized, options.lights,
                            out.optimizedDisplacement ? &*out.optimizedDisplacement : nullptr,
                            tessellationOf(material.graph), material.graph.spriteSize.value_or(0));
  out.layout.renderState = material.graph.renderState;
  out.layout.targets = options.targets;
  out.layout.variantKey = variantKey(material.variant);
  for (const auto& [axis, value] : material.variant) {
    const auto a = std::find_if(material.axes.begin(), material.axes.end(),
                                [&](const StaticAxis& x) { return x.name == axis; });
    out.layout.staticValues.push_back({axis, value, a != material.axes.end() && a->isBool});
  }
  out.layoutJson = layoutJson(out.layout, out.fileStem);
  bool missing =
      options.targets.msl && !checkMslStages(out, material.graph.file, material.graph, result.diags);
  for (Language language : kLanguages)
    if (options.targets[language]) missing |= reportMissingStages(material, out, language, result.diags);
  if (missing) {
    result.status = Status::InputError;
    return result;
  }
  // The msl target converts the GLSL stages' SPIR-V: they are printed for it even without glsl.
  for (Language language : kLanguages)
    for (Stage stage : out.layout.stages()) {
      if (!options.targets[language] && !(language == Language::Glsl && options.targets.msl)) continue;
      PrintedSource printed = printStage(out, stage, language);
      out.stages.push_back({stage,
                            language,
                            std::move(printed.text),
                            {},
                            std::move(printed.lineOrigins),
                            stage == Stage::TessEvaluation});
    }
  if (options.spirv &&
      !compileStagesToSpirv(out, std::nullopt, options.optimize, material.graph.file, result.diags)) {
    result.status = Status::InternalError;
    return result;
  }
  if (options.spirv && !convertToMsl(out, material.graph.file, result.diags)) {
    result.status = Status::InternalError;
    return result;
  }
  result.output = std::move(out);
  return result;
}

CompileResult compileFile(const std::string& path, const CompileOptions& options) {
  CompileResult result;
  std::optional<Material> material = loadMaterial(path, result.diags, options.paths, false, options.variant);
  if (!material) {
    result.status = Status::InputError;
    return result;
  }
  CompileResult compiled = compileMaterial(*material, options);
  compiled.diags.append(result.diags);
  return compiled;
}

}  // namespace fenyx
