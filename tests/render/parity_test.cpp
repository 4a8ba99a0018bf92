// Parity: every example scene (graphs/*.scene.json) rendered through the GLSL path, the HLSL path and
// the CPU reference (static lights), and through GLSL and HLSL with the dynamic light array, agrees
// with the GLSL static render by path_parity.h's rule: at most 5/255 per channel, at most 0.1% of
// the compared pixels over that, silhouette pixels (where the CPU coverage differs from any
// 8-neighbour) left out. A failure leaves the two images and a diff under failureDir() and names them.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "image/png.h"
#include "path_parity.h"
#include "render_support.h"

namespace fenyx::rtest {
namespace {

namespace fs = std::filesystem;

constexpr size_t kMinDistinctColors = 32;

class ParityTest : public RenderFixture, public ::testing::WithParamInterface<std::string> {};

TEST(ParityScenes, ExamplesExist) {
  // The parity suite is only as good as its scene list: the example scenes of the repository, one
  // per feature (lights, textures, custom lighting, geometry stage, sprites, tessellation,
  // post-process).
  EXPECT_GE(exampleScenes().size(), 11u);
}

TEST_P(ParityTest, AllPathsAgreeWithGlsl) {
  const std::string scene = GetParam();
  const std::string stem = testcommon::exampleName(scene);

  std::vector<RenderResult> results;
  for (const PathCase& p : allPathsDynamic()) {
    const auto t0 = std::chrono::steady_clock::now();
    RenderResult r = renderer().render(scene, p.options);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_EQ(r.status, Status::Ok) << p.name << ": " << r.diags.format() << r.deviceError;
    ASSERT_TRUE(r.image.has_value()) << p.name;
    std::printf("[render time] %-16s %-13s %7.1f ms wall (pipeline %.1f, frame %.1f, readback %.1f ms)\n",
                stem.c_str(), p.name, ms, r.timings.pipelineMs, r.timings.frameMs, r.timings.readbackMs);
    results.push_back(std::move(r));
  }
  const RenderResult* cpu = cpuResult(results, allPathsDynamic());
  ASSERT_NE(cpu, nullptr);
  const Image& reference = *results[0].image;  // GLSL, static lights
  const uint32_t w = reference.width, h = reference.height;
  ASSERT_GT(w, 0u);
  ASSERT_EQ(cpu->coverage.size(), size_t(w) * h) << "the CPU path gives no coverage mask";

  // Not trivially uniform: a black (or background-only) render must not pass.
  const size_t covered = size_t(std::count(cpu->coverage.begin(), cpu->coverage.end(), uint8_t(1)));
  EXPECT_GT(covered, size_t(w) * h / 20) << "the mesh covers under 5% of the image";
  for (size_t i = 0; i < results.size(); ++i) {
    const size_t colours = distinctColors(*results[i].image);
    EXPECT_GE(colours, kMinDistinctColors)
        << allPathsDynamic()[i].name << ": only " << colours << " distinct colours";
  }
  expectPathsAgree(results, allPathsDynamic(), stem);
}

// The failure images themselves: the diff marks differences per channel (x16), excluded pixels blue.
TEST(ParityHelpers, FailureImagesAreWritten) {
  Image a, b;
  a.width = b.width = 3;
  a.height = b.height = 1;
  a.rgba = {10, 20, 30, 255, 0, 0, 0, 255, 5, 5, 5, 255};
  b.rgba = {12, 20, 30, 255, 0, 0, 0, 255, 5, 5, 5, 255};
  const std::string diffPath = writeFailureImages("selftest", a, b, {0, 0, 1});
  Image diff;
  std::string error;
  ASSERT_TRUE(readPng(diffPath, diff, error)) << diffPath << ": " << error;
  ASSERT_EQ(diff.width, 3u);
  EXPECT_EQ(px(diff, 0, 0), (std::array<int, 4>{32, 0, 0, 255}));
  EXPECT_EQ(px(diff, 1, 0), (std::array<int, 4>{0, 0, 0, 255}));
  EXPECT_EQ(px(diff, 2, 0), (std::array<int, 4>{0, 0, 255, 255}));
  for (const char* suffix : {"_diff.png", "_reference.png", "_actual.png"}) {
    const fs::path p = fs::path(failureDir()) / (std::string("selftest") + suffix);
    EXPECT_TRUE(fs::exists(p)) << p;
    fs::remove(p);
  }
}

std::string paramName(const ::testing::TestParamInfo<std::string>& info) {
  return testcommon::exampleName(info.param);
}

INSTANTIATE_TEST_SUITE_P(Examples, ParityTest, ::testing::ValuesIn(exampleScenes()), paramName);

}  // namespace
}  // namespace fenyx::rtest
