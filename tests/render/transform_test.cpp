// transform (docs/formats.md "Matrices and spaces") on the GLSL path, the HLSL path and the CPU
// reference: points, vectors and normals between object, world, view and tangent space, through
// the frame's world, normal and view matrices and the surface's tangent frame. The plane's world
// matrix shears it into z and stretches z (a matrix that is neither orthogonal nor uniform, so the
// normal matrix differs from it), and the expected values come from that matrix and the plane
// camera's view matrix, inverted and multiplied here.
#include <cmath>

#include "op_cells.h"

namespace fenyx::rtest {
namespace {

using M3 = std::array<std::array<double, 3>, 3>;

// World: x and y kept, z' = 0.5 x + 0.25 y + 2 z + 0.5.
const std::array<double, 16> kWorld = {1, 0, 0, 0, 0, 1, 0, 0, 0.5, 0.25, 2, 0.5, 0, 0, 0, 1};
const M3 kW3 = {{{1, 0, 0}, {0, 1, 0}, {0.5, 0.25, 2}}};
const V3 kWorldTranslation = {0, 0, 0.5};
// The plane scene's camera: at (0, 0, 5) looking at the origin with y up: view = translate by -5 in z.
const V3 kViewTranslation = {0, 0, -5};

V3 mul(const M3& m, const V3& v) {
  return {m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2], m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
          m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2]};
}
M3 transposed(const M3& m) {
  M3 t{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) t[r][c] = m[c][r];
  return t;
}
// The inverse by Cramer's rule.
M3 inverse(const M3& m) {
  const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                     m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  M3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int r0 = (j + 1) % 3, r1 = (j + 2) % 3, c0 = (i + 1) % 3, c1 = (i + 2) % 3;
      r[i][j] = (m[r0][c0] * m[r1][c1] - m[r0][c1] * m[r1][c0]) / det;
    }
  return r;
}

V3 objectToWorldPoint(const V3& p) {
  return add(mul(kW3, p), kWorldTranslation);
}
V3 worldToObjectPoint(const V3& p) {
  return mul(inverse(kW3), sub(p, kWorldTranslation));
}
V3 objectToWorldNormal(const V3& n) {
  return norm3(mul(transposed(inverse(kW3)), n));
}
V3 worldToObjectNormal(const V3& n) {
  return norm3(mul(transposed(kW3), n));
}

// The plane's tangent frame in world space, as normal_map builds it: its object tangent (1, 0, 0)
// (handedness +1) by the world matrix, its normal (0, 0, 1) by the normal matrix, the tangent made
// perpendicular to the normal, the bitangent cross(N, T).
struct Frame {
  V3 t, b, n;
};
Frame tangentFrame() {
  const V3 n = objectToWorldNormal({0, 0, 1});
  const V3 rawT = norm3(mul(kW3, {1, 0, 0}));
  const V3 t = norm3(sub(rawT, scale(n, dot3(n, rawT))));
  const V3 b = {n[1] * t[2] - n[2] * t[1], n[2] * t[0] - n[0] * t[2], n[0] * t[1] - n[1] * t[0]};
  return {t, b, n};
}

CellInput float3In(const V3& v) {
  return {"in", "float3", {v[0], v[1], v[2]}};
}

class TransformTest : public OpCellTest {
 protected:
  TransformTest() { world_ = kWorld; }

  // A cell whose expected value shows as 0.5 in each channel: offset = 0.125 - expected, scale 4,
  // so a difference d from the formula shows as 4 d (the 2/255 tolerance is 0.002 of the value).
  OpCell cell(const char* from, const char* to, const char* kind, const V3& in, const V3& expected) {
    OpCell c{"transform",
             {float3In(in)},
             {expected[0], expected[1], expected[2], 0},
             3,
             {0.125 - expected[0], 0.125 - expected[1], 0.125 - expected[2], 0.125},
             {4, 4, 4, 4},
             std::string(kind) + " " + from + " to " + to};
    c.fields = R"({"from": ")" + std::string(from) + R"(", "to": ")" + to + R"(", "kind": ")" + kind + "\"}";
    return c;
  }
};

TEST_F(TransformTest, ObjectWorldAndViewSpaces) {
  const V3 p{0.3, -0.2, 0.7}, v{0.5, 1, -0.25}, n{0.6, 0, 0.8};
  checkCells({
      cell("object", "world", "point", p, objectToWorldPoint(p)),
      cell("object", "world", "vector", v, mul(kW3, v)),
      cell("object", "world", "normal", n, objectToWorldNormal(n)),
      cell("world", "object", "point", p, worldToObjectPoint(p)),
      cell("world", "object", "vector", v, mul(inverse(kW3), v)),
      cell("world", "object", "normal", n, worldToObjectNormal(n)),
      cell("world", "view", "point", p, add(p, kViewTranslation)),
      cell("view", "world", "point", p, sub(p, kViewTranslation)),
      cell("world", "view", "normal", n, n),
      cell("object", "view", "point", p, add(objectToWorldPoint(p), kViewTranslation)),
      cell("view", "object", "vector", v, mul(inverse(kW3), v)),
      cell("world", "world", "point", p, p),
  });
}

TEST_F(TransformTest, TangentSpaceIsTheSurfacesTangentFrame) {
  const Frame f = tangentFrame();
  const V3 v{0.5, 1, -0.25}, n{0.6, 0, 0.8};
  auto toWorld = [&](const V3& x) { return add(add(scale(f.t, x[0]), scale(f.b, x[1])), scale(f.n, x[2])); };
  auto toTangent = [&](const V3& x) { return V3{dot3(x, f.t), dot3(x, f.b), dot3(x, f.n)}; };
  checkCells({
      cell("tangent", "world", "vector", v, toWorld(v)),
      cell("tangent", "world", "normal", n, norm3(toWorld(n))),
      cell("tangent", "world", "vector", {0, 0, 1}, f.n),
      cell("world", "tangent", "vector", v, toTangent(v)),
      cell("world", "tangent", "normal", n, norm3(toTangent(n))),
      cell("tangent", "object", "vector", v, mul(inverse(kW3), toWorld(v))),
      cell("object", "tangent", "normal", {0, 0, 1}, {0, 0, 1}),
  });
}

// A tangent-space point is an offset from the surface point: (0, 0, 0) in tangent space is the
// pixel's world position, and a world point expressed in tangent space is (its offset from there)
// along T, B and N. Checked at every pixel of the sheared plane.
TEST_F(TransformTest, TangentSpacePointsAreOffsetsFromTheSurfacePoint) {
  const Frame f = tangentFrame();
  PlaneScene s;
  s.width = s.height = 16;
  s.world = kWorld;
  for (const char* direction : {"to_world", "to_tangent"}) {
    SCOPED_TRACE(direction);
    const bool toWorld = std::string(direction) == "to_world";
    TempDir dir;
    const Json nodes = {
        {"t",
         {{"op", "transform"},
          {"from", toWorld ? "tangent" : "world"},
          {"to", toWorld ? "world" : "tangent"},
          {"kind", "point"},
          {"inputs", {{"in", "origin"}}}}},
        // A uniform, not a literal: spirv-opt would fold T * 0 away, and the varyings with it.
        {"origin", {{"op", "parameter"}, {"type", "float3"}, {"default", {0, 0, 0}}}},
        {"shifted", {{"op", "add"}, {"inputs", {{"a", "t"}, {"b", 2}}}}},
        {"shown", {{"op", "multiply"}, {"inputs", {{"a", "shifted"}, {"b", 0.25}}}}},
        {"out", {{"op", "combine"}, {"inputs", {{"x", "shown"}, {"w", 1}}}}},
    };
    dir.write("material.json",
              Json{{"fenyx", 1}, {"name", "tangent_points"}, {"nodes", nodes}, {"output", "out"}});
    const std::string scene = dir.write("scene.json", planeSceneJson(s));
    auto expected = [&](uint32_t x, uint32_t y) {
      const V3 q = planePoint(s, x, y);  // on z = 0; the world matrix keeps x and y
      const V3 world = objectToWorldPoint(q);
      const V3 v = toWorld ? world : V3{-dot3(world, f.t), -dot3(world, f.b), -dot3(world, f.n)};
      return V4{(v[0] + 2) / 4, (v[1] + 2) / 4, (v[2] + 2) / 4, 1};
    };
    const std::vector<Image> images =
        renderAndCheck(scene, s.width, s.height, {{8, 8, expected(8, 8), "the centre"}}, allPaths());
    for (size_t i = 0; i < images.size(); ++i) checkEveryPixel(images[i], allPaths()[i].name, expected);
  }
}

}  // namespace
}  // namespace fenyx::rtest
