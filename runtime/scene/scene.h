// The scene document of formats-v1 section 2: what to render, loaded and fully validated. Every
// user error becomes one diagnostic `FILE: /json/pointer: error: message`, all of a document's
// independent errors in document order; a document with any error gives no Scene.
// Conventions and extensions: README.md in this folder.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "base/json.h"
#include "base/lights.h"
#include "base/path_policy.h"
#include "math/linalg.h"
#include "scene/camera.h"
#include "scene/mesh.h"
#include "scene/meshes.h"

namespace fenyx {

struct Light {
  LightType type = LightType::Directional;
  math::Vec3 position{0, 0, 0};
  math::Vec3 direction{0, 0, -1};  // normalized on load
  math::Vec4 diffuse{1, 1, 1, 1}, specular{1, 1, 1, 1};
  math::Vec3 attenuation{1, 0, 0};  // constant, linear, quadratic
  double cosInner = 1, cosOuter = 0;
  std::string pointer;  // e.g. /lights/2, for the renderer's own diagnostics
};

struct ParameterOverride {
  std::string name;
  JsonValue value;           // a number, an array of 2 to 4, 9 or 16 numbers, or a string (a PNG path)
  std::string pointer;       // e.g. /parameters/kd
  std::string resolvedPath;  // for a string value: the path resolved relative to the scene file
};

struct SceneLimits {
  uint32_t maxImageDimension = 16384;
  uint32_t maxLights = kMaxLights;
  // Where the files the scene names (material, mesh, textures, post) may lie: inside the scene's
  // folder tree, or one of these (base/path_policy.h; the CLI's --allow-path).
  PathPolicy paths;
  // Vertices, and as many triangle corners, that all the meshes the scene loads hold together (the
  // bound of one mesh, kMaxGltfVertices; tests lower it).
  size_t maxMeshVertices = kMaxObjVertices;
};

// One thing a scene draws: a material on a mesh under a world transform. The single-object form of
// formats-v1 (material, parameters, mesh and world at the top level) is one object with pointer "";
// `"objects": [...]` lists several (docs/formats.md, "Scenes of several objects").
struct SceneObject {
  std::string pointer;                        // where its members are: "" or "/objects/2"
  std::string materialPath;                   // resolved relative to the scene file's directory
  std::vector<ParameterOverride> parameters;  // in document order
  std::string meshName;                       // "plane" | "sphere" | "cube" | "points" | resolved path
  std::shared_ptr<const Mesh> mesh;           // shared by the objects that name the same mesh file
  math::Mat4 world = math::Mat4::identity();
  math::Mat4 normalMatrix = math::Mat4::identity();  // inverse-transpose of world's upper 3x3
};

struct Scene {
  std::string path;                  // as given
  std::string postPath;              // a post-process graph, resolved relative to the scene; "" for none
  std::vector<SceneObject> objects;  // at least one, in document order
  Camera camera;
  // Vulkan clip conventions (camera.h): y down, depth in [0, 1]. viewProjection = projection * view.
  math::Mat4 view = math::Mat4::identity(), projection = math::Mat4::identity(),
             viewProjection = math::Mat4::identity();
  math::Vec4 ambient{0, 0, 0, 1};
  std::vector<Light> lights;
  uint32_t width = 256, height = 256;
  math::Vec4 background{0, 0, 0, 1};
  double time = 0;  // seconds: what the `time` op reads
  // "output_encoding": "srgb" writes the image sRGB-encoded, as a swapchain would (docs/formats.md,
  // "Texture sampling"); false (linear, the default) writes the shaded values as they are.
  bool srgbOutput = false;
};

// The largest |time| a scene may give, in seconds.
inline constexpr double kMaxSceneTime = 1e6;

// The most objects a scene may list (each is one draw with its own material inputs).
inline constexpr size_t kMaxSceneObjects = 256;

// The most points a `"mesh": {"points": [...]}` may list.
inline constexpr size_t kMaxPoints = 1u << 20;

// Scene files larger than this are refused before parsing.
inline constexpr uint64_t kMaxSceneFileBytes = uint64_t(16) << 20;

// Reads and validates the scene file at `path`. Relative paths inside it (material, mesh, texture
// parameters) are resolved against the file's directory. An OBJ mesh is loaded; textures are not.
std::optional<Scene> loadScene(const std::string& path, DiagnosticList& diags,
                               const SceneLimits& limits = {});

// As loadScene, from text; `path` names the document in diagnostics and anchors relative paths.
std::optional<Scene> parseScene(const std::string& text, const std::string& path, DiagnosticList& diags,
                                const SceneLimits& limits = {});

}  // namespace fenyx
