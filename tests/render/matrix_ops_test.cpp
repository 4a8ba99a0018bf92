// The matrix ops (docs/formats.md, "Matrices and spaces": mul, transpose, inverse, determinant,
// matrix_from_columns, matrix_column) on the GLSL path, the HLSL path and the CPU reference, at
// chosen float3x3 and float4x4 parameters (uniforms: the GPU computes every op, and the values
// travel through the row-major layout), against products, transposes and inverses computed here:
// the inverse by Gauss-Jordan elimination and the determinant from its pivots, not by the
// adjugate that the implementations use.
#include <cmath>
#include <cstdlib>
#include <utility>

#include "op_cells.h"

namespace fenyx::rtest {
namespace {

// An n x n matrix, its columns one after another (the documents' order): a[c * n + r].
struct Matrix {
  int n = 3;
  std::vector<double> a;
  double at(int r, int c) const { return a[size_t(c * n + r)]; }
  double& at(int r, int c) { return a[size_t(c * n + r)]; }
};

Matrix product(const Matrix& x, const Matrix& y) {
  Matrix p{x.n, std::vector<double>(x.a.size(), 0.0)};
  for (int r = 0; r < x.n; ++r)
    for (int c = 0; c < x.n; ++c)
      for (int k = 0; k < x.n; ++k) p.at(r, c) += x.at(r, k) * y.at(k, c);
  return p;
}

std::vector<double> times(const Matrix& x, const std::vector<double>& v) {
  std::vector<double> out(size_t(x.n), 0.0);
  for (int r = 0; r < x.n; ++r)
    for (int k = 0; k < x.n; ++k) out[size_t(r)] += x.at(r, k) * v[size_t(k)];
  return out;
}

Matrix transposed(const Matrix& x) {
  Matrix t = x;
  for (int r = 0; r < x.n; ++r)
    for (int c = 0; c < x.n; ++c) t.at(r, c) = x.at(c, r);
  return t;
}

// Gauss-Jordan elimination with partial pivoting on [x | identity]; the determinant is the product
// of the pivots, its sign turned by each row swap.
std::pair<Matrix, double> invertedAndDeterminant(Matrix x) {
  const int n = x.n;
  Matrix inv{n, std::vector<double>(x.a.size(), 0.0)};
  for (int i = 0; i < n; ++i) inv.at(i, i) = 1;
  double det = 1;
  for (int col = 0; col < n; ++col) {
    int pivot = col;
    for (int r = col + 1; r < n; ++r)
      if (std::abs(x.at(r, col)) > std::abs(x.at(pivot, col))) pivot = r;
    if (pivot != col) {
      for (int c = 0; c < n; ++c) {
        std::swap(x.at(col, c), x.at(pivot, c));
        std::swap(inv.at(col, c), inv.at(pivot, c));
      }
      det = -det;
    }
    const double p = x.at(col, col);
    det *= p;
    for (int c = 0; c < n; ++c) {
      x.at(col, c) /= p;
      inv.at(col, c) /= p;
    }
    for (int r = 0; r < n; ++r) {
      if (r == col) continue;
      const double f = x.at(r, col);
      for (int c = 0; c < n; ++c) {
        x.at(r, c) -= f * x.at(col, c);
        inv.at(r, c) -= f * inv.at(col, c);
      }
    }
  }
  return {inv, det};
}

std::vector<double> column(const Matrix& x, int c) {
  return {x.a.begin() + c * x.n, x.a.begin() + (c + 1) * x.n};
}

V4 as4(const std::vector<double>& v) {
  V4 out{0, 0, 0, 0};
  for (size_t k = 0; k < v.size() && k < 4; ++k) out[k] = v[k];
  return out;
}

CellInput matrixIn(const std::string& port, const Matrix& m) {
  return {port, m.n == 3 ? "float3x3" : "float4x4", m.a};
}

CellInput vectorIn(const std::string& port, const std::vector<double>& v) {
  return {port, "float" + std::to_string(v.size()), v};
}

// Not symmetric, not triangular, well conditioned: every entry of each inverse stays within +-2.
const Matrix kA{3, {1.2, 0.3, -0.2, 0.1, 0.9, 0.4, -0.3, 0.2, 1.1}};
const Matrix kB{3, {0.5, -0.4, 0.2, 0.3, 0.6, -0.1, -0.2, 0.1, 0.7}};
const Matrix kC{4, {1.1, 0.2, 0, -0.3, 0.1, 0.9, 0.3, 0, 0, -0.2, 1.2, 0.1, 0.4, 0, 0.2, 1}};
const Matrix kD{4, {0.8, 0.1, -0.2, 0.4, 0, 0.9, 0.1, -0.1, 0.2, -0.3, 0.7, 0, -0.1, 0.2, 0, 0.6}};

using MatrixOpsTest = OpCellTest;

// Values shown as (v + 2) / 4.
TEST_F(MatrixOpsTest, ProductsTransposesAndColumnsOfFloat3x3AndFloat4x4) {
  const V4 shift{2, 2, 2, 2}, quarter{0.25, 0.25, 0.25, 0.25};
  auto cell = [&](const std::string& op, std::vector<CellInput> in, const std::vector<double>& expected,
                  int column, const std::string& what) {
    OpCell c{op, std::move(in), as4(expected), int(expected.size()), shift, quarter, what};
    c.column = column;
    return c;
  };
  const std::vector<double> v3{0.3, -0.6, 0.9}, v4{0.5, -0.25, 0.75, 1};
  OpCell pick = cell("matrix_column", {matrixIn("a", kC)}, column(kC, 2), -1, "column 2 of a float4x4");
  pick.fields = R"({"column": 2})";
  checkCells({
      cell("mul", {matrixIn("a", kA), vectorIn("b", v3)}, times(kA, v3), -1,
           "float3x3 times a float3 column"),
      cell("mul", {matrixIn("a", kC), vectorIn("b", v4)}, times(kC, v4), -1,
           "float4x4 times a float4 column"),
      cell("mul", {matrixIn("a", kA), matrixIn("b", kB)}, column(product(kA, kB), 0), 0, "A B, column 0"),
      cell("mul", {matrixIn("a", kA), matrixIn("b", kB)}, column(product(kA, kB), 2), 2, "A B, column 2"),
      cell("mul", {matrixIn("a", kC), matrixIn("b", kD)}, column(product(kC, kD), 1), 1, "C D, column 1"),
      cell("mul", {matrixIn("a", kD), matrixIn("b", kC)}, column(product(kD, kC), 1), 1,
           "D C, column 1: not C D"),
      cell("transpose", {matrixIn("a", kA)}, column(transposed(kA), 0), 0, "column 0 is row 0"),
      cell("transpose", {matrixIn("a", kC)}, column(transposed(kC), 3), 3, "column 3 is row 3"),
      cell("matrix_from_columns",
           {vectorIn("x", v3), vectorIn("y", column(kA, 1)), vectorIn("z", column(kB, 2))}, column(kA, 1), 1,
           "three float3: column 1 is y"),
      cell("matrix_from_columns",
           {vectorIn("x", v4), vectorIn("y", column(kC, 1)), vectorIn("z", column(kC, 2)),
            vectorIn("w", column(kD, 3))},
           column(kD, 3), 3, "four float4: column 3 is w"),
      pick,
  });
}

// Values shown as (v + 2) / 4; the determinants as (v + 2) / 4 too (both lie in (0, 2)).
TEST_F(MatrixOpsTest, InversesAndDeterminants) {
  const V4 shift{2, 2, 2, 2}, quarter{0.25, 0.25, 0.25, 0.25};
  auto cell = [&](const std::string& op, std::vector<CellInput> in, const std::vector<double>& expected,
                  int column, const std::string& what) {
    OpCell c{op, std::move(in), as4(expected), int(expected.size()), shift, quarter, what};
    c.column = column;
    return c;
  };
  const auto [invA, detA] = invertedAndDeterminant(kA);
  const auto [invC, detC] = invertedAndDeterminant(kC);
  const auto [invD, detD] = invertedAndDeterminant(kD);
  std::vector<OpCell> cells;
  for (int c = 0; c < 3; ++c)
    cells.push_back(
        cell("inverse", {matrixIn("a", kA)}, column(invA, c), c, "float3x3, column " + std::to_string(c)));
  for (int c = 0; c < 4; ++c)
    cells.push_back(
        cell("inverse", {matrixIn("a", kC)}, column(invC, c), c, "float4x4, column " + std::to_string(c)));
  cells.push_back(cell("inverse", {matrixIn("a", kD)}, column(invD, 0), 0, "another float4x4, column 0"));
  // A determinant is a float: the harness broadcasts it to the four channels.
  auto det = [&](const Matrix& m, double d, const std::string& what) {
    OpCell c{"determinant", {matrixIn("a", m)}, V4{d, d, d, d}, 1, shift, quarter, what};
    return c;
  };
  cells.push_back(det(kA, detA, "float3x3"));
  cells.push_back(det(kC, detC, "float4x4"));
  cells.push_back(det(kD, detD, "another float4x4"));
  checkCells(cells);
}

// A scene sets a matrix parameter by its columns, as a graph does; the uniform gets it row-major.
// Shown: (M v) / 4 + 0.5, alpha 1.
TEST_F(MatrixOpsTest, ASceneSetsAMatrixParameterByItsColumns) {
  TempDir dir;
  dir.write("material.json", R"({"fenyx": 1, "name": "scene_matrix", "nodes": {
    "M": {"op": "parameter", "type": "float3x3"},
    "v": {"op": "parameter", "type": "float3", "default": [0.3, -0.6, 0.9]},
    "mv": {"op": "mul", "inputs": {"a": "M", "b": "v"}},
    "quarter": {"op": "multiply", "inputs": {"a": "mv", "b": 0.25}},
    "shown": {"op": "add", "inputs": {"a": "quarter", "b": 0.5}},
    "color": {"op": "combine", "inputs": {"x": "shown", "w": 1}}
  }, "output": "color"})");
  PlaneScene s;
  s.width = s.height = 8;
  Json scene = planeSceneJson(s);
  scene["parameters"] = {{"M", kA.a}};
  const std::string path = dir.write("scene.json", scene);
  const std::vector<double> mv = times(kA, {0.3, -0.6, 0.9});
  const V4 expected{mv[0] / 4 + 0.5, mv[1] / 4 + 0.5, mv[2] / 4 + 0.5, 1};
  const std::vector<Image> images =
      renderAndCheck(path, s.width, s.height, {{4, 4, expected, "M v"}}, allPaths());
  for (size_t i = 0; i < images.size(); ++i)
    checkEveryPixel(images[i], allPaths()[i].name, [&](uint32_t, uint32_t) { return expected; });

  // A single number does not broadcast into a matrix: exit 1, the diagnostic at its pointer.
  scene["parameters"] = {{"M", 1}};
  const std::string bad = dir.write("bad.scene.json", scene);
  const std::string err = dir.file("err.txt");
  const std::string command = std::string("'") + FENYX_CLI + "' render '" + bad + "' --via cpu -o '" +
                              dir.file("bad.png") + "' 2> '" + err + "'";
  const int status = std::system(command.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1) << status;
  EXPECT_EQ(testcommon::readFile(err),
            bad +
                ": /parameters/M: error: 'M' is a float3x3 parameter: expected 9 numbers, its columns one "
                "after another\n");
  EXPECT_FALSE(std::filesystem::exists(dir.file("bad.png")));
}

}  // namespace
}  // namespace fenyx::rtest
