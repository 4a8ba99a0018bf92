#include "scene/meshes.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fenyx {
namespace {

// The built-in meshes' tangents are exact: the unit direction of increasing u, handedness +1 (the
// texture's up, decreasing v, is cross(normal, tangent) on all three). uv1 repeats uv.
Vertex makeVertex(double px, double py, double pz, double nx, double ny, double nz, double u, double v,
                  double tx, double ty, double tz) {
  return Vertex{
      {float(px), float(py), float(pz)},       {float(nx), float(ny), float(nz)}, {float(u), float(v)},
      {float(tx), float(ty), float(tz), 1.0f}, {1.0f, 1.0f, 1.0f, 1.0f},          {float(u), float(v)}};
}

}  // namespace

Mesh makePlane() {
  Mesh mesh;
  for (auto [x, y] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}})
    mesh.vertices.push_back(makeVertex(x, y, 0, 0, 0, 1, (x + 1) / 2, (1 - y) / 2, 1, 0, 0));
  mesh.indices = {0, 1, 2, 0, 2, 3};
  return mesh;
}

Mesh makeSphere(uint32_t segments, uint32_t rings) {
  segments = std::max(segments, 3u);
  rings = std::max(rings, 2u);
  Mesh mesh;
  mesh.vertices.reserve(size_t(segments + 1) * (rings + 1));
  for (uint32_t i = 0; i <= rings; ++i) {
    const double v = double(i) / rings;
    // Exact poles: sin(pi) is not 0 in floating point.
    const double sinTheta = (i == 0 || i == rings) ? 0.0 : std::sin(v * std::numbers::pi);
    const double cosTheta = i == 0 ? 1.0 : i == rings ? -1.0 : std::cos(v * std::numbers::pi);
    for (uint32_t j = 0; j <= segments; ++j) {
      const double u = double(j) / segments;
      // The seam column reuses column 0's angle so both copies have the same position bit for bit.
      const double phi = (j == segments ? 0.0 : u) * 2.0 * std::numbers::pi;
      const double x = -std::cos(phi) * sinTheta, y = cosTheta, z = std::sin(phi) * sinTheta;
      // d(position)/d(phi) is (sin(phi), 0, cos(phi)) sin(theta): the same direction at the poles.
      mesh.vertices.push_back(makeVertex(x, y, z, x, y, z, u, v, std::sin(phi), 0, std::cos(phi)));
    }
  }
  // Seen from outside, row i+1 lies below row i and column j+1 right of column j.
  const uint32_t stride = segments + 1;
  for (uint32_t i = 0; i < rings; ++i) {
    for (uint32_t j = 0; j < segments; ++j) {
      const uint32_t a = i * stride + j, b = a + stride, c = a + 1, d = b + 1;
      if (i != 0) mesh.indices.insert(mesh.indices.end(), {a, b, c});
      if (i + 1 != rings) mesh.indices.insert(mesh.indices.end(), {c, b, d});
    }
  }
  return mesh;
}

Mesh makeCube() {
  // Per face: outward normal n and the image's up direction seen from outside; right = up x n.
  struct Face {
    double n[3], up[3];
  };
  static constexpr Face kFaces[6] = {
      {{1, 0, 0}, {0, 1, 0}},  {{-1, 0, 0}, {0, 1, 0}}, {{0, 1, 0}, {0, 0, -1}},
      {{0, -1, 0}, {0, 0, 1}}, {{0, 0, 1}, {0, 1, 0}},  {{0, 0, -1}, {0, 1, 0}},
  };
  Mesh mesh;
  for (const Face& f : kFaces) {
    const double r[3] = {f.up[1] * f.n[2] - f.up[2] * f.n[1], f.up[2] * f.n[0] - f.up[0] * f.n[2],
                         f.up[0] * f.n[1] - f.up[1] * f.n[0]};
    const auto base = uint32_t(mesh.vertices.size());
    // Corners bottom-left, bottom-right, top-right, top-left as seen from outside.
    for (auto [s, t] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}) {
      double p[3];
      for (int k = 0; k < 3; ++k) p[k] = f.n[k] + s * r[k] + t * f.up[k];
      mesh.vertices.push_back(
          makeVertex(p[0], p[1], p[2], f.n[0], f.n[1], f.n[2], (s + 1) / 2, (1 - t) / 2, r[0], r[1], r[2]));
    }
    mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  return mesh;
}

}  // namespace fenyx
