// Scenes of several objects ("objects": [...]) on the GLSL path, the HLSL path and the CPU
// reference: the depth test between objects whatever their document order, opaque objects drawn
// before blended ones, blended ones back to front, and one material drawn twice with different
// parameters (compiled once), against values computed here from the blend equations.
#include <cmath>

#include "term_support.h"

namespace fenyx::rtest {
namespace {

using SceneObjectsTest = TermTest;

constexpr uint32_t kSize = 64;

// An unlit material of one colour, or of its float4 parameter `c` when `colour` is empty.
Json unlitMaterial(const std::optional<V4>& colour, const std::string& blend = "opaque") {
  Json c = colour
               ? Json{{"op", "constant"}, {"value", {(*colour)[0], (*colour)[1], (*colour)[2], (*colour)[3]}}}
               : Json{{"op", "parameter"}, {"type", "float4"}, {"default", {1, 1, 1, 1}}};
  return {{"fenyx", 1},
          {"name", "flat"},
          {"nodes", {{"c", c}}},
          {"output", "c"},
          {"render_state", {{"blend", blend}}}};
}

// An object: the plane scaled by (sx, sy), moved to (tx, ty, tz).
Json planeObject(const std::string& material, double sx, double sy, double tx, double ty, double tz) {
  return {{"material", material},
          {"mesh", "plane"},
          {"world", {{"translate", {tx, ty, tz}}, {"scale", {sx, sy, 1}}}}};
}

// An orthographic view of [-1, 1]^2 from +z over `background`, drawing `objects`.
Json sceneOf(const Json& objects, const V4& background = {0, 0, 0, 1}) {
  return {{"fenyx", 1},
          {"objects", objects},
          {"camera", {{"eye", {0, 0, 5}}, {"orthographic", {{"half_height", 1}}}}},
          {"width", kSize},
          {"height", kSize},
          {"background", {background[0], background[1], background[2], background[3]}}};
}

// `src` blended over `dst` with the "blend" mode's equations (straight alpha).
V4 over(const V4& src, const V4& dst) {
  const double a = src[3];
  return {src[0] * a + dst[0] * (1 - a), src[1] * a + dst[1] * (1 - a), src[2] * a + dst[2] * (1 - a),
          a + dst[3] * (1 - a)};
}

V4 quantized(const V4& c) {  // as an rgba8 attachment holds a colour between draws
  V4 q;
  for (size_t k = 0; k < 4; ++k) q[k] = std::round(std::clamp(c[k], 0.0, 1.0) * 255) / 255;
  return q;
}

bool left(uint32_t px) {
  return px < kSize / 2;
}
bool top(uint32_t py) {
  return py < kSize / 2;
}

TEST_F(SceneObjectsTest, TheNearerOpaqueObjectWinsWhateverTheDocumentOrder) {
  TempDir dir;
  const V4 green = {0.1, 0.8, 0.2, 1}, red = {0.9, 0.1, 0.1, 1};
  dir.write("green.json", unlitMaterial(green));
  dir.write("red.json", unlitMaterial(red));
  // Green covers the left half at z = 0.5, in front of the red plane at z = 0 that covers all.
  const Json nearGreen = planeObject("green.json", 0.5, 1, -0.5, 0, 0.5);
  const Json farRed = planeObject("red.json", 1, 1, 0, 0, 0);
  auto expected = [&](uint32_t x, uint32_t) { return left(x) ? green : red; };
  for (const Json& objects : {Json::array({nearGreen, farRed}), Json::array({farRed, nearGreen})}) {
    SCOPED_TRACE(objects.dump());
    const std::string scene = dir.write("scene.json", sceneOf(objects));
    const std::vector<Image> images = renderAndCheck(
        scene, kSize, kSize, {{8, 32, green, "left: the near green"}, {56, 32, red, "right: the far red"}},
        allPaths());
    for (size_t i = 0; i < images.size(); ++i) checkEveryPixel(images[i], allPaths()[i].name, expected);
  }
}

TEST_F(SceneObjectsTest, OpaqueObjectsAreDrawnBeforeBlendedOnesListedFirst) {
  TempDir dir;
  const V4 glass = {0.2, 0.4, 0.9, 0.4}, floor = {0.8, 0.6, 0.1, 1}, bg = {0.1, 0.2, 0.3, 1};
  dir.write("glass.json", unlitMaterial(glass, "blend"));
  dir.write("floor.json", unlitMaterial(floor));
  // The glass (left half, z = 0.5) comes first in the document; the floor (top half, z = 0) after
  // it. Drawn in document order the floor would cover the glass, which writes no depth.
  const Json objects = Json::array(
      {planeObject("glass.json", 0.5, 1, -0.5, 0, 0.5), planeObject("floor.json", 1, 0.5, 0, 0.5, 0)});
  const std::string scene = dir.write("scene.json", sceneOf(objects, bg));
  const V4 background = quantized(bg);
  auto expected = [&](uint32_t x, uint32_t y) {
    const V4 behind = top(y) ? floor : background;
    return left(x) ? over(glass, behind) : behind;
  };
  const std::vector<Image> images =
      renderAndCheck(scene, kSize, kSize,
                     {{8, 8, over(glass, floor), "glass over the floor"},
                      {8, 56, over(glass, background), "glass over the background"},
                      {56, 8, floor, "the floor alone"}},
                     allPaths());
  for (size_t i = 0; i < images.size(); ++i) checkEveryPixel(images[i], allPaths()[i].name, expected);
}

TEST_F(SceneObjectsTest, BlendedObjectsAreDrawnBackToFront) {
  TempDir dir;
  const V4 nearColour = {0.9, 0.2, 0.1, 0.5}, farColour = {0.1, 0.3, 0.9, 0.6}, bg = {0.2, 0.2, 0.2, 1};
  dir.write("near.json", unlitMaterial(nearColour, "blend"));
  dir.write("far.json", unlitMaterial(farColour, "blend"));
  // The near pane first in the document: sorted by view depth, the far one is drawn first.
  const Json objects =
      Json::array({planeObject("near.json", 1, 1, 0, 0, 1), planeObject("far.json", 1, 1, 0, 0, -1)});
  const std::string scene = dir.write("scene.json", sceneOf(objects, bg));
  const V4 expected = over(nearColour, quantized(over(farColour, quantized(bg))));
  const std::vector<Image> images = renderAndCheck(
      scene, kSize, kSize, {{32, 32, expected, "near over far over the background"}}, allPaths());
  for (size_t i = 0; i < images.size(); ++i)
    checkEveryPixel(images[i], allPaths()[i].name, [&](uint32_t, uint32_t) { return expected; });
}

TEST_F(SceneObjectsTest, OneMaterialDrawnTwiceWithItsOwnParametersIsCompiledOnce) {
  TempDir dir;
  dir.write("flat.json", unlitMaterial(std::nullopt));
  const V4 a = {0.9, 0.5, 0.1, 1}, b = {0.1, 0.5, 0.9, 1};
  Json left = planeObject("flat.json", 0.5, 1, -0.5, 0, 0),
       right = planeObject("flat.json", 0.5, 1, 0.5, 0, 0);
  left["parameters"] = {{"c", {a[0], a[1], a[2], a[3]}}};
  right["parameters"] = {{"c", {b[0], b[1], b[2], b[3]}}};
  const std::string scene = dir.write("scene.json", sceneOf(Json::array({left, right})));
  const std::vector<Image> images = renderAndCheck(
      scene, kSize, kSize, {{8, 32, a, "the left object's c"}, {56, 32, b, "the right one's"}}, allPaths());
  for (size_t i = 0; i < images.size(); ++i)
    checkEveryPixel(images[i], allPaths()[i].name,
                    [&](uint32_t x, uint32_t) { return x < kSize / 2 ? a : b; });
  const RenderResult glsl = renderOk(scene, allPaths()[0], kSize, kSize);
  EXPECT_EQ(glsl.compiledMaterials, 1u);
}

}  // namespace
}  // namespace fenyx::rtest
