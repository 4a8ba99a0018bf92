// One glTF material as a fenyx graph (gltf_import.h; the rules in docs/formats.md, "glTF import").
#pragma once

#include <tiny_gltf.h>

#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "base/diagnostics.h"

namespace fenyx::import {

struct MaterialSource {
  const tinygltf::Model& model;
  std::string gltfName;  // the glTF file as the warnings name it
  // The output file (relative to the graph) holding image i as a PNG, or "" when it cannot be
  // used (the caller has warned why): the texture is then left out and its factor kept.
  std::function<std::string(int image)> imageFile;
  DiagnosticList& warnings;
};

// The graph of material `index` (-1: glTF's default material, for primitives that name none),
// named `graphName`. `vertexColors`: some primitive drawn with it has COLOR_0, which glTF
// multiplies into the base colour.
nlohmann::ordered_json materialGraph(const MaterialSource& source, int index, const std::string& graphName,
                                     bool vertexColors);

}  // namespace fenyx::import
