#include "target_support.h"

#include <cstdio>
#include <cstdlib>

#include "frontend/build_ir.h"
#include "frontend/graph_document.h"
#include "frontend/type_check.h"

namespace fenyx::fuzz {

std::string checkDiagnostics(const DiagnosticList& diags) {
  for (const Diagnostic& d : diags.all()) {
    const std::string line = formatDiagnostic(d);
    for (size_t i = 0; i < line.size(); ++i) {
      const unsigned char c = static_cast<unsigned char>(line[i]);
      const bool c1 = c == 0xc2 && i + 1 < line.size() && static_cast<unsigned char>(line[i + 1]) >= 0x80 &&
                      static_cast<unsigned char>(line[i + 1]) <= 0x9f;
      if (c < 0x20 || c == 0x7f || c1)
        return "a diagnostic has control character " + std::to_string(int(c)) + ": " + line;
    }
    if (d.message.empty()) return "a diagnostic has an empty message: " + line;
  }
  return {};
}

const Material& fixedMaterial() {
  static const Material material = [] {
    static const char* kGraph = R"({
  "fenyx": 1, "name": "fuzz_phong",
  "nodes": {
    "ambientColor":  { "op": "parameter", "type": "float4", "default": [0.2, 0.05, 0.05, 1] },
    "diffuseColor":  { "op": "parameter", "type": "float4", "default": [0.8, 0.1, 0.1, 1] },
    "specularColor": { "op": "parameter", "type": "float4", "default": [1, 1, 1, 1] },
    "specularPower": { "op": "parameter", "type": "float",  "default": 32 },
    "surface": { "op": "phong", "inputs": { "ambientColor": "ambientColor", "diffuseColor": "diffuseColor",
                 "specularColor": "specularColor", "specularPower": "specularPower" } }
  },
  "output": "surface"
})";
    DiagnosticList diags;
    std::optional<GraphDoc> graph = parseGraph(kGraph, "fuzz_phong.json", diags);
    std::optional<GraphTyping> typing;
    if (graph) typing = typeCheck(*graph, diags);
    if (!graph || !typing) {
      std::fprintf(stderr, "fuzz: the fixed material does not load:\n%s", diags.format().c_str());
      std::abort();
    }
    Material m = makeMaterial(std::move(*graph), std::move(*typing));
    return m;
  }();
  return material;
}

}  // namespace fenyx::fuzz
