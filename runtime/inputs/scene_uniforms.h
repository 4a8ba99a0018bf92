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

// The clip space the frame block's clip-space matrices (worldViewProjection, viewProjection) map
// to. fenyx's cameras build Vulkan's: y down, depth 0..w. OpenGL's is y up, depth -w..w: for it both
// are premultiplied by the fixed matrix y -> -y, z -> 2z - w, so the picture is the same and GL's
// window depth (after its default depth range) is Vulkan's; read back top row first, the image is
// the Vulkan path's (docs/formats.md, "OpenGL and OpenGL ES").
enum class ClipSpace { Vulkan, OpenGl };

// `object` (one of scene's) gives the world transform.
std::map<std::string, std::vector<double>> sceneUniforms(const Layout& layout, const Scene& scene,
                                                         const SceneObject& object, const Material& material,
                                                         const MaterialInputs& inputs,
                                                         ClipSpace clip = ClipSpace::Vulkan);

}  // namespace fenyx
