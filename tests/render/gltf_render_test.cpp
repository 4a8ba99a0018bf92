// Real glTF models of Debian's assimp-testmodels, each framed by a scene written here and lit by the
// seed's Phong material, rendered through GLSL and HLSL (Vulkan, lavapipe) and the CPU reference:
// the three agree within the parity suite's tolerance (at most 5/255 per channel on at most 0.1%
// of the pixels, silhouette pixels left out, parity_test.cpp). And a broken glTF through the CLI:
// one diagnostic, exit code 1, no image.
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "path_parity.h"
#include "render_support.h"
#include "scene/gltf.h"

namespace fenyx::rtest {
namespace {

namespace fs = std::filesystem;

constexpr uint32_t kSize = 96;

const fs::path kModels = "/usr/share/assimp/models";

struct Model {
  const char* name;
  const char* path;  // under kModels
  size_t minTriangles;
};

// A real engine part of many nodes with matrices; a box with uvs (tangents generated); a cube with
// morph targets (the base mesh is drawn) and its own TANGENT; a triangle strip and an indexed fan.
const Model kRealModels[] = {
    {"TwoCylinderEngine", "glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb", 10000},
    {"BoxTextured", "glTF2/BoxTextured-glTF/BoxTextured.gltf", 12},
    {"AnimatedMorphCube", "glTF2/glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf", 12},
    {"TriangleStrip", "glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_04.gltf", 2},
    {"IndexedTriangleFan", "glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_12.gltf", 2},
};

// The scene framing the mesh: a perspective camera from the (1, 0.8, 1.5) side at three times its
// bounding sphere's radius, a point light above and left of it (so that even a flat face shades
// across its pixels), the seed material.
Json framingScene(const Mesh& mesh, const std::string& modelPath) {
  V3 lo{1e30, 1e30, 1e30}, hi{-1e30, -1e30, -1e30};
  for (const Vertex& v : mesh.vertices)
    for (int k = 0; k < 3; ++k) {
      lo[size_t(k)] = std::min(lo[size_t(k)], double(v.position[k]));
      hi[size_t(k)] = std::max(hi[size_t(k)], double(v.position[k]));
    }
  const V3 centre = scale(add(lo, hi), 0.5);
  const double radius = std::max(len3(sub(hi, lo)) * 0.5, 1e-3);
  const V3 eye = add(centre, scale(norm3({1, 0.8, 1.5}), 3 * radius));
  Json j;
  j["fenyx"] = 1;
  j["material"] = "material.json";
  j["mesh"] = modelPath;
  j["camera"] = {{"eye", eye},           {"target", centre},  {"up", {0, 1, 0}},
                 {"near", radius * 0.5}, {"far", radius * 6}, {"perspective", {{"fov_y_deg", 42}}}};
  j["ambient"] = {0.15, 0.15, 0.15, 1};
  LightDesc light;
  light.type = LightDesc::Point;
  light.position = add(centre, scale(norm3({-0.6, 1, 1.2}), 2 * radius));
  j["lights"] = Json::array({lightJson(light)});
  j["width"] = kSize;
  j["height"] = kSize;
  j["background"] = {0.1, 0.2, 0.3, 1};
  return j;
}

class GltfModels : public RenderFixture, public ::testing::WithParamInterface<Model> {};

TEST_P(GltfModels, AllPathsAgree) {
  const Model& model = GetParam();
  const fs::path file = kModels / model.path;
  if (!fs::exists(file)) GTEST_SKIP() << file << " is absent: install Debian's assimp-testmodels";

  Mesh mesh;
  std::string error;
  GltfOptions options;
  options.paths.allowedDirs = {kModels.string()};
  ASSERT_TRUE(loadGltf(file.string(), options, mesh, error)) << error;
  EXPECT_GE(mesh.indices.size() / 3, model.minTriangles);

  TempDir dir;
  PhongMaterial material;
  material.ambient = {0.8, 0.7, 0.6, 1};
  material.diffuse = {0.8, 0.7, 0.6, 1};
  material.specular = {0.5, 0.5, 0.5, 1};
  material.power = 16;
  dir.write("material.json", phongGraph(material));
  const std::string scene = dir.write("model.scene.json", framingScene(mesh, file.string()));

  std::vector<RenderResult> results;
  for (const PathCase& p : allPaths()) {
    RenderOptions o = p.options;
    o.paths.allowedDirs = {kModels.string()};  // the model lies outside the scene's folder
    RenderResult r = renderer().render(scene, o);
    ASSERT_EQ(r.status, Status::Ok) << p.name << ": " << r.diags.format() << r.deviceError;
    ASSERT_TRUE(r.image.has_value()) << p.name;
    results.push_back(std::move(r));
  }
  const RenderResult* cpu = cpuResult(results, allPaths());
  ASSERT_NE(cpu, nullptr);
  ASSERT_EQ(cpu->coverage.size(), size_t(kSize) * kSize);
  const size_t covered = size_t(std::count(cpu->coverage.begin(), cpu->coverage.end(), uint8_t(1)));
  EXPECT_GT(covered, size_t(kSize) * kSize / 10) << "the model covers under 10% of the image";
  for (size_t i = 0; i < results.size(); ++i)
    EXPECT_GE(distinctColors(*results[i].image), 8u) << allPaths()[i].name << ": a flat image proves nothing";
  expectPathsAgree(results, allPaths(), std::string("gltf_") + model.name);
}

INSTANTIATE_TEST_SUITE_P(AssimpTestModels, GltfModels, ::testing::ValuesIn(kRealModels),
                         [](const ::testing::TestParamInfo<Model>& info) {
                           return std::string(info.param.name);
                         });

// The CLI on a scene whose glTF has an index out of range: exit code 1, one line naming /mesh, and
// no image written.
TEST(GltfCli, BrokenFileExitsOneAndWritesNothing) {
  TempDir dir;
  dir.write("material.json", phongGraph({}));
  // One triangle, indices (0, 1, 7) over three vertices: a data URI of 36 + 6 bytes, written here.
  std::string bin(44, '\0');
  const float p[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::memcpy(bin.data(), p, 36);
  const uint16_t idx[3] = {0, 1, 7};
  std::memcpy(bin.data() + 36, idx, 6);
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string b64;
  for (size_t i = 0; i + 2 < bin.size(); i += 3) {  // 44 bytes: 14 groups and 2 bytes left
    const uint32_t v =
        uint32_t(uint8_t(bin[i])) << 16 | uint32_t(uint8_t(bin[i + 1])) << 8 | uint8_t(bin[i + 2]);
    for (int s = 18; s >= 0; s -= 6) b64.push_back(k[(v >> s) & 63]);
  }
  const uint32_t tail = uint32_t(uint8_t(bin[42])) << 16 | uint32_t(uint8_t(bin[43])) << 8;
  b64 += std::string{k[(tail >> 18) & 63], k[(tail >> 12) & 63], k[(tail >> 6) & 63], '='};
  const Json gltf = {
      {"asset", {{"version", "2.0"}}},
      {"buffers", {{{"byteLength", 44}, {"uri", "data:application/octet-stream;base64," + b64}}}},
      {"bufferViews",
       {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 36}},
        {{"buffer", 0}, {"byteOffset", 36}, {"byteLength", 6}}}},
      {"accessors",
       {{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}},
        {{"bufferView", 1}, {"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}}}},
      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}}}}}},
      {"nodes", {{{"mesh", 0}}}},
      {"scenes", {{{"nodes", {0}}}}}};
  dir.write("broken.gltf", gltf);
  PlaneScene s;
  Json scene = planeSceneJson(s);
  scene["mesh"] = "broken.gltf";
  const std::string scenePath = dir.write("broken.scene.json", scene);
  const std::string out = dir.file("out.png");
  const testcommon::ProcessResult r =
      testcommon::run({fenyxCli(), "render", scenePath, "-o", out, "--via", "cpu"});
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  EXPECT_EQ(r.err,
            scenePath +
                ": /mesh: error: cannot load mesh 'broken.gltf': mesh 0 primitive 0: index 2 is 7, but the "
                "primitive has 3 vertices\n");
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace fenyx::rtest
