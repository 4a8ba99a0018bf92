// A material's render_state on the GLSL path, the HLSL path and the CPU reference: each blend mode
// over a known background, alpha cut-out at the cutoff, back- and front-face culling, double-sided
// lighting, and depth test and write off, against values computed here from the blend equations.
#include <cmath>

#include "term_support.h"

namespace fenyx::rtest {
namespace {

using RenderStateTest = TermTest;

// An unlit material of one colour with the given render_state.
std::string unlitMaterial(const V4& c, const std::string& renderState) {
  Json j = {{"fenyx", 1},
            {"name", "state"},
            {"nodes", {{"c", {{"op", "constant"}, {"value", {c[0], c[1], c[2], c[3]}}}}}},
            {"output", "c"}};
  j["render_state"] = Json::parse(renderState);
  return j.dump();
}

double stored(double background) {  // the background as the rgba8 image stores it
  return std::round(background * 255) / 255;
}

TEST_F(RenderStateTest, EachBlendModeOverAKnownBackground) {
  TempDir dir;
  const V4 src = {0.8, 0.4, 0.2, 0.6}, bg = {0.1, 0.3, 0.5, 0.4};
  const double a = src[3];
  V4 dst;
  for (int k = 0; k < 4; ++k) dst[k] = stored(bg[k]);
  struct Case {
    const char* state;
    V4 expected;
  };
  const Case cases[] = {
      {R"({"blend": "opaque"})", src},
      {R"({"blend": "blend"})",
       {src[0] * a + dst[0] * (1 - a), src[1] * a + dst[1] * (1 - a), src[2] * a + dst[2] * (1 - a),
        a + dst[3] * (1 - a)}},
      {R"({"blend": "blend", "premultiplied": true})",
       {src[0] + dst[0] * (1 - a), src[1] + dst[1] * (1 - a), std::min(1.0, src[2] + dst[2] * (1 - a)),
        a + dst[3] * (1 - a)}},
      {R"({"blend": "additive"})",
       {std::min(1.0, src[0] * a + dst[0]), src[1] * a + dst[1], src[2] * a + dst[2], dst[3]}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.state);
    dir.write("material.json", unlitMaterial(src, c.state));
    PlaneScene s;
    s.halfHeight = 0.5;
    s.background = bg;
    const std::string scene = dir.write("scene.json", planeSceneJson(s));
    const std::vector<Image> images =
        renderAndCheck(scene, s.width, s.height, {{32, 32, c.expected, c.state}}, allPaths());
    for (size_t i = 0; i < images.size(); ++i)
      checkEveryPixel(images[i], allPaths()[i].name, [&](uint32_t, uint32_t) { return c.expected; });
  }
}

// With "output_encoding": "srgb" the attachment is sRGB: the stored background is decoded, blended
// in linear and the result encoded again.
TEST_F(RenderStateTest, BlendingIntoAnSrgbImageBlendsInLinear) {
  TempDir dir;
  const V4 src = {0.8, 0.4, 0.2, 0.6}, bg = {0.1, 0.3, 0.5, 1};
  auto toSrgb = [](double l) { return l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1 / 2.4) - 0.055; };
  auto toLinear = [](double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); };
  V4 expected;
  for (int k = 0; k < 3; ++k) {
    const double stored = std::round(toSrgb(bg[k]) * 255) / 255;  // the background as the image holds it
    expected[k] = toSrgb(src[k] * src[3] + toLinear(stored) * (1 - src[3]));
  }
  expected[3] = src[3] + bg[3] * (1 - src[3]);
  dir.write("material.json", unlitMaterial(src, R"({"blend": "blend"})"));
  PlaneScene s;
  s.halfHeight = 0.5;
  s.background = bg;
  Json doc = planeSceneJson(s);
  doc["output_encoding"] = "srgb";
  const std::string scene = dir.write("scene.json", doc);
  const std::vector<Image> images =
      renderAndCheck(scene, s.width, s.height, {{32, 32, expected, "blended"}}, allPaths());
  for (size_t i = 0; i < images.size(); ++i)
    checkEveryPixel(images[i], allPaths()[i].name, [&](uint32_t, uint32_t) { return expected; });
}

TEST_F(RenderStateTest, MaskedCutsOutBelowTheCutoff) {
  TempDir dir;
  // alpha = u: the left part of the plane is cut away.
  dir.write("material.json", R"({ "fenyx": 1, "name": "cutout",
    "nodes": { "uv": { "op": "texcoord" }, "u": { "op": "swizzle", "components": "x", "inputs": { "a": "uv" } },
               "c": { "op": "combine", "inputs": { "x": 1, "y": 0.5, "z": 0.25, "w": "u" } } },
    "output": "c", "render_state": { "blend": "masked", "alpha_cutoff": 0.4 } })");
  PlaneScene s;
  s.background = {0, 0, 1, 1};
  const std::string scene = dir.write("scene.json", planeSceneJson(s));
  auto u = [&](uint32_t x) { return (x + 0.5) / s.width; };  // the plane fills the image: u = x / W
  auto expected = [&](uint32_t x, uint32_t) -> V4 {
    return u(x) >= 0.4 ? V4{1, 0.5, 0.25, u(x)} : V4{0, 0, 1, 1};
  };
  const std::vector<Image> images =
      renderAndCheck(scene, s.width, s.height,
                     {{10, 5, expected(10, 5), "cut out"}, {40, 5, expected(40, 5), "kept"}}, allPaths());
  // No pixel centre lies within 1/1000 of the cutoff ((x + 0.5) / 64 misses 0.4), so float rounding
  // cannot move a pixel across it.
  for (size_t i = 0; i < images.size(); ++i) checkEveryPixel(images[i], allPaths()[i].name, expected);
}

TEST_F(RenderStateTest, CullingDropsTheFacesItNames) {
  TempDir dir;
  const V4 red = {1, 0, 0, 1}, bg = {0, 0, 0, 1};
  struct Case {
    const char* cull;
    double eyeZ;  // +5 sees the plane's front, -5 its back
    bool drawn;
  };
  const Case cases[] = {
      {"back", 5, true}, {"back", -5, false}, {"front", 5, false}, {"front", -5, true}, {"none", -5, true}};
  for (const Case& c : cases) {
    SCOPED_TRACE(std::string(c.cull) + (c.eyeZ > 0 ? " from the front" : " from behind"));
    dir.write("material.json", unlitMaterial(red, std::string(R"({"cull": ")") + c.cull + "\"}"));
    PlaneScene s;
    s.eyeZ = c.eyeZ;
    s.halfHeight = 0.5;
    const std::string scene = dir.write("scene.json", planeSceneJson(s));
    const V4 expected = c.drawn ? red : bg;
    const std::vector<Image> images =
        renderAndCheck(scene, s.width, s.height, {{32, 32, expected, "centre"}}, allPaths());
    for (size_t i = 0; i < images.size(); ++i)
      checkEveryPixel(images[i], allPaths()[i].name, [&](uint32_t, uint32_t) { return expected; });
  }
}

TEST_F(RenderStateTest, DoubleSidedLightsTheBackFaceWithTheNormalTurned) {
  TempDir dir;
  PhongMaterial m;
  m.ambient = {0.1, 0.1, 0.1, 1};
  for (const bool doubleSided : {false, true}) {
    SCOPED_TRACE(doubleSided ? "double-sided" : "single-sided");
    Json graph = phongGraph(m);
    graph["render_state"] = {{"double_sided", doubleSided}};
    dir.write("material.json", graph);
    // Seen from behind, lit from behind: the light travels +z, onto the plane's back.
    PlaneScene s;
    s.eyeZ = -5;
    s.halfHeight = 0.5;
    s.ambientLight = {1, 1, 1, 1};
    LightDesc light;
    light.direction = {0.3, 0, 1};
    s.lights = {light};
    const std::string scene = dir.write("scene.json", planeSceneJson(s));
    const V3 normal = doubleSided ? V3{0, 0, -1} : V3{0, 0, 1};
    const V4 expected = phongRef(m, s.ambientLight, s.lights, {0, 0, 0}, normal, {0, 0, s.eyeZ});
    const std::vector<Image> images =
        renderAndCheck(scene, s.width, s.height, {{32, 32, expected, "centre"}}, allPaths());
    for (size_t i = 0; i < images.size(); ++i)
      checkEveryPixel(images[i], allPaths()[i].name, [&](uint32_t, uint32_t) { return expected; });
  }
}

TEST_F(RenderStateTest, WithoutDepthTestOrWriteTheLastTriangleWins) {
  TempDir dir;
  // The cube's faces in index order +x, -x, +y, -y, +z, -z, coloured by their flat normal: seen from
  // +z, the +z face is in front, and the -z face is drawn last.
  const char* nodes =
      R"({ "n": { "op": "world_normal" }, "h": { "op": "multiply", "inputs": { "a": "n", "b": 0.5 } },
      "rgb": { "op": "add", "inputs": { "a": "h", "b": 0.5 } }, "c": { "op": "combine", "inputs": { "x": "rgb", "w": 1 } } })";
  struct Case {
    const char* state;
    V4 expected;
  };
  const Case cases[] = {{R"({})", {0.5, 0.5, 1, 1}},
                        {R"({"depth_test": false})", {0.5, 0.5, 0, 1}},
                        {R"({"depth_write": false})", {0.5, 0.5, 0, 1}}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.state);
    Json graph = {{"fenyx", 1}, {"name", "faces"}, {"nodes", Json::parse(nodes)}, {"output", "c"}};
    graph["render_state"] = Json::parse(c.state);
    dir.write("material.json", graph);
    PlaneScene s;
    s.halfHeight = 0.9;  // inside the cube's front face
    Json doc = planeSceneJson(s);
    doc["mesh"] = "cube";
    const std::string scene = dir.write("scene.json", doc);
    const std::vector<Image> images =
        renderAndCheck(scene, s.width, s.height, {{32, 32, c.expected, "centre"}}, allPaths());
    for (size_t i = 0; i < images.size(); ++i)
      checkEveryPixel(images[i], allPaths()[i].name, [&](uint32_t, uint32_t) { return c.expected; });
  }
}

}  // namespace
}  // namespace fenyx::rtest
