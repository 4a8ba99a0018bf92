// Small double-precision linear algebra for scenes, cameras and the CPU reference.
// Matrices are row-major and act on column vectors: p' = M * p (formats-v1 section 2).
#pragma once

#include <array>
#include <cmath>

namespace fenyx::math {

using Vec2 = std::array<double, 2>;
using Vec3 = std::array<double, 3>;
using Vec4 = std::array<double, 4>;

struct Mat4 {
  std::array<double, 16> m{};  // row-major: m[row * 4 + col]
  double& at(int row, int col) { return m[row * 4 + col]; }
  double at(int row, int col) const { return m[row * 4 + col]; }
  static Mat4 identity() {
    Mat4 r;
    r.at(0, 0) = r.at(1, 1) = r.at(2, 2) = r.at(3, 3) = 1.0;
    return r;
  }
};

inline Vec3 operator+(const Vec3& a, const Vec3& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
inline Vec3 operator-(const Vec3& a, const Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
inline Vec3 operator*(const Vec3& a, double s) {
  return {a[0] * s, a[1] * s, a[2] * s};
}
inline double dot(const Vec3& a, const Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double length(const Vec3& a) {
  return std::sqrt(dot(a, a));
}
inline Vec3 normalize(const Vec3& a) {
  return a * (1.0 / length(a));
}

inline Mat4 operator*(const Mat4& a, const Mat4& b) {
  Mat4 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      double s = 0.0;
      for (int k = 0; k < 4; ++k) s += a.at(i, k) * b.at(k, j);
      r.at(i, j) = s;
    }
  return r;
}

inline Vec4 operator*(const Mat4& a, const Vec4& v) {
  Vec4 r{};
  for (int i = 0; i < 4; ++i)
    r[i] = a.at(i, 0) * v[0] + a.at(i, 1) * v[1] + a.at(i, 2) * v[2] + a.at(i, 3) * v[3];
  return r;
}

inline Vec3 transformPoint(const Mat4& a, const Vec3& p) {
  Vec4 r = a * Vec4{p[0], p[1], p[2], 1.0};
  return {r[0], r[1], r[2]};
}

inline Vec3 transformDirection(const Mat4& a, const Vec3& d) {
  Vec4 r = a * Vec4{d[0], d[1], d[2], 0.0};
  return {r[0], r[1], r[2]};
}

// Determinant of the upper 3x3.
inline double determinant3(const Mat4& a) {
  return a.at(0, 0) * (a.at(1, 1) * a.at(2, 2) - a.at(1, 2) * a.at(2, 1)) -
         a.at(0, 1) * (a.at(1, 0) * a.at(2, 2) - a.at(1, 2) * a.at(2, 0)) +
         a.at(0, 2) * (a.at(1, 0) * a.at(2, 1) - a.at(1, 1) * a.at(2, 0));
}

// Inverse-transpose of the upper 3x3, embedded in a 4x4 with no translation: the normal matrix.
// The caller checks that the determinant is not zero.
inline Mat4 normalMatrix(const Mat4& a) {
  const double det = determinant3(a);
  Mat4 cof;  // cofactor matrix = det * inverse^T
  cof.at(0, 0) = a.at(1, 1) * a.at(2, 2) - a.at(1, 2) * a.at(2, 1);
  cof.at(0, 1) = -(a.at(1, 0) * a.at(2, 2) - a.at(1, 2) * a.at(2, 0));
  cof.at(0, 2) = a.at(1, 0) * a.at(2, 1) - a.at(1, 1) * a.at(2, 0);
  cof.at(1, 0) = -(a.at(0, 1) * a.at(2, 2) - a.at(0, 2) * a.at(2, 1));
  cof.at(1, 1) = a.at(0, 0) * a.at(2, 2) - a.at(0, 2) * a.at(2, 0);
  cof.at(1, 2) = -(a.at(0, 0) * a.at(2, 1) - a.at(0, 1) * a.at(2, 0));
  cof.at(2, 0) = a.at(0, 1) * a.at(1, 2) - a.at(0, 2) * a.at(1, 1);
  cof.at(2, 1) = -(a.at(0, 0) * a.at(1, 2) - a.at(0, 2) * a.at(1, 0));
  cof.at(2, 2) = a.at(0, 0) * a.at(1, 1) - a.at(0, 1) * a.at(1, 0);
  Mat4 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.at(i, j) = cof.at(i, j) / det;
  r.at(3, 3) = 1.0;
  return r;
}

// The inverse of an affine matrix (an upper 3x3 and a translation, bottom row 0 0 0 1): the 3x3's
// inverse (the normal matrix transposed) and the translation taken back through it. The caller
// checks that the 3x3's determinant is not zero.
inline Mat4 affineInverse(const Mat4& a) {
  const Mat4 n = normalMatrix(a);
  Mat4 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.at(i, j) = n.at(j, i);
  for (int i = 0; i < 3; ++i)
    r.at(i, 3) = -(r.at(i, 0) * a.at(0, 3) + r.at(i, 1) * a.at(1, 3) + r.at(i, 2) * a.at(2, 3));
  r.at(3, 3) = 1.0;
  return r;
}

}  // namespace fenyx::math
