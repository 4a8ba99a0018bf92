// The compiler's front door: a graph file in; sources, SPIR-V, layout and diagnostics out.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "backend/decide_layout.h"
#include "backend/printer.h"
#include "base/diagnostics.h"
#include "base/status.h"
#include "frontend/graph_document.h"
#include "frontend/static_variants.h"
#include "frontend/type_check.h"
#include "ir/ir.h"
#include "spirv/spirv.h"

namespace fenyx {

struct CompileOptions {
  LightConfig lights;    // dynamic (default, 8 lights) or static
  bool optimize = true;  // IR passes and spirv-opt
  bool spirv = true;     // compile the sources to SPIR-V (false: sources and layout only)
  // The IR passes to run (passes::allPasses() names) instead of passes::defaultPassNames; the
  // list must suit the lights (passes::checkPassList).
  std::optional<std::vector<std::string>> passes;
  bool dumpIr = false;  // CompileResult::irDump: the IR as built and after each pass
  PathPolicy paths;     // compileFile: where the graph's texture defaults may lie (path_policy.h)
  // The languages printed and compiled (at least one). msl needs `spirv`: its source is converted
  // from the GLSL stages' SPIR-V, which are printed and compiled for it even without glsl.
  LanguageTargets targets;
  // compileFile: the variant to build (a value for each static parameter); none: the defaults.
  std::optional<StaticChoice> variant;
};

// A loaded, typed material and its unoptimized IR (the CPU reference interprets that one).
struct Material {
  GraphDoc graph;
  GraphTyping typing;
  ir::Module module;
  std::optional<ir::Module> displacement;  // a displaced material: the displacement graph's IR
  // The variant built (static_variants.h): `graph` is the graph specialized to it. Empty without
  // static parameters.
  StaticChoice variant;
  std::vector<StaticAxis> axes;  // the graph's static parameters
};

// The graph's tessellation setting as the layout takes it (disabled without one).
TessellationConfig tessellationOf(const GraphDoc& graph);

// A loaded, typed graph with its IR built (and its displacement's). A graph with static parameters
// is specialized to `variant` (its defaults when nullopt) and typed again first.
Material makeMaterial(GraphDoc graph, GraphTyping typing, const std::optional<StaticChoice>& variant = {});

// `paths`: where the graph's texture defaults may lie besides its own folder (path_policy.h).
// `namedByDocument`: another document (a scene) named the file, so no diagnostic quotes its bytes.
std::optional<Material> loadMaterial(const std::string& path, DiagnosticList& diags,
                                     const PathPolicy& paths = {}, bool namedByDocument = false,
                                     const std::optional<StaticChoice>& variant = {});

// One stage of one language of a compiled material.
struct StageOutput {
  Stage stage = Stage::Vertex;
  Language language = Language::Glsl;
  std::string source;
  std::vector<uint32_t> spirv;      // empty until compiled (CompileOptions::spirv)
  std::vector<int> lineOrigins;     // per source line, the IR origin of its statement or -1 (printer.h)
  bool printsDisplacement = false;  // its origins are the displacement module's
};

// One stage of the msl target: Metal source converted from the GLSL stage's SPIR-V.
struct MetalStage {
  Stage stage = Stage::Vertex;
  std::string source;
};

struct CompiledMaterial {
  std::string name;
  // What its files are called after: the name, and for a variant its values (variantStem).
  std::string fileStem;
  // What the outputs depend on besides the graph file: the node definition files it imports
  // (GraphDoc::importedFiles) and its texture defaults, as paths (`fenyx compile --depfile`).
  std::vector<std::string> inputFiles;
  Layout layout;
  std::string layoutJson;
  // The stages the layout lists (Layout::stages(), pipeline order), GLSL first, then HLSL. With the
  // msl target and without glsl, the GLSL stages are here until convertToMsl has used them.
  std::vector<StageOutput> stages;
  std::vector<MetalStage> metal;  // the msl target's, in pipeline order (convertToMsl)
  ir::Module optimized;
  std::optional<ir::Module> optimizedDisplacement;

  // nullptr when the layout has no such stage.
  const StageOutput* find(Stage stage, Language language) const;
  StageOutput* find(Stage stage, Language language);
  // The stage's source and SPIR-V; empty when the layout has no such stage.
  const std::string& source(Stage stage, Language language) const;
  const std::vector<uint32_t>& spirv(Stage stage, Language language) const;
};

// The diagnostic for glslang rejecting one of the generated stages (a compiler bug): it names the
// graph node whose statement is on the line glslang reports. The one place such errors are mapped.
void reportRejection(const CompiledMaterial& m, const StageOutput& stage, const SpirvResult& rejected,
                     const std::string& file, DiagnosticList& diags);

// Compiles the stages of `m` in `language` (both when nullopt) to SPIR-V; a rejection is reported
// with reportRejection. Returns whether every one compiled.
bool compileStagesToSpirv(CompiledMaterial& m, std::optional<Language> language, bool optimize,
                          const std::string& file, DiagnosticList& diags);

// Refuses the msl target for a material with a stage Metal has no equivalent for here (geometry,
// tessellation): an input error at the graph place that asked for the stage. Returns whether the
// material may be compiled for Metal.
bool checkMslStages(const CompiledMaterial& m, const std::string& file, const GraphDoc& graph,
                    DiagnosticList& diags);

// The msl target, once the GLSL stages have their SPIR-V: converts each through SPIRV-Cross into
// m.metal, then drops the GLSL stages when glsl is not a target. A module SPIRV-Cross refuses is a
// compiler bug, reported as reportRejection reports glslang's. Returns whether every one converted.
// Does nothing without the msl target.
bool convertToMsl(CompiledMaterial& m, const std::string& file, DiagnosticList& diags);

struct CompileResult {
  Status status = Status::Ok;
  DiagnosticList diags;
  std::optional<CompiledMaterial> output;
  std::string irDump;  // with CompileOptions::dumpIr
};

CompileResult compileMaterial(const Material& material, const CompileOptions& options);
CompileResult compileFile(const std::string& path, const CompileOptions& options);

}  // namespace fenyx
