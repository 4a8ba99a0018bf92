// The geometry-stage ops (face_normal, barycentric): rendered on the GLSL path, the HLSL path and the
// CPU reference and compared with values computed here from the mesh, not with an earlier render.
// - barycentric on the plane (two triangles, orthographic): every pixel against the barycentric
//   coordinates of its plane point in the triangle that covers it.
// - face_normal on the cube (flat vertex normals already): the same image as the vertex normals,
//   also under a mirroring world matrix (the face normal must still point outwards).
// - face_normal on the sphere: close to the smooth normal (within a facet's angle) and not equal to
//   it: the facets show.
#include <cmath>

#include "term_support.h"

namespace fenyx::rtest {
namespace {

// An unlit material whose colour is combine(value * 0.5 + 0.5, 1) for a float3 op: a direction
// or a barycentric triple, mapped into [0, 1] (bias 0.5, scale 0.5).
Json colourOf(const std::string& op) {
  return Json::parse(R"({"fenyx": 1, "name": "shows_)" + op + R"(", "nodes": {
    "value":  { "op": ")" +
                     op + R"(" },
    "scaled": { "op": "multiply", "inputs": { "a": "value", "b": 0.5 } },
    "biased": { "op": "add", "inputs": { "a": "scaled", "b": 0.5 } },
    "color":  { "op": "combine", "inputs": { "x": "biased", "w": 1 } }
  }, "output": "color"})");
}

// A phong material lit through `normal` (an op: world_normal or face_normal).
Json phongLitBy(const std::string& normalOp) {
  return Json::parse(R"({"fenyx": 1, "name": "lit", "nodes": {
    "n": { "op": ")" +
                     normalOp + R"(" },
    "surface": { "op": "phong", "inputs": { "diffuseColor": [0.8, 0.6, 0.3, 1],
      "specularColor": [0.5, 0.5, 0.5, 1], "specularPower": 16, "ambientColor": [0.1, 0.1, 0.1, 1],
      "normal": "n" } }
  }, "output": "surface"})");
}

Json meshScene(const std::string& mesh, const Json& world) {
  return Json{{"fenyx", 1},
              {"material", "material.json"},
              {"mesh", mesh},
              {"world", world},
              {"camera", {{"eye", {0, 0, 4}}, {"perspective", {{"fov_y_deg", 45}}}}},
              {"ambient", {1, 1, 1, 1}},
              {"lights",
               {{{"type", "directional"}, {"direction", {-1, -0.6, -1}}},
                {{"type", "point"}, {"position", {2, 1, 2}}, {"diffuse", {0.4, 0.4, 0.5, 1}}}}},
              {"width", 96},
              {"height", 96}};
}

using GeometryStageTest = TermTest;

// Barycentric coordinates of p in triangle (a, b, c) in the z = 0 plane.
V3 barycentricOf(const V3& p, const V3& a, const V3& b, const V3& c) {
  const double det = (b[1] - c[1]) * (a[0] - c[0]) + (c[0] - b[0]) * (a[1] - c[1]);
  const double l0 = ((b[1] - c[1]) * (p[0] - c[0]) + (c[0] - b[0]) * (p[1] - c[1])) / det;
  const double l1 = ((c[1] - a[1]) * (p[0] - c[0]) + (a[0] - c[0]) * (p[1] - c[1])) / det;
  return {l0, l1, 1 - l0 - l1};
}

TEST_F(GeometryStageTest, BarycentricOnThePlaneIsThePixelsPositionInItsTriangle) {
  TempDir dir;
  dir.write("material.json", colourOf("barycentric"));
  PlaneScene s;
  const std::string scene = dir.write("scene.json", planeSceneJson(s));
  // The plane's triangles (meshes.h): vertices (-1,-1), (1,-1), (1,1), (-1,1); indices 0 1 2, 0 2 3.
  const V3 v0{-1, -1, 0}, v1{1, -1, 0}, v2{1, 1, 0}, v3{-1, 1, 0};
  const double pixel = 2.0 / s.width;
  size_t checked = 0;
  for (const PathCase& path : allPathsDynamic()) {
    const RenderResult r = renderOk(scene, path, s.width, s.height);
    if (!r.image) continue;
    checkEveryPixel(*r.image, path.name, [&](uint32_t x, uint32_t y) {
      const V3 p = planePoint(s, x, y);
      const double side = p[1] - p[0];  // > 0: above the diagonal y = x, in triangle 0 2 3
      // On the diagonal either triangle may own the pixel: there both give (b0, 0, b2) or
      // (b0, b2, 0), so a pixel within one pixel of it is compared with the owner it is nearest to.
      const V3 b = side > 0 ? barycentricOf(p, v0, v2, v3) : barycentricOf(p, v0, v1, v2);
      if (std::abs(side) < 1.5 * pixel) {
        const V3 other = side > 0 ? barycentricOf(p, v0, v1, v2) : barycentricOf(p, v0, v2, v3);
        const std::array<int, 4> got = px(*r.image, x, y);
        const V4 mine{b[0] * 0.5 + 0.5, b[1] * 0.5 + 0.5, b[2] * 0.5 + 0.5, 1};
        const V4 theirs{other[0] * 0.5 + 0.5, other[1] * 0.5 + 0.5, other[2] * 0.5 + 0.5, 1};
        return channelError(got, mine) <= channelError(got, theirs) ? mine : theirs;
      }
      ++checked;
      return V4{b[0] * 0.5 + 0.5, b[1] * 0.5 + 0.5, b[2] * 0.5 + 0.5, 1};
    });
  }
  EXPECT_GT(checked, 3000u);  // the sweep covered the image away from the diagonal
}

// The cube's vertex normals are its face normals: lighting with face_normal gives the same image,
// also when the world matrix mirrors x (its triangles then wind the other way round on screen, and
// cross(p1 - p0, p2 - p0) points inwards until it is turned to the vertex normals' side).
TEST_F(GeometryStageTest, FaceNormalOnTheCubeIsItsFlatVertexNormal) {
  for (const Json& world :
       {Json{{"rotate_deg", {25, 35, 0}}}, Json{{"rotate_deg", {-20, 130, 10}}, {"scale", {-1, 1.2, 0.8}}}}) {
    SCOPED_TRACE(world.dump());
    TempDir dir;
    const std::string scene = dir.write("scene.json", meshScene("cube", world));
    for (const PathCase& path : allPaths()) {
      dir.write("material.json", phongLitBy("world_normal"));
      const RenderResult smooth = renderOk(scene, path, 96, 96);
      dir.write("material.json", phongLitBy("face_normal"));
      const RenderResult flat = renderOk(scene, path, 96, 96);
      if (!smooth.image || !flat.image) continue;
      EXPECT_GT(distinctColors(*flat.image), 3u) << path.name;  // lit faces, not one flat colour
      checkEveryPixel(*flat.image, path.name, [&](uint32_t x, uint32_t y) {
        const std::array<int, 4> p = px(*smooth.image, x, y);
        return V4{p[0] / 255.0, p[1] / 255.0, p[2] / 255.0, p[3] / 255.0};
      });
    }
  }
}

// On the sphere (64 x 32 segments) a triangle's normal is within its angular size (about 6 degrees,
// so a component differs by at most ~0.1) of the smooth normal at any of its points, and the facets
// show: many pixels differ from the smooth normal by more than the rounding of 8 bits.
TEST_F(GeometryStageTest, FaceNormalOnTheSphereIsPerTriangle) {
  TempDir dir;
  const std::string scene = dir.write("scene.json", meshScene("sphere", Json{{"rotate_deg", {10, 20, 0}}}));
  for (const PathCase& path : allPaths()) {
    dir.write("material.json", colourOf("world_normal"));
    const RenderResult smooth = renderOk(scene, path, 96, 96);
    dir.write("material.json", colourOf("face_normal"));
    const RenderResult flat = renderOk(scene, path, 96, 96);
    if (!smooth.image || !flat.image) continue;
    size_t covered = 0, faceted = 0;
    for (uint32_t y = 0; y < 96; ++y)
      for (uint32_t x = 0; x < 96; ++x) {
        const std::array<int, 4> s = px(*smooth.image, x, y), f = px(*flat.image, x, y);
        if (s == std::array<int, 4>{0, 0, 0, 255}) continue;  // background
        ++covered;
        int worst = 0;
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(s[size_t(c)] - f[size_t(c)]));
        EXPECT_LE(worst, 14) << path.name << " pixel (" << x << ", " << y << ")";  // 0.11 * 127.5
        faceted += worst > 2;
      }
    EXPECT_GT(covered, 2000u) << path.name;
    EXPECT_GT(faceted, covered / 4) << path.name << ": the face normal looks like the smooth one";
  }
}

}  // namespace
}  // namespace fenyx::rtest
