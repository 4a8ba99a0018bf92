// The scene camera and its matrices in Vulkan conventions: view space is right-handed with the
// camera looking down -z; clip space has x right, y DOWN and depth z in [0, 1] (near 0, far 1), so
// with a standard positive-height viewport world +y appears up in the image.
#pragma once

#include "math/linalg.h"

namespace fenyx {

// The nearest a scene's camera may see (its "near"): nearer, float depth loses the precision the
// paths need to draw alike (docs/formats.md).
inline constexpr double kMinCameraNear = 1e-6;

struct Camera {
  math::Vec3 eye{0, 0, 0}, target{0, 0, 0}, up{0, 1, 0};
  bool perspective = false;
  double halfHeight = 1, fovYDeg = 60, nearPlane = 0.1, farPlane = 100;
};

// World to view: eye at the origin, looking down -z, up projected to +y. The caller guarantees
// eye != target and up not parallel to target - eye (the scene loader checks both).
math::Mat4 lookAt(const math::Vec3& eye, const math::Vec3& target, const math::Vec3& up);

// View-space y in [-halfHeight, halfHeight] and x in [-halfHeight*aspect, halfHeight*aspect] fill
// the image; view z = -near maps to depth 0 and z = -far to depth 1.
math::Mat4 orthographicProjection(double halfHeight, double aspect, double nearPlane, double farPlane);

// fovYDeg is the full vertical field of view; depth as for the orthographic projection.
math::Mat4 perspectiveProjection(double fovYDeg, double aspect, double nearPlane, double farPlane);

// The projection the camera asks for; aspect is width / height.
math::Mat4 projectionMatrix(const Camera& camera, double aspect);

}  // namespace fenyx
