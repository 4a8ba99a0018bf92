// Model transforms of formats-v1 section 2: M = T * Rz * Ry * Rx * S, right-handed rotations in
// degrees, acting on column vectors.
#pragma once

#include "math/linalg.h"

namespace fenyx {

math::Mat4 translationMatrix(const math::Vec3& t);
math::Mat4 scaleMatrix(const math::Vec3& s);
// Right-handed rotation about one axis (0 = x, 1 = y, 2 = z): counter-clockwise when the axis
// points at the viewer. Multiples of 90 degrees are exact, so axis-aligned scenes stay exact.
math::Mat4 rotationMatrix(int axis, double degrees);
// T * Rz * Ry * Rx * S: scale first, then rotate about x, y, z, then translate.
math::Mat4 trsMatrix(const math::Vec3& translate, const math::Vec3& rotateDeg, const math::Vec3& scale);

}  // namespace fenyx
