// Real glTF models of Debian's assimp-testmodels, each framed by a scene written here and lit by the
// seed's Phong material, rendered through GLSL and HLSL (Vulkan, lavapipe) and the CPU reference:
// the three agree within the parity suite's tolerance (at most 5/255 per channel on at most 0.1%
// of the pixels, silhouette pixels left out, parity_test.cpp). And a broken glTF through the CLI:
// one diagnostic, exit code 1, no image.
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "render_support.h"
#include "scene/gltf.h"

namespace fenyx::rtest {
namespace {

namespace fs = std::filesystem;

constexpr int kChannelTolerance = 5;
constexpr double kFailingFraction = 0.001;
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

// 1 for pixels where the CPU coverage differs from one of the 8 neighbours (as parity_test.cpp).
std::vector<uint8_t> silhouette(const std::vector<uint8_t>& coverage, uint32_t w, uint32_t h) {
  std::vector<uint8_t> edge(coverage.size(), 0);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = int(x) + dx, ny = int(y) + dy;
          if (nx < 0 || ny < 0 || nx >= int(w) || ny >= int(h)) continue;
          if (coverage[size_t(ny) * w + size_t(nx)] != coverage[size_t(y) * w + x])
            edge[size_t(y) * w + x] = 1;
        }
  return edge;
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
  const RenderResult* cpu = nullptr;
  for (size_t i = 0; i < results.size(); ++i)
    if (allPaths()[i].options.via == RenderPath::Cpu) cpu = &results[i];
  ASSERT_NE(cpu, nullptr);
  const Image& reference = *results[0].image;  // GLSL
  ASSERT_EQ(cpu->coverage.size(), size_t(kSize) * kSize);
  const size_t covered = size_t(std::count(cpu->coverage.begin(), cpu->coverage.end(), uint8_t(1)));
  EXPECT_GT(covered, size_t(kSize) * kSize / 10) << "the model covers under 10% of the image";
  for (size_t i = 0; i < results.size(); ++i)
    EXPECT_GE(distinctColors(*results[i].image), 8u) << allPaths()[i].name << ": a flat image proves nothing";

  const std::vector<uint8_t> edge = silhouette(cpu->coverage, kSize, kSize);
  const size_t compared = size_t(std::count(edge.begin(), edge.end(), uint8_t(0)));
  for (size_t i = 1; i < results.size(); ++i) {
    const Image& img = *results[i].image;
    size_t failing = 0;
    int maxDiff = 0;
    for (uint32_t y = 0; y < kSize; ++y)
      for (uint32_t x = 0; x < kSize; ++x) {
        if (edge[size_t(y) * kSize + x]) continue;
        int d = 0;
        for (int k = 0; k < 4; ++k)
          d = std::max(d, std::abs(int(reference.pixel(x, y)[k]) - int(img.pixel(x, y)[k])));
        maxDiff = std::max(maxDiff, d);
        if (d > kChannelTolerance) ++failing;
      }
    std::printf("[gltf parity] %-18s glsl vs %-4s max %3d/255, %zu of %zu compared pixels over %d/255\n",
                model.name, allPaths()[i].name, maxDiff, failing, compared, kChannelTolerance);
    if (double(failing) > kFailingFraction * double(compared))
      ADD_FAILURE() << model.name << ": glsl vs " << allPaths()[i].name << ": " << failing << " of "
                    << compared << " pixels differ by more than " << kChannelTolerance << "/255 (max "
                    << maxDiff << "); images: "
                    << writeFailureImages(std::string("gltf_") + model.name, reference, img, edge);
  }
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
