// The math primitives added with the op table (atan2, exp, log, sign), per pixel on the GLSL path,
// the HLSL path and the CPU reference: an unlit material of the plane's world position whose four
// channels are one op each, compared with the formulas evaluated here in double precision.
#include <cmath>
#include <numbers>

#include "term_support.h"

namespace fenyx::rtest {
namespace {

constexpr const char* kMaterial = R"({
  "fenyx": 1,
  "name": "math_ops",
  "nodes": {
    "p":     { "op": "world_position" },
    "x":     { "op": "swizzle", "components": "x", "inputs": { "a": "p" } },
    "y":     { "op": "swizzle", "components": "y", "inputs": { "a": "p" } },
    "angle": { "op": "atan2", "inputs": { "y": "y", "x": "x" } },
    "turns": { "op": "divide", "inputs": { "a": "angle", "b": 6.283185307179586 } },
    "r":     { "op": "add", "inputs": { "a": "turns", "b": 0.5 } },
    "xm1":   { "op": "subtract", "inputs": { "a": "x", "b": 1 } },
    "g":     { "op": "exp", "inputs": { "a": "xm1" } },
    "y2":    { "op": "add", "inputs": { "a": "y", "b": 2 } },
    "ln":    { "op": "log", "inputs": { "a": "y2" } },
    "b":     { "op": "divide", "inputs": { "a": "ln", "b": 1.0986122886681098 } },
    "s":     { "op": "sign", "inputs": { "a": "x" } },
    "s4":    { "op": "multiply", "inputs": { "a": "s", "b": 0.25 } },
    "alpha": { "op": "add", "inputs": { "a": "s4", "b": 0.5 } },
    "color": { "op": "combine", "inputs": { "x": "r", "y": "g", "z": "b", "w": "alpha" } }
  },
  "output": "color"
})";

using MathOpsTest = TermTest;

TEST_F(MathOpsTest, Atan2ExpLogAndSignOfThePlanesPosition) {
  TempDir dir;
  dir.write("material.json", kMaterial);
  PlaneScene s;
  const std::string scene = dir.write("scene.json", planeSceneJson(s));
  // r: the angle of (x, y) in turns, 0 to 1 from -pi to pi; g: e^(x - 1); b: log base 3 of y + 2;
  // alpha: 0.25 left of the y axis, 0.75 right of it (pixel centres never lie on an axis).
  auto expected = [&](uint32_t px, uint32_t py) -> V4 {
    const V3 p = planePoint(s, px, py);
    const double sign = p[0] > 0 ? 1.0 : -1.0;
    return {std::atan2(p[1], p[0]) / (2 * std::numbers::pi) + 0.5, std::exp(p[0] - 1),
            std::log(p[1] + 2) / std::log(3.0), 0.5 + 0.25 * sign};
  };
  const std::vector<Image> images =
      renderAndCheck(scene, s.width, s.height,
                     {{48, 16, expected(48, 16), "upper right: angle pi/4, sign +1"},
                      {16, 48, expected(16, 48), "lower left: angle -3pi/4, sign -1"},
                      {0, 31, expected(0, 31), "just above the negative x axis: angle near pi"},
                      {0, 32, expected(0, 32), "just below it: angle near -pi"}},
                     allPaths());
  for (size_t i = 0; i < images.size(); ++i) checkEveryPixel(images[i], allPaths()[i].name, expected);
}

}  // namespace
}  // namespace fenyx::rtest
