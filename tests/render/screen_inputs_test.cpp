// The screen and time inputs (frag_coord, screen_uv, viewport_size, view_depth, front_facing, time)
// per pixel on the GLSL path, the HLSL path and the CPU reference, against values computed here.
#include <cmath>
#include <numbers>

#include "term_support.h"

namespace fenyx::rtest {
namespace {

using ScreenInputsTest = TermTest;

TEST_F(ScreenInputsTest, FragCoordAndScreenUvAreThePixelCentre) {
  TempDir dir;
  dir.write("material.json", R"({ "fenyx": 1, "name": "screen",
    "nodes": { "p": { "op": "frag_coord" }, "s": { "op": "screen_uv" },
               "scaled": { "op": "divide", "inputs": { "a": "p", "b": 100 } },
               "c": { "op": "combine", "inputs": { "x": "scaled", "y": "s" } } }, "output": "c" })");
  PlaneScene s;
  s.width = 48;  // not square: screen_uv divides by each dimension
  s.height = 32;
  s.halfHeight = 0.5;  // the plane covers every pixel
  const std::string scene = dir.write("scene.json", planeSceneJson(s));
  auto expected = [&](uint32_t x, uint32_t y) -> V4 {
    return {(x + 0.5) / 100, (y + 0.5) / 100, (x + 0.5) / s.width, (y + 0.5) / s.height};
  };
  const std::vector<Image> images = renderAndCheck(
      scene, s.width, s.height,
      {{0, 0, expected(0, 0), "top-left"}, {47, 31, expected(47, 31), "bottom-right"}}, allPaths());
  for (size_t i = 0; i < images.size(); ++i) checkEveryPixel(images[i], allPaths()[i].name, expected);
}

TEST_F(ScreenInputsTest, ViewDepthOnAPlaneTiltedByAKnownAngle) {
  TempDir dir;
  dir.write("material.json", R"({ "fenyx": 1, "name": "depth",
    "nodes": { "d": { "op": "view_depth" }, "r": { "op": "divide", "inputs": { "a": "d", "b": 10 } },
               "c": { "op": "combine", "inputs": { "x": "r", "y": 0, "z": 0, "w": 1 } } }, "output": "c" })");
  const double theta = 30 * std::numbers::pi / 180, c = std::cos(theta), sn = std::sin(theta);
  PlaneScene s;
  s.halfHeight = 0.5;
  s.world = std::array<double, 16>{1, 0, 0, 0, 0, c, -sn, 0, 0, sn, c, 0, 0, 0, 0, 1};  // about x
  const std::string scene = dir.write("scene.json", planeSceneJson(s));
  // The ray through the pixel meets the tilted plane at z = y tan(theta); the camera at z = 5 looks
  // along -z, so the depth is 5 - z.
  auto expected = [&](uint32_t x, uint32_t y) -> V4 {
    const V3 p = planePoint(s, x, y);
    return {(s.eyeZ - p[1] * std::tan(theta)) / 10, 0, 0, 1};
  };
  const std::vector<Image> images =
      renderAndCheck(scene, s.width, s.height, {{32, 2, expected(32, 2), "top row"}}, allPaths());
  for (size_t i = 0; i < images.size(); ++i) checkEveryPixel(images[i], allPaths()[i].name, expected);
}

TEST_F(ScreenInputsTest, FrontFacingIsOneInFrontAndZeroBehind) {
  TempDir dir;
  dir.write("material.json", R"({ "fenyx": 1, "name": "facing",
    "nodes": { "f": { "op": "front_facing" }, "b": { "op": "subtract", "inputs": { "a": 1, "b": "f" } },
               "c": { "op": "combine", "inputs": { "x": "f", "y": "b", "z": 0, "w": 1 } } }, "output": "c" })");
  for (const double eyeZ : {5.0, -5.0}) {
    SCOPED_TRACE(eyeZ > 0 ? "seen from the front (+z)" : "seen from behind (-z)");
    PlaneScene s;
    s.eyeZ = eyeZ;
    s.halfHeight = 0.5;
    const std::string scene = dir.write("scene.json", planeSceneJson(s));
    const V4 expected = eyeZ > 0 ? V4{1, 0, 0, 1} : V4{0, 1, 0, 1};
    const std::vector<Image> images =
        renderAndCheck(scene, s.width, s.height, {{32, 32, expected, "centre"}}, allPaths());
    for (size_t i = 0; i < images.size(); ++i)
      checkEveryPixel(images[i], allPaths()[i].name, [&](uint32_t, uint32_t) { return expected; });
  }
}

TEST_F(ScreenInputsTest, TimeComesFromTheScene) {
  TempDir dir;
  dir.write("material.json", R"({ "fenyx": 1, "name": "clock",
    "nodes": { "t": { "op": "time" }, "f": { "op": "fract", "inputs": { "a": "t" } },
               "s": { "op": "viewport_size" }, "w": { "op": "swizzle", "components": "x", "inputs": { "a": "s" } },
               "ws": { "op": "divide", "inputs": { "a": "w", "b": 256 } },
               "c": { "op": "combine", "inputs": { "x": "f", "y": "ws", "z": 0, "w": 1 } } }, "output": "c" })");
  for (const double time : {0.0, 2.25, 7.6}) {
    SCOPED_TRACE(time);
    PlaneScene s;
    s.halfHeight = 0.5;
    Json doc = planeSceneJson(s);
    if (time != 0) doc["time"] = time;  // absent: 0
    const std::string scene = dir.write("scene.json", doc);
    const V4 expected = {time - std::floor(time), s.width / 256.0, 0, 1};
    const std::vector<Image> images =
        renderAndCheck(scene, s.width, s.height, {{32, 32, expected, "centre"}}, allPaths());
    for (size_t i = 0; i < images.size(); ++i)
      checkEveryPixel(images[i], allPaths()[i].name, [&](uint32_t, uint32_t) { return expected; });
  }
}

}  // namespace
}  // namespace fenyx::rtest
