// The values a material's parameters take in a scene: the graph's defaults, overridden by the
// scene's `parameters`, with textures loaded from PNG. Shared by the Vulkan and the CPU paths.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "base/diagnostics.h"
#include "driver/compile.h"
#include "image/image.h"
#include "scene/scene.h"

namespace fenyx {

struct MaterialInputs {
  // By parameter index (numeric parameters); a matrix's columns one after another.
  std::vector<std::array<double, kMaxValueComponents>> numbers;
  std::vector<Image> textures;  // by parameter index (texture parameters; others empty)
};

// Reports an unknown parameter name, a value of the wrong shape, a texture parameter without a
// path, and a missing or corrupt PNG, each at the place in the document that named it.
// The graph's defaults alone (a post-process graph's parameters: a scene does not override them).
MaterialInputs defaultInputs(const Material& material);

// `object` (one of scene's) gives the overrides; the scene names the document in diagnostics.
// `texelsBefore`: what the scene's other objects decoded already, out of the one texture budget of
// the scene (budgets::kMaxSceneTexels).
std::optional<MaterialInputs> resolveMaterialInputs(const Material& material, const Scene& scene,
                                                    const SceneObject& object, uint32_t maxTextureDimension,
                                                    DiagnosticList& diags, uint64_t texelsBefore = 0);

// Every object's inputs, in scene.objects' order (objectMaterials[i] is object i's material), within
// one texel budget for the whole scene: each object decodes its own textures, so a PNG that three
// objects use counts three times. nullopt when any object has an error; every object's are reported.
std::optional<std::vector<MaterialInputs>> resolveSceneInputs(
    const Scene& scene, const std::vector<const Material*>& objectMaterials, uint32_t maxTextureDimension,
    DiagnosticList& diags);

}  // namespace fenyx
