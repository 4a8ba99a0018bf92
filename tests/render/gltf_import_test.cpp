// `fenyx import` (tools/import): the glTF files of Debian's assimp-testmodels that use materials
// are imported and their scenes rendered alike on GLSL, HLSL and the CPU reference (the parity
// rule of path_parity.h), with what the importer wrote checked against the glTF (texture, colour
// space, sampler, texture transform, camera); a glTF written here with known factors, a
// KHR_lights_punctual light and a camera renders the metallic-roughness formula at every pixel;
// unsupported features are warnings naming them; bad input is exit 1 with nothing written.
#include <algorithm>
#include <filesystem>
#include <fstream>

#include "../scene/gltf_writer.h"
#include "driver/compile.h"
#include "path_parity.h"
#include "pbr_reference.h"
#include "scene/scene.h"
#include "term_support.h"

namespace fenyx::rtest {
namespace {

namespace fs = std::filesystem;

const fs::path kModels = "/usr/share/assimp/models/glTF2";
constexpr uint32_t kSize = 96;

Json readJson(const fs::path& p) {
  std::ifstream in(p);
  return Json::parse(in);
}

// Imports `gltf` into `out` with the CLI; returns its result.
testcommon::ProcessResult importGltf(const fs::path& gltf, const fs::path& out) {
  return testcommon::run({fenyxCli(), "import", gltf.string(), "-o", out.string()});
}

// The scene file an import wrote (the only *.scene.json), made kSize square to keep the CPU path cheap.
std::string smallScene(const fs::path& dir) {
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().string().ends_with(".scene.json")) {
      Json scene = readJson(entry.path());
      scene["width"] = kSize;
      scene["height"] = kSize;
      std::ofstream(entry.path()) << scene.dump(2);
      return entry.path().string();
    }
  ADD_FAILURE() << "no scene written in " << dir;
  return "";
}

struct AssimpModel {
  const char* name;
  const char* path;  // under kModels
};

const AssimpModel kModelsWithMaterials[] = {
    {"BoxTextured", "BoxTextured-glTF/BoxTextured.gltf"},                   // an external image and .bin
    {"BoxTexturedBinary", "BoxTextured-glTF-Binary/BoxTextured.glb"},       // the image in a buffer view
    {"BoxTexturedEmbedded", "BoxTextured-glTF-Embedded/BoxTextured.gltf"},  // data URIs
    {"TextureTransform", "textureTransform/TextureTransformTest.gltf"},     // KHR_texture_transform
    {"Cameras", "cameras/Cameras.gltf"},                                    // a perspective camera
};

class GltfImportModels : public RenderFixture, public ::testing::WithParamInterface<AssimpModel> {};

TEST_P(GltfImportModels, ImportAndRenderAlikeOnEveryPath) {
  const fs::path file = kModels / GetParam().path;
  if (!fs::exists(file)) GTEST_SKIP() << file << " is absent: install Debian's assimp-testmodels";
  TempDir dir;
  const fs::path out = dir.path() / "imported";
  const testcommon::ProcessResult r = importGltf(file, out);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string scene = smallScene(out);
  std::vector<RenderResult> results;
  for (const PathCase& p : allPaths()) results.push_back(renderOk(scene, p, kSize, kSize));
  for (size_t i = 0; i < results.size(); ++i)
    if (results[i].image) {
      EXPECT_GE(distinctColors(*results[i].image), 8u) << allPaths()[i].name;
    }
  expectPathsAgree(results, allPaths(), std::string("import_") + GetParam().name);
}

INSTANTIATE_TEST_SUITE_P(AssimpTestModels, GltfImportModels, ::testing::ValuesIn(kModelsWithMaterials),
                         [](const ::testing::TestParamInfo<AssimpModel>& info) {
                           return std::string(info.param.name);
                         });

using GltfImportTest = TermTest;

// What the importer wrote for BoxTextured: the base colour texture decoded from sRGB, the glTF
// sampler's filters and wraps (LINEAR / NEAREST_MIPMAP_LINEAR, MIRRORED_REPEAT / CLAMP_TO_EDGE), the
// image as a PNG beside the graph, the model copied, glTF's metallic and roughness factors, and the
// one warning the sampler needs (fenyx filters magnification and minification alike).
TEST_F(GltfImportTest, BoxTexturedCarriesItsTextureSamplerAndFactors) {
  const fs::path file = kModels / "BoxTextured-glTF/BoxTextured.gltf";
  if (!fs::exists(file)) GTEST_SKIP() << file << " is absent: install Debian's assimp-testmodels";
  TempDir dir;
  const fs::path out = dir.path() / "imported";
  const testcommon::ProcessResult r = importGltf(file, out);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err,
            "BoxTextured.gltf: /samplers/0: warning: fenyx filters magnification and minification alike: the "
            "magnification filter (linear) is used for both\n");
  const Json graph = readJson(out / "BoxTextured_Texture.json");
  const Json& texture = graph["nodes"]["baseColorTexture"];
  EXPECT_EQ(texture["color_space"], "srgb");
  EXPECT_EQ(texture["sampler"],
            Json({{"filter", "linear"}, {"mipmaps", true}, {"wrap", {"mirror", "clamp"}}}));
  EXPECT_TRUE(fs::is_regular_file(out / texture["default"].get<std::string>()));
  EXPECT_EQ(graph["nodes"]["metallicFactor"]["default"], 0.0);
  EXPECT_EQ(graph["nodes"]["roughnessFactor"]["default"], 1.0);
  EXPECT_EQ(graph["render_state"], Json({{"cull", "back"}}));
  EXPECT_EQ(fs::file_size(out / "BoxTextured0.bin"), fs::file_size(file.parent_path() / "BoxTextured0.bin"));
  const Json scene = readJson(out / "BoxTextured.scene.json");
  EXPECT_EQ(scene["objects"][0]["mesh"], Json({{"gltf", "BoxTextured.gltf"}, {"scene", 0}, {"material", 0}}));
  EXPECT_EQ(scene["lights"].size(), 2u) << "the default rig";
}

// KHR_texture_transform's "All" material: scale, then rotate, then offset the uv.
TEST_F(GltfImportTest, TextureTransformBecomesUvNodes) {
  const fs::path file = kModels / "textureTransform/TextureTransformTest.gltf";
  if (!fs::exists(file)) GTEST_SKIP() << file << " is absent: install Debian's assimp-testmodels";
  TempDir dir;
  const fs::path out = dir.path() / "imported";
  ASSERT_EQ(importGltf(file, out).exitCode, 0);
  const Json source = readJson(file);
  int all = -1;
  for (size_t m = 0; m < source["materials"].size(); ++m)
    if (source["materials"][m]["name"] == "All") all = int(m);
  ASSERT_GE(all, 0);
  const Json& t = source["materials"][size_t(all)]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"]
                        ["KHR_texture_transform"];
  const Json nodes = readJson(out / "TextureTransformTest_All.json")["nodes"];
  const double rotation = t.value("rotation", 0.0);
  EXPECT_EQ(nodes["baseColorUvScaled"]["inputs"]["b"], t["scale"]);
  EXPECT_NEAR(nodes["baseColorUvU"]["inputs"]["b"][1].get<double>(), std::sin(rotation), 1e-12);
  EXPECT_NEAR(nodes["baseColorUvV"]["inputs"]["b"][0].get<double>(), -std::sin(rotation), 1e-12);
  EXPECT_EQ(nodes["baseColorUv"]["inputs"]["b"], t["offset"]);
  EXPECT_EQ(nodes["baseColorSample"]["inputs"]["uv"], "baseColorUv");
}

// A 2 x 2 quad at z = 0 facing +z under glTF's orthographic camera at (0, 0, 5) (ymag 1: the quad
// fills the image as PlaneScene's plane does) and a KHR_lights_punctual point light, with known
// factors, emission (KHR_materials_emissive_strength), alpha mode MASK and double-sidedness: every
// pixel is the metallic-roughness formula for what docs/formats.md says the import means (the
// light's colour times intensity, falling off with the inverse square), on every path.
TEST_F(GltfImportTest, FactorsLightAndCameraFollowTheFormula) {
  test::GltfWriter w;
  const int pos = w.floats({-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}, "VEC3");
  w.doc["accessors"][size_t(pos)]["min"] = {-1, -1, 0};
  w.doc["accessors"][size_t(pos)]["max"] = {1, 1, 0};
  const int nrm = w.floats({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
  const int idx = w.accessor(std::vector<uint16_t>{0, 1, 2, 0, 2, 3}, "SCALAR", 5123);
  const int quad =
      w.node({{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}}}, {"indices", idx}, {"material", 0}});
  w.doc["materials"] = Json::array(
      {{{"name", "painted"},
        {"pbrMetallicRoughness",
         {{"baseColorFactor", {0.8, 0.4, 0.2, 0.8}}, {"metallicFactor", 0.3}, {"roughnessFactor", 0.55}}},
        {"emissiveFactor", {0.1, 0.05, 0}},
        {"alphaMode", "MASK"},
        {"alphaCutoff", 0.25},
        {"doubleSided", true},
        {"extensions",
         {{"KHR_materials_emissive_strength", {{"emissiveStrength", 2}}},
          {"KHR_materials_clearcoat", {{"clearcoatFactor", 1}}}}}}});
  w.doc["cameras"] =
      Json::array({{{"type", "orthographic"},
                    {"orthographic", {{"xmag", 1}, {"ymag", 1}, {"znear", 0.1}, {"zfar", 10}}}}});
  w.doc["nodes"].push_back({{"translation", {0, 0, 5}}, {"camera", 0}});
  w.doc["extensionsUsed"] = {"KHR_lights_punctual", "KHR_materials_emissive_strength",
                             "KHR_materials_clearcoat"};
  w.doc["extensions"] = {{"KHR_lights_punctual",
                          {{"lights", {{{"type", "point"}, {"color", {1, 0.9, 0.8}}, {"intensity", 2.5}}}}}}};
  w.doc["nodes"].push_back(
      {{"translation", {0.3, 0.2, 1.5}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  w.scene({quad, 1, 2});
  TempDir dir;
  const fs::path gltf = dir.path() / "model.gltf";
  std::ofstream(gltf) << w.dataUriGltf();
  const fs::path out = dir.path() / "imported";
  const testcommon::ProcessResult r = importGltf(gltf, out);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err,
            "model.gltf: /materials/0/extensions/KHR_materials_clearcoat: warning: material extension "
            "KHR_materials_clearcoat is not supported; ignored\n");
  const Json graph = readJson(out / "model_painted.json");
  EXPECT_EQ(graph["render_state"],
            Json({{"blend", "masked"}, {"alpha_cutoff", 0.25}, {"double_sided", true}}));

  const std::string scene = smallScene(out);
  PbrMaterial m{{0.8, 0.4, 0.2, 0.8}, 0.3, 0.55, 1, {0.2, 0.1, 0}};
  LightDesc light;
  light.type = LightDesc::Point;
  light.position = {0.3, 0.2, 1.5};
  light.diffuse = light.specular = {2.5, 2.25, 2.0, 1};
  light.attenuation = {0, 0, 1};
  PlaneScene plane;  // the same camera and image: planePoint gives each pixel's point
  plane.width = plane.height = kSize;
  auto expected = [&](uint32_t x, uint32_t y) {
    return pbrRef(m, {0, 0, 0, 1}, {light}, planePoint(plane, x, y), {0, 0, 1}, {0, 0, 5});
  };
  const std::vector<Image> images = renderAndCheck(
      scene, kSize, kSize, {{kSize / 2, kSize / 2, expected(kSize / 2, kSize / 2), "centre"}}, allPaths());
  for (size_t i = 0; i < images.size(); ++i) checkEveryPixel(images[i], allPaths()[i].name, expected);
}

// Bad input: one diagnostic naming the file, exit 1, and no output folder.
TEST(GltfImportCli, BadInputExitsOneAndWritesNothing) {
  TempDir dir;
  const fs::path out = dir.path() / "imported";
  // The message starts with `message` and is one line.
  auto expectRefused = [&](const fs::path& file, const std::string& message) {
    const testcommon::ProcessResult r = importGltf(file, out);
    EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
    EXPECT_EQ(r.err.rfind(file.string() + ": error: " + message, 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out));
  };
  expectRefused(dir.path() / "missing.gltf", "file not found");
  dir.write("broken.gltf", "{\"asset\": ");
  expectRefused(dir.path() / "broken.gltf", "invalid gltf file: ");
  test::GltfWriter w;
  w.floats({0, 0, 0}, "VEC3");
  w.doc["asset"]["version"] = "1.0";
  dir.write("old.gltf", w.dataUriGltf());
  expectRefused(dir.path() / "old.gltf", "unsupported gltf version '1.0' (expected 2.0)");
  test::GltfWriter outside;
  const int pos = outside.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  outside.node({{"attributes", {{"POSITION", pos}}}});
  outside.scene({0});
  dir.write("outside.gltf", outside.externalGltf("../elsewhere.bin"));
  expectRefused(dir.path() / "outside.gltf",
                "cannot read buffer '../elsewhere.bin': the path '../elsewhere.bin' is outside");
  // A primitive the mesh reader refuses (lines): the import says so, never writes a scene that
  // cannot render.
  test::GltfWriter lines;
  const int lp = lines.floats({0, 0, 0, 1, 0, 0}, "VEC3");
  lines.node({{"attributes", {{"POSITION", lp}}}, {"mode", 1}});
  lines.scene({0});
  dir.write("lines.gltf", lines.dataUriGltf());
  expectRefused(dir.path() / "lines.gltf",
                "scene 0, material -1: mesh 0 primitive 0: primitive mode 1 (lines) is not supported");
}

// What the scene reader would refuse is brought in with a warning: a camera whose far plane is over
// 1e6 times its near one, a light whose node scales it to nothing (the default rig then lights the
// scene).
TEST(GltfImportCli, CameraAndLightsTheSceneReaderWouldRefuseAreAdjustedWithWarnings) {
  test::GltfWriter w;
  const int pos = w.floats({-1, -1, 0, 1, -1, 0, 0, 1, 0}, "VEC3");
  const int tri = w.node({{"attributes", {{"POSITION", pos}}}});
  w.doc["cameras"] = Json::array(
      {{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.05}, {"zfar", 1e7}}}}});
  w.doc["nodes"].push_back({{"translation", {0, 0, 3}}, {"camera", 0}});
  w.doc["extensionsUsed"] = {"KHR_lights_punctual"};
  w.doc["extensions"] = {{"KHR_lights_punctual", {{"lights", {{{"type", "directional"}}}}}}};
  w.doc["nodes"].push_back({{"scale", {0, 0, 0}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  w.scene({tri, 1, 2});
  TempDir dir;
  dir.write("model.gltf", w.dataUriGltf());
  const fs::path out = dir.path() / "imported";
  const testcommon::ProcessResult r = importGltf(dir.path() / "model.gltf", out);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("model.gltf: /cameras/0/perspective/zfar: warning: zfar is more than 1e6 times znear"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("model.gltf: /nodes/2: warning: the light's node scales it to nothing"),
            std::string::npos)
      << r.err;
  const Json scene = readJson(out / "model.scene.json");
  EXPECT_NEAR(scene["camera"]["far"].get<double>(), 0.05 * 0.999e6, 1e-6);
  EXPECT_EQ(scene["lights"].size(), 2u) << "the default rig";
  DiagnosticList diags;
  EXPECT_TRUE(loadScene((out / "model.scene.json").string(), diags)) << diags.format();
}

// More that the scene reader refuses, each written into the scene as it was before (exit 0, a
// scene that then did not load): a near plane under 1e-6, a spot cone of angle 0 (inner and outer
// both 0) and a light whose colour times intensity is beyond 1e9.
TEST(GltfImportCli, NearPlaneSpotConeAndLightRangeAreAdjustedWithWarnings) {
  test::GltfWriter w;
  const int pos = w.floats({-1, -1, 0, 1, -1, 0, 0, 1, 0}, "VEC3");
  const int tri = w.node({{"attributes", {{"POSITION", pos}}}});
  w.doc["cameras"] = Json::array(
      {{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 1e-9}, {"zfar", 100}}}}});
  w.doc["nodes"].push_back({{"translation", {0, 0, 3}}, {"camera", 0}});
  w.doc["extensionsUsed"] = {"KHR_lights_punctual"};
  w.doc["extensions"] = {{"KHR_lights_punctual",
                          {{"lights",
                            {{{"type", "spot"}, {"spot", {{"innerConeAngle", 0}, {"outerConeAngle", 0}}}},
                             {{"type", "point"}, {"intensity", 1e30}}}}}}};
  w.doc["nodes"].push_back(
      {{"translation", {0, 0, 2}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  w.doc["nodes"].push_back(
      {{"translation", {0, 1, 2}}, {"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}});
  w.scene({tri, 1, 2, 3});
  TempDir dir;
  dir.write("model.gltf", w.dataUriGltf());
  const fs::path out = dir.path() / "imported";
  const testcommon::ProcessResult r = importGltf(dir.path() / "model.gltf", out);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* warning : {"model.gltf: /cameras/0/perspective/znear: warning: znear is below 1e-06",
                              "model.gltf: /extensions/KHR_lights_punctual/lights/0/spot: warning: the "
                              "cone's inner angle is not below",
                              "model.gltf: /extensions/KHR_lights_punctual/lights/1/intensity: warning: the "
                              "light's colour times its "
                              "intensity is out of the range a scene takes"})
    EXPECT_NE(r.err.find(warning), std::string::npos) << warning << "\n" << r.err;
  const Json scene = readJson(out / "model.scene.json");
  EXPECT_EQ(scene["camera"]["near"].get<double>(), 1e-6);
  ASSERT_EQ(scene["lights"].size(), 1u) << "the spot light; the point light is left out";
  EXPECT_LT(scene["lights"][0]["cos_outer"].get<double>(), scene["lights"][0]["cos_inner"].get<double>());
  DiagnosticList diags;
  EXPECT_TRUE(loadScene((out / "model.scene.json").string(), diags)) << diags.format();
}

// An image whose header is larger than a scene loads is left out with a warning (it was copied, and
// the scene then failed to load it), and a factor beyond float's range is filled in as a missing
// one is (it was written, and the graph reader refused it).
TEST(GltfImportCli, OversizedImagesAndFactorsBeyondFloatAreLeftOut) {
  test::GltfWriter w;
  const int pos = w.floats({-1, -1, 0, 1, -1, 0, 0, 1, 0}, "VEC3");
  const int uv = w.floats({0, 0, 1, 0, 0, 1}, "VEC2");
  const int tri = w.node({{"attributes", {{"POSITION", pos}, {"TEXCOORD_0", uv}}}, {"material", 0}});
  w.doc["images"] = Json::array({{{"uri", "huge.png"}}});
  w.doc["textures"] = Json::array({{{"source", 0}}});
  w.doc["materials"] =
      Json::array({{{"name", "big"},
                    {"pbrMetallicRoughness",
                     {{"baseColorFactor", {1e308, 1e308, 1, 1}}, {"baseColorTexture", {{"index", 0}}}}}}});
  w.scene({tri});
  TempDir dir;
  auto be32 = [](uint32_t v) { return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; };
  dir.write("huge.png", "\x89PNG\r\n\x1a\n" + be32(13) + "IHDR" + be32(100000) + be32(100000) +
                            std::string("\x08\x06\x00\x00\x00", 5) + be32(0));
  dir.write("model.gltf", w.dataUriGltf());
  const fs::path out = dir.path() / "imported";
  const testcommon::ProcessResult r = importGltf(dir.path() / "model.gltf", out);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("model.gltf: /images/0: warning: the image is larger than 16384 texels a side"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out / "model_textures"));
  DiagnosticList diags;
  EXPECT_TRUE(loadMaterial((out / "model_big.json").string(), diags)) << diags.format();
  EXPECT_TRUE(loadScene((out / "model.scene.json").string(), diags)) << diags.format();
}

// A warning quotes the glTF's names as fenyx's diagnostics do: control characters escaped (one line
// that cannot drive the terminal), and a name in the pointer escaped as RFC 6901 says ('/' as ~1,
// '~' as ~0).
TEST(GltfImportCli, WarningsEscapeTheNamesTheyQuote) {
  test::GltfWriter w;
  const int pos = w.floats({-1, -1, 0, 1, -1, 0, 0, 1, 0}, "VEC3");
  const int tri = w.node({{"attributes", {{"POSITION", pos}}}, {"material", 0}});
  w.doc["materials"] = Json::array({{{"extensions", {{"KHR_materials_a/b~c\n", Json::object()}}}}});
  w.doc["extensionsUsed"] = {"EXT_odd\x1b[2J"};
  w.scene({tri});
  TempDir dir;
  dir.write("model.gltf", w.dataUriGltf());
  const testcommon::ProcessResult r = importGltf(dir.path() / "model.gltf", dir.path() / "imported");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err,
            "model.gltf: /extensionsUsed/0: warning: extension EXT_odd\\x1b[2J is not supported; ignored\n"
            "model.gltf: /materials/0/extensions/KHR_materials_a~1b~0c\\n: warning: material extension "
            "KHR_materials_a/b~c\\n is not supported; ignored\n");
}

// Every glTF 2.0 file of assimp-testmodels (broken ones included: bad normals, infinities, indices
// out of range, lines and points, missing buffers, cycles, Draco) is either imported into graphs
// that `fenyx check` accepts and scenes that load, or refused with exit 1: never a crash, never an
// output that does not read back.
TEST(GltfImportCli, EveryAssimpGltfImportsIntoDocumentsThatLoadOrIsRefused) {
  if (!fs::exists(kModels)) GTEST_SKIP() << kModels << " is absent: install Debian's assimp-testmodels";
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(kModels))
    if (entry.path().extension() == ".gltf" || entry.path().extension() == ".glb")
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 30u);
  size_t imported = 0;
  for (size_t i = 0; i < files.size(); ++i) {
    SCOPED_TRACE(files[i].string());
    TempDir dir;
    const fs::path out = dir.path() / "imported";
    const testcommon::ProcessResult r = importGltf(files[i], out);
    ASSERT_TRUE(r.exitCode == 0 || r.exitCode == 1) << r.exitCode << " " << r.err;
    if (r.exitCode == 1) {
      EXPECT_FALSE(fs::exists(out));
      continue;
    }
    ++imported;
    std::vector<std::string> graphs = {"check"};
    for (const auto& entry : fs::directory_iterator(out)) {
      const std::string name = entry.path().string();
      if (name.ends_with(".scene.json")) {
        DiagnosticList diags;
        EXPECT_TRUE(loadScene(name, diags)) << diags.format();
      } else if (name.ends_with(".json")) {
        graphs.push_back(name);
      }
    }
    EXPECT_GE(graphs.size(), 2u) << "an import writes at least one graph";
    graphs.insert(graphs.begin(), fenyxCli());
    const testcommon::ProcessResult check = testcommon::run(graphs);
    EXPECT_EQ(check.exitCode, 0) << check.err;
  }
  EXPECT_GE(imported, 20u);
}

}  // namespace
}  // namespace fenyx::rtest
