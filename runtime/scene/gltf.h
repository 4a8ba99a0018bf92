// glTF 2.0 meshes (`"mesh": "model.gltf"` or `"model.glb"` in a scene), read by Debian's tinygltf
// and flattened into one fenyx::Mesh: every primitive of every mesh of the default scene, baked by
// its node's world transform. README.md in this folder gives the rules in full.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "base/path_policy.h"
#include "scene/mesh.h"
#include "scene/meshes.h"

namespace fenyx {

// The most vertices (and the most triangle corners) a glTF mesh may bake into, as for OBJ files.
inline constexpr size_t kMaxGltfVertices = kMaxObjVertices;
// Each file tinygltf reads (the .gltf or .glb, its .bin buffers, the images it reads but fenyx
// never decodes) is at most this large, and all of them together at most kMaxGltfTotalBytes.
inline constexpr uint64_t kMaxGltfFileBytes = uint64_t(256) << 20;
inline constexpr uint64_t kMaxGltfTotalBytes = uint64_t(512) << 20;
// The JSON of a .gltf (or a .glb's JSON chunk) is held as a tree by tinygltf: at most 64 MiB, as
// a graph, and nested at most 64 deep, as graphs and scenes.
inline constexpr uint64_t kMaxGltfJsonBytes = uint64_t(64) << 20;
inline constexpr size_t kMaxGltfJsonDepth = 64;

struct GltfOptions {
  // Where the files a glTF names may lie: the same rule as for the scene's own paths
  // (base/path_policy.h), judged against the scene document that named the glTF ("" to judge
  // against the glTF file itself).
  std::string documentPath;
  PathPolicy paths;
  size_t maxVertices = kMaxGltfVertices;  // and triangle corners; tests lower it
  // Which primitives to bake: those under the nodes of `scene` (-1: the default scene, else scene
  // 0, else every root node), and, when `material` is set, only those whose material it is (-1: the
  // primitives that name none). `fenyx import` draws each glTF material as an object of its own.
  int scene = -1;
  std::optional<int> material;
};

// Loads `path` (.gltf: JSON with external or data-URI buffers; .glb: binary). On failure `error`
// is one lower-case phrase without the path and `mesh` is untouched. Errors: a missing, unreadable
// or oversized file or buffer, a file outside the policy, invalid JSON or GLB, a version other than
// 2.x, an index (scene, node, mesh, accessor, buffer view, buffer) out of range, a node cycle or a
// node with two parents, accessors outside their buffer view or buffer, wrong accessor types or
// component types, byteStride smaller than an element, sparse accessors, non-finite values,
// indices out of range, primitive modes other than triangles, strips and fans, required
// extensions, no triangles, and more than options.maxVertices vertices or corners.
bool loadGltf(const std::string& path, const GltfOptions& options, Mesh& mesh, std::string& error);

}  // namespace fenyx
