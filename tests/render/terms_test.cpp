// Per-term tests of the seed's lighting model (formats-v1 section 1, seed-digest sections 4 and 6).
// Every test puts the `plane` mesh (two triangles over [-1,1]^2 at z = 0, normal +z) under an
// orthographic camera looking straight down -z from (0, 0, eyeZ), up +y, half height 1, in a square
// image: the plane fills the image exactly, and the centre of pixel (px, py) of a W x W image sees
// world point ((2 px + 1) / W - 1, 1 - (2 py + 1) / W, 0) (render_support.h: planePoint). The expected
// colour of each pixel is computed here from the formulas (phongRef, or written out by hand) and
// compared within 2/255 on the GLSL path, the HLSL path and the CPU reference, with static and
// dynamic lights.
#include <cmath>
#include <filesystem>

#include "image/png.h"
#include "term_support.h"

namespace fenyx::rtest {
namespace {

namespace fs = std::filesystem;

// Writes material.json and scene.json into dir; returns the scene's path.
std::string writePlaneScene(const TempDir& dir, const PhongMaterial& m, const PlaneScene& s) {
  dir.write("material.json", phongGraph(m));
  return dir.write("scene.json", planeSceneJson(s));
}

// phongRef for the flat plane (normal +z) at pixel (x, y) of scene s.
V4 planeRef(const PhongMaterial& m, const PlaneScene& s, uint32_t x, uint32_t y,
            bool ignoreUnlitSideRule = false) {
  return phongRef(m, s.ambientLight, s.lights, planePoint(s, x, y), {0, 0, 1}, {0, 0, s.eyeZ},
                  ignoreUnlitSideRule);
}

using AmbientTest = TermTest;

// No lights: every pixel is ambientColor * ambientLight in rgb and diffuseColor's alpha in a.
TEST_F(AmbientTest, AmbientOnly) {
  TempDir dir;
  PhongMaterial m;
  m.ambient = {0.4, 0.6, 0.8, 0.9};
  m.diffuse = {0.3, 0.5, 0.7, 0.6};
  m.specular = {1, 1, 1, 1};
  m.power = 8;
  PlaneScene s;
  s.ambientLight = {0.5, 0.25, 1.0, 1};
  s.background = {1, 0, 1, 1};  // never visible: the plane fills the image
  const std::string scene = writePlaneScene(dir, m, s);
  const V4 expected{0.4 * 0.5, 0.6 * 0.25, 0.8 * 1.0, 0.6};  // (51, 38.25, 204, 153)
  const std::vector<Image> images = renderAndCheck(
      scene, 64, 64, {{0, 0, expected, "corner"}, {32, 32, expected, "centre"}, {63, 20, expected, "edge"}});
  for (size_t i = 0; i < images.size(); ++i)
    checkEveryPixel(images[i], allPathsDynamic()[i].name, [&](uint32_t, uint32_t) { return expected; });
}

using DirectionalTest = TermTest;

// A directional light 60 degrees off the normal: direction (-sqrt 3, 0, -1) (not normalized in the
// file; the loader normalizes it to (-0.866, 0, -0.5)), so toLight = (0.866, 0, 0.5) and
// cos(theta) = dot(+z, toLight) = 0.5 at every pixel. With no specular colour and no ambient the
// colour is kd * Ld * 0.5 everywhere: (0.9*1, 0.6*0.8, 0.3*0.5) * 0.5 = (0.45, 0.24, 0.075).
TEST_F(DirectionalTest, LambertAtSixtyDegrees) {
  TempDir dir;
  PhongMaterial m;
  m.diffuse = {0.9, 0.6, 0.3, 1};
  m.specular = {0, 0, 0, 1};
  PlaneScene s;
  LightDesc l;
  l.type = LightDesc::Directional;
  l.direction = {-std::sqrt(3.0), 0, -1};
  l.diffuse = {1, 0.8, 0.5, 1};
  s.lights = {l};
  const std::string scene = writePlaneScene(dir, m, s);
  const V4 expected{0.9 * 1 * 0.5, 0.6 * 0.8 * 0.5, 0.3 * 0.5 * 0.5, 1};
  // The formula's own answer agrees with the hand computation.
  const V4 ref = planeRef(m, s, 10, 50);
  for (int k = 0; k < 4; ++k) ASSERT_NEAR(ref[k], expected[k], 1e-12);
  const std::vector<Image> images = renderAndCheck(
      scene, 64, 64,
      {{0, 0, expected, "corner"}, {31, 31, expected, "centre"}, {63, 63, expected, "corner"}});
  for (size_t i = 0; i < images.size(); ++i)
    checkEveryPixel(images[i], allPathsDynamic()[i].name, [&](uint32_t, uint32_t) { return expected; });
}

using SpecularTest = TermTest;

// The highlight of a point light is where the mirror direction hits the eye. The eye is (0, 0, 5)
// and the light (34/64, 2/64, 5): at the same height, so the mirror point is half way between their
// feet, (17/64, 1/64, 0), which is the centre of pixel (40, 31) of the 64 x 64 image
// ((2*40+1)/64 - 1 = 17/64, 1 - (2*31+1)/64 = 1/64). There reflect(-toLight, n) = toEye exactly, so
// specularIntensity = 1 whatever the power. The material splits the terms over the channels:
// green has no diffuse, so green = ambient + specular only and must peak at that pixel (power 1000
// makes the next pixel's green about 13/255 lower: the angle between r and v grows by ~2*(1/32)/5
// rad per pixel, cos^1000 of that is ~0.925).
TEST_F(SpecularTest, HighlightWhereTheMirrorDirectionHitsTheEye) {
  TempDir dir;
  PhongMaterial m;
  m.ambient = {0.2, 0.2, 0.2, 1};
  m.diffuse = {0.5, 0.0, 0.4, 1};
  m.specular = {0.0, 0.7, 0.3, 1};
  m.power = 1000;
  PlaneScene s;
  s.ambientLight = {0.25, 0.25, 0.25, 1};
  LightDesc l;
  l.type = LightDesc::Point;
  l.position = {34.0 / 64, 2.0 / 64, 5};
  s.lights = {l};
  const std::string scene = writePlaneScene(dir, m, s);

  const uint32_t hx = 40, hy = 31;
  const V3 p = planePoint(s, hx, hy);
  ASSERT_DOUBLE_EQ(p[0], 17.0 / 64);
  ASSERT_DOUBLE_EQ(p[1], 1.0 / 64);
  // ambient + diffuse + specular at the highlight, written out: cos(theta) = 5 / |light - p|,
  // specularIntensity = 1.
  const double cosTheta = 5.0 / len3(sub(l.position, p));
  const V4 atHighlight{0.05 + 0.5 * cosTheta, 0.05 + 0.7, 0.05 + 0.4 * cosTheta + 0.3, 1};
  const V4 ref = planeRef(m, s, hx, hy);
  for (int k = 0; k < 4; ++k) ASSERT_NEAR(ref[k], atHighlight[k], 1e-9);

  const std::vector<Image> images =
      renderAndCheck(scene, 64, 64,
                     {{hx, hy, atHighlight, "the highlight (ambient + diffuse + full specular)"},
                      {hx + 1, hy, planeRef(m, s, hx + 1, hy), "right of the highlight"},
                      {hx, hy - 3, planeRef(m, s, hx, hy - 3), "above the highlight"},
                      {0, 63, planeRef(m, s, 0, 63), "a corner: no highlight"}});
  for (size_t i = 0; i < images.size(); ++i) {
    const Image& img = images[i];
    if (img.rgba.empty()) continue;
    const std::string name = allPathsDynamic()[i].name;
    // The green (specular) maximum is at the highlight pixel and nowhere else.
    const int peak = px(img, hx, hy)[1];
    for (uint32_t y = 0; y < img.height; ++y)
      for (uint32_t x = 0; x < img.width; ++x)
        if (x != hx || y != hy) {
          ASSERT_LT(px(img, x, y)[1], peak)
              << name << ": green at (" << x << ", " << y << ") is not below the "
              << "highlight's " << peak;
        }
    checkEveryPixel(img, name, [&](uint32_t x, uint32_t y) { return planeRef(m, s, x, y); });
  }
}

using SpotTest = TermTest;

// A spot light at (0, 0, 2) pointing straight down, cos_inner 0.95, cos_outer 0.85. For the plane
// point p at distance r from the origin, dot(direction, -toLight) = 2 / sqrt(r^2 + 4), the same as
// cos(theta) = dot(+z, toLight). Inside the inner cone (r < 0.657) the light is full Lambert,
// outside the outer cone (r > 1.240: only the image's corners) there is no light at all, and between
// the factor is smoothstep(0.85, 0.95, 2 / sqrt(r^2 + 4)). Ambient 0.4 * 0.2 = 0.08 everywhere, no
// specular.
TEST_F(SpotTest, InnerAndOuterConeEdges) {
  TempDir dir;
  PhongMaterial m;
  m.ambient = {0.4, 0.4, 0.4, 1};
  m.diffuse = {0.8, 0.8, 0.8, 1};
  m.specular = {0, 0, 0, 1};
  PlaneScene s;
  s.ambientLight = {0.2, 0.2, 0.2, 1};
  LightDesc l;
  l.type = LightDesc::Spot;
  l.position = {0, 0, 2};
  l.direction = {0, 0, -1};
  l.cosInner = 0.95;
  l.cosOuter = 0.85;
  l.diffuse = {1, 0.9, 0.7, 1};
  s.lights = {l};
  const std::string scene = writePlaneScene(dir, m, s);

  auto spotCos = [&](uint32_t x, uint32_t y) { return 2.0 / len3(sub(l.position, planePoint(s, x, y))); };
  auto lambert = [&](uint32_t x, uint32_t y, double factor) {
    const double c = spotCos(x, y);  // = cos(theta) here
    return V4{0.08 + factor * 0.8 * 1.0 * c, 0.08 + factor * 0.8 * 0.9 * c, 0.08 + factor * 0.8 * 0.7 * c, 1};
  };
  const V4 ambientOnly{0.08, 0.08, 0.08, 1};

  // Two pixels in the transition band, with their smoothstep factor written out.
  struct Between {
    uint32_t x, y;
  };
  std::vector<PixelCheck> checks;
  for (Between b : {Between{62, 31}, Between{52, 10}}) {
    const double c = spotCos(b.x, b.y);
    const double t = (c - 0.85) / (0.95 - 0.85);
    const double factor = t * t * (3 - 2 * t);
    ASSERT_GT(factor, 0.2) << "pixel (" << b.x << ", " << b.y
                           << ") should be well inside the transition band";
    ASSERT_LT(factor, 0.8) << "pixel (" << b.x << ", " << b.y
                           << ") should be well inside the transition band";
    checks.push_back(
        {b.x, b.y, lambert(b.x, b.y, factor), "between the cones (factor " + std::to_string(factor) + ")"});
  }
  checks.push_back({31, 31, lambert(31, 31, 1), "the centre: full light"});
  checks.push_back({0, 0, ambientOnly, "a corner: outside the outer cone"});
  checks.push_back({63, 63, ambientOnly, "a corner: outside the outer cone"});

  const std::vector<Image> images = renderAndCheck(scene, 64, 64, checks);
  for (size_t i = 0; i < images.size(); ++i) {
    const Image& img = images[i];
    if (img.rgba.empty()) continue;
    const std::string name = allPathsDynamic()[i].name;
    size_t inside = 0, outside = 0;
    for (uint32_t y = 0; y < 64; ++y)
      for (uint32_t x = 0; x < 64; ++x) {
        const double c = spotCos(x, y);
        if (c > 0.96) {  // well inside the inner cone: full light
          ++inside;
          EXPECT_LE(channelError(px(img, x, y), lambert(x, y, 1)), kTermTolerance)
              << name << ": (" << x << ", " << y << ") inside the inner cone: got "
              << describe(px(img, x, y));
        } else if (c < 0.84) {  // well outside the outer cone: no light
          ++outside;
          EXPECT_LE(channelError(px(img, x, y), ambientOnly), kTermTolerance)
              << name << ": (" << x << ", " << y << ") outside the outer cone: got "
              << describe(px(img, x, y));
        }
      }
    EXPECT_GT(inside, 500u);
    EXPECT_GT(outside, 50u);
    checkEveryPixel(img, name, [&](uint32_t x, uint32_t y) { return planeRef(m, s, x, y); });
  }
}

using AttenuationTest = TermTest;

// A point light at (0, 0, 0.75) with attenuation [c, l, q] = [0.5, 0.3, 0.6]: at the plane point p
// the distance is d = sqrt(r^2 + 0.5625), cos(theta) = 0.75 / d, and the colour is
// kd * Ld * cos(theta) / (0.5 + 0.3 d + 0.6 d^2). The checked pixels are at d = 0.7503 (centre),
// about 1.17 and 1.58 (corners); the test also asserts that dropping the attenuation, or (at the
// corners) swapping l and q, would change the expectation by more than the tolerance.
TEST_F(AttenuationTest, ConstantLinearQuadratic) {
  TempDir dir;
  PhongMaterial m;
  m.diffuse = {0.9, 0.7, 0.5, 1};
  m.specular = {0, 0, 0, 1};
  PlaneScene s;
  LightDesc l;
  l.type = LightDesc::Point;
  l.position = {0, 0, 0.75};
  l.attenuation = {0.5, 0.3, 0.6};
  s.lights = {l};
  const std::string scene = writePlaneScene(dir, m, s);

  auto expectedWith = [&](uint32_t x, uint32_t y, double c, double lin, double q) {
    const double d = len3(sub(l.position, planePoint(s, x, y)));
    const double k = (0.75 / d) / (c + lin * d + q * d * d);
    return V4{0.9 * k, 0.7 * k, 0.5 * k, 1};
  };
  std::vector<PixelCheck> checks;
  struct At {
    uint32_t x, y;
  };
  for (At a : {At{31, 32}, At{52, 12}, At{0, 0}, At{63, 0}}) {
    const V4 e = expectedWith(a.x, a.y, 0.5, 0.3, 0.6);
    const double d = len3(sub(l.position, planePoint(s, a.x, a.y)));
    for (int k = 0; k < 4; ++k) ASSERT_NEAR(planeRef(m, s, a.x, a.y)[k], e[k], 1e-12);
    // Without attenuation the pixel would be visibly different; at the corners (d ~ 1.58) so would
    // it be with l and q swapped (nearer the centre the swap changes 0.3*d + 0.6*d^2 too little).
    EXPECT_GT(std::abs(expectedWith(a.x, a.y, 1, 0, 0)[0] - e[0]) * 255, 3 * kTermTolerance);
    if (d > 1.5) {
      EXPECT_GT(std::abs(expectedWith(a.x, a.y, 0.5, 0.6, 0.3)[0] - e[0]) * 255, 2 * kTermTolerance);
    }
    checks.push_back({a.x, a.y, e, "at distance " + std::to_string(d)});
  }
  const std::vector<Image> images = renderAndCheck(scene, 64, 64, checks);
  for (size_t i = 0; i < images.size(); ++i)
    checkEveryPixel(images[i], allPathsDynamic()[i].name,
                    [&](uint32_t x, uint32_t y) { return planeRef(m, s, x, y); });
}

using LightSumTest = TermTest;

// Light terms add: the image lit by a directional and a point light together equals the sum of the
// images lit by each alone minus the unlit (ambient-only) image, up to the three renders' rounding
// (<= 2/255). The colours stay below 1 everywhere so no clamping hides a term.
TEST_F(LightSumTest, TwoLightsAreTheSumOfEachAlone) {
  PhongMaterial m;
  m.ambient = {0.2, 0.2, 0.2, 1};
  m.diffuse = {0.4, 0.4, 0.4, 0.8};
  m.specular = {0.2, 0.2, 0.2, 1};
  m.power = 16;
  LightDesc a;
  a.type = LightDesc::Directional;
  a.direction = {0.3, -0.2, -1};
  a.diffuse = {0.6, 0.5, 0.4, 1};
  a.specular = {0.5, 0.5, 0.5, 1};
  LightDesc b;
  b.type = LightDesc::Point;
  b.position = {0.5, 0.5, 1};
  b.attenuation = {1, 0, 0.5};
  b.diffuse = {0.5, 0.6, 0.7, 1};
  b.specular = {1, 1, 1, 1};

  PlaneScene s;
  s.ambientLight = {0.3, 0.3, 0.3, 1};
  std::vector<std::vector<LightDesc>> sets = {{}, {a}, {b}, {a, b}};
  std::vector<std::vector<Image>> images;  // [set][path]
  for (const auto& lights : sets) {
    TempDir dir;
    PlaneScene si = s;
    si.lights = lights;
    const std::string scene = writePlaneScene(dir, m, si);
    images.push_back(renderAndCheck(
        scene, 64, 64,
        {{20, 20, planeRef(m, si, 20, 20), "formula"}, {45, 40, planeRef(m, si, 45, 40), "formula"}}));
    for (size_t i = 0; i < images.back().size(); ++i) {
      // No channel saturates, so the sum below is a fair test.
      for (uint32_t y = 0; y < 64; ++y)
        for (uint32_t x = 0; x < 64; ++x) {
          const V4 e = planeRef(m, si, x, y);
          for (int k = 0; k < 3; ++k) ASSERT_LT(e[k], 0.95);
        }
      checkEveryPixel(images.back()[i], allPathsDynamic()[i].name,
                      [&](uint32_t x, uint32_t y) { return planeRef(m, si, x, y); });
    }
  }
  for (size_t i = 0; i < allPathsDynamic().size(); ++i) {
    const Image &none = images[0][i], &onlyA = images[1][i], &onlyB = images[2][i], &both = images[3][i];
    if (none.rgba.empty() || onlyA.rgba.empty() || onlyB.rgba.empty() || both.rgba.empty()) continue;
    size_t failing = 0;
    int worst = 0;
    for (size_t j = 0; j < both.rgba.size(); ++j) {
      const int sum = int(onlyA.rgba[j]) + int(onlyB.rgba[j]) - int(none.rgba[j]);
      const int d = std::abs(int(both.rgba[j]) - sum);
      worst = std::max(worst, d);
      if (d > 2) ++failing;
    }
    EXPECT_EQ(failing, 0u) << allPathsDynamic()[i].name
                           << ": two lights differ from the sum of each alone by up to " << worst << "/255";
    // And the second light really adds something.
    EXPECT_GT(int(both.pixel(48, 16)[0]) - int(onlyA.pixel(48, 16)[0]), 20) << allPathsDynamic()[i].name;
  }
}

using UnlitSideTest = TermTest;

// The diffuseIntensity <= 0 rule: a light on the far side of the surface gives no specular even
// where the mirror direction points at the eye. The directional light's direction (-1, 0, 0.1)
// makes toLight = (0.995, 0, -0.0995): just below the plane (n = +z), so diffuseIntensity =
// saturate(-0.0995) = 0. The eye is at (0, 0, 0.5), close to the plane, so for pixels with x > 0.3
// v = normalize(eye - p) leans far towards -x, and reflect(-toLight, n) = (-0.995, 0, -0.0995) has
// dot(r, v) well above 0: without the rule the specular term (power 2, ks = 1) would add up to
// ~0.5 there. With the rule the colour is ambient only (0.3 * 0.5 = 0.15). The mirrored light,
// direction (-1, 0, -0.1), just above the plane, is the control: it has a visible highlight there.
TEST_F(UnlitSideTest, NoSpecularFromBelowTheSurface) {
  PhongMaterial m;
  m.ambient = {0.3, 0.3, 0.3, 1};
  m.diffuse = {0.6, 0.6, 0.6, 1};
  m.specular = {1, 1, 1, 1};
  m.power = 2;
  for (double z : {0.1, -0.1}) {
    SCOPED_TRACE(z > 0 ? "light below the surface" : "control: light above the surface");
    TempDir dir;
    PlaneScene s;
    s.eyeZ = 0.5;
    s.ambientLight = {0.5, 0.5, 0.5, 1};
    LightDesc l;
    l.type = LightDesc::Directional;
    l.direction = {-1, 0, z};
    s.lights = {l};
    const std::string scene = writePlaneScene(dir, m, s);
    std::vector<PixelCheck> checks;
    for (uint32_t x : {42u, 48u, 56u, 63u}) {
      const V4 e = planeRef(m, s, x, 32);
      const V4 naive = planeRef(m, s, x, 32, /*ignoreUnlitSideRule=*/true);
      if (z > 0) {
        // Ambient only, and a renderer without the rule would be far off.
        EXPECT_NEAR(e[0], 0.15, 1e-12);
        EXPECT_GT((naive[0] - e[0]) * 255, 10 * kTermTolerance) << "pixel " << x;
        checks.push_back({x, 32, e, "far side of the light: ambient only"});
      } else {
        EXPECT_GT((e[0] - 0.15 - 0.6 * 0.0995) * 255, 10 * kTermTolerance)
            << "control pixel " << x << " has no highlight";
        checks.push_back({x, 32, e, "control: ambient + grazing diffuse + highlight"});
      }
    }
    const std::vector<Image> images = renderAndCheck(scene, 64, 64, checks);
    for (size_t i = 0; i < images.size(); ++i)
      checkEveryPixel(images[i], allPathsDynamic()[i].name,
                      [&](uint32_t x, uint32_t y) { return planeRef(m, s, x, y); });
  }
}

// ---- Textures ---------------------------------------------------------------------------------------

using TextureTest = TermTest;

// texels4.png is 4 x 4 with texel (x, y) = (x*60+15, y*60+15, (x+y)*25+10, 255). On the plane
// (uv = ((x+1)/2, (1-y)/2)) under the orthographic camera with half_height 1 and a 4 x 4 image, pixel
// (px, py)'s centre has uv ((px + 0.5) / 4, (py + 0.5) / 4): texel (px, py)'s centre, where linear
// filtering returns the texel itself. So each pixel equals its texel exactly, through a float4
// output of `sample` (treated as unlit) and through an `unlit` surface.
TEST_F(TextureTest, TexelsMapOneToOneOntoPixels) {
  TempDir dir;
  fs::copy_file(fs::path(sourceDir()) / "graphs" / "textures" / "texels4.png", dir.path() / "texels4.png");
  {
    // The texture is what the brief says it is.
    Image t;
    std::string error;
    ASSERT_TRUE(readPng(dir.file("texels4.png"), t, error)) << error;
    ASSERT_EQ(t.width, 4u);
    ASSERT_EQ(t.height, 4u);
    for (uint32_t y = 0; y < 4; ++y)
      for (uint32_t x = 0; x < 4; ++x)
        ASSERT_EQ(px(t, x, y),
                  (std::array<int, 4>{int(x * 60 + 15), int(y * 60 + 15), int((x + y) * 25 + 10), 255}))
            << "texel (" << x << ", " << y << ")";
  }
  const Json texNodes = {
      {"tex", {{"op", "parameter"}, {"type", "texture2d"}, {"default", "texels4.png"}}},
      {"uv", {{"op", "texcoord"}}},
      {"s", {{"op", "sample"}, {"inputs", {{"texture", "tex"}, {"uv", "uv"}}}}},
  };
  Json sampleGraph = {{"fenyx", 1}, {"name", "sample_out"}, {"nodes", texNodes}, {"output", "s"}};
  Json unlitGraph = {{"fenyx", 1}, {"name", "unlit_out"}, {"nodes", texNodes}, {"output", "u"}};
  unlitGraph["nodes"]["u"] = {{"op", "unlit"}, {"inputs", {{"color", "s"}}}};
  dir.write("sample.json", sampleGraph);
  dir.write("unlit.json", unlitGraph);
  for (const char* material : {"sample.json", "unlit.json"}) {
    SCOPED_TRACE(material);
    PlaneScene s;
    s.material = material;
    s.width = s.height = 4;
    s.background = {1, 0, 1, 1};
    const std::string scene = dir.write(std::string("scene_") + material, planeSceneJson(s));
    std::vector<PixelCheck> checks;
    for (uint32_t y = 0; y < 4; ++y)
      for (uint32_t x = 0; x < 4; ++x)
        checks.push_back({x, y,
                          V4{(x * 60 + 15) / 255.0, (y * 60 + 15) / 255.0, ((x + y) * 25 + 10) / 255.0, 1},
                          "texel (" + std::to_string(x) + ", " + std::to_string(y) + ")"});
    renderAndCheck(scene, 4, 4, checks, allPathsDynamic(), /*tolerance=*/0.0);
  }
}

}  // namespace
}  // namespace fenyx::rtest
