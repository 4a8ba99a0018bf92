#include "scene/camera.h"

#include <gtest/gtest.h>

#include "scene/scene.h"

namespace fenyx {
namespace {

using math::Vec3;
using math::Vec4;

struct Projected {
  double x, y, depth;  // pixel coordinates (Vulkan viewport, (0,0) top-left) and depth in [0, 1]
};

// What the rasterizer does with a world point: clip = viewProjection * p, divide, viewport.
Projected project(const Scene& s, const Vec3& p) {
  const Vec4 clip = s.viewProjection * Vec4{p[0], p[1], p[2], 1};
  const double x = clip[0] / clip[3], y = clip[1] / clip[3], z = clip[2] / clip[3];
  return {(x + 1) / 2 * s.width, (y + 1) / 2 * s.height, z};
}

Scene sceneWith(const std::string& camera, int width, int height) {
  const std::string text = R"({"fenyx": 1, "material": "m.json", "width": )" + std::to_string(width) +
                           R"(, "height": )" + std::to_string(height) + R"(, "camera": )" + camera + "}";
  DiagnosticList diags;
  auto s = parseScene(text, "cam.json", diags);
  EXPECT_TRUE(s.has_value()) << diags.format();
  return s.value_or(Scene{});
}

TEST(Camera, OrthographicPointLandsOnTheExpectedPixel) {
  // half_height 2 and aspect 2: the image shows x in [-4, 4] and y in [-2, 2].
  const Scene s = sceneWith(R"({"eye": [0, 0, 5], "orthographic": {"half_height": 2}})", 200, 100);
  const Projected p = project(s, {2, 1, 0});
  EXPECT_NEAR(p.x, 150, 1e-9);
  EXPECT_NEAR(p.y, 25, 1e-9) << "world +y is up: a smaller row";
  const Projected corner = project(s, {-4, 2, 0});
  EXPECT_NEAR(corner.x, 0, 1e-9);
  EXPECT_NEAR(corner.y, 0, 1e-9) << "top-left of the view is pixel (0, 0)";
  EXPECT_NEAR(p.depth, (5 - 0.1) / (100 - 0.1), 1e-12);
}

TEST(Camera, OrthographicDepthRunsFromNearToFar) {
  const Scene s =
      sceneWith(R"({"eye": [0, 0, 5], "orthographic": {"half_height": 1}, "near": 1, "far": 11})", 64, 64);
  EXPECT_NEAR(project(s, {0, 0, 4}).depth, 0, 1e-12);
  EXPECT_NEAR(project(s, {0, 0, -6}).depth, 1, 1e-12);
  EXPECT_NEAR(project(s, {0, 0, -1}).depth, 0.5, 1e-12);
}

TEST(Camera, PerspectivePointLandsOnTheExpectedPixel) {
  // fov 90: at distance 1 the view spans [-1, 1] vertically.
  const Scene s = sceneWith(R"({"eye": [0, 0, 5], "perspective": {"fov_y_deg": 90}})", 100, 100);
  const Projected p = project(s, {0.5, 0.5, 4});
  EXPECT_NEAR(p.x, 75, 1e-9);
  EXPECT_NEAR(p.y, 25, 1e-9) << "world +y is up: a smaller row";
  // Twice as far away, the same offset lands half as far from the centre.
  const Projected q = project(s, {0.5, 0.5, 3});
  EXPECT_NEAR(q.x, 62.5, 1e-9);
  EXPECT_NEAR(q.y, 37.5, 1e-9);
}

TEST(Camera, PerspectiveDepthRunsFromNearToFar) {
  const Scene s =
      sceneWith(R"({"eye": [0, 0, 5], "perspective": {"fov_y_deg": 60}, "near": 0.5, "far": 50})", 64, 32);
  EXPECT_NEAR(project(s, {0, 0, 4.5}).depth, 0, 1e-12);
  EXPECT_NEAR(project(s, {0, 0, -45}).depth, 1, 1e-12);
  const double mid = project(s, {0, 0, 0}).depth;
  EXPECT_GT(mid, 0);
  EXPECT_LT(mid, 1);
}

TEST(Camera, PerspectiveUsesTheAspectRatioForX) {
  const Scene s = sceneWith(R"({"eye": [0, 0, 5], "perspective": {"fov_y_deg": 90}})", 200, 100);
  const Projected p = project(s, {1, 0, 4});  // x = 1 at distance 1: half of the half-width 2
  EXPECT_NEAR(p.x, 150, 1e-9);
  EXPECT_NEAR(p.y, 50, 1e-9);
}

TEST(Camera, LookAtFromTheSideIsRightHanded) {
  // Looking from +x at the origin with +y up: -z is to the right, +y up.
  const Scene s =
      sceneWith(R"({"eye": [5, 0, 0], "target": [0, 0, 0], "orthographic": {"half_height": 1}})", 100, 100);
  const Projected p = project(s, {0, 0.5, -0.5});
  EXPECT_NEAR(p.x, 75, 1e-9);
  EXPECT_NEAR(p.y, 25, 1e-9);
}

TEST(Camera, UpIsOrthogonalizedAndTargetMoved) {
  // A tilted up vector only needs to be non-parallel; the target offsets everything.
  const Scene s =
      sceneWith(R"({"eye": [1, 2, 5], "target": [1, 2, 0], "up": [0, 1, 1], "orthographic": {}})", 10, 10);
  const Projected p = project(s, {1, 2, 0});
  EXPECT_NEAR(p.x, 5, 1e-9);
  EXPECT_NEAR(p.y, 5, 1e-9);
  EXPECT_NEAR(project(s, {1, 3, 0}).y, 0, 1e-9) << "default half_height 1";
}

TEST(Camera, MatricesMatchTheirParts) {
  const Scene s = sceneWith(R"({"eye": [3, 4, 5], "perspective": {}})", 64, 48);
  const math::Mat4 expectedView = lookAt({3, 4, 5}, {0, 0, 0}, {0, 1, 0});
  const math::Mat4 expectedProj = perspectiveProjection(60, 64.0 / 48.0, 0.1, 100);
  for (int i = 0; i < 16; ++i) {
    EXPECT_DOUBLE_EQ(s.view.m[i], expectedView.m[i]);
    EXPECT_DOUBLE_EQ(s.projection.m[i], expectedProj.m[i]);
    EXPECT_DOUBLE_EQ(s.viewProjection.m[i], (expectedProj * expectedView).m[i]);
  }
  // The eye maps to the view-space origin.
  const Vec4 e = s.view * Vec4{3, 4, 5, 1};
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(e[i], 0, 1e-12);
}

}  // namespace
}  // namespace fenyx
