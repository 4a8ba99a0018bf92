// Normals under a sheared and under a non-uniformly scaled world matrix light correctly
// (formats-v1 section 2: normals use the inverse-transpose of M's upper 3x3). The plane (normal +z)
// is placed with a `{"matrix": [...]}` world and lit by one directional light; the expected Lambert
// value comes from the inverse-transpose normal computed here, and each test also computes what a
// naive World * normal would give and asserts that the two differ by far more than the tolerance,
// so a renderer that transforms normals naively fails.
#include <cmath>

#include "term_support.h"

namespace fenyx::rtest {
namespace {

using M3 = std::array<std::array<double, 3>, 3>;

M3 upper3(const std::array<double, 16>& m) {
  M3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = m[size_t(i * 4 + j)];
  return r;
}

V3 mul(const M3& m, const V3& v) {
  return {m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2], m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
          m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2]};
}

// (M^-1)^T by the adjugate: (M^-1)^T = cofactor(M) / det(M).
M3 inverseTranspose(const M3& m) {
  M3 c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      c[i][j] = m[i1][j1] * m[i2][j2] - m[i1][j2] * m[i2][j1];  // cyclic indices carry the sign
    }
  const double det = m[0][0] * c[0][0] + m[0][1] * c[0][1] + m[0][2] * c[0][2];
  for (auto& row : c)
    for (double& x : row) x /= det;
  return c;
}

struct NormalCase {
  std::array<double, 16> world;
  V3 lightDirection;
  std::vector<std::pair<uint32_t, uint32_t>> covered;    // pixels on the transformed plane
  std::vector<std::pair<uint32_t, uint32_t>> uncovered;  // pixels showing the background
};

class NormalsTest : public TermTest {
 protected:
  void run(const NormalCase& c) {
    const M3 m = upper3(c.world);
    const V3 n0{0, 0, 1};
    const V3 correct = norm3(mul(inverseTranspose(m), n0));
    const V3 naive = norm3(mul(m, n0));
    // The inverse-transpose normal is perpendicular to the transformed surface (its tangents are
    // M * (1,0,0) and M * (0,1,0)); the naive one is not, which is why it lights wrongly.
    const V3 tx = mul(m, {1, 0, 0}), ty = mul(m, {0, 1, 0});
    ASSERT_NEAR(dot3(correct, tx), 0, 1e-12);
    ASSERT_NEAR(dot3(correct, ty), 0, 1e-12);
    ASSERT_GT(std::abs(dot3(naive, norm3(tx))) + std::abs(dot3(naive, norm3(ty))), 0.1);

    PhongMaterial mat;
    mat.diffuse = {0.8, 0.7, 0.6, 1};
    mat.specular = {0, 0, 0, 1};
    PlaneScene s;
    s.world = c.world;
    s.background = {0, 0, 1, 1};
    LightDesc l;
    l.type = LightDesc::Directional;
    l.direction = c.lightDirection;
    s.lights = {l};
    const V3 toLight = scale(norm3(c.lightDirection), -1);
    auto lambert = [&](const V3& n) {
      const double k = saturate(dot3(n, toLight));
      return V4{0.8 * k, 0.7 * k, 0.6 * k, 1};
    };
    const V4 expected = lambert(correct), wrong = lambert(naive);
    // The point of the test: the naive normal's value is far outside the tolerance.
    ASSERT_GT(std::abs(expected[0] - wrong[0]) * 255, 5 * kTermTolerance)
        << "expected " << describe(expected) << " vs naive " << describe(wrong);
    // phongRef with the analytic normal agrees (the normal is constant, the light directional).
    const V4 ref = phongRef(mat, s.ambientLight, s.lights, {0, 0, 0}, correct, {0, 0, 5});
    for (int k = 0; k < 4; ++k) ASSERT_NEAR(ref[k], expected[k], 1e-12);

    TempDir dir;
    dir.write("material.json", phongGraph(mat));
    const std::string scene = dir.write("scene.json", planeSceneJson(s));
    std::vector<PixelCheck> checks;
    for (auto [x, y] : c.covered)
      checks.push_back({x, y, expected, "on the plane (inverse-transpose normal)"});
    for (auto [x, y] : c.uncovered) checks.push_back({x, y, V4{0, 0, 1, 1}, "background"});
    renderAndCheck(scene, 64, 64, checks);
  }
};

// Shear z' = z + 0.5 x: the plane becomes z = 0.5 x, whose true normal is (-0.5, 0, 1)/|.|
// (inverse-transpose), while World * (0, 0, 1) stays (0, 0, 1). With the light direction
// (0.6, 0, -0.8), toLight = (-0.6, 0, 0.8): the true cos(theta) is (0.3 + 0.8) / 1.118 = 0.984, the
// naive one 0.8, a difference of 0.8 * 0.184 * 255 = 37/255 in red. The shear keeps x and y, so the
// plane still fills the image.
TEST_F(NormalsTest, ShearedWorldMatrix) {
  NormalCase c;
  c.world = {1,   0, 0, 0,  //
             0,   1, 0, 0,  //
             0.5, 0, 1, 0,  //
             0,   0, 0, 1};
  c.lightDirection = {0.6, 0, -0.8};
  c.covered = {{0, 0}, {10, 50}, {32, 32}, {63, 63}, {63, 5}};
  run(c);
}

// Non-uniform scale after a rotation, World = diag(1, 1, 2) * RotY(45 deg): (x, y, 0) goes to
// (0.707 x, y, -1.414 x). The rotation alone turns the normal to (0.707, 0, 0.707); the z scale of 2
// tilts the surface further, so its true normal is S^-1 R n = (0.707, 0, 0.354)/|.| =
// (0.894, 0, 0.447) and cos(theta) under a light straight down (toLight = +z) is 0.447, whereas the
// naive S R n = (0.707, 0, 1.414)/|.| gives 0.894: twice as bright. The plane covers only
// |x| < 0.707 of the view, so pixel columns 10..53; the columns at the sides show the background.
TEST_F(NormalsTest, NonUniformlyScaledWorldMatrix) {
  const double r = std::sqrt(0.5);
  NormalCase c;
  c.world = {r,      0, r,     0,  //
             0,      1, 0,     0,  //
             -2 * r, 0, 2 * r, 0,  //
             0,      0, 0,     1};
  c.lightDirection = {0, 0, -1};
  c.covered = {{16, 0}, {32, 32}, {47, 63}, {20, 40}};
  c.uncovered = {{2, 32}, {61, 10}};
  run(c);
}

}  // namespace
}  // namespace fenyx::rtest
