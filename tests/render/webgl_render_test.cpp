// WebGL 2 in a real browser (issue 16 item 5): every example scene whose materials fit GLSL ES 3.00
// is turned into a WebGL scene (runtime/web/webgl_scene.h), drawn by Debian's Chromium, headless
// (its WebGL 2 runs on SwiftShader), with runtime/web/fenyx_webgl.js, and the pixels it hands back
// agree with the CPU reference by the render suite's rule (path_parity.h: 5/255 per channel, 0.1%
// of the pixels, the silhouette left out). A scene WebGL cannot draw is refused with one
// diagnostic at the place that asked for what it lacks. One browser draws every scene
// (tests/web/driver.js, puppeteer-core); without Chromium or the driver's npm package the tests
// skip and say why, and CI installs both.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include "driver/compile.h"
#include "path_parity.h"
#include "render_support.h"
#include "web/webgl_scene.h"

namespace fenyx::rtest {
namespace {

namespace fs = std::filesystem;

// Why WebGL 2 cannot draw the scene, found from the scene's and its materials' own declarations
// (not from webglScene): a post-process, or a material whose stages GLSL ES 3.00 lacks. "" if it can.
std::string whyNotDrawable(const std::string& scene) {
  const Json doc = Json::parse(testcommon::readFile(scene));
  if (doc.contains("post")) return "/post";
  std::vector<std::string> materials;
  if (doc.contains("material")) materials.push_back(doc["material"]);
  for (const Json& o : doc.value("objects", Json::array())) materials.push_back(o["material"]);
  for (const std::string& m : materials) {
    CompileOptions options;
    options.spirv = false;
    const CompileResult r = compileFile((fs::path(scene).parent_path() / m).string(), options);
    if (!r.output) return "material does not compile";
    for (Stage s : r.output->layout.stages())
      if (s != Stage::Vertex && s != Stage::Fragment) return "target 'essl300'";
  }
  return "";
}

// Every drawable scene drawn once, in one browser: scene path -> RGBA bytes or the page's error.
struct BrowserRun {
  std::string skipped;  // why there was no browser run ("" when it ran)
  std::map<std::string, std::string> rgba, errors;
  std::string log;
};

const BrowserRun& browserRun() {
  static const BrowserRun run = [] {
    BrowserRun r;
    const fs::path web = fs::path(sourceDir()) / "tests" / "web";
    if (!fs::exists("/usr/bin/chromium")) {
      r.skipped = "no Chromium (/usr/bin/chromium, Debian package chromium)";
      return r;
    }
    if (!fs::exists(web / "node_modules" / "puppeteer-core")) {
      r.skipped = "no puppeteer-core in tests/web/node_modules (npm ci in tests/web)";
      return r;
    }
    static TempDir dir;
    std::vector<std::string> argv{FENYX_NODE, (web / "driver.js").string(), "render",
                                  (fs::path(sourceDir()) / "runtime" / "web" / "fenyx_webgl.js").string(),
                                  dir.path().string()};
    std::map<std::string, std::string> fileOf;
    for (const std::string& scene : exampleScenes()) {
      if (!whyNotDrawable(scene).empty()) continue;
      const WebGlScene w = webglScene(scene);
      if (w.status != Status::Ok) {
        r.errors[scene] = "webglScene: " + w.diags.format();
        continue;
      }
      const std::string file = dir.file(testcommon::exampleName(scene) + ".json");
      testcommon::writeFile(file, w.json);
      fileOf[scene] = file;
      argv.push_back(file);
    }
    const testcommon::ProcessResult p = testcommon::run(argv);
    r.log = p.out + p.err;
    if (p.exitCode == 2) {
      r.skipped = "the driver found no browser: " + p.err;
      return r;
    }
    if (p.exitCode != 0) {
      r.skipped.clear();
      for (const auto& [scene, file] : fileOf) r.errors[scene] = "the driver failed: " + r.log;
      return r;
    }
    for (const auto& [scene, file] : fileOf) {
      const std::string name = fs::path(file).filename().string();
      if (fs::exists(dir.path() / (name + ".rgba")))
        r.rgba[scene] = testcommon::readFile(dir.path() / (name + ".rgba"));
      else if (fs::exists(dir.path() / (name + ".error")))
        r.errors[scene] = testcommon::readFile(dir.path() / (name + ".error"));
      else
        r.errors[scene] = "no result: " + r.log;
    }
    return r;
  }();
  return run;
}

class WebGlRender : public RenderFixture, public ::testing::WithParamInterface<std::string> {};

TEST_P(WebGlRender, AgreesWithTheCpuReference) {
  const std::string scene = GetParam();
  const std::string why = whyNotDrawable(scene);
  if (!why.empty()) {
    // Refused, with one error at the place that asked for what WebGL 2 lacks.
    const WebGlScene w = webglScene(scene);
    EXPECT_EQ(w.status, Status::InputError);
    EXPECT_TRUE(w.json.empty());
    ASSERT_EQ(w.diags.errorCount(), 1u) << w.diags.format();
    EXPECT_NE(w.diags.format().find(why), std::string::npos) << w.diags.format();
    return;
  }
  const BrowserRun& run = browserRun();
  if (!run.skipped.empty()) GTEST_SKIP() << run.skipped;
  ASSERT_FALSE(run.errors.count(scene)) << run.errors.at(scene);
  ASSERT_TRUE(run.rgba.count(scene));
  PathCase cpu{"cpu", allPaths()[2].options};
  ASSERT_EQ(cpu.options.via, RenderPath::Cpu);
  RenderResult reference = renderer().render(scene, cpu.options);
  ASSERT_TRUE(reference.image) << reference.diags.format();
  RenderResult webgl;
  Image image;
  image.width = reference.image->width;
  image.height = reference.image->height;
  const std::string& bytes = run.rgba.at(scene);
  ASSERT_EQ(bytes.size(), size_t(image.width) * image.height * 4);
  image.rgba.assign(bytes.begin(), bytes.end());
  webgl.image = std::move(image);
  PathCase webglCase{"webgl", allPaths()[0].options};
  std::vector<RenderResult> results;
  results.push_back(std::move(reference));
  results.push_back(std::move(webgl));
  expectPathsAgree(results, {cpu, webglCase}, "webgl_" + testcommon::exampleName(scene));
}

// `fenyx export-web` writes exactly the document webglScene makes; a scene WebGL cannot draw is
// its one diagnostic, exit 1, nothing written.
TEST(ExportWebCli, WritesTheWebGlSceneOrNothing) {
  TempDir dir;
  const std::string scene = (fs::path(sourceDir()) / "graphs" / "seed_spot.scene.json").string();
  const std::string out = dir.file("seed_spot.json");
  testcommon::ProcessResult p = testcommon::run({FENYX_CLI, "export-web", scene, "-o", out});
  ASSERT_EQ(p.exitCode, 0) << p.err;
  const WebGlScene w = webglScene(scene);
  ASSERT_EQ(w.status, Status::Ok) << w.diags.format();
  EXPECT_EQ(testcommon::readFile(out), w.json);
  const Json doc = Json::parse(w.json);
  EXPECT_EQ(doc["objects"].size(), 1u);
  EXPECT_NE(doc["objects"][0]["fragment"].get<std::string>().find("#version 300 es"), std::string::npos);

  const std::string post = (fs::path(sourceDir()) / "graphs" / "tonemap.scene.json").string();
  const std::string refused = dir.file("tonemap.json");
  p = testcommon::run({FENYX_CLI, "export-web", post, "-o", refused});
  EXPECT_EQ(p.exitCode, 1) << p.err;
  EXPECT_EQ(testcommon::lines(p.err).size(), 1u) << p.err;
  EXPECT_NE(p.err.find(post + ": /post: error: "), std::string::npos) << p.err;
  EXPECT_FALSE(fs::exists(refused));
}

INSTANTIATE_TEST_SUITE_P(Examples, WebGlRender, ::testing::ValuesIn(exampleScenes()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return testcommon::exampleName(info.param);
                         });

}  // namespace
}  // namespace fenyx::rtest
