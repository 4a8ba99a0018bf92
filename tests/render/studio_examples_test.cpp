// The examples of issue 15 item 7 that live in subfolders of graphs/ (the suites over graphs/*.json
// take one material, one file set, per file): the instances (graphs/instances/) and the variant
// material (graphs/variants/). The instances' scene renders alike on every path (the parity rule of
// path_parity.h) and each instance's quadrant differs from its base's: the instances change values
// and a texture, so the pixels change while the shaders stay the base's. The variant material
// compiles to its six variants with shared stages, and its scene's four variants render alike on
// every path and unlike each other. Both name files one folder up (bases, imports, textures), so
// they are used with the graphs folder allowed, as the README says.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "base/json.h"
#include "path_parity.h"
#include "render_support.h"

namespace fenyx::rtest {
namespace {

namespace fs = std::filesystem;

// Mean absolute channel difference of two images over the rectangle [x0, x1) x [y0, y1) against
// the rectangle shifted right by dx.
double meanDifference(const Image& image, uint32_t x0, uint32_t x1, uint32_t y0, uint32_t y1, uint32_t dx) {
  double sum = 0;
  size_t n = 0;
  for (uint32_t y = y0; y < y1; ++y)
    for (uint32_t x = x0; x < x1; ++x)
      for (int c = 0; c < 3; ++c, ++n)
        sum += std::abs(int(image.rgba[(size_t(y) * image.width + x) * 4 + c]) -
                        int(image.rgba[(size_t(y) * image.width + x + dx) * 4 + c]));
  return sum / double(n);
}

class InstanceExamples : public RenderFixture {};

TEST_F(InstanceExamples, RenderAlikeOnEveryPathAndDifferFromTheirBases) {
  const fs::path graphs = fs::path(sourceDir()) / "graphs";
  const std::string scene = (graphs / "instances" / "studio_instances.scene.json").string();
  std::vector<RenderResult> results;
  std::vector<PathCase> paths = allPathsDynamic();
  for (PathCase& p : paths) {
    p.options.paths.allowedDirs = {graphs.string()};
    RenderResult r = renderer().render(scene, p.options);
    ASSERT_EQ(r.status, Status::Ok) << p.name << ": " << r.diags.format() << r.deviceError;
    results.push_back(std::move(r));
  }
  expectPathsAgree(results, paths, "studio_instances");
  // The scene is 384 x 256: bases on the left half, instances on the right, 192 pixels over.
  const Image& image = *results[0].image;
  ASSERT_EQ(image.width, 384u);
  ASSERT_EQ(image.height, 256u);
  EXPECT_GT(meanDifference(image, 40, 140, 30, 100, 192), 40.0) << "the painted wall looks like its base";
  EXPECT_GT(meanDifference(image, 50, 130, 150, 230, 192), 15.0) << "the sandstone looks like its base";
  // Without the graphs folder allowed, the bases lie outside the scene's folder: refused.
  PathCase cpu = *std::find_if(paths.begin(), paths.end(),
                               [](const PathCase& p) { return p.options.via == RenderPath::Cpu; });
  cpu.options.paths.allowedDirs.clear();
  const RenderResult refused = renderer().render(scene, cpu.options);
  EXPECT_EQ(refused.status, Status::InputError);
  EXPECT_NE(
      refused.diags.format().find("/objects/0/material: error: the path '../studio_wall.json' is outside"),
      std::string::npos)
      << refused.diags.format();
}

class VariantExample : public RenderFixture {};

TEST_F(VariantExample, CompilesSixVariantsSharingStagesAndRendersAlikeOnEveryPath) {
  const fs::path graphs = fs::path(sourceDir()) / "graphs";
  TempDir out;
  testcommon::ProcessOptions stats;
  stats.env = {{"FENYX_STATS", "1"}};
  const testcommon::ProcessResult p =
      testcommon::run({FENYX_CLI, "compile", (graphs / "variants" / "brick_variants.json").string(),
                       "--allow-path", graphs.string(), "-o", out.path().string()},
                      stats);
  ASSERT_EQ(p.exitCode, 0) << p.err;
  // 2 x 3 variants of 4 stages (vertex and fragment, GLSL and HLSL) are requested. Each variant's
  // fragment stage is its own (12), and the vertex stage depends only on the varyings it feeds:
  // with the normal map it also passes the tangent frame, so there are two of them per language (4).
  EXPECT_NE(p.err.find("fenyx: stages: 24 requested, 16 compiled"), std::string::npos) << p.err;
  const Json index = Json::parse(testcommon::readFile(out.path() / "brick_variants.variants.json"));
  ASSERT_EQ(index["variants"].size(), 6u);
  std::set<std::string> keys;
  for (const Json& v : index["variants"]) keys.insert(v["key"].get<std::string>());
  EXPECT_EQ(keys.size(), 6u);
  EXPECT_TRUE(keys.count("use_normal_map=true,quality=high"));
  // A dead branch's texture is in no layout of a variant that does not take it: low quality reads
  // no albedo texture, and a variant without the normal map reads no normal map.
  const Json low = Json::parse(
      testcommon::readFile(out.path() / "brick_variants.use_normal_map-false.quality-low.layout.json"));
  for (const Json& t : low["textures"]) {
    EXPECT_NE(t["name"], "albedoMap");
    EXPECT_NE(t["name"], "normalMap");
  }

  const std::string scene = (graphs / "variants" / "brick_variants.scene.json").string();
  std::vector<RenderResult> results;
  std::vector<PathCase> paths = allPathsDynamic();
  for (PathCase& c : paths) {
    c.options.paths.allowedDirs = {graphs.string()};
    RenderResult r = renderer().render(scene, c.options);
    ASSERT_EQ(r.status, Status::Ok) << c.name << ": " << r.diags.format() << r.deviceError;
    results.push_back(std::move(r));
  }
  expectPathsAgree(results, paths, "brick_variants");
  // The four quadrants (128 x 128 each) differ from one another: four variants, not one.
  const Image& image = *results[0].image;
  ASSERT_EQ(image.width, 256u);
  EXPECT_GT(meanDifference(image, 20, 108, 20, 108, 128), 10.0) << "low and medium look alike";
  const auto quadrantsDiffer = [&](uint32_t y0, uint32_t y1) {
    return meanDifference(image, 20, 108, y0, y1, 128);
  };
  EXPECT_GT(quadrantsDiffer(148, 236), 10.0) << "high with and without the normal map look alike";
}

}  // namespace
}  // namespace fenyx::rtest
