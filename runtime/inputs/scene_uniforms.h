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

// sceneUniforms for OpenGL and WebGL: the frame block's clip-space matrices (worldViewProjection,
// viewProjection) premultiplied by the map from Vulkan's clip space (y down, depth 0..1) to
// OpenGL's (y up, depth -1..1), so that an OpenGL renderer, drawing the OpenGL way, shows the same
// picture (read back bottom row first). docs/formats.md, "OpenGL and OpenGL ES".
void toOpenGlClipSpace(std::map<std::string, std::vector<double>>& uniforms);

}  // namespace fenyx
