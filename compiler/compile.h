// The compiler's front door: a graph file in; sources, SPIR-V, layout and diagnostics out.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "diagnostics.h"
#include "graph_document.h"
#include "ir.h"
#include "layout.h"
#include "printer.h"
#include "type_check.h"

namespace fenyx {

struct CompileOptions {
  LightConfig lights;    // dynamic (default, 8 lights) or static
  bool optimize = true;  // IR passes and spirv-opt
  bool spirv = true;     // compile the sources to SPIR-V (false: sources and layout only)
  PathPolicy paths;      // compileFile: where the graph's texture defaults may lie (path_policy.h)
};

// A loaded, typed material and its unoptimized IR (the CPU reference interprets that one).
struct Material {
  GraphDoc graph;
  GraphTyping typing;
  ir::Module module;
  std::optional<ir::Module> displacement;  // a displaced material: the displacement graph's IR
};

// The graph's tessellation setting as the layout takes it (disabled without one).
TessellationConfig tessellationOf(const GraphDoc& graph);

// A loaded, typed graph with its IR built (and its displacement's).
Material makeMaterial(GraphDoc graph, GraphTyping typing);

// `paths`: where the graph's texture defaults may lie besides its own folder (path_policy.h).
// `namedByDocument`: another document (a scene) named the file, so no diagnostic quotes its bytes.
std::optional<Material> loadMaterial(const std::string& path, DiagnosticList& diags,
                                     const PathPolicy& paths = {}, bool namedByDocument = false);

struct CompiledMaterial {
  std::string name;
  Layout layout;
  std::string layoutJson;
  std::string vertexGlsl, fragmentGlsl, vertexHlsl, fragmentHlsl;
  std::vector<uint32_t> glslVertexSpirv, glslFragmentSpirv, hlslVertexSpirv, hlslFragmentSpirv;
  std::string geometryGlsl, geometryHlsl;  // empty when the layout has no geometry stage
  std::vector<uint32_t> glslGeometrySpirv, hlslGeometrySpirv;
  // A post-process graph has only these (and the vertex and fragment members stay empty).
  std::string computeGlsl, computeHlsl;
  std::vector<uint32_t> glslComputeSpirv, hlslComputeSpirv;
  // A tessellated material: the control (hull) and evaluation (domain) stages.
  std::string tessControlGlsl, tessControlHlsl, tessEvaluationGlsl, tessEvaluationHlsl;
  std::vector<uint32_t> glslTessControlSpirv, hlslTessControlSpirv, glslTessEvaluationSpirv,
      hlslTessEvaluationSpirv;
  std::optional<ir::Module> optimizedDisplacement;
  ir::Module optimized;
};

// One stage of one language of a compiled material: where its source and SPIR-V live.
struct StageCode {
  Stage stage;
  Language language;
  std::string* source;
  std::vector<uint32_t>* spirv;
};
// The stages the layout lists, in pipeline order, GLSL first, then HLSL.
std::vector<StageCode> stageCode(CompiledMaterial& m);
std::vector<StageCode> stageCode(const CompiledMaterial& m);  // the same; do not write through it

enum class CompileStatus { Ok = 0, InputError = 1, InternalError = 3 };

struct CompileResult {
  CompileStatus status = CompileStatus::Ok;
  DiagnosticList diags;
  std::optional<CompiledMaterial> output;
};

CompileResult compileMaterial(const Material& material, const CompileOptions& options);
CompileResult compileFile(const std::string& path, const CompileOptions& options);

}  // namespace fenyx
