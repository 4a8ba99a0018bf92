// The OpenGL paths (`--via gl410`, `--via gl330`: OpenGL 4.1 and 3.3 core on Mesa's llvmpipe through
// EGL, drawing with the compiler's glsl410 and glsl330 sources): every example scene against the CPU
// reference by the parity rule (path_parity.h), or, for a scene the dialect cannot draw, the input
// error that says so; and terms whose expected pixels come from formulas (a point light's Phong
// shading, frag_coord, front_facing, culling), which a wrong clip-space flip, winding or readback
// order would fail. Where EGL cannot create the context the tests are skipped with its reason.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <set>

#include "path_parity.h"
#include "term_support.h"

namespace fenyx::rtest {
namespace {

namespace fs = std::filesystem;

PathCase pathCase(const char* name, RenderPath via) {
  PathCase p{name, {}};
  p.options.via = via;
  return p;
}

const std::vector<PathCase>& glPaths() {
  static const std::vector<PathCase> paths = {pathCase("gl410", RenderPath::Gl410),
                                              pathCase("gl330", RenderPath::Gl330)};
  return paths;
}

// Why OpenGL 4.1 or 3.3 cannot be used here, or "" when both can (the process's Renderer keeps the
// contexts it creates for the renders).
std::string glUnavailable() {
  for (const PathCase& p : glPaths())
    if (const std::string why = renderer().glUnavailable(p.options.via); !why.empty())
      return std::string(p.name) + ": " + why;
  return {};
}

#define SKIP_WITHOUT_GL()                                                           \
  do {                                                                              \
    if (const std::string why = glUnavailable(); !why.empty()) GTEST_SKIP() << why; \
  } while (0)

// The example scenes each dialect cannot draw, from what the languages lack (docs/formats.md,
// "OpenGL and OpenGL ES"): a post-process is a compute stage, which neither has; GLSL 3.30 gets no
// geometry stage (face_normal, barycentric, sprites) and has no tessellation (displacement).
const std::set<std::string> kRefusedByBoth = {"tonemap"};
const std::set<std::string> kRefusedByGl330 = {"flat_shaded", "wireframe", "particles", "displaced"};

class OpenGlParity : public RenderFixture, public ::testing::WithParamInterface<std::string> {};

double millisecondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

TEST_P(OpenGlParity, AgreesWithTheCpuReferenceOrRefusesTheScene) {
  SKIP_WITHOUT_GL();
  const std::string scene = GetParam();
  const std::string stem = testcommon::exampleName(scene);
  const PathCase cpu = pathCase("cpu", RenderPath::Cpu);
  std::vector<RenderResult> results;
  std::vector<PathCase> paths;
  if (!kRefusedByBoth.count(stem)) {
    results.push_back(renderer().render(scene, cpu.options));
    ASSERT_EQ(results.back().status, Status::Ok) << results.back().diags.format();
    paths.push_back(cpu);
  }
  for (const PathCase& p : glPaths()) {
    const bool gl330 = p.options.via == RenderPath::Gl330;
    const auto t0 = std::chrono::steady_clock::now();
    RenderResult r = renderer().render(scene, p.options);
    std::printf("[render time] %-16s %-6s %7.1f ms wall (programs %.1f, frame %.1f, readback %.1f ms)\n",
                stem.c_str(), p.name, millisecondsSince(t0), r.timings.pipelineMs, r.timings.frameMs,
                r.timings.readbackMs);
    const std::string diags = r.diags.format();
    if (kRefusedByBoth.count(stem)) {
      EXPECT_EQ(r.status, Status::InputError) << p.name << ": " << diags << r.deviceError;
      EXPECT_FALSE(r.image.has_value()) << p.name;
      // The compiler's refusal of the post-process graph, and the scene's place that named it.
      EXPECT_NE(diags.find(std::string("target '") + (gl330 ? "glsl330" : "glsl410") + "'"),
                std::string::npos)
          << diags;
      EXPECT_NE(diags.find("/post: error: the OpenGL path"), std::string::npos) << diags;
      continue;
    }
    if (gl330 && kRefusedByGl330.count(stem)) {
      EXPECT_EQ(r.status, Status::InputError) << p.name << ": " << diags << r.deviceError;
      EXPECT_FALSE(r.image.has_value()) << p.name;
      EXPECT_NE(diags.find("error: target 'glsl330'"), std::string::npos) << diags;
      continue;
    }
    ASSERT_EQ(r.status, Status::Ok) << p.name << ": " << diags << r.deviceError;
    ASSERT_TRUE(r.image.has_value()) << p.name;
    // Not trivially uniform: a background-only render must not pass.
    EXPECT_GE(distinctColors(*r.image), 32u) << p.name;
    results.push_back(std::move(r));
    paths.push_back(p);
  }
  if (kRefusedByBoth.count(stem)) return;
  ASSERT_GE(results.size(), 2u) << "every scene but the refused ones draws on gl410 at least";
  expectPathsAgree(results, paths, stem);
}

std::string paramName(const ::testing::TestParamInfo<std::string>& info) {
  return testcommon::exampleName(info.param);
}

INSTANTIATE_TEST_SUITE_P(Examples, OpenGlParity, ::testing::ValuesIn(exampleScenes()), paramName);

TEST(OpenGlScenes, TheRefusedScenesExist) {
  // The refusal lists name example scenes, so a renamed scene cannot make its check vacuous.
  std::set<std::string> stems;
  for (const std::string& s : exampleScenes()) stems.insert(testcommon::exampleName(s));
  for (const auto* list : {&kRefusedByBoth, &kRefusedByGl330})
    for (const std::string& name : *list) EXPECT_TRUE(stems.count(name)) << name;
}

using OpenGlTerms = TermTest;

// A point light off the centre of the plane, below and right of it, with attenuation and a
// highlight, in a wide image: every pixel against the seed's Phong formula (phongRef). An image
// upside down, mirrored or stretched (a wrong clip-space flip or readback order) fails it.
TEST_F(OpenGlTerms, PointLightPhongAtEveryPixel) {
  SKIP_WITHOUT_GL();
  TempDir dir;
  PhongMaterial m;
  m.ambient = {0.1, 0.05, 0.1, 1};
  m.diffuse = {0.8, 0.5, 0.3, 1};
  m.specular = {0.6, 0.6, 0.6, 1};
  m.power = 16;
  PlaneScene s;
  s.width = 64;
  s.height = 48;
  s.halfHeight = 0.75;  // the view is 2 x 1.5: the plane ([-1, 1]^2) covers every pixel
  s.ambientLight = {1, 1, 1, 1};
  LightDesc l;
  l.type = LightDesc::Point;
  l.position = {0.5, -0.4, 1.2};
  l.attenuation = {1, 0.2, 0.1};
  s.lights = {l};
  dir.write("material.json", phongGraph(m));
  const std::string scene = dir.write("scene.json", planeSceneJson(s));
  auto expected = [&](uint32_t x, uint32_t y) {
    return phongRef(m, s.ambientLight, s.lights, planePoint(s, x, y), {0, 0, 1}, {0, 0, s.eyeZ});
  };
  // The brightest pixel is under the light, right of and below the centre.
  const std::vector<Image> images = renderAndCheck(
      scene, s.width, s.height,
      {{48, 36, expected(48, 36), "under the light"}, {5, 5, expected(5, 5), "far corner"}}, glPaths());
  for (size_t i = 0; i < images.size(); ++i) checkEveryPixel(images[i], glPaths()[i].name, expected);
}

// frag_coord keeps fenyx's screen space (origin top-left, y down) on OpenGL's lower-left window.
TEST_F(OpenGlTerms, FragCoordIsThePixelCentreFromTheTopLeft) {
  SKIP_WITHOUT_GL();
  TempDir dir;
  dir.write("material.json", R"({ "fenyx": 1, "name": "screen",
    "nodes": { "p": { "op": "frag_coord" }, "s": { "op": "screen_uv" },
               "scaled": { "op": "divide", "inputs": { "a": "p", "b": 100 } },
               "c": { "op": "combine", "inputs": { "x": "scaled", "y": "s" } } }, "output": "c" })");
  PlaneScene s;
  s.width = 48;
  s.height = 32;
  s.halfHeight = 0.5;  // the plane covers every pixel
  const std::string scene = dir.write("scene.json", planeSceneJson(s));
  auto expected = [&](uint32_t x, uint32_t y) -> V4 {
    return {(x + 0.5) / 100, (y + 0.5) / 100, (x + 0.5) / s.width, (y + 0.5) / s.height};
  };
  const std::vector<Image> images = renderAndCheck(
      scene, s.width, s.height,
      {{0, 0, expected(0, 0), "top-left"}, {47, 31, expected(47, 31), "bottom-right"}}, glPaths());
  for (size_t i = 0; i < images.size(); ++i) checkEveryPixel(images[i], glPaths()[i].name, expected);
}

// gl_FrontFacing and culling name the faces the CPU reference does (glFrontFace(GL_CCW) after the
// clip-space flip): the plane's front is +z.
TEST_F(OpenGlTerms, FrontFacingAndCullingSeeTheSameFaces) {
  SKIP_WITHOUT_GL();
  TempDir dir;
  struct Case {
    const char* cull;
    double eyeZ;  // +5 sees the plane's front, -5 its back
    V4 expected;  // front: red, back: green, culled: the black background
  };
  const V4 red = {1, 0, 0, 1}, green = {0, 1, 0, 1}, black = {0, 0, 0, 1};
  const Case cases[] = {{"none", 5, red},    {"none", -5, green}, {"back", 5, red},
                        {"back", -5, black}, {"front", 5, black}, {"front", -5, green}};
  for (const Case& c : cases) {
    SCOPED_TRACE(std::string(c.cull) + (c.eyeZ > 0 ? " from the front" : " from behind"));
    dir.write("material.json", std::string(R"({ "fenyx": 1, "name": "facing",
      "nodes": { "f": { "op": "front_facing" }, "b": { "op": "subtract", "inputs": { "a": 1, "b": "f" } },
                 "c": { "op": "combine", "inputs": { "x": "f", "y": "b", "z": 0, "w": 1 } } }, "output": "c",
      "render_state": { "cull": ")") +
                                   c.cull + R"(" } })");
    PlaneScene s;
    s.eyeZ = c.eyeZ;
    s.halfHeight = 0.5;
    const std::string scene = dir.write("scene.json", planeSceneJson(s));
    const std::vector<Image> images =
        renderAndCheck(scene, s.width, s.height, {{32, 32, c.expected, "centre"}}, glPaths());
    for (size_t i = 0; i < images.size(); ++i)
      checkEveryPixel(images[i], glPaths()[i].name, [&](uint32_t, uint32_t) { return c.expected; });
  }
}

// "output_encoding": "srgb": the shaded colour and the clear colour are encoded with the sRGB OETF
// (GL_SRGB8_ALPHA8 with GL_FRAMEBUFFER_SRGB), alpha as it is.
TEST_F(OpenGlTerms, SrgbOutputEncodesTheShadedAndTheClearColour) {
  SKIP_WITHOUT_GL();
  TempDir dir;
  const V4 colour = {0.2, 0.5, 0.8, 0.6}, background = {0.01, 0.25, 1, 1};
  dir.write(
      "material.json",
      Json{{"fenyx", 1},
           {"name", "flat"},
           {"nodes", {{"c", {{"op", "constant"}, {"value", {colour[0], colour[1], colour[2], colour[3]}}}}}},
           {"output", "c"}}
          .dump());
  PlaneScene s;
  s.halfHeight = 2;  // the plane covers the middle half of the image; the background the rest
  s.background = background;
  Json doc = planeSceneJson(s);
  doc["output_encoding"] = "srgb";
  const std::string scene = dir.write("scene.json", doc);
  auto oetf = [](double l) { return l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1 / 2.4) - 0.055; };
  auto encoded = [&](const V4& c) { return V4{oetf(c[0]), oetf(c[1]), oetf(c[2]), c[3]}; };
  renderAndCheck(scene, s.width, s.height,
                 {{32, 32, encoded(colour), "the plane"}, {2, 2, encoded(background), "the background"}},
                 glPaths());
}

// The CLI: `--via gl410` and `--via gl330` write the PNG the library renders; a scene the dialect
// cannot draw is exit 1 with the compiler's diagnostic, nothing written.
TEST(OpenGlCli, RendersOrRefusesThroughTheChosenVersion) {
  SKIP_WITHOUT_GL();
  TempDir dir;
  const std::string graphs = (fs::path(sourceDir()) / "graphs").string();
  for (const char* via : {"gl410", "gl330"}) {
    SCOPED_TRACE(via);
    const std::string out = dir.file(std::string("seed_spot_") + via + ".png");
    testcommon::ProcessResult r =
        testcommon::run({fenyxCli(), "render", graphs + "/seed_spot.scene.json", "-o", out, "--via", via});
    EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_TRUE(fs::exists(out));
  }
  const std::string out = dir.file("displaced.png");
  testcommon::ProcessResult r =
      testcommon::run({fenyxCli(), "render", graphs + "/displaced.scene.json", "-o", out, "--via", "gl330"});
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("displaced.json: /tessellation: error: target 'glsl330'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace fenyx::rtest
