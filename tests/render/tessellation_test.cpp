// Tessellation and displacement: the plane (normal +z) displaced by d(x, y) = a sin(f x) cos(f y)
// under an orthographic camera looking straight down -z. Displacement moves points along z only, so
// pixel (px, py) sees the displaced point above planePoint(px, py): its height and its normal
// normalize(-dd/dx, -dd/dy, 1) are known in closed form. Every pixel is compared with them on the
// GLSL path, the HLSL path and the CPU reference (which tessellates on its own uniform grid).
#include <cmath>

#include "image/png.h"
#include "term_support.h"

namespace fenyx::rtest {
namespace {

constexpr double kAmplitude = 0.1, kFrequency = 3.0;

// An unlit material showing `shown` (a float3 expression node of the graph) as colour * 0.5 + 0.5,
// displaced by d(x, y), tessellated as `tessellation` says.
Json displacedPlane(const std::string& shown, const Json& tessellation) {
  Json g = Json::parse(R"({"fenyx": 1, "name": "displaced_plane", "nodes": {
    "a":   { "op": "constant", "value": 0.1 },
    "f":   { "op": "constant", "value": 3 },
    "p":   { "op": "world_position" },
    "n":   { "op": "world_normal" },
    "px":  { "op": "swizzle", "components": "x", "inputs": { "a": "p" } },
    "py":  { "op": "swizzle", "components": "y", "inputs": { "a": "p" } },
    "fx":  { "op": "multiply", "inputs": { "a": "px", "b": "f" } },
    "fy":  { "op": "multiply", "inputs": { "a": "py", "b": "f" } },
    "sx":  { "op": "sin", "inputs": { "a": "fx" } },
    "cy":  { "op": "cos", "inputs": { "a": "fy" } },
    "w":   { "op": "multiply", "inputs": { "a": "sx", "b": "cy" } },
    "d":   { "op": "multiply", "inputs": { "a": "w", "b": "a" } },
    "height": { "op": "swizzle", "components": "zzz", "inputs": { "a": "p" } },
    "heightScaled": { "op": "multiply", "inputs": { "a": "height", "b": 5 } },
    "noNormal": { "op": "step", "inputs": { "edge": 2, "x": "n" } },
    "heightLit": { "op": "add", "inputs": { "a": "heightScaled", "b": "noNormal" } },
    "scaled": { "op": "multiply", "inputs": { "a": "SHOWN", "b": 0.5 } },
    "biased": { "op": "add", "inputs": { "a": "scaled", "b": 0.5 } },
    "c": { "op": "combine", "inputs": { "x": "biased", "w": 1 } }
  }, "output": "c", "displacement": "d"})");
  g["nodes"]["scaled"]["inputs"]["a"] = shown;
  g["tessellation"] = tessellation;
  return g;
}

double height(double x, double y) {
  return kAmplitude * std::sin(kFrequency * x) * std::cos(kFrequency * y);
}

V3 normalAt(double x, double y) {
  const double dx = kAmplitude * kFrequency * std::cos(kFrequency * x) * std::cos(kFrequency * y);
  const double dy = -kAmplitude * kFrequency * std::sin(kFrequency * x) * std::sin(kFrequency * y);
  return norm3({-dx, -dy, 1});
}

using TessellationTest = TermTest;

// The normal the evaluation stage recomputes from the displaced surface, per pixel. The surface is
// piecewise linear between tessellated vertices: 32 segments per edge keep it within 3/255.
TEST_F(TessellationTest, DisplacedNormalIsTheAnalyticSurfaceNormal) {
  TempDir dir;
  dir.write("material.json", displacedPlane("n", Json{{"factor", 32}}));
  PlaneScene s;
  const std::string scene = dir.write("scene.json", planeSceneJson(s));
  for (const PathCase& p : allPaths()) {
    const RenderResult r = renderOk(scene, p, s.width, s.height);
    if (!r.image) continue;
    checkEveryPixel(
        *r.image, p.name,
        [&](uint32_t x, uint32_t y) {
          const V3 q = planePoint(s, x, y);
          const V3 n = normalAt(q[0], q[1]);
          return V4{n[0] * 0.5 + 0.5, n[1] * 0.5 + 0.5, n[2] * 0.5 + 0.5, 1};
        },
        3.0);
  }
}

// The displaced height: world_position.z is d(x, y) (times 5 to make it show; step(2, normal), 0 for
// a unit normal, is added because an unlit output must read a normal for displacement to be allowed).
TEST_F(TessellationTest, DisplacedPositionIsTheAnalyticHeight) {
  TempDir dir;
  dir.write("material.json", displacedPlane("heightLit", Json{{"factor", 32}}));
  PlaneScene s;
  const std::string scene = dir.write("scene.json", planeSceneJson(s));
  for (const PathCase& p : allPaths()) {
    const RenderResult r = renderOk(scene, p, s.width, s.height);
    if (!r.image) continue;
    checkEveryPixel(
        *r.image, p.name,
        [&](uint32_t x, uint32_t y) {
          const V3 q = planePoint(s, x, y);
          const double h = height(q[0], q[1]) * 5 * 0.5 + 0.5;
          return V4{h, h, h, 1};
        },
        3.0);
  }
}

// View-dependent LOD: near the eye the factor is the maximum (32), so with the eye close over the
// plane the image is the one of the constant factor.
TEST_F(TessellationTest, LodNearTheEyeUsesTheMaximumFactor) {
  TempDir dir;
  dir.write("material.json",
            displacedPlane("n", Json{{"lod", {{"near", 100}, {"far", 200}, {"max", 32}, {"min", 2}}}}));
  PlaneScene s;
  const std::string scene = dir.write("scene.json", planeSceneJson(s));
  for (const PathCase& p : allPaths()) {
    const RenderResult r = renderOk(scene, p, s.width, s.height);
    if (!r.image) continue;
    checkEveryPixel(
        *r.image, p.name,
        [&](uint32_t x, uint32_t y) {
          const V3 q = planePoint(s, x, y);
          const V3 n = normalAt(q[0], q[1]);
          return V4{n[0] * 0.5 + 0.5, n[1] * 0.5 + 0.5, n[2] * 0.5 + 0.5, 1};
        },
        3.0);
  }
}

// Far from the eye the factor falls to the minimum: the surface is coarse, and the normals of a
// 2-segment tessellation are far from the analytic ones (the LOD does something).
TEST_F(TessellationTest, LodFarFromTheEyeIsCoarse) {
  TempDir dir;
  dir.write("material.json",
            displacedPlane("n", Json{{"lod", {{"near", 0.5}, {"far", 1}, {"max", 32}, {"min", 2}}}}));
  PlaneScene s;
  const std::string scene = dir.write("scene.json", planeSceneJson(s));
  const PathCase& glsl = allPaths()[0];
  const RenderResult r = renderOk(scene, glsl, s.width, s.height);
  ASSERT_TRUE(r.image.has_value());
  size_t off = 0;
  for (uint32_t y = 0; y < s.height; ++y)
    for (uint32_t x = 0; x < s.width; ++x) {
      const V3 q = planePoint(s, x, y);
      const V3 n = normalAt(q[0], q[1]);
      off +=
          channelError(px(*r.image, x, y), V4{n[0] * 0.5 + 0.5, n[1] * 0.5 + 0.5, n[2] * 0.5 + 0.5, 1}) > 6;
    }
  EXPECT_GT(off, size_t(s.width) * s.height / 4);
}

// A displacement read from a texture (sampled at mip level 0 in the evaluation stage): a smooth
// height map, so the three paths agree (the GPU's filtering precision would show in normals from
// too small a step: they are central differences of half a segment).
TEST_F(TessellationTest, TextureDisplacementAgreesOnEveryPath) {
  TempDir dir;
  Image height;
  height.width = height.height = 64;
  height.rgba.resize(64 * 64 * 4);
  for (uint32_t y = 0; y < 64; ++y)
    for (uint32_t x = 0; x < 64; ++x) {
      const double v = 0.5 + 0.5 * std::sin(2 * M_PI * (x + 0.5) / 64) * std::cos(2 * M_PI * (y + 0.5) / 64);
      uint8_t* p = height.pixel(x, y);
      p[0] = p[1] = p[2] = uint8_t(std::lround(v * 255));
      p[3] = 255;
    }
  std::string error;
  ASSERT_TRUE(writePng(dir.file("height.png"), height, error)) << error;
  dir.write("material.json", R"({"fenyx": 1, "nodes": {
    "height": { "op": "parameter", "type": "texture2d", "default": "height.png" },
    "uv": { "op": "texcoord" },
    "s": { "op": "sample", "inputs": { "texture": "height", "uv": "uv" } },
    "r": { "op": "swizzle", "components": "x", "inputs": { "a": "s" } },
    "d": { "op": "multiply", "inputs": { "a": "r", "b": 0.15 } },
    "surface": { "op": "phong", "inputs": { "diffuseColor": [0.8, 0.7, 0.6, 1] } }
  }, "output": "surface", "displacement": "d", "tessellation": { "factor": 32 }})");
  PlaneScene s;
  LightDesc l;
  l.direction = {-0.4, -0.5, -1};
  s.lights = {l};
  const std::string scene = dir.write("scene.json", planeSceneJson(s));
  std::vector<Image> images;
  for (const PathCase& p : allPaths()) {
    const RenderResult r = renderOk(scene, p, s.width, s.height);
    if (r.image) images.push_back(*r.image);
  }
  ASSERT_EQ(images.size(), 3u);
  EXPECT_GT(distinctColors(images[0]), 50u);  // the displaced normal shades it
  for (size_t i = 1; i < images.size(); ++i)
    checkEveryPixel(
        images[i], allPaths()[i].name,
        [&](uint32_t x, uint32_t y) {
          const std::array<int, 4> p = px(images[0], x, y);
          return V4{p[0] / 255.0, p[1] / 255.0, p[2] / 255.0, p[3] / 255.0};
        },
        4.0);
}

}  // namespace
}  // namespace fenyx::rtest
