// The "objects" form of the scene document: each object's members where the document puts them,
// one mesh shared by the objects that name it, and every error at its object's pointer.
#include <gtest/gtest.h>

#include <string>

#include "scene/scene.h"

namespace fenyx {
namespace {

const char* kCamera = R"("camera": {"eye": [0, 0, 5], "orthographic": {"half_height": 1}})";

std::string doc(const std::string& members) {
  return std::string(R"({"fenyx": 1, )") + kCamera + ", " + members + "}";
}

std::optional<Scene> parse(const std::string& text, DiagnosticList& diags) {
  return parseScene(text, "scenes/s.json", diags);
}

std::string diagnose(const std::string& text) {
  DiagnosticList diags;
  const std::optional<Scene> scene = parse(text, diags);
  EXPECT_EQ(scene.has_value(), !diags.hasErrors());
  return diags.format();
}

TEST(SceneObjects, EachObjectHasItsOwnMaterialParametersMeshAndWorld) {
  DiagnosticList diags;
  const std::optional<Scene> s = parse(doc(R"("objects": [
      {"material": "a.json", "parameters": {"kd": [1, 0, 0, 1]}, "mesh": "sphere",
       "world": {"translate": [1, 2, 3]}},
      {"material": "b.json", "comment": "defaults: the plane, no transform"},
      {"material": "a.json", "mesh": "sphere", "parameters": {"kd": 0.5}}])"),
                                       diags);
  ASSERT_TRUE(s) << diags.format();
  ASSERT_EQ(s->objects.size(), 3u);
  const SceneObject &a = s->objects[0], &b = s->objects[1], &c = s->objects[2];
  EXPECT_EQ(a.pointer, "/objects/0");
  EXPECT_EQ(a.materialPath, "scenes/a.json") << "relative to the scene file";
  ASSERT_EQ(a.parameters.size(), 1u);
  EXPECT_EQ(a.parameters[0].pointer, "/objects/0/parameters/kd");
  EXPECT_EQ(a.meshName, "sphere");
  EXPECT_EQ(a.world.at(0, 3), 1);
  EXPECT_EQ(a.world.at(2, 3), 3);
  EXPECT_EQ(b.materialPath, "scenes/b.json");
  EXPECT_TRUE(b.parameters.empty());
  EXPECT_EQ(b.meshName, "plane");
  EXPECT_EQ(b.mesh->vertices.size(), 4u);
  EXPECT_EQ(b.world.at(0, 3), 0);
  EXPECT_EQ(c.parameters.at(0).pointer, "/objects/2/parameters/kd");
  EXPECT_EQ(a.mesh.get(), c.mesh.get()) << "objects naming the same mesh share it";
}

TEST(SceneObjects, TheSingleObjectFormIsObjectZero) {
  DiagnosticList diags;
  const std::optional<Scene> s =
      parse(doc(R"("material": "m.json", "mesh": "cube", "parameters": {"kd": 1})"), diags);
  ASSERT_TRUE(s) << diags.format();
  ASSERT_EQ(s->objects.size(), 1u);
  EXPECT_EQ(s->objects[0].pointer, "");
  EXPECT_EQ(s->objects[0].meshName, "cube");
  EXPECT_EQ(s->objects[0].parameters.at(0).pointer, "/parameters/kd");
}

TEST(SceneObjects, ErrorsNameTheirObject) {
  EXPECT_EQ(
      diagnose(doc(R"("objects": [
      {"material": "a.json", "world": {"scale": [0, 1, 1]}},
      {"mesh": "teapot", "colour": [1, 0, 0, 1]},
      {"material": "a.json", "parameters": {"bad name": 1, "kd": "x.png", "ks": null}},
      "not an object"])")),
      "scenes/s.json: /objects/0/world/scale/0: error: scale must not be zero (normals would be undefined)\n"
      "scenes/s.json: /objects/1/mesh: error: unknown mesh 'teapot' (expected plane, sphere, cube or a path "
      "to a .obj, .gltf or .glb file)\n"
      "scenes/s.json: /objects/1/colour: error: unknown key 'colour' for a scene object (expected one of: "
      "material, parameters, mesh, world)\n"
      "scenes/s.json: /objects/1/material: error: missing required key 'material'\n"
      "scenes/s.json: /objects/2/parameters/bad name: error: parameter name 'bad name' is not an "
      "identifier\n"
      "scenes/s.json: /objects/2/parameters/ks: error: expected a number, an array of 2 to 4, 9 or 16 "
      "numbers, a boolean or a png path, got null\n"
      "scenes/s.json: /objects/3: error: expected an object, got string\n");
}

TEST(SceneObjects, ObjectsAndTheTopLevelObjectMembersExcludeEachOther) {
  EXPECT_EQ(diagnose(doc(R"("material": "m.json", "mesh": "plane", "objects": [{"material": "a.json"}])")),
            "scenes/s.json: /material: error: a scene with \"objects\" gives each object its own material, "
            "parameters, mesh and world; move 'material' into the objects\n"
            "scenes/s.json: /mesh: error: a scene with \"objects\" gives each object its own material, "
            "parameters, mesh and world; move 'mesh' into the objects\n");
}

TEST(SceneObjects, TheListHoldsOneToTheLimitOfObjects) {
  EXPECT_EQ(diagnose(doc(R"("objects": [])")),
            "scenes/s.json: /objects: error: expected an array of 1 to 256 objects, got 0 elements\n");
  EXPECT_EQ(diagnose(doc(R"("objects": {"material": "a.json"})")),
            "scenes/s.json: /objects: error: expected an array of 1 to 256 objects, got object\n");
  std::string many;
  for (size_t i = 0; i <= kMaxSceneObjects; ++i)
    many += std::string(i ? ", " : "") + R"({"material": "a.json"})";
  EXPECT_EQ(diagnose(doc(R"("objects": [)" + many + "]")),
            "scenes/s.json: /objects: error: expected an array of 1 to 256 objects, got 257 elements\n");
}

}  // namespace
}  // namespace fenyx
