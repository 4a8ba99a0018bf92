// Graph documents through loading, checking, IR building, the passes, both printers and glslang.
#include <array>
#include <string>
#include <vector>

#include "base/json.h"
#include "driver/compile.h"
#include "frontend/build_ir.h"
#include "frontend/graph_document.h"
#include "frontend/type_check.h"
#include "fuzz_targets.h"
#include "reference/interpreter.h"
#include "target_support.h"

namespace fenyx::fuzz {

namespace {

// Generated sources are printable ASCII and newlines only: no user text reaches them except
// identifiers and numbers (formats-v1 section 1, and the reliability docs).
std::string checkSource(const std::string& what, const std::string& text) {
  for (size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '\n' || (c >= 0x20 && c < 0x7f)) continue;
    return what + " has byte " + std::to_string(int(c)) + " at offset " + std::to_string(i);
  }
  return {};
}

// The CPU interpreter on one fragment, with a light of each type and 1x1 textures (and a 1x1
// rendered image for a post-process graph's image_sample and image_size).
void shadeOneFragment(const ir::Module& module) {
  static const Image kTexel = [] {
    Image img;
    img.width = img.height = 1;
    img.rgba = {10, 20, 30, 255};
    return img;
  }();
  reference::ShadingInputs in;
  in.module = &module;
  for (const ir::Parameter& p : module.parameters) {
    in.parameters.push_back(p.defaultValue.v);
    in.textures.push_back(&kTexel);
  }
  for (int type = 0; type < 3; ++type) {
    reference::LightValues l;
    l.type = type;
    l.position = {0, 0, 2};
    l.cosOuter = 0.9;
    l.cosInner = 0.95;
    in.lights.push_back(l);
  }
  in.eyePosition = {0, 0, 5};
  in.sourceImage = &kTexel;
  reference::Interpreter interpreter(in);
  reference::FragmentInputs f;
  f.worldPosition = {0.25, -0.5, 0};
  f.worldNormal = {0, 0, 1};
  f.uv = {0.25, 0.75};
  (void)interpreter.shade(f);
}

}  // namespace

std::string runGraph(const uint8_t* data, size_t size) {
  return runGraphMode(data, size, int(size % 3));
}

std::string runGraphMode(const uint8_t* data, size_t size, int mode) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string file = "fuzz/input.json";
  DiagnosticList diags;
  std::optional<GraphDoc> graph = parseGraph(text, file, diags);
  std::optional<GraphTyping> typing;
  if (graph) typing = typeCheck(*graph, diags);
  if (std::string bad = checkDiagnostics(diags); !bad.empty()) return bad;
  if (!graph || !typing) {
    if (!diags.hasErrors()) return "a rejected graph has no error diagnostic";
    return {};
  }
  if (diags.hasErrors()) return "an accepted graph has error diagnostics:\n" + diags.format();
  Material material = makeMaterial(std::move(*graph), std::move(*typing));
  shadeOneFragment(material.module);

  CompileOptions options;
  switch (mode) {
    case 0:
      break;  // dynamic lights (8), optimized
    case 1:
      options.lights.dynamic = false;
      options.lights.staticTypes = {LightType::Directional, LightType::Point, LightType::Spot,
                                    LightType::Point};
      break;
    case 2:
      options.optimize = false;
      options.lights.maxLights = 1;
      break;
  }
  CompileResult result = compileMaterial(material, options);
  if (std::string bad = checkDiagnostics(result.diags); !bad.empty()) return bad;
  if (result.status != Status::Ok || !result.output)
    return "compileMaterial failed on an accepted graph:\n" + result.diags.format();
  const CompiledMaterial& out = *result.output;
  // Every stage the layout lists (vertex and fragment, or a post-process's compute stage, plus
  // geometry and tessellation stages where the graph needs them).
  for (const StageOutput& s : out.stages) {
    const std::string what =
        std::string(stageInfo(s.stage).name) + (s.language == Language::Glsl ? " GLSL" : " HLSL");
    if (std::string bad = checkSource(what, s.source); !bad.empty()) return bad;
    if (s.spirv.empty()) return "empty SPIR-V for the " + what + " stage";
  }
  if (!parseJson(out.layoutJson).value) return "layout.json is not valid JSON";

  // Determinism: the sources and layout again, without SPIR-V (cheap), must be byte-identical.
  CompileOptions again = options;
  again.spirv = false;
  CompileResult second = compileMaterial(material, again);
  if (!second.output || second.output->layoutJson != out.layoutJson)
    return "a second compile of the same graph gave a different layout";
  for (size_t i = 0; i < out.stages.size(); ++i)
    if (second.output->stages[i].source != out.stages[i].source)
      return "a second compile of the same graph gave different sources";
  return {};
}

}  // namespace fenyx::fuzz
