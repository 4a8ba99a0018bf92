// The derivative ops ddx, ddy and fwidth on the GLSL path, the HLSL path and the CPU reference (which
// shades in 2x2 quads for them): of a ramp q = 3u + v on the plane, where uv moves 1/64 per pixel
// on a 64-pixel target, so ddx(q) = 3/64, ddy(q) = 1/64 and fwidth(q) = 4/64 at every pixel.
#include "term_support.h"

namespace fenyx::rtest {
namespace {

constexpr const char* kMaterial = R"({"fenyx": 1, "name": "ramp_derivatives", "nodes": {
  "uv": { "op": "texcoord" },
  "u":  { "op": "swizzle", "components": "x", "inputs": { "a": "uv" } },
  "v":  { "op": "swizzle", "components": "y", "inputs": { "a": "uv" } },
  "u3": { "op": "multiply", "inputs": { "a": "u", "b": 3 } },
  "q":  { "op": "add", "inputs": { "a": "u3", "b": "v" } },
  "dx": { "op": "ddx", "inputs": { "a": "q" } },
  "dy": { "op": "ddy", "inputs": { "a": "q" } },
  "fw": { "op": "fwidth", "inputs": { "a": "q" } },
  "r":  { "op": "multiply", "inputs": { "a": "dx", "b": 8 } },
  "g":  { "op": "multiply", "inputs": { "a": "dy", "b": 16 } },
  "b":  { "op": "multiply", "inputs": { "a": "fw", "b": 8 } },
  "c":  { "op": "combine", "inputs": { "x": "r", "y": "g", "z": "b", "w": 1 } },
  "out": { "op": "unlit", "inputs": { "color": "c" } } }, "output": "out"})";

using DerivativesTest = TermTest;

TEST_F(DerivativesTest, OfAKnownRampOnEveryPath) {
  TempDir dir;
  dir.write("material.json", kMaterial);
  PlaneScene s;  // 64 x 64, the plane filling it: uv = ((x + 0.5) / 64, (y + 0.5) / 64)
  const std::string scene = dir.write("scene.json", planeSceneJson(s));
  const double rate = 1.0 / s.width;
  const V4 expected{3 * rate * 8, 1 * rate * 16, 4 * rate * 8, 1};  // 0.375, 0.25, 0.5
  const std::vector<Image> images =
      renderAndCheck(scene, s.width, s.height, {{10, 20, expected, "ramp"}}, allPaths(), 1.0);
  for (size_t i = 0; i < images.size(); ++i)
    checkEveryPixel(
        images[i], allPaths()[i].name, [&](uint32_t, uint32_t) { return expected; }, 1.0);
}

}  // namespace
}  // namespace fenyx::rtest
