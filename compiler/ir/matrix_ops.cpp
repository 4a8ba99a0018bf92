#include "ir/matrix_ops.h"

namespace fenyx::ir {

namespace {

int sizeOf(const Inst& inst, const Module& m, int arg = 0) {
  return matrixSize(m.insts[inst.args[arg]].type);
}

double at(const Value& a, int n, int row, int column) {
  return a.v[size_t(column * n + row)];
}

// The determinant of the (n-1) x (n-1) matrix left when row `skipRow` and column `skipColumn` of
// the n x n matrix a are removed (n = 3 or 4).
double minor(const Value& a, int n, int skipRow, int skipColumn) {
  int rows[3], columns[3], k = 0, l = 0;
  for (int i = 0; i < n; ++i) {
    if (i != skipRow) rows[k++] = i;
    if (i != skipColumn) columns[l++] = i;
  }
  auto e = [&](int r, int c) { return at(a, n, rows[r], columns[c]); };
  if (n == 3) return e(0, 0) * e(1, 1) - e(0, 1) * e(1, 0);
  return e(0, 0) * (e(1, 1) * e(2, 2) - e(1, 2) * e(2, 1)) -
         e(0, 1) * (e(1, 0) * e(2, 2) - e(1, 2) * e(2, 0)) +
         e(0, 2) * (e(1, 0) * e(2, 1) - e(1, 1) * e(2, 0));
}

double cofactor(const Value& a, int n, int row, int column) {
  return ((row + column) % 2 ? -1.0 : 1.0) * minor(a, n, row, column);
}

double determinant(const Value& a, int n) {  // along the first row
  double d = 0.0;
  for (int c = 0; c < n; ++c) d += at(a, n, 0, c) * cofactor(a, n, 0, c);
  return d;
}

}  // namespace

void evaluateMatrixFromColumns(const Inst& inst, const Value* a, const Module&, Value& out) {
  const int n = matrixSize(inst.type);
  for (int c = 0; c < n; ++c)
    for (int r = 0; r < n; ++r) out.v[size_t(c * n + r)] = a[c].v[size_t(r)];
}

void evaluateMatrixColumn(const Inst& inst, const Value* a, const Module& m, Value& out) {
  const int n = sizeOf(inst, m);
  for (int r = 0; r < n; ++r) out.v[size_t(r)] = at(a[0], n, r, int(inst.index));
}

void evaluateMul(const Inst& inst, const Value* a, const Module& m, Value& out) {
  const int n = sizeOf(inst, m);
  const int columns = isMatrix(inst.type) ? n : 1;  // of the right-hand side (a vector: one)
  for (int c = 0; c < columns; ++c)
    for (int r = 0; r < n; ++r) {
      double s = 0.0;
      for (int k = 0; k < n; ++k) s += at(a[0], n, r, k) * a[1].v[size_t(c * n + k)];
      out.v[size_t(c * n + r)] = s;
    }
}

void evaluateTranspose(const Inst& inst, const Value* a, const Module&, Value& out) {
  const int n = matrixSize(inst.type);
  for (int c = 0; c < n; ++c)
    for (int r = 0; r < n; ++r) out.v[size_t(c * n + r)] = at(a[0], n, c, r);
}

void evaluateInverse(const Inst& inst, const Value* a, const Module&, Value& out) {
  const int n = matrixSize(inst.type);
  const double d = determinant(a[0], n);
  // inverse(row r, column c) = cofactor(row c, column r) / det
  for (int c = 0; c < n; ++c)
    for (int r = 0; r < n; ++r) out.v[size_t(c * n + r)] = cofactor(a[0], n, c, r) / d;
}

void evaluateDeterminant(const Inst& inst, const Value* a, const Module& m, Value& out) {
  out.v[0] = determinant(a[0], sizeOf(inst, m));
}

}  // namespace fenyx::ir
