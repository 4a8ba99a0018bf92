// Static and dynamic lights agree: the shaders specialized to a scene's lights (--lights static) and
// the generic light array (--lights dynamic) give the same image, on the GLSL and on the HLSL path,
// for a scene with a directional, a point and a spot light together. Also: the validation layer is
// on for this binary's Vulkan renders when it is installed.
#include <algorithm>
#include <cstdio>

#include "render_support.h"

namespace fenyx::rtest {
namespace {

// At most this much per channel between static and dynamic lights, at every pixel (same rasterizer,
// so no edge exclusion; the shading differs only in how the light values reach the shader).
constexpr int kStaticDynamicTolerance = 1;

Json threeLightScene(const std::string& material, bool withSpot) {
  Json lights = Json::array();
  LightDesc d;
  d.type = LightDesc::Directional;
  d.direction = {-1, -0.6, -0.8};
  d.diffuse = {0.5, 0.5, 0.45, 1};
  d.specular = {0.4, 0.4, 0.4, 1};
  lights.push_back(lightJson(d));
  LightDesc p;
  p.type = LightDesc::Point;
  p.position = {1.5, 1.2, 1.5};
  p.diffuse = {0.3, 0.35, 0.6, 1};
  p.attenuation = {1, 0.2, 0.1};
  lights.push_back(lightJson(p));
  if (withSpot) {
    LightDesc s;
    s.type = LightDesc::Spot;
    s.position = {-0.3, 0.2, 3};
    s.direction = {0.1, -0.07, -1};
    s.cosInner = 0.995;
    s.cosOuter = 0.985;
    s.diffuse = {0.9, 0.6, 0.2, 1};
    s.specular = {1, 1, 1, 1};
    lights.push_back(lightJson(s));
  }
  return Json{{"fenyx", 1},
              {"material", material},
              {"parameters", {{"diffuseColor", {0.6, 0.6, 0.6, 1}}, {"specularPower", 24}}},
              {"mesh", "sphere"},
              {"camera", {{"eye", {0, 0, 4}}, {"perspective", {{"fov_y_deg", 40}}}}},
              {"ambient", {0.2, 0.2, 0.2, 1}},
              {"lights", lights},
              {"width", 128},
              {"height", 128},
              {"background", {0.1, 0.1, 0.1, 1}}};
}

using StaticDynamicTest = RenderFixture;

TEST_F(StaticDynamicTest, DirectionalPointAndSpotTogether) {
  TempDir dir;
  const std::string material = sourceDir() + "/graphs/seed_phong.json";
  const std::string scene = dir.write("three.scene.json", threeLightScene(material, true));
  const std::string noSpot = dir.write("two.scene.json", threeLightScene(material, false));
  for (RenderPath via : {RenderPath::Glsl, RenderPath::Hlsl}) {
    const char* name = via == RenderPath::Glsl ? "glsl" : "hlsl";
    SCOPED_TRACE(name);
    PathCase staticCase{name, allPaths()[via == RenderPath::Glsl ? 0 : 1].options};
    PathCase dynamicCase = staticCase;
    dynamicCase.options.staticLights = false;
    const RenderResult a = renderOk(scene, staticCase, 128, 128);
    const RenderResult b = renderOk(scene, dynamicCase, 128, 128);
    const RenderResult c = renderOk(noSpot, staticCase, 128, 128);
    if (a.image->rgba.empty() || b.image->rgba.empty() || c.image->rgba.empty()) continue;
    EXPECT_GE(distinctColors(*a.image), 100u);
    int worst = 0;
    size_t differing = 0;
    for (size_t i = 0; i < a.image->rgba.size(); ++i) {
      const int d = std::abs(int(a.image->rgba[i]) - int(b.image->rgba[i]));
      worst = std::max(worst, d);
      if (d) ++differing;
    }
    std::printf("[static vs dynamic] %s: max %d/255, %zu channel values differ\n", name, worst, differing);
    EXPECT_LE(worst, kStaticDynamicTolerance) << name << ": static and dynamic lights differ by up to "
                                              << worst << "/255 (" << differing << " channel values differ)";
    // Every light counts: the spot's cone is visible (it points at the sphere's front, slightly left
    // and up of centre), so removing it changes the image there.
    int spotGain = 0;
    for (size_t i = 0; i < a.image->rgba.size(); i += 4)
      spotGain = std::max(spotGain, int(a.image->rgba[i]) - int(c.image->rgba[i]));
    EXPECT_GT(spotGain, 40) << name << ": the spot light adds nothing";
  }
  // The CPU reference agrees with both too (same tolerance as the parity suite, on the interior).
  PathCase cpu = allPaths()[2];
  const RenderResult r = renderOk(scene, cpu, 128, 128);
  PathCase glsl = allPaths()[0];
  glsl.options.staticLights = false;
  const RenderResult g = renderOk(scene, glsl, 128, 128);
  if (!r.image->rgba.empty() && !g.image->rgba.empty() && r.coverage.size() == 128u * 128u) {
    size_t failing = 0;
    int worst = 0;
    for (uint32_t y = 1; y + 1 < 128; ++y)
      for (uint32_t x = 1; x + 1 < 128; ++x) {
        bool edge = false;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            if (r.coverage[(y + dy) * 128 + x + dx] != r.coverage[y * 128 + x]) edge = true;
        if (edge) continue;
        int d = 0;
        for (int k = 0; k < 4; ++k)
          d = std::max(d, std::abs(int(r.image->pixel(x, y)[k]) - int(g.image->pixel(x, y)[k])));
        worst = std::max(worst, d);
        if (d > 5) ++failing;
      }
    std::printf("[static vs dynamic] cpu vs glsl dynamic: max %d/255\n", worst);
    EXPECT_LE(failing, 16u) << "cpu vs glsl dynamic: " << failing << " pixels over 5/255, max " << worst;
  }
}

using ValidationTest = RenderFixture;

// When VK_LAYER_KHRONOS_validation is installed, this binary's Vulkan renders run under it (and
// RenderFixture's TearDown fails each test on any message it caused).
TEST_F(ValidationTest, LayerIsOnWhenInstalled) {
  TempDir dir;
  PlaneScene s;
  s.width = s.height = 16;
  s.material = sourceDir() + "/graphs/textured.json";
  const std::string scene = dir.write("scene.json", planeSceneJson(s));
  renderOk(scene, allPaths()[0], 16, 16);
  if (!validationRequested()) GTEST_SKIP() << "FENYX_VK_VALIDATION=0";
  if (!validationLayerInstalled()) GTEST_SKIP() << "VK_LAYER_KHRONOS_validation is not installed";
  EXPECT_TRUE(renderer().validationEnabled()) << "the layer is installed but the renderer runs without it";
}

}  // namespace
}  // namespace fenyx::rtest
