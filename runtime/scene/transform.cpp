#include "scene/transform.h"

#include <numbers>

namespace fenyx {
namespace {

// cos and sin of an angle in degrees, exact at multiples of 90 where std::sin(pi) is not zero.
void sinCosDeg(double degrees, double& s, double& c) {
  const double r = std::fmod(degrees, 360.0);
  const double quarter = r / 90.0;
  if (quarter == std::floor(quarter)) {
    static constexpr double kSin[4] = {0, 1, 0, -1};
    const int q = (int(quarter) % 4 + 4) % 4;
    s = kSin[q];
    c = kSin[(q + 1) % 4];
    return;
  }
  const double rad = r * std::numbers::pi / 180.0;
  s = std::sin(rad);
  c = std::cos(rad);
}

}  // namespace

math::Mat4 translationMatrix(const math::Vec3& t) {
  math::Mat4 m = math::Mat4::identity();
  m.at(0, 3) = t[0];
  m.at(1, 3) = t[1];
  m.at(2, 3) = t[2];
  return m;
}

math::Mat4 scaleMatrix(const math::Vec3& s) {
  math::Mat4 m = math::Mat4::identity();
  m.at(0, 0) = s[0];
  m.at(1, 1) = s[1];
  m.at(2, 2) = s[2];
  return m;
}

math::Mat4 rotationMatrix(int axis, double degrees) {
  double s = 0, c = 1;
  sinCosDeg(degrees, s, c);
  // The two axes that turn: (a, b) rotates so that a goes towards b.
  const int a = (axis + 1) % 3, b = (axis + 2) % 3;
  math::Mat4 m = math::Mat4::identity();
  m.at(a, a) = c;
  m.at(a, b) = -s;
  m.at(b, a) = s;
  m.at(b, b) = c;
  return m;
}

math::Mat4 trsMatrix(const math::Vec3& translate, const math::Vec3& rotateDeg, const math::Vec3& scale) {
  return translationMatrix(translate) * rotationMatrix(2, rotateDeg[2]) * rotationMatrix(1, rotateDeg[1]) *
         rotationMatrix(0, rotateDeg[0]) * scaleMatrix(scale);
}

}  // namespace fenyx
