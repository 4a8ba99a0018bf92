// The uniform values of a scene, keyed "Block.member" as the Vulkan renderer takes them: what an
// engine would write into the buffers that NAME.layout.json describes.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "inputs/material_inputs.h"
#include "layout/model.h"
#include "scene/scene.h"

namespace fenyx {

// The FenyxMaterial members alone (what a post-process's compute stage binds).
std::map<std::string, std::vector<double>> materialUniforms(const Layout& layout, const Material& material,
                                                            const MaterialInputs& inputs);

// `object` (one of scene's) gives the world transform.
std::map<std::string, std::vector<double>> sceneUniforms(const Layout& layout, const Scene& scene,
                                                         const SceneObject& object, const Material& material,
                                                         const MaterialInputs& inputs);

}  // namespace fenyx
