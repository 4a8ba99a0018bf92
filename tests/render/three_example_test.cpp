// examples/web (issue 16 item 7): fenyx's essl300 output in three.js, the way a web engine embeds
// it. The example page (index.html, main.js, fenyx_three.js) is served over HTTP from a copy with
// graphs/seed_phong.json compiled by `fenyx compile --target essl300` into its out/ folder, opened
// in Debian's Chromium (tests/web/driver.js page), and the pixels of its canvas are the seed's Phong
// model computed here from the formula (docs/formats.md, "Light uniforms"; stdlib phong): a 2x2
// plane at z = 0 facing a camera 3 units away (vertical field of view 45 degrees), both moved by
// (0.5, 0.3, 0) so that every matrix has a translation (a transposed matrix moves the picture), one
// directional light along -z, the parameters main.js sets. The screenshot is left in the build
// folder for review. Without Chromium or the npm packages (three, puppeteer-core) it skips.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "render_support.h"

namespace fenyx::rtest {
namespace {

namespace fs = std::filesystem;

// main.js's values.
constexpr double kAmbientColor[3] = {0.2, 0.05, 0.05}, kAmbientLight = 0.5;
constexpr double kDiffuseColor[3] = {0.4, 0.1, 0.1}, kSpecularColor = 0.2, kSpecularPower = 8;
constexpr int kSize = 256;

// The expected colour of pixel (x, y) (row y from the top), or nullopt off the plane.
std::optional<V3> phongAt(int x, int y) {
  const double t = std::tan(22.5 * M_PI / 180);
  const double ndcX = (x + 0.5) / kSize * 2 - 1, ndcY = 1 - (y + 0.5) / kSize * 2;
  // The ray from the eye meets z = 0 there, relative to the plane's centre (and the eye's x, y).
  const double px = 3 * ndcX * t, py = 3 * ndcY * t;
  if (std::abs(px) > 0.98 || std::abs(py) > 0.98) return std::nullopt;  // off (or at the edge of) the plane
  // N = L = (0, 0, 1): diffuse intensity 1; R = reflect(-L, N) = (0, 0, 1), so R.V = V.z.
  const double vz = 3 / std::sqrt(px * px + py * py + 9);
  const double specular = std::pow(vz, kSpecularPower) * kSpecularColor;
  V3 c;
  for (int i = 0; i < 3; ++i) c[size_t(i)] = kAmbientColor[i] * kAmbientLight + kDiffuseColor[i] + specular;
  return c;
}

TEST(ThreeJsExample, DrawsTheSeedMaterialAsItsFormulaSays) {
  const fs::path example = fs::path(sourceDir()) / "examples" / "web";
  const fs::path web = fs::path(sourceDir()) / "tests" / "web";
  if (!fs::exists("/usr/bin/chromium")) GTEST_SKIP() << "no Chromium (/usr/bin/chromium)";
  if (!fs::exists(example / "node_modules" / "three"))
    GTEST_SKIP() << "no three in examples/web (npm ci there)";
  if (!fs::exists(web / "node_modules" / "puppeteer-core")) GTEST_SKIP() << "no puppeteer-core in tests/web";
  TempDir site;
  for (const char* file : {"index.html", "main.js", "fenyx_three.js"})
    fs::copy_file(example / file, site.path() / file);
  fs::create_directory_symlink(example / "node_modules", site.path() / "node_modules");
  const testcommon::ProcessResult compiled =
      testcommon::run({fenyxCli(), "compile", (fs::path(sourceDir()) / "graphs" / "seed_phong.json").string(),
                       "--target", "essl300", "-o", site.file("out")});
  ASSERT_EQ(compiled.exitCode, 0) << compiled.err;
  const fs::path shot = fs::path(failureDir()).parent_path() / "three_example";
  const testcommon::ProcessResult page = testcommon::run(
      {FENYX_NODE, (web / "driver.js").string(), "page", site.path().string(), "index.html", shot.string()});
  if (page.exitCode == 2) GTEST_SKIP() << page.err;
  ASSERT_EQ(page.exitCode, 0) << page.out << page.err;
  ASSERT_FALSE(fs::exists(shot.string() + ".error")) << testcommon::readFile(shot.string() + ".error");
  const std::string rgba = testcommon::readFile(shot.string() + ".rgba");
  ASSERT_EQ(rgba.size(), size_t(kSize) * kSize * 4);
  auto pixel = [&](int x, int y, int c) {
    return int(uint8_t(rgba[(size_t(y) * kSize + size_t(x)) * 4 + size_t(c)]));
  };
  int onPlane = 0;
  for (const auto& [x, y] : {std::pair{128, 128}, std::pair{64, 64}, std::pair{200, 100}, std::pair{40, 210},
                             std::pair{230, 230}, std::pair{5, 5}, std::pair{250, 128}}) {
    SCOPED_TRACE("pixel (" + std::to_string(x) + ", " + std::to_string(y) + ")");
    const std::optional<V3> want = phongAt(x, y);
    if (!want) {
      if (x < 20 || x > 236 || y < 20 || y > 236) {  // well off the plane: the black clear colour
        EXPECT_EQ(pixel(x, y, 0), 0);
        EXPECT_EQ(pixel(x, y, 3), 255);
      }
      continue;
    }
    ++onPlane;
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(pixel(x, y, c), std::min(1.0, (*want)[size_t(c)]) * 255, 2.0) << c;
    EXPECT_EQ(pixel(x, y, 3), 255);  // alpha from diffuseColor
  }
  EXPECT_EQ(onPlane, 4);  // (230, 230) is just past the edge, (5, 5) and (250, 128) well past it
}

}  // namespace
}  // namespace fenyx::rtest
