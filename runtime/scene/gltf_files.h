// Internal to gltf.cpp: the file access tinygltf is given (its FsCallbacks). Every file a glTF
// names goes through fenyx's one reader of input files (base/input_file.h: regular files only,
// bounded) and the scene's path policy (base/path_policy.h), and nothing else is opened: no search
// of the working directory, no `~` or `$VAR` expansion, no writes.
#pragma once

#include <tiny_gltf.h>

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "math/linalg.h"
#include "scene/gltf.h"
#include "scene/mesh.h"

namespace fenyx::gltfio {

struct FileReads {
  GltfOptions policy;
  std::string gltfPath;    // the .gltf or .glb, whose folder its relative URIs are resolved against
  uint64_t bytesLeft = 0;  // of kMaxGltfTotalBytes, after the files read so far
  // Each failed read: the path tinygltf asked for and why, to name the file tinygltf fails on.
  struct Failure {
    std::string path, message;
  };
  std::vector<Failure> failures;
};

// The callbacks; `reads` is their user data and must outlive the load.
tinygltf::FsCallbacks fileCallbacks(FileReads& reads);

// The folder tinygltf joins relative URIs to: the glTF file's own, "." for a bare file name.
std::string baseDirOf(const std::string& gltfPath);

// The JSON text of a .gltf, or of a .glb's JSON chunk: "" when it may go to tinygltf, else why
// not. Over kMaxGltfJsonBytes, or nested deeper than kMaxGltfJsonDepth (tinygltf converts `extras`
// and `extensions` recursively: 200,000 nested arrays overflowed the stack).
std::string checkJsonText(std::string_view json);

// The JSON chunk of a .glb, as its header gives it (cut to the file), for checkJsonText.
std::string_view glbJsonChunk(std::string_view glb);

// tinygltf's error text made into one diagnostic phrase: the read failure it reports (with the
// reason fenyx's reader gave), else its first line, lower-cased, without a trailing period.
std::string describeLoadError(const std::string& tinygltfError, const FileReads& reads);

// Reads the glTF at `path` into `model` under options' policy and limits, with `images` deciding
// what becomes of each image's bytes (nullptr: they are dropped, as for meshes); checks the version
// and the geometry extensions required. "" on success, else one diagnostic phrase.
std::string readModel(const std::string& path, const GltfOptions& options, tinygltf::Model& model,
                      tinygltf::LoadImageDataFunction images, void* imageData);

// Bakes the primitives `options` selects (scene, material, maxVertices) of an already read model
// into `mesh`, as loadGltf does: "" on success, else the phrase loadGltf would give.
std::string bakeModel(const tinygltf::Model& model, const GltfOptions& options, Mesh& mesh);

// "" when the file is glTF 2.x and needs no geometry extension fenyx lacks.
std::string checkVersion(const tinygltf::Model& model);

// Visits every node under `scene` (-1: the default scene, as GltfOptions says), parents before
// children, with its world transform; the hierarchy is checked first (children in range, one
// parent each, no cycles). Stops at the first non-empty string `visit` returns and returns it.
std::string visitNodes(const tinygltf::Model& model, int scene,
                       const std::function<std::string(int, const math::Mat4&)>& visit);

}  // namespace fenyx::gltfio
