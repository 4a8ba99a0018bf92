#include "scene/camera.h"

#include <cmath>
#include <numbers>

namespace fenyx {

// linalg.h's operators are in fenyx::math, which argument-dependent lookup on std::array misses.
using math::operator+;
using math::operator-;
using math::operator*;

math::Mat4 lookAt(const math::Vec3& eye, const math::Vec3& target, const math::Vec3& up) {
  const math::Vec3 f = math::normalize(target - eye);
  const math::Vec3 s = math::normalize(math::cross(f, up));
  const math::Vec3 u = math::cross(s, f);
  math::Mat4 m = math::Mat4::identity();
  for (int i = 0; i < 3; ++i) {
    m.at(0, i) = s[i];
    m.at(1, i) = u[i];
    m.at(2, i) = -f[i];
  }
  m.at(0, 3) = -math::dot(s, eye);
  m.at(1, 3) = -math::dot(u, eye);
  m.at(2, 3) = math::dot(f, eye);
  return m;
}

math::Mat4 orthographicProjection(double halfHeight, double aspect, double nearPlane, double farPlane) {
  math::Mat4 m = math::Mat4::identity();
  m.at(0, 0) = 1.0 / (halfHeight * aspect);
  m.at(1, 1) = -1.0 / halfHeight;  // Vulkan's y points down
  m.at(2, 2) = -1.0 / (farPlane - nearPlane);
  m.at(2, 3) = -nearPlane / (farPlane - nearPlane);
  return m;
}

math::Mat4 perspectiveProjection(double fovYDeg, double aspect, double nearPlane, double farPlane) {
  const double t = std::tan(fovYDeg * std::numbers::pi / 360.0);  // tan of half the field of view
  math::Mat4 m;
  m.at(0, 0) = 1.0 / (t * aspect);
  m.at(1, 1) = -1.0 / t;  // Vulkan's y points down
  m.at(2, 2) = -farPlane / (farPlane - nearPlane);
  m.at(2, 3) = -farPlane * nearPlane / (farPlane - nearPlane);
  m.at(3, 2) = -1.0;  // w = distance in front of the camera
  return m;
}

math::Mat4 projectionMatrix(const Camera& camera, double aspect) {
  return camera.perspective
             ? perspectiveProjection(camera.fovYDeg, aspect, camera.nearPlane, camera.farPlane)
             : orthographicProjection(camera.halfHeight, aspect, camera.nearPlane, camera.farPlane);
}

}  // namespace fenyx
