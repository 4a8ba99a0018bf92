#include "matrix_helpers.h"

#include <algorithm>
#include <string>

namespace fenyx {

namespace {

// m[r] is row r in HLSL. The columns of the inverse of a 3x3 are the cross products of its rows
// over the determinant (dot(row 0, cross(row 1, row 2))).
constexpr const char* kInverse3 = R"(float3x3 fenyx_inverse(float3x3 m) {
  float3 c0 = cross(m[1], m[2]);
  float3 c1 = cross(m[2], m[0]);
  float3 c2 = cross(m[0], m[1]);
  return transpose(float3x3(c0, c1, c2)) / dot(m[0], c0);
})";

// Laplace expansion by 2x2 minors: s of rows 0 and 1, c of rows 2 and 3 (s01 = m00 m11 - m01 m10,
// with columns 0 and 1, and so on); the constructor takes the adjugate row by row.
constexpr const char* kInverse4 = R"(float4x4 fenyx_inverse(float4x4 m) {
  float s01 = m[0][0] * m[1][1] - m[0][1] * m[1][0];
  float s02 = m[0][0] * m[1][2] - m[0][2] * m[1][0];
  float s03 = m[0][0] * m[1][3] - m[0][3] * m[1][0];
  float s12 = m[0][1] * m[1][2] - m[0][2] * m[1][1];
  float s13 = m[0][1] * m[1][3] - m[0][3] * m[1][1];
  float s23 = m[0][2] * m[1][3] - m[0][3] * m[1][2];
  float c01 = m[2][0] * m[3][1] - m[2][1] * m[3][0];
  float c02 = m[2][0] * m[3][2] - m[2][2] * m[3][0];
  float c03 = m[2][0] * m[3][3] - m[2][3] * m[3][0];
  float c12 = m[2][1] * m[3][2] - m[2][2] * m[3][1];
  float c13 = m[2][1] * m[3][3] - m[2][3] * m[3][1];
  float c23 = m[2][2] * m[3][3] - m[2][3] * m[3][2];
  float det = s01 * c23 - s02 * c13 + s03 * c12 + s12 * c03 - s13 * c02 + s23 * c01;
  float4x4 adjugate = float4x4(
    m[1][1] * c23 - m[1][2] * c13 + m[1][3] * c12, -m[0][1] * c23 + m[0][2] * c13 - m[0][3] * c12,
    m[3][1] * s23 - m[3][2] * s13 + m[3][3] * s12, -m[2][1] * s23 + m[2][2] * s13 - m[2][3] * s12,
    -m[1][0] * c23 + m[1][2] * c03 - m[1][3] * c02, m[0][0] * c23 - m[0][2] * c03 + m[0][3] * c02,
    -m[3][0] * s23 + m[3][2] * s03 - m[3][3] * s02, m[2][0] * s23 - m[2][2] * s03 + m[2][3] * s02,
    m[1][0] * c13 - m[1][1] * c03 + m[1][3] * c01, -m[0][0] * c13 + m[0][1] * c03 - m[0][3] * c01,
    m[3][0] * s13 - m[3][1] * s03 + m[3][3] * s01, -m[2][0] * s13 + m[2][1] * s03 - m[2][3] * s01,
    -m[1][0] * c12 + m[1][1] * c02 - m[1][2] * c01, m[0][0] * c12 - m[0][1] * c02 + m[0][2] * c01,
    -m[3][0] * s12 + m[3][1] * s02 - m[3][2] * s01, m[2][0] * s12 - m[2][1] * s02 + m[2][2] * s01);
  return adjugate / det;
})";

}  // namespace

void declareMatrixHelpers(Writer& w, const ir::Module& m, const Dialect& dialect) {
  if (dialect.hasInverse()) return;
  bool inverts[2] = {false, false};  // float3x3, float4x4
  for (const ir::Inst& inst : m.insts)
    if (inst.op == ir::Op::Inverse) inverts[inst.type == Type::Float4x4] = true;
  for (int k = 0; k < 2; ++k) {
    if (!inverts[k]) continue;
    w.line(k ? kInverse4 : kInverse3);
    w.line();
  }
}

}  // namespace fenyx
