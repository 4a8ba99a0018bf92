#include "scene/scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "scene/meshes.h"
#include "test_support.h"

namespace fenyx {
namespace {

using math::Vec3;
using math::Vec4;
using test::TempDir;

const char* kCamera = R"("camera": {"eye": [0, 0, 5], "orthographic": {"half_height": 1}})";

// A scene document with the required fields and `extra` members.
std::string doc(const std::string& extra = "") {
  return std::string(R"({"fenyx": 1, "material": "../graphs/m.json", )") + kCamera +
         (extra.empty() ? "" : ", " + extra) + "}";
}

// These documents name files around the scene's folder ("../graphs/m.json") to test how paths
// resolve; the path policy that confines them to the folder has its own tests (reliability_tests,
// HostilePaths.*), so here every folder is allowed.
SceneLimits anywhere() {
  SceneLimits limits;
  limits.paths.allowedDirs = {"/"};
  return limits;
}

Scene parseOk(const std::string& text, const std::string& path = "scenes/s.json") {
  DiagnosticList diags;
  auto s = parseScene(text, path, diags, anywhere());
  EXPECT_TRUE(s.has_value());
  EXPECT_EQ(diags.format(), "");
  return s.value_or(Scene{});
}

void expectMat(const math::Mat4& a, const math::Mat4& b, double tol = 1e-12) {
  for (int i = 0; i < 16; ++i) EXPECT_NEAR(a.m[i], b.m[i], tol) << "element " << i;
}

void expectVec(const Vec3& a, const Vec3& b, double tol = 1e-12) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], tol) << "component " << i;
}

TEST(Scene, Defaults) {
  const Scene s = parseOk(doc());
  EXPECT_EQ(s.path, "scenes/s.json");
  EXPECT_EQ(s.objects[0].materialPath, "graphs/m.json") << "relative to the scene file's directory";
  EXPECT_TRUE(s.objects[0].parameters.empty());
  EXPECT_EQ(s.objects[0].meshName, "plane");
  EXPECT_EQ(s.objects[0].mesh->vertices.size(), makePlane().vertices.size());
  expectMat(s.objects[0].world, math::Mat4::identity());
  expectMat(s.objects[0].normalMatrix, math::Mat4::identity());
  EXPECT_EQ(s.camera.eye, (Vec3{0, 0, 5}));
  EXPECT_EQ(s.camera.target, (Vec3{0, 0, 0}));
  EXPECT_EQ(s.camera.up, (Vec3{0, 1, 0}));
  EXPECT_FALSE(s.camera.perspective);
  EXPECT_EQ(s.camera.halfHeight, 1);
  EXPECT_EQ(s.camera.nearPlane, 0.1);
  EXPECT_EQ(s.camera.farPlane, 100);
  EXPECT_EQ(s.ambient, (Vec4{0, 0, 0, 1}));
  EXPECT_EQ(s.background, (Vec4{0, 0, 0, 1}));
  EXPECT_TRUE(s.lights.empty());
  EXPECT_EQ(s.width, 256u);
  EXPECT_EQ(s.height, 256u);
}

TEST(Scene, PathsResolveAgainstTheSceneDirectory) {
  EXPECT_EQ(parseOk(doc(), "s.json").objects[0].materialPath, "../graphs/m.json");
  EXPECT_EQ(parseOk(doc(), "/abs/dir/s.json").objects[0].materialPath, "/abs/graphs/m.json");
  EXPECT_EQ(parseOk(R"({"fenyx": 1, "material": "/x/m.json", )" + std::string(kCamera) + "}", "a/s.json")
                .objects[0]
                .materialPath,
            "/x/m.json");
}

TEST(Scene, FullDocumentFromTheSpec) {
  const Scene s = parseOk(R"({
  "fenyx": 1,
  "material": "../graphs/red_spot.json",
  "parameters": { "kd": [0.2, 0.6, 0.2, 1] },
  "mesh": "plane",
  "world": { "translate": [0, 0, 0], "rotate_deg": [0, 0, 0], "scale": [1, 1, 1] },
  "camera": { "eye": [0, 0, 5], "target": [0, 0, 0], "up": [0, 1, 0],
              "orthographic": { "half_height": 1 }, "near": 0.1, "far": 100 },
  "ambient": [0.1, 0.1, 0.1, 1],
  "lights": [
    { "type": "directional", "direction": [0, 0, -1], "diffuse": [1, 1, 1, 1], "specular": [1, 1, 1, 1] },
    { "type": "point", "position": [0, 0, 2], "diffuse": [1, 1, 1, 1], "attenuation": [1, 0, 0] },
    { "type": "spot", "position": [0, 0, 3], "direction": [0, 0, -1], "cos_inner": 0.95, "cos_outer": 0.9 }
  ],
  "width": 256, "height": 256,
  "background": [0, 0, 0, 1]
})");
  EXPECT_EQ(s.objects[0].materialPath, "graphs/red_spot.json");
  ASSERT_EQ(s.lights.size(), 3u);
  EXPECT_EQ(s.ambient, (Vec4{0.1, 0.1, 0.1, 1}));
  EXPECT_EQ(s.lights[2].type, LightType::Spot);
  EXPECT_EQ(s.lights[2].cosInner, 0.95);
  EXPECT_EQ(s.lights[2].cosOuter, 0.9);
}

TEST(Scene, ParametersInDocumentOrder) {
  const Scene s = parseOk(doc(R"("parameters": {"zeta": 2, "kd": [0.2, 0.6, 0.2, 1], "uv2": [1, 2],
                                                 "tex": "../textures/checker.png", "comment": "ignored"})"));
  ASSERT_EQ(s.objects[0].parameters.size(), 4u);
  EXPECT_EQ(s.objects[0].parameters[0].name, "zeta");
  EXPECT_EQ(s.objects[0].parameters[0].value.number, 2);
  EXPECT_EQ(s.objects[0].parameters[0].pointer, "/parameters/zeta");
  EXPECT_EQ(s.objects[0].parameters[0].resolvedPath, "");
  EXPECT_EQ(s.objects[0].parameters[1].name, "kd");
  ASSERT_EQ(s.objects[0].parameters[1].value.items.size(), 4u);
  EXPECT_EQ(s.objects[0].parameters[1].value.items[1].number, 0.6);
  EXPECT_EQ(s.objects[0].parameters[2].name, "uv2");
  EXPECT_EQ(s.objects[0].parameters[3].name, "tex");
  EXPECT_EQ(s.objects[0].parameters[3].value.string, "../textures/checker.png");
  EXPECT_EQ(s.objects[0].parameters[3].resolvedPath, "textures/checker.png");
}

TEST(Scene, BuiltInMeshes) {
  EXPECT_EQ(parseOk(doc(R"("mesh": "sphere")")).objects[0].mesh->vertices.size(),
            makeSphere().vertices.size());
  EXPECT_EQ(parseOk(doc(R"("mesh": "sphere")")).objects[0].meshName, "sphere");
  EXPECT_EQ(parseOk(doc(R"("mesh": "cube")")).objects[0].mesh->vertices.size(), 24u);
  EXPECT_EQ(parseOk(doc(R"("mesh": "cube")")).objects[0].meshName, "cube");
}

TEST(Scene, ObjMeshRelativeToTheSceneFile) {
  TempDir dir;
  dir.write("meshes/tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::string path = dir.write("scenes/s.json", doc(R"("mesh": "../meshes/tri.obj")"));
  DiagnosticList diags;
  auto s = loadScene(path, diags, anywhere());
  ASSERT_TRUE(s) << diags.format();
  EXPECT_EQ(s->objects[0].meshName, dir.file("meshes/tri.obj"));
  EXPECT_EQ(s->objects[0].mesh->vertices.size(), 3u);
}

TEST(Scene, Lights) {
  const Scene s = parseOk(doc(R"("lights": [
      {"type": "directional", "direction": [0, 0, -2], "diffuse": [0.5, 0.25, 1], "comment": "key"},
      {"type": "point", "position": [1, 2, 3], "specular": [0, 0, 0, 0]},
      {"type": "spot", "position": [0, 0, 3], "direction": [3, 0, -4], "cos_inner": 0.9, "cos_outer": -0.5,
       "attenuation": [1, 0.5, 0.25]}])"));
  ASSERT_EQ(s.lights.size(), 3u);
  const Light& d = s.lights[0];
  EXPECT_EQ(d.type, LightType::Directional);
  EXPECT_EQ(d.direction, (Vec3{0, 0, -1})) << "normalized";
  EXPECT_EQ(d.diffuse, (Vec4{0.5, 0.25, 1, 1})) << "rgb gets alpha 1";
  EXPECT_EQ(d.specular, (Vec4{1, 1, 1, 1}));
  EXPECT_EQ(d.pointer, "/lights/0");
  const Light& p = s.lights[1];
  EXPECT_EQ(p.type, LightType::Point);
  EXPECT_EQ(p.position, (Vec3{1, 2, 3}));
  EXPECT_EQ(p.diffuse, (Vec4{1, 1, 1, 1}));
  EXPECT_EQ(p.specular, (Vec4{0, 0, 0, 0}));
  EXPECT_EQ(p.attenuation, (Vec3{1, 0, 0}));
  EXPECT_EQ(p.pointer, "/lights/1");
  const Light& sp = s.lights[2];
  EXPECT_EQ(sp.type, LightType::Spot);
  expectVec(sp.direction, {0.6, 0, -0.8});
  EXPECT_EQ(sp.cosInner, 0.9);
  EXPECT_EQ(sp.cosOuter, -0.5);
  EXPECT_EQ(sp.attenuation, (Vec3{1, 0.5, 0.25}));
}

TEST(Scene, SizeAndColours) {
  const Scene s =
      parseOk(doc(R"("width": 640, "height": 1, "ambient": [0.1, 0.2, 0.3], "background": [1, 0, 0, 0.5])"));
  EXPECT_EQ(s.width, 640u);
  EXPECT_EQ(s.height, 1u);
  EXPECT_EQ(s.ambient, (Vec4{0.1, 0.2, 0.3, 1}));
  EXPECT_EQ(s.background, (Vec4{1, 0, 0, 0.5}));
}

TEST(Scene, CommentAndDescriptionAreAllowedEverywhere) {
  parseOk(R"({"fenyx": 1, "comment": "c", "description": {"any": ["thing"]}, "material": "m.json",
              "camera": {"eye": [0, 0, 5], "comment": 1, "perspective": {"description": "wide", "fov_y_deg": 90}},
              "world": {"comment": "w", "matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}})");
}

TEST(Scene, LimitsAreConfigurable) {
  SceneLimits limits = anywhere();
  limits.maxImageDimension = 100000;
  limits.maxLights = 1;
  DiagnosticList diags;
  auto s = parseScene(doc(R"("width": 20000, "lights": [{"type": "point", "position": [0, 0, 1]}])"),
                      "s.json", diags, limits);
  ASSERT_TRUE(s) << diags.format();
  EXPECT_EQ(s->width, 20000u);
}

// World transforms.

TEST(World, TrsOrderIsTranslateRzRyRxScale) {
  const Scene s =
      parseOk(doc(R"("world": {"translate": [1, 2, 3], "rotate_deg": [90, 90, 90], "scale": [2, 3, 4]})"));
  // (1,1,1) -S-> (2,3,4) -Rx-> (2,-4,3) -Ry-> (3,-4,-2) -Rz-> (4,3,-2) -T-> (5,5,1)
  expectVec(math::transformPoint(s.objects[0].world, {1, 1, 1}), {5, 5, 1});
  // Rotations are right-handed: +x turns to +y about z.
  const Scene rz = parseOk(doc(R"("world": {"rotate_deg": [0, 0, 90]})"));
  expectVec(math::transformPoint(rz.objects[0].world, {1, 0, 0}), {0, 1, 0});
  // Arbitrary angles agree with the matrix product written out.
  const Scene a = parseOk(doc(R"("world": {"rotate_deg": [30, 0, 0]})"));
  expectVec(math::transformPoint(a.objects[0].world, {0, 1, 0}),
            {0, std::cos(std::numbers::pi / 6), std::sin(std::numbers::pi / 6)});
}

TEST(World, MatrixIsRowMajorWithTranslationInElements3_7_11) {
  const Scene s =
      parseOk(doc(R"("world": {"matrix": [0, -1, 0, 10,  1, 0, 0, 20,  0, 0, 1, 30,  0, 0, 0, 1]})"));
  expectVec(math::transformPoint(s.objects[0].world, {1, 2, 3}), {8, 21, 33});
  EXPECT_EQ(s.objects[0].world.at(0, 3), 10);
  EXPECT_EQ(s.objects[0].world.at(1, 0), 1);
}

// The normal matrix keeps normals perpendicular to surfaces under shear and non-uniform scale.
void expectNormalsStayPerpendicular(const Scene& s) {
  const Vec3 pairs[][2] = {
      {{1, 0, 0}, {0, 1, 0}}, {{0, 1, 1}, {0, 1, -1}}, {{1, 2, 3}, {3, 0, -1}}, {{0, 0, 1}, {1, 1, 0}}};
  for (const auto& pair : pairs) {
    const Vec3& tangent = pair[0];
    const Vec3& normal = pair[1];
    ASSERT_EQ(math::dot(tangent, normal), 0);
    const Vec3 t = math::transformDirection(s.objects[0].world, tangent);
    const Vec3 n = math::transformDirection(s.objects[0].normalMatrix, normal);
    EXPECT_NEAR(math::dot(t, n), 0, 1e-12);
    EXPECT_GT(math::length(n), 0.1);
  }
}

TEST(World, NormalMatrixUnderShearAndNonUniformScale) {
  const Scene shear =
      parseOk(doc(R"("world": {"matrix": [1, 2, 0, 5,  0, 1, 0, 0,  0.5, 0, 3, 0,  0, 0, 0, 1]})"));
  expectNormalsStayPerpendicular(shear);
  EXPECT_EQ(shear.objects[0].normalMatrix.at(0, 3), 0) << "no translation";
  const Scene scaled = parseOk(doc(R"("world": {"rotate_deg": [10, 20, 30], "scale": [1, 4, 0.5]})"));
  expectNormalsStayPerpendicular(scaled);
  // A mirror is fine too: only singular transforms are refused.
  expectNormalsStayPerpendicular(parseOk(doc(R"("world": {"scale": [-1, 1, 1]})")));
}

TEST(World, TinyButHonestScaleIsNotSingular) {
  const Scene s = parseOk(doc(R"("world": {"scale": [1e-6, 1, 1e6]})"));
  expectNormalsStayPerpendicular(s);
}

// Files.

TEST(Scene, LoadFromFile) {
  TempDir dir;
  const std::string path = dir.write("a/s.json", doc());
  DiagnosticList diags;
  auto s = loadScene(path, diags, anywhere());
  ASSERT_TRUE(s) << diags.format();
  EXPECT_EQ(s->path, path);
  EXPECT_EQ(s->objects[0].materialPath, dir.file("graphs/m.json"));
}

}  // namespace
}  // namespace fenyx
