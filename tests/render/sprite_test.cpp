// Point sprites: a sprite material ("sprites": {"size": s}) draws each point of a points mesh as a
// camera-facing square of s world units whose uv covers it. Under PlaneScene's orthographic camera
// (looking down -z, up +y) a point at (cx, cy, z) covers the pixels whose plane point lies within
// s/2 of it in x and y, with uv ((x - cx) / s + 0.5, 0.5 - (y - cy) / s): every pixel is compared
// with that on the GLSL path, the HLSL path and the CPU reference.
#include <cmath>

#include "term_support.h"

namespace fenyx::rtest {
namespace {

const char* kUvSprites = R"({"fenyx": 1, "name": "uv_sprites", "sprites": {"size": 0.5}, "nodes": {
  "uv": { "op": "texcoord" },
  "n":  { "op": "world_normal" },
  "nz": { "op": "swizzle", "components": "z", "inputs": { "a": "n" } },
  "c":  { "op": "combine", "inputs": { "x": "uv", "y": "nz", "w": 1 } }
}, "output": "c"})";

using SpriteTest = TermTest;

TEST_F(SpriteTest, EachPointIsACameraFacingSquareCoveredByItsUv) {
  TempDir dir;
  dir.write("material.json", kUvSprites);
  PlaneScene s;
  s.background = {0, 0, 0, 1};
  Json scene = planeSceneJson(s);
  // Three points, the middle one nearer the camera (it wins where squares overlap).
  const std::vector<V3> points{{-0.5, 0.4, 0}, {-0.2, 0.2, 0.5}, {0.55, -0.45, 0}};
  scene["mesh"] = Json{{"points", Json::array()}};
  for (const V3& p : points) scene["mesh"]["points"].push_back({p[0], p[1], p[2]});
  const std::string path = dir.write("scene.json", scene);
  const double size = 0.5, pixel = 2.0 / s.width;
  for (const PathCase& p : allPaths()) {
    const RenderResult r = renderOk(path, p, s.width, s.height);
    if (!r.image) continue;
    size_t inside = 0;
    checkEveryPixel(*r.image, p.name, [&](uint32_t x, uint32_t y) {
      const V3 q = planePoint(s, x, y);
      V4 expected{0, 0, 0, 1};
      double nearest = -1e9;
      for (const V3& c : points) {
        const double u = (q[0] - c[0]) / size + 0.5, v = 0.5 - (q[1] - c[1]) / size;
        if (u < 0 || u > 1 || v < 0 || v > 1 || c[2] <= nearest) continue;
        // A pixel centre within half a pixel of a square's edge may fall either way: take what
        // was drawn there when it is this square's colour or the background.
        const bool edge = std::min({u, 1 - u, v, 1 - v}) * size < 0.5 * pixel;
        const V4 colour{u, v, 1, 1};
        if (edge && channelError(px(*r.image, x, y), colour) > kTermTolerance) continue;
        nearest = c[2];
        expected = colour;
      }
      inside += expected[2] == 1;
      return expected;
    });
    EXPECT_GT(inside, 600u) << p.name;  // the three squares: about 3 x 16 x 16 pixels
  }
}

TEST_F(SpriteTest, MeshAndMaterialMustAgree) {
  TempDir dir;
  dir.write("material.json", kUvSprites);
  PlaneScene s;
  const std::string plane = dir.write("scene.json", planeSceneJson(s));
  RenderResult r = renderer().render(plane, allPaths()[0].options);
  EXPECT_EQ(r.status, Status::InputError);
  EXPECT_NE(r.diags.format().find("scene.json: /mesh: error: the material '"), std::string::npos)
      << r.diags.format();
  dir.write("material.json",
            R"({"fenyx": 1, "nodes": {"c": {"op": "constant", "value": [1, 1, 1, 1]}}, "output": "c"})");
  Json scene = planeSceneJson(s);
  scene["mesh"] = Json{{"points", {{0, 0, 0}}}};
  const std::string points = dir.write("points.json", scene);
  r = renderer().render(points, allPaths()[0].options);
  EXPECT_EQ(r.status, Status::InputError);
  EXPECT_NE(r.diags.format().find("points.json: /mesh: error: a points mesh is drawn by a sprite material"),
            std::string::npos)
      << r.diags.format();
}

}  // namespace
}  // namespace fenyx::rtest
