// A scene mesh that is part of a glTF ({"gltf": FILE, "scene": S, "material": M}, what `fenyx
// import` writes): each selection draws only its primitives, two selections of one file are two
// meshes, and every bad member is an error at its pointer.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "gltf_writer.h"
#include "scene/scene.h"
#include "test_support.h"

namespace fenyx {
namespace {

namespace fs = std::filesystem;

// Two triangles of material 0 and one of material 1 (in one mesh of two primitives), and a second
// scene holding only the material-1 node.
std::string writeModel(const fs::path& dir) {
  test::GltfWriter w;
  const int a = w.floats({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, "VEC3");
  const int ia = w.accessor(std::vector<uint16_t>{0, 1, 2, 1, 3, 2}, "SCALAR", 5123);
  const int b = w.floats({0, 0, 1, 1, 0, 1, 0, 1, 1}, "VEC3");
  using Json = nlohmann::ordered_json;
  Json first = {{"attributes", {{"POSITION", a}}}, {"indices", ia}, {"material", 0}};
  Json second = {{"attributes", {{"POSITION", b}}}, {"material", 1}};
  Json unnamed = {{"attributes", {{"POSITION", b}}}};
  w.doc["meshes"] = Json::array();
  w.doc["meshes"].push_back({{"primitives", Json::array({first, second})}});
  w.doc["meshes"].push_back({{"primitives", Json::array({unnamed})}});
  w.doc["nodes"] = Json::array({Json{{"mesh", 0}}, Json{{"mesh", 1}}});
  w.doc["scenes"] = Json::array({Json{{"nodes", {0}}}, Json{{"nodes", {1}}}});
  w.doc["scene"] = 0;
  std::ofstream(dir / "model.gltf") << w.dataUriGltf();
  return (dir / "s.json").string();
}

std::string sceneText(const std::string& objects) {
  return R"({"fenyx": 1, "camera": {"eye": [0, 0, 5], "perspective": {"fov_y_deg": 40}}, "objects": [)" +
         objects + "]}";
}

TEST(GltfSelection, EachSelectionDrawsOnlyItsPrimitives) {
  test::TempDir dir;
  const std::string path = writeModel(dir.path());
  DiagnosticList diags;
  const std::optional<Scene> s = parseScene(sceneText(R"(
      {"material": "m.json", "mesh": {"gltf": "model.gltf", "material": 0}},
      {"material": "m.json", "mesh": {"gltf": "model.gltf", "scene": 0, "material": 1}},
      {"material": "m.json", "mesh": "model.gltf"},
      {"material": "m.json", "mesh": {"gltf": "model.gltf", "scene": 1, "material": -1}})"),
                                            path, diags);
  ASSERT_TRUE(s) << diags.format();
  EXPECT_EQ(s->objects[0].mesh->indices.size(), 6u) << "material 0: two triangles";
  EXPECT_EQ(s->objects[1].mesh->indices.size(), 3u) << "material 1: one";
  EXPECT_EQ(s->objects[2].mesh->indices.size(), 9u) << "the whole default scene";
  EXPECT_EQ(s->objects[3].mesh->indices.size(), 3u) << "scene 1's primitive without a material";
  EXPECT_NE(s->objects[0].mesh.get(), s->objects[1].mesh.get());
  EXPECT_NE(s->objects[0].meshName, s->objects[1].meshName);
}

// The scene's meshes share one bound: distinct selections of one file each stayed within a mesh's
// bound, so 256 of them multiplied it (200 GB for a 10 MB glTF). Material 0 (4 vertices, 6 corners)
// fits a bound of 8, as does material 1 (3 and 3) alone, but not beside it; the whole scene again
// is the cached mesh, free. Every mesh is counted once, however many objects name it.
TEST(GltfSelection, TheScenesMeshesShareOneBound) {
  test::TempDir dir;
  const std::string path = writeModel(dir.path());
  SceneLimits limits;
  limits.maxMeshVertices = 8;
  DiagnosticList diags;
  EXPECT_TRUE(parseScene(sceneText(R"({"material": "m.json", "mesh": {"gltf": "model.gltf", "material": 0}},
      {"material": "m.json", "mesh": {"gltf": "model.gltf", "material": 0}})"),
                         path, diags, limits))
      << diags.format();
  EXPECT_FALSE(parseScene(sceneText(R"({"material": "m.json", "mesh": {"gltf": "model.gltf", "material": 0}},
      {"material": "m.json", "mesh": {"gltf": "model.gltf", "material": 1}})"),
                          path, diags, limits));
  EXPECT_EQ(diags.format(),
            path +
                ": /objects/1/mesh: error: cannot load mesh 'model.gltf': the mesh has more than 2 vertices "
                "or triangle corners (what the scene's meshes before it leave of the 8 they may hold "
                "together)\n");
}

TEST(GltfSelection, BadMembersAreErrorsAtTheirPointers) {
  test::TempDir dir;
  const std::string path = writeModel(dir.path());
  auto diagnose = [&](const std::string& mesh) {
    DiagnosticList diags;
    EXPECT_FALSE(parseScene(sceneText(R"({"material": "m.json", "mesh": )" + mesh + "}"), path, diags));
    return diags.format();
  };
  EXPECT_EQ(diagnose(R"({"gltf": "model.gltf", "material": -2})"),
            path + ": /objects/0/mesh/material: error: expected an integer from -1 to 1000000, got -2\n");
  EXPECT_EQ(diagnose(R"({"gltf": "model.gltf", "scene": 0.5})"),
            path + ": /objects/0/mesh/scene: error: expected an integer from 0 to 1000000, got 0.5\n");
  EXPECT_EQ(
      diagnose(R"({"gltf": "model.obj"})"),
      path + ": /objects/0/mesh/gltf: error: expected a path to a .gltf or .glb file, got 'model.obj'\n");
  EXPECT_EQ(
      diagnose(R"({"gltf": "model.gltf", "scene": 7})"),
      path +
          ": /objects/0/mesh: error: cannot load mesh 'model.gltf': scene 7 does not exist (the file has 2 "
          "scenes)\n");
  EXPECT_EQ(
      diagnose(R"({"gltf": "model.gltf", "material": 5})"),
      path +
          ": /objects/0/mesh: error: cannot load mesh 'model.gltf': the scene has no triangles of material "
          "5\n");
  EXPECT_NE(diagnose(R"({"gltf": "model.gltf", "materials": 0})").find("/objects/0/mesh/materials: error:"),
            std::string::npos);
}

}  // namespace
}  // namespace fenyx
