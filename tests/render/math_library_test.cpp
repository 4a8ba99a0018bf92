// The math library of issue 14 (tan, asin, acos, atan, exp2, log2, ceil, round, trunc, mod, remap,
// inverse_lerp, distance, faceforward, refract) on the GLSL path, the HLSL path and the CPU
// reference, against the documented formulas evaluated here in double precision: the defined
// edges at chosen inputs (op_cells.h: the inputs are uniforms, so the GPU computes them), and smooth
// functions of the plane's world position at every pixel.
#include <cmath>
#include <numbers>

#include "op_cells.h"

namespace fenyx::rtest {
namespace {

constexpr double kPi = std::numbers::pi;

// The documented formulas, written out independently of the op table.
double roundHalfEven(double x) {
  const double f = std::floor(x);
  const double d = x - f;
  if (d != 0.5) return d < 0.5 ? f : f + 1;
  return std::fmod(f, 2.0) == 0 ? f : f + 1;
}
double truncate(double x) {
  return x < 0 ? std::ceil(x) : std::floor(x);
}
double modFloor(double x, double y) {
  return x - y * std::floor(x / y);
}
V4 each(const V4& a, double (*f)(double)) {
  return {f(a[0]), f(a[1]), f(a[2]), f(a[3])};
}
V4 each(const V4& a, const V4& b, double (*f)(double, double)) {
  return {f(a[0], b[0]), f(a[1], b[1]), f(a[2], b[2]), f(a[3], b[3])};
}
std::vector<double> vec(const V4& v) {
  return {v[0], v[1], v[2], v[3]};
}
CellInput float4In(const std::string& port, const V4& v) {
  return {port, "float4", vec(v)};
}
// GLSL's refract, from its specification.
V3 refractRef(const V3& i, const V3& n, double eta) {
  const double d = dot3(n, i);
  const double k = 1 - eta * eta * (1 - d * d);
  if (k < 0) return {0, 0, 0};
  return sub(scale(i, eta), scale(n, eta * d + std::sqrt(k)));
}

using MathLibraryTest = OpCellTest;

// Values shown as (v + 4) / 8: integers one eighth apart, far beyond the 2/255 tolerance.
TEST_F(MathLibraryTest, RoundingAndModAtTheirEdges) {
  const V4 shift{4, 4, 4, 4}, eighth{0.125, 0.125, 0.125, 0.125};
  auto cell = [&](const std::string& op, std::vector<CellInput> in, const V4& expected,
                  const std::string& what) {
    return OpCell{op, std::move(in), expected, 4, shift, eighth, what};
  };
  const V4 halves{0.5, -0.5, 1.5, 2.5}, moreHalves{-1.5, -2.5, 0.49, 3.5};
  const V4 negatives{-1.5, -0.5, 1.2, -2.7}, mixed{-1.5, 1.7, -2.7, -0.3};
  const V4 x1{-1, 1, -1, 5.5}, y1{3, -3, -3, 2}, x2{-7.5, 7.5, 0, -0.25}, y2{2, 2, 5, 1};
  const V4 signs{0, -0.0, -3, 2};
  checkCells({
      cell("round", {float4In("a", halves)}, each(halves, roundHalfEven), "0.5, -0.5, 1.5, 2.5 to even"),
      cell("round", {float4In("a", moreHalves)}, each(moreHalves, roundHalfEven), "-1.5, -2.5 to even"),
      cell("ceil", {float4In("a", negatives)}, each(negatives, std::ceil), "of negatives: towards +inf"),
      cell("trunc", {float4In("a", mixed)}, each(mixed, truncate), "towards zero both ways"),
      cell("mod", {float4In("x", x1), float4In("y", y1)}, each(x1, y1, modFloor), "negatives: sign of y"),
      cell("mod", {float4In("x", x2), float4In("y", y2)}, each(x2, y2, modFloor), "fractions and zero"),
      cell("sign", {float4In("a", signs)}, V4{0, 0, -1, 1}, "sign of +0 and -0 is 0"),
      cell("floor", {float4In("a", negatives)}, each(negatives, std::floor),
           "floor, for contrast with trunc"),
  });
}

// Angles shown as (v + pi) / 2pi.
TEST_F(MathLibraryTest, InverseTrigonometryAndExponentialsAtChosenInputs) {
  const V4 shift{kPi, kPi, kPi, kPi}, turn{0.5 / kPi, 0.5 / kPi, 0.5 / kPi, 0.5 / kPi};
  auto cell = [&](const std::string& op, std::vector<CellInput> in, const V4& expected,
                  const std::string& what) {
    return OpCell{op, std::move(in), expected, 4, shift, turn, what};
  };
  const V4 tangents{0, 1, -1, 3}, unit{-1, 0, 0.5, 1}, angles{0, kPi / 4, -kPi / 4, 1};
  const V4 powers{-1, 0, 1, 1.5}, logs{0.5, 1, 2, 8};
  const V4 ys{0, 1, 0, -1}, xs{1, 0, -1, 0};
  checkCells({
      cell("atan", {float4In("a", tangents)}, each(tangents, std::atan), "atan(0) = 0, +-pi/4"),
      cell("atan2", {float4In("y", ys), float4In("x", xs)}, each(ys, xs, std::atan2), "on the axes"),
      cell("asin", {float4In("a", unit)}, each(unit, std::asin), "-1, 0, 0.5, 1"),
      cell("acos", {float4In("a", unit)}, each(unit, std::acos), "-1, 0, 0.5, 1"),
      cell("tan", {float4In("a", angles)}, each(angles, std::tan), "0, pi/4, -pi/4, 1"),
      cell("exp2", {float4In("a", powers)}, each(powers, std::exp2), "-1, 0, 1, 1.5"),
      cell("log2", {float4In("a", logs)}, each(logs, std::log2), "0.5, 1, 2, 8"),
  });
}

// Shown as (v + 1) / 2.
TEST_F(MathLibraryTest, RemapInverseLerpDistanceFaceforwardAndRefract) {
  const V4 shift{1, 1, 1, 1}, half{0.5, 0.5, 0.5, 0.5};
  const V4 x{0.5, 2, -1, 3}, inLow{0, 1, -2, 3}, inHigh{1, 3, 0, 5}, outLow{-1, 0, 1, 0.5},
      outHigh{1, 2, -1, -0.5};
  V4 remapped;
  for (int k = 0; k < 4; ++k)
    remapped[k] = outLow[k] + (x[k] - inLow[k]) * (outHigh[k] - outLow[k]) / (inHigh[k] - inLow[k]);
  const V4 a{0, 2, -1, 1}, b{1, 4, 1, 3}, t{0.25, 2.5, 0, 1};
  V4 inverse;
  for (int k = 0; k < 4; ++k) inverse[k] = (t[k] - a[k]) / (b[k] - a[k]);
  const V3 p{0.25, -0.5, 0.5}, q{-0.25, -0.1, 0.7};
  const double dist = len3(sub(p, q));
  auto f3 = [](const V3& v) { return std::vector<double>{v[0], v[1], v[2]}; };
  auto as4 = [](const V3& v) { return V4{v[0], v[1], v[2], 0}; };
  const V3 up{0, 0, 1}, down{0, 0, -1}, side{0.6, 0, 0.8};
  const V3 oblique = norm3({1, 0, -1});
  const V3 through = refractRef(oblique, up, 1 / 1.5);
  const V3 normal = refractRef(down, up, 0.75);
  auto cell = [&](const std::string& op, std::vector<CellInput> in, const V4& expected, int width,
                  const std::string& what) {
    return OpCell{op, std::move(in), expected, width, shift, half, what};
  };
  checkCells({
      cell("remap",
           {float4In("x", x), float4In("inLow", inLow), float4In("inHigh", inHigh),
            float4In("outLow", outLow), float4In("outHigh", outHigh)},
           remapped, 4, "unclamped, rising and falling ranges"),
      cell("remap", {{"x", "float", {0.25}}}, V4{0.25, 0.25, 0.25, 0.25}, 1,
           "the defaults: [0, 1] to [0, 1]"),
      cell("inverse_lerp", {float4In("a", a), float4In("b", b), float4In("x", t)}, inverse, 4, "unclamped"),
      cell("distance", {{"a", "float3", f3(p)}, {"b", "float3", f3(q)}}, V4{dist, dist, dist, dist}, 1,
           "of two points"),
      cell("faceforward",
           {{"n", "float3", f3(side)}, {"i", "float3", f3(down)}, {"reference", "float3", f3(up)}}, as4(side),
           3, "dot(reference, i) < 0: n"),
      cell("faceforward",
           {{"n", "float3", f3(side)}, {"i", "float3", f3(up)}, {"reference", "float3", f3(up)}},
           as4(scale(side, -1)), 3, "dot(reference, i) > 0: -n"),
      cell("faceforward",
           {{"n", "float3", f3(side)}, {"i", "float3", {1, 0, 0}}, {"reference", "float3", f3(up)}},
           as4(scale(side, -1)), 3, "dot(reference, i) = 0: -n"),
      cell("refract", {{"i", "float3", f3(down)}, {"n", "float3", f3(up)}, {"eta", "float", {0.75}}},
           as4(normal), 3, "normal incidence goes straight through"),
      cell("refract", {{"i", "float3", f3(oblique)}, {"n", "float3", f3(up)}, {"eta", "float", {1 / 1.5}}},
           as4(through), 3, "45 degrees into glass"),
      cell("refract", {{"i", "float3", f3(oblique)}, {"n", "float3", f3(up)}, {"eta", "float", {1.5}}},
           V4{0, 0, 0, 0}, 3, "45 degrees out of glass: total internal reflection gives 0"),
  });
}

// Smooth functions of the world position (x, y in [-1, 1]) at every pixel, on float2 and float3 too.
constexpr const char* kSweep = R"({
  "fenyx": 1,
  "name": "math_sweep",
  "nodes": {
    "p":      { "op": "world_position" },
    "xy":     { "op": "swizzle", "components": "xy", "inputs": { "a": "p" } },
    "x":      { "op": "swizzle", "components": "x", "inputs": { "a": "p" } },
    "y":      { "op": "swizzle", "components": "y", "inputs": { "a": "p" } },
    "scaled": { "op": "multiply", "inputs": { "a": "xy", "b": [0.7, 0.9] } },
    "tans":   { "op": "tan", "inputs": { "a": "scaled" } },
    "sines":  { "op": "asin", "inputs": { "a": "scaled" } },
    "r0":     { "op": "swizzle", "components": "x", "inputs": { "a": "tans" } },
    "r":      { "op": "remap", "inputs": { "x": "r0", "inLow": -1, "inHigh": 1, "outLow": 0, "outHigh": 1 } },
    "g0":     { "op": "swizzle", "components": "y", "inputs": { "a": "sines" } },
    "g":      { "op": "inverse_lerp", "inputs": { "a": -1.5707963267948966, "b": 1.5707963267948966, "x": "g0" } },
    "here":   { "op": "combine", "inputs": { "x": "xy", "z": 0 } },
    "from":   { "op": "distance", "inputs": { "a": "here", "b": [0.25, -0.5, 0.5] } },
    "b":      { "op": "divide", "inputs": { "a": "from", "b": 2 } },
    "e":      { "op": "exp2", "inputs": { "a": "y" } },
    "l":      { "op": "log2", "inputs": { "a": "e" } },
    "ac":     { "op": "acos", "inputs": { "a": "x" } },
    "at":     { "op": "atan", "inputs": { "a": "l" } },
    "sum":    { "op": "add", "inputs": { "a": "ac", "b": "at" } },
    "above":  { "op": "add", "inputs": { "a": "sum", "b": 0.7853981633974483 } },
    "alpha":  { "op": "divide", "inputs": { "a": "above", "b": 4.71238898038469 } },
    "color":  { "op": "combine", "inputs": { "x": "r", "y": "g", "z": "b", "w": "alpha" } }
  },
  "output": "color"
})";

TEST_F(MathLibraryTest, SmoothOpsOfThePlanesPositionAtEveryPixel) {
  TempDir dir;
  dir.write("material.json", kSweep);
  PlaneScene s;
  s.width = s.height = 32;
  const std::string scene = dir.write("scene.json", planeSceneJson(s));
  // r: tan(0.7 x) from [-1, 1] to [0, 1]; g: where asin(0.9 y) lies in [-pi/2, pi/2]; b: half the
  // distance to (0.25, -0.5, 0.5); alpha: (acos(x) + atan(log2(exp2(y))) + pi/4) / (3 pi / 2).
  auto expected = [&](uint32_t px, uint32_t py) -> V4 {
    const V3 p = planePoint(s, px, py);
    const double r = (std::tan(0.7 * p[0]) + 1) / 2;
    const double g = (std::asin(0.9 * p[1]) + kPi / 2) / kPi;
    const double b = len3(sub({p[0], p[1], 0}, {0.25, -0.5, 0.5})) / 2;
    const double alpha = (std::acos(p[0]) + std::atan(p[1]) + kPi / 4) / (1.5 * kPi);
    return {r, g, b, alpha};
  };
  const std::vector<Image> images = renderAndCheck(
      scene, s.width, s.height,
      {{16, 16, expected(16, 16), "near the centre"}, {0, 0, expected(0, 0), "a corner"}}, allPaths());
  for (size_t i = 0; i < images.size(); ++i) checkEveryPixel(images[i], allPaths()[i].name, expected);
}

}  // namespace
}  // namespace fenyx::rtest
