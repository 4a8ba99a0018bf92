// `fenyx import`: a glTF 2.0 file's materials as fenyx graphs (pbr_metallic_roughness with the
// material's factors, textures, samplers and colour spaces, normal, occlusion and emissive maps,
// alpha mode and cutoff, double-sidedness and KHR_texture_transform), and its scenes as fenyx
// scenes (an object per material, drawing that material's primitives; the glTF's camera and
// KHR_lights_punctual lights, else a default rig), which `fenyx render` draws. The model's files
// are copied beside them so that the output folder stands alone. docs/formats.md ("glTF import")
// states every rule; whatever the importer cannot carry over is a warning that names it.
#pragma once

#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "base/path_policy.h"

namespace fenyx::import {

struct ImportedFile {
  std::string name;  // relative to the output folder: "model.gltf", "model_brick.json", ...
  std::string contents;
};

struct ImportResult {
  std::vector<ImportedFile> files;  // everything to write, in a stable order
  DiagnosticList warnings;          // at pointers into the glTF, which they name by its file name
};

// At most this many materials (and so objects per scene) and scenes are imported.
inline constexpr size_t kMaxImportedMaterials = 256;
inline constexpr size_t kMaxImportedScenes = 64;

// Reads the .gltf or .glb at `path` (its buffers and images under `policy`, judged against the
// glTF itself) and builds every output in memory: "" on success, else one diagnostic phrase
// (nothing is written by this function).
std::string importGltf(const std::string& path, const PathPolicy& policy, ImportResult& out);

}  // namespace fenyx::import
