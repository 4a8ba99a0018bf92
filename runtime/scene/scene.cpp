// loadScene / parseScene: the top level of the scene document, its parameters and its mesh; the
// world, camera and lights have their own files (scene_sections.h).
#include "scene/scene.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <new>
#include <string_view>

#include "base/names.h"
#include "scene/file_io.h"
#include "scene/gltf.h"
#include "scene/json_read.h"
#include "scene/meshes.h"
#include "scene/scene_sections.h"

namespace fenyx {
namespace {

using json::Json;
namespace fs = std::filesystem;

// Relative paths are relative to the scene file's directory (formats-v1 section 2), and every path
// the scene names must stay inside its folder tree or an allowed one (base/path_policy.h).
struct PathResolver {
  std::string scenePath;
  fs::path dir;
  const PathPolicy& policy;

  std::optional<std::string> operator()(const std::string& written, const std::string& pointer,
                                        json::Reporter& r) const {
    std::string resolved = (dir / written).lexically_normal().string();
    if (std::string outside = checkNamedPath(resolved, scenePath, policy, written); !outside.empty()) {
      r.error(pointer, outside);
      return std::nullopt;
    }
    return resolved;
  }
};

void readVersion(const Json& v, json::Reporter& r) {
  const bool integer = v.isNumber() && v.integerToken;
  if (integer && v.number != 1)
    r.error("/fenyx", "unsupported format version " + jsonNumberText(v) + " (expected 1)");
  else if (!integer)
    r.error("/fenyx", "expected the integer 1, got " +
                          (v.isNumber() ? jsonNumberText(v) : std::string(jsonKindName(v.kind))));
}

std::optional<std::string> readPath(const Json& v, const std::string& pointer, json::Reporter& r) {
  auto s = json::readString(v, pointer, r);
  if (s && s->empty()) {
    r.error(pointer, "expected a path, got an empty string");
    return std::nullopt;
  }
  return s;
}

// A parameter value: a number, an array of 2 to 4 numbers (9 or 16: a float3x3 or float4x4, by
// columns), true or false (or an array of 2 to 4 of them), or a texture's PNG path. Whether the
// graph has the parameter, and of which type (whole numbers for an int, booleans for a bool), is
// for whoever loads the graph to check.
void readParameters(const Json& v, const std::string& at, const PathResolver& resolve,
                    std::vector<ParameterOverride>& out, json::Reporter& r) {
  if (!v.isObject()) {
    r.error(at, "expected an object of parameter values, got " + std::string(jsonKindName(v.kind)));
    return;
  }
  for (const auto& [name, value] : v.members) {
    if (name == "comment" || name == "description") continue;  // allowed everywhere, as elsewhere
    const std::string pointer = jsonPointerAppend(at, name);
    ParameterOverride p{name, value, pointer, {}};
    bool ok = true;
    if (!isIdentifier(name)) {
      r.error(pointer, "parameter name " + json::quote(name) + " is not an identifier");
      ok = false;
    } else if (value.isNumber()) {
      ok = json::readNumber(value, pointer, r).has_value();
    } else if (value.kind == JsonValue::Kind::Bool) {
    } else if (value.isArray() && !value.items.empty() && value.items[0].kind == JsonValue::Kind::Bool) {
      const size_t n = value.items.size();
      ok = n >= 2 && n <= 4;
      if (!ok) r.error(pointer, "expected an array of 2 to 4 booleans, got " + std::to_string(n));
      for (size_t i = 0; ok && i < n; ++i)
        if (value.items[i].kind != JsonValue::Kind::Bool) {
          r.error(jsonPointerAppend(pointer, i),
                  "expected true or false (the array's first element is a "
                  "boolean), got " +
                      std::string(jsonKindName(value.items[i].kind)));
          ok = false;
        }
    } else if (value.isArray()) {
      const size_t n = value.items.size();
      ok = (n >= 2 && n <= 4) || n == 9 || n == 16;
      if (ok)
        ok = json::readNumbers(value, pointer, n, r).has_value();
      else
        r.error(pointer, "expected an array of 2 to 4, 9 or 16 numbers, got " + std::to_string(n) +
                             (n == 1 ? " element" : " elements"));
    } else if (value.isString()) {
      auto path = readPath(value, pointer, r);
      if (path) path = resolve(*path, pointer, r);
      ok = path.has_value();
      if (path) p.resolvedPath = *path;
    } else {
      r.error(pointer,
              "expected a number, an array of 2 to 4, 9 or 16 numbers, a boolean or a png path, got " +
                  std::string(jsonKindName(value.kind)));
      ok = false;
    }
    if (ok) out.push_back(std::move(p));
  }
}

// Whether `s` ends in `ext` (lower case), in any case.
bool endsWith(const std::string& s, std::string_view ext) {
  if (s.size() < ext.size()) return false;
  std::string tail = s.substr(s.size() - ext.size());
  std::transform(tail.begin(), tail.end(), tail.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return tail == ext;
}

// {"points": [[x, y, z], ...]}: a point list for sprite materials (model space, as any mesh).
// `at`: the mesh member's place.
std::shared_ptr<const Mesh> readPoints(const Json& v, const std::string& at, json::Reporter& r) {
  if (!json::checkObject(v, at, {"points"}, r)) return nullptr;
  const Json* points = json::required(v, at, "points", r);
  if (!points) return nullptr;
  if (!points->isArray() || points->items.empty() || points->items.size() > kMaxPoints) {
    r.error(at + "/points", "expected an array of 1 to " + std::to_string(kMaxPoints) + " points [x, y, z]");
    return nullptr;
  }
  auto mesh = std::make_shared<Mesh>();
  mesh->points = true;
  for (size_t i = 0; i < points->items.size(); ++i) {
    const auto p = json::readVec3(points->items[i], at + "/points/" + std::to_string(i), r);
    if (!p) continue;
    mesh->vertices.push_back(
        Vertex{{float((*p)[0]), float((*p)[1]), float((*p)[2])}, {0.0f, 0.0f, 1.0f}, {0.0f, 0.0f}});
    mesh->indices.push_back(uint32_t(mesh->indices.size()));
  }
  return mesh;
}

// The meshes a scene has loaded, by resolved name and selection: objects that name the same mesh
// share it, so a scene's memory grows with its distinct meshes, not with its objects. Together they
// hold at most kMaxGltfVertices vertices and as many triangle corners, the bound of one mesh, so
// that distinct selections of one file (each of a glTF's materials, its scenes) cannot multiply it.
struct MeshCache {
  size_t limit = kMaxGltfVertices;  // SceneLimits::maxMeshVertices
  std::map<std::string, std::shared_ptr<const Mesh>> byKey;
  size_t vertices = 0, corners = 0;  // of every mesh in byKey

  // What a mesh loaded next may hold of each.
  size_t left() const { return limit - std::min(std::max(vertices, corners), limit); }
};

// An object's "mesh" member (`object` holds it; `at` is the object's place, "" or "/objects/N").
// An integer from `min` to 1,000,000 (a glTF index: -1 only where "none" is meant).
std::optional<int> readGltfIndex(const Json& v, const std::string& pointer, int min, json::Reporter& r) {
  if (!v.isNumber() || !v.integerToken || v.number < min || v.number > 1e6) {
    r.error(pointer, "expected an integer from " + std::to_string(min) + " to 1000000, got " +
                         (v.isNumber() ? jsonNumberText(v) : std::string(jsonKindName(v.kind))));
    return std::nullopt;
  }
  return int(v.number);
}

// {"gltf": "model.gltf", "scene": S, "material": M}: part of a glTF, the primitives of scene S
// (default: the file's default scene) whose material is M (-1: those with none; default: all).
bool readGltfSelection(const Json& v, const std::string& at, std::string& name, GltfOptions& options,
                       json::Reporter& r) {
  if (!json::checkObject(v, at, {"gltf", "scene", "material"}, r, "a glTF mesh selection")) return false;
  const size_t errorsBefore = r.errorCount();
  if (auto path = json::requiredMember(v, at, "gltf", readPath, r)) name = *path;
  if (const Json* s = json::member(v, "scene"))
    if (auto scene = readGltfIndex(*s, at + "/scene", 0, r)) options.scene = *scene;
  if (const Json* m = json::member(v, "material"))
    if (auto material = readGltfIndex(*m, at + "/material", -1, r)) options.material = *material;
  if (r.errorCount() > errorsBefore) return false;
  if (!endsWith(name, ".gltf") && !endsWith(name, ".glb")) {
    r.error(at + "/gltf", "expected a path to a .gltf or .glb file, got " + json::quote(name));
    return false;
  }
  return true;
}

void readMesh(const Json& object, const std::string& at, const PathResolver& resolve, MeshCache& cache,
              SceneObject& out, json::Reporter& r) {
  const std::string pointer = at + "/mesh";
  GltfOptions selection;
  std::optional<std::string> name;
  std::string pathPointer = pointer;  // where the file's name is
  if (const Json* m = json::member(object, "mesh"); m && m->isObject()) {
    if (!json::member(*m, "gltf")) {
      out.mesh = readPoints(*m, pointer, r);
      out.meshName = "points";
      return;
    }
    name.emplace();
    pathPointer = pointer + "/gltf";
    if (!readGltfSelection(*m, pointer, *name, selection, r)) return;
  } else {
    name = json::optionalMember(object, at, "mesh", std::string("plane"), readPath, r);
  }
  if (!name) return;
  const bool builtIn = *name == "plane" || *name == "sphere" || *name == "cube";
  const bool gltf = endsWith(*name, ".gltf") || endsWith(*name, ".glb");
  if (!builtIn && !gltf && !endsWith(*name, ".obj")) {
    r.error(pointer, "unknown mesh " + json::quote(*name) +
                         " (expected plane, sphere, cube or a path to a .obj, .gltf or .glb file)");
    return;
  }
  std::string key = *name;
  if (!builtIn) {
    const std::optional<std::string> resolved = resolve(*name, pathPointer, r);
    if (!resolved) return;
    key = *resolved;
  }
  std::string file = key;
  if (selection.scene >= 0) key += "#scene=" + std::to_string(selection.scene);
  if (selection.material) key += "#material=" + std::to_string(*selection.material);
  out.meshName = key;
  if (auto cached = cache.byKey.find(key); cached != cache.byKey.end()) {
    out.mesh = cached->second;
    return;
  }
  auto mesh = std::make_shared<Mesh>();
  if (*name == "plane") {
    *mesh = makePlane();
  } else if (*name == "sphere") {
    *mesh = makeSphere();
  } else if (*name == "cube") {
    *mesh = makeCube();
  } else {
    std::string error;
    // A glTF's buffers are held to the scene's path policy, as the scene's own paths are.
    selection.documentPath = resolve.scenePath;
    selection.paths = resolve.policy;
    selection.maxVertices = std::min(selection.maxVertices, cache.left());
    const bool loaded = gltf ? loadGltf(file, selection, *mesh, error) : loadObj(file, *mesh, error);
    if (!loaded && selection.maxVertices < kMaxGltfVertices)  // the limit left by the other meshes
      if (const size_t at = error.find(" (the limit)"); at != std::string::npos)
        error.replace(at, std::string(" (the limit)").size(),
                      " (what the scene's meshes before it leave of the " + std::to_string(cache.limit) +
                          " they may hold together)");
    if (!loaded) {
      // The OBJ reader names the file it was given (FILE:LINE: ...): name it as the scene wrote it.
      if (error.starts_with(file + ":")) error.replace(0, file.size(), *name);
      r.error(pointer, "cannot load mesh " + json::quote(*name) + ": " + error);
      return;
    }
  }
  if (std::max(mesh->vertices.size(), mesh->indices.size()) > cache.left()) {
    r.error(pointer,
            "mesh " + json::quote(*name) + " has " + std::to_string(mesh->vertices.size()) +
                " vertices and " + std::to_string(mesh->indices.size()) +
                " triangle corners, more than the scene's meshes may hold beside the ones before it (" +
                std::to_string(cache.limit) + " of each together)");
    return;
  }
  cache.vertices += mesh->vertices.size();
  cache.corners += mesh->indices.size();
  out.mesh = mesh;
  cache.byKey.emplace(key, std::move(mesh));
}

// The members of one object, at `at` in `v` (the document's root for the single-object form).
std::optional<SceneObject> readObject(const Json& v, const std::string& at, const PathResolver& resolve,
                                      MeshCache& meshes, json::Reporter& r) {
  const size_t errorsBefore = r.errorCount();
  SceneObject object;
  object.pointer = at;
  if (auto m = json::requiredMember(v, at, "material", readPath, r))
    if (auto resolved = resolve(*m, at + "/material", r)) object.materialPath = *resolved;
  if (const Json* p = json::member(v, "parameters"))
    readParameters(*p, at + "/parameters", resolve, object.parameters, r);
  readMesh(v, at, resolve, meshes, object, r);
  if (const Json* w = json::member(v, "world")) {
    if (auto world = sceneio::readWorld(*w, at + "/world", r)) {
      object.world = world->matrix;
      object.normalMatrix = world->normalMatrix;
    }
  }
  if (r.errorCount() > errorsBefore) return std::nullopt;
  return object;
}

// The members an object holds, which the objects form gives per object and never at the top level.
const std::initializer_list<std::string_view> kObjectMembers = {"material", "parameters", "mesh", "world"};

void readObjects(const Json& root, const PathResolver& resolve, size_t maxMeshVertices, Scene& scene,
                 json::Reporter& r) {
  MeshCache meshes;
  meshes.limit = maxMeshVertices;
  const Json* list = json::member(root, "objects");
  if (!list) {  // the single-object form of formats-v1
    if (auto object = readObject(root, "", resolve, meshes, r)) scene.objects.push_back(std::move(*object));
    return;
  }
  for (std::string_view key : kObjectMembers)
    if (json::member(root, key))
      r.error("/" + std::string(key),
              "a scene with \"objects\" gives each object its own material, "
              "parameters, mesh and world; move '" +
                  std::string(key) + "' into the objects");
  if (!list->isArray() || list->items.empty() || list->items.size() > kMaxSceneObjects) {
    r.error("/objects", "expected an array of 1 to " + std::to_string(kMaxSceneObjects) + " objects, got " +
                            (list->isArray() ? std::to_string(list->items.size()) + " elements"
                                             : std::string(jsonKindName(list->kind))));
    return;
  }
  for (size_t i = 0; i < list->items.size(); ++i) {
    const std::string at = "/objects/" + std::to_string(i);
    if (!json::checkObject(list->items[i], at, kObjectMembers, r, "a scene object")) continue;
    if (auto object = readObject(list->items[i], at, resolve, meshes, r))
      scene.objects.push_back(std::move(*object));
  }
}

void readColorMember(const Json& root, const char* key, math::Vec4& out, json::Reporter& r) {
  if (auto c = json::optionalMember(root, "", key, out, json::readColor, r)) out = *c;
}

std::optional<Scene> parse(const std::string& text, const std::string& path, DiagnosticList& diags,
                           const SceneLimits& limits) {
  const std::optional<Json> doc = json::parseDocument(text, path, diags);
  if (!doc) return std::nullopt;
  const Json& root = *doc;
  json::Reporter r(root, path);
  Scene scene;
  scene.path = path;
  const PathResolver resolve{path, fs::path(path).parent_path(), limits.paths};

  if (json::checkObject(root, "",
                        {"fenyx", "material", "parameters", "mesh", "world", "objects", "camera", "ambient",
                         "lights", "width", "height", "background", "post", "time", "output_encoding"},
                        r)) {
    if (const Json* v = json::required(root, "", "fenyx", r)) readVersion(*v, r);
    readObjects(root, resolve, limits.maxMeshVertices, scene, r);
    if (const Json* v = json::member(root, "post"))
      if (auto post = readPath(*v, "/post", r))
        if (auto resolved = resolve(*post, "/post", r)) scene.postPath = *resolved;
    if (const Json* v = json::required(root, "", "camera", r)) {
      if (auto camera = sceneio::readCamera(*v, r)) scene.camera = *camera;
    }
    readColorMember(root, "ambient", scene.ambient, r);
    if (const Json* v = json::member(root, "lights")) {
      if (auto lights = sceneio::readLights(*v, limits.maxLights, r)) scene.lights = std::move(*lights);
    }
    auto dimension = [&](const char* key, uint32_t& out) {
      auto read = [&](const Json& v, const std::string& pointer, json::Reporter& rep) {
        return json::readPositiveInt(v, pointer, limits.maxImageDimension, key, rep);
      };
      if (auto n = json::optionalMember(root, "", key, out, read, r)) out = *n;
    };
    dimension("width", scene.width);
    dimension("height", scene.height);
    readColorMember(root, "background", scene.background, r);
    if (const Json* v = json::member(root, "time"))
      if (auto t = json::readNumber(*v, "/time", r)) {
        // Float time loses milliseconds past about 16,000 s; beyond a million seconds, whole ones.
        if (std::abs(*t) > kMaxSceneTime)
          r.error("/time", "expected seconds from -1e6 to 1e6, got " + jsonNumberText(*v));
        else
          scene.time = *t;
      }
    if (const Json* v = json::member(root, "output_encoding"))
      if (auto encoding = json::readString(*v, "/output_encoding", r)) {
        if (*encoding == "srgb" || *encoding == "linear")
          scene.srgbOutput = *encoding == "srgb";
        else
          r.error("/output_encoding",
                  "unknown output encoding '" + *encoding + "' (expected linear or srgb)");
      }
  }
  if (r.errorCount() > 0) {
    r.flush(diags);
    return std::nullopt;
  }
  scene.view = lookAt(scene.camera.eye, scene.camera.target, scene.camera.up);
  scene.projection = projectionMatrix(scene.camera, double(scene.width) / double(scene.height));
  scene.viewProjection = scene.projection * scene.view;
  return scene;
}

}  // namespace

std::optional<Scene> parseScene(const std::string& text, const std::string& path, DiagnosticList& diags,
                                const SceneLimits& limits) {
  try {
    return parse(text, path, diags, limits);
  } catch (const std::bad_alloc&) {
    throw;                             // not the scene's fault: the command's boundary reports it (exit 3)
  } catch (const std::exception& e) {  // never a crash
    diags.error(path, "", std::string("internal error while reading the scene: ") + e.what());
    return std::nullopt;
  }
}

std::optional<Scene> loadScene(const std::string& path, DiagnosticList& diags, const SceneLimits& limits) {
  std::string text, error;
  if (!readFileCapped(path, kMaxSceneFileBytes, text, error)) {
    diags.error(path, "", error);
    return std::nullopt;
  }
  return parseScene(text, path, diags, limits);
}

}  // namespace fenyx
