// One glTF scene as a fenyx scene (gltf_import.h; the rules in docs/formats.md, "glTF import").
#pragma once

#include <tiny_gltf.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "math/linalg.h"

namespace fenyx::import {

// What the scene's nodes hold, gathered by one walk of its hierarchy.
struct SceneContents {
  std::vector<int> materials;  // of the primitives drawn, in order of first use; -1 for none
  bool hasCamera = false;
  math::Mat4 cameraWorld = math::Mat4::identity();
  int camera = -1;
  struct PlacedLight {
    int light;  // index into KHR_lights_punctual's lights
    math::Mat4 world;
    int node;
  };
  std::vector<PlacedLight> lights;
  math::Vec3 boundsMin{0, 0, 0}, boundsMax{0, 0, 0};  // of the vertices drawn, in world space (the caller's)
};

// Walks scene `scene` (-1: the default one, as the mesh loader chooses). "" on success.
std::string gatherScene(const tinygltf::Model& model, int scene, SceneContents& out);

struct SceneSource {
  const tinygltf::Model& model;
  std::string gltfName;   // as warnings name it
  std::string modelFile;  // the copied model, relative to the scene: "model.gltf"
  DiagnosticList& warnings;
};

// The scene document: an object per material (materialFiles[i] draws contents.materials[i]).
nlohmann::ordered_json sceneDocument(const SceneSource& source, int scene, const SceneContents& contents,
                                     const std::vector<std::string>& materialFiles);

}  // namespace fenyx::import
