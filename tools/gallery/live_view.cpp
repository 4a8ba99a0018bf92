#include "live_view.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "inputs/material_inputs.h"
#include "node_preview.h"
#include "web/webgl_scene.h"

namespace fenyx::gallery {

namespace {

// `type` is the parameter's (a bool is a uint member of the block).
ParameterControl controlFor(const BlockMember& member, Type type,
                            const std::array<double, kMaxValueComponents>& value) {
  ParameterControl c;
  c.name = member.name;
  c.type = std::string(typeName(type));
  c.offset = member.offset;
  const Scalar s = scalarOf(type);
  c.scalar = s == Scalar::Int ? "int" : s == Scalar::Float ? "float" : "uint";
  const int n = widthOf(type);
  c.value.assign(value.begin(), value.begin() + n);
  const bool unit = std::all_of(c.value.begin(), c.value.end(), [](double v) { return v >= 0 && v <= 1; });
  if (s == Scalar::Bool) {
    c.widget = "checkbox";
  } else if (s == Scalar::Float && (n == 3 || n == 4) && unit) {
    c.widget = "colour";  // rgb; a float4's alpha keeps its value
  } else {
    c.widget = "slider";
    double low = 0, high = 1;
    for (double v : c.value) {
      low = std::min(low, v < 0 ? 2 * v : 0.0);
      high = std::max(high, v > 0 ? 2 * v : 0.0);
    }
    c.min = low;
    c.max = high;
    c.step = s == Scalar::Float ? 0 : 1;
    if (s != Scalar::Float) c.max = std::max(c.max, 10.0);
  }
  return c;
}

}  // namespace

LiveView liveView(const Material& material, const CompiledMaterial& compiled, uint32_t size,
                  const PathPolicy& paths) {
  LiveView live;
  const std::filesystem::path file(material.graph.file);
  const WebGlScene w =
      webglSceneFromText(previewSceneJson(file.filename().string(), size),
                         (file.parent_path() / "fenyx-gallery-preview.scene.json").string(), paths);
  if (w.status != Status::Ok) {
    for (const Diagnostic& d : w.diags.all())
      if (d.severity == Severity::Error) live.note += (live.note.empty() ? "" : "; ") + d.message;
    return live;
  }
  live.sceneJson = w.json;
  const MaterialInputs defaults = defaultInputs(material);
  const std::vector<ir::Parameter>& parameters = material.module.parameters;
  for (const UniformBlock& b : compiled.layout.blocks) {
    if (b.name != "FenyxMaterial") continue;
    for (const BlockMember& member : b.members) {
      if (isMatrix(member.type) || member.arraySize) continue;  // no control for a matrix
      for (size_t p = 0; p < parameters.size(); ++p)
        if (parameters[p].name == member.name && p < defaults.numbers.size())
          live.controls.push_back(controlFor(member, parameters[p].type, defaults.numbers[p]));
    }
  }
  return live;
}

}  // namespace fenyx::gallery
