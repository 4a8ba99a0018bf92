// What every renderer of a scene loads first: each distinct material the objects name, checked
// against its object (a sprite material on a points mesh, tessellation within budget), and the
// scene's post-process graph. The Vulkan, OpenGL and CPU paths (render.cpp) and the WebGL export
// (web/webgl_scene.cpp) share it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "base/path_policy.h"
#include "driver/compile.h"
#include "inputs/material_inputs.h"
#include "scene/scene.h"

namespace fenyx {

// A material the scene names, loaded once however many objects draw with it.
// A material with static parameters is loaded once per variant its objects choose (their
// "parameters" naming a static parameter pick its value: docs/formats.md, "Static switches and
// variants").
struct SceneMaterial {
  std::string path;
  std::string variantKey;  // "" without static parameters
  Material material;
  std::optional<CompileResult> compiled;  // the GPU paths': compiled once as well
};

// Loads the material of every object (each distinct one once) and checks that it suits its object.
// materialOf[i] is object i's index into the result; nullopt after reporting an error.
std::optional<std::vector<SceneMaterial>> loadSceneMaterials(const Scene& scene, const PathPolicy& paths,
                                                             std::vector<size_t>& materialOf,
                                                             DiagnosticList& diags);

// Every object's inputs (its parameters and textures) within the scene's one texture budget
// (inputs/material_inputs.h, resolveSceneInputs), object i drawn with materials[materialOf[i]];
// nullopt when any object has an error, each reported.
std::optional<std::vector<MaterialInputs>> resolveObjectInputs(const Scene& scene,
                                                               const std::vector<SceneMaterial>& materials,
                                                               const std::vector<size_t>& materialOf,
                                                               uint32_t maxTextureDimension,
                                                               DiagnosticList& diags);

// The variant `object` draws `material` in: the material's (its defaults), with each static
// parameter the object's "parameters" name at the value given (a bool true or false, an enum's
// value by name). nullopt after reporting a value the parameter does not have.
std::optional<StaticChoice> objectVariant(const Scene& scene, const SceneObject& object,
                                          const Material& material, DiagnosticList& diags);

// The scene's post-process graph (nullopt without one, or with `failed` set after reporting why).
std::optional<Material> loadPostProcess(const Scene& scene, const PathPolicy& paths, DiagnosticList& diags,
                                        bool& failed);

}  // namespace fenyx
