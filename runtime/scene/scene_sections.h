// Internal to fenyx_scene: readers for the parts of a scene document. Each reports every error it
// finds to the Reporter and returns nullopt if its part is unusable.
#pragma once

#include <optional>
#include <vector>

#include "scene/json_read.h"
#include "scene/scene.h"

namespace fenyx::sceneio {

struct World {
  math::Mat4 matrix, normalMatrix;
};

// `pointer`: the member's place, "/world" or "/objects/N/world".
std::optional<World> readWorld(const json::Json& v, const std::string& pointer, json::Reporter& r);
std::optional<Camera> readCamera(const json::Json& v, json::Reporter& r);  // "/camera"
std::optional<std::vector<Light>> readLights(const json::Json& v, uint32_t maxLights,
                                             json::Reporter& r);  // "/lights"

}  // namespace fenyx::sceneio
