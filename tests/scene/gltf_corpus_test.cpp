// Every glTF file of Debian's assimp-testmodels: the broken ones (and the glTF 1.0 ones, which
// tinygltf does not read) are refused with one line naming what is wrong; every other one loads.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "scene/gltf.h"

namespace fenyx {
namespace {

namespace fs = std::filesystem;

const fs::path kModels = "/usr/share/assimp/models";

// glTF 2.0 files that are broken for meshes, and the phrase their diagnostic must contain.
const std::map<std::string, std::string> kBroken = {
    {"glTF2/BoxBadNormals-glTF-Binary/BoxBadNormals.glb", "NORMAL of vertex 0 has length 0"},
    {"glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb",
     "(POSITION) has a non-finite value in element 0"},
    {"glTF2/IncorrectVertexArrays/Cube.gltf", "primitive mode 1 (lines) is not supported"},
    {"glTF2/IndexOutOfRange/AllIndicesOutOfRange.gltf",
     "index 0 is 65535, but the primitive has 24 vertices"},
    {"glTF2/IndexOutOfRange/IndexOutOfRange.gltf", "index 0 is 255, but the primitive has 24 vertices"},
    {"glTF2/MissingBin/BoxTextured.gltf", "cannot read buffer 'BoxTextured0.bin': file not found"},
    {"glTF2/RecursiveNodes/RecursiveNodes.gltf", "node 0 is its own ancestor"},
    // Its `scene` is a string; its buffer is not shipped beside it either, which is found first.
    {"glTF2/SchemaFailures/sceneWrongType.gltf", "cannot read buffer 'BoxTextured0.bin': file not found"},
    {"glTF2/TestNoRootNode/NoScene.gltf", "the default scene 0 does not exist (the file has 0 scenes)"},
    {"glTF2/TestNoRootNode/SceneWithoutNodes.gltf", "the default scene has no triangles"},
    // Draco-compressed accessors have no buffer view: tinygltf refuses them.
    {"glTF2/draco/2CylinderEngine.gltf", "invalid gltf file: accessor[0] invalid bufferView"},
    // `primitives` is an object: tinygltf skips it, leaving nothing to draw.
    {"glTF2/wrongTypes/badArray.gltf", "the default scene has no triangles"},
};

// The glTF Asset Generator's primitive modes: 0-3 and 7-10 are points, lines, line loops and
// line strips (fenyx draws triangles), the others triangles, strips and fans.
std::string primitiveModeCase(const std::string& name, int& mode) {
  const std::string prefix = "Mesh_PrimitiveMode_";
  const size_t at = name.find(prefix);
  if (at == std::string::npos) return "";
  const int n = std::stoi(name.substr(at + prefix.size(), 2));
  if ((n >= 4 && n <= 6) || n >= 11) return "";
  mode = n <= 3 ? n : n - 7;
  static const char* kNames[] = {"points", "lines", "line loop", "line strip"};
  return "primitive mode " + std::to_string(mode) + " (" + kNames[mode] + ") is not supported";
}

std::vector<std::string> corpus() {
  std::vector<std::string> files;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(kModels, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    const std::string rel = fs::relative(it->path(), kModels).string();
    const std::string ext = it->path().extension().string();
    if (it->is_regular_file() && (ext == ".gltf" || ext == ".glb") &&
        (rel.starts_with("glTF/") || rel.starts_with("glTF2/")))
      files.push_back(rel);
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(GltfCorpus, BrokenFilesAreRefusedAndTheRestLoad) {
  if (!fs::is_directory(kModels / "glTF2"))
    GTEST_SKIP() << kModels << " is absent: install Debian's assimp-testmodels";
  const std::vector<std::string> files = corpus();
  ASSERT_GE(files.size(), 50u) << "the package's glTF files were not found";
  size_t loaded = 0, refused = 0;
  for (const std::string& rel : files) {
    SCOPED_TRACE(rel);
    Mesh mesh;
    std::string error;
    GltfOptions options;
    options.paths.allowedDirs = {kModels.string()};
    const bool ok = loadGltf((kModels / rel).string(), options, mesh, error);
    int mode = -1;
    std::string expected = primitiveModeCase(rel, mode);
    if (auto it = kBroken.find(rel); it != kBroken.end()) expected = it->second;
    if (rel.starts_with("glTF/")) {
      // glTF 1.0: refused, by version where the file says it, else as tinygltf cannot read it.
      EXPECT_FALSE(ok);
      EXPECT_TRUE(error.starts_with("unsupported gltf version '1.0'") ||
                  error.starts_with("invalid gltf file: "))
          << error;
    } else if (!expected.empty()) {
      EXPECT_FALSE(ok);
      EXPECT_NE(error.find(expected), std::string::npos) << error;
    } else {
      EXPECT_TRUE(ok) << error;
      EXPECT_GT(mesh.indices.size(), 0u);
      EXPECT_EQ(mesh.indices.size() % 3, 0u);
      for (uint32_t i : mesh.indices) ASSERT_LT(i, mesh.vertices.size());
    }
    if (!ok) {
      ++refused;
      EXPECT_FALSE(error.empty());
      EXPECT_TRUE(std::none_of(error.begin(), error.end(), [](char c) { return (unsigned char)c < 0x20; }))
          << "a diagnostic is one printable line";
    } else {
      ++loaded;
    }
  }
  EXPECT_GE(loaded, 20u);
  EXPECT_GE(refused, 25u);
}

}  // namespace
}  // namespace fenyx
