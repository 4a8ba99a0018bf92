#include "reference/tessellate.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace fenyx::reference {

namespace {

using math::Vec3;

Vec3 at(const RasterVertex& v, size_t i) {
  return {v.varyings[i], v.varyings[i + 1], v.varyings[i + 2]};
}

double edgeFactor(const TessellationConfig& t, const Vec3& a, const Vec3& b, const Vec3& eye) {
  const Vec3 mid{0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])};
  const Vec3 d{mid[0] - eye[0], mid[1] - eye[1], mid[2] - eye[2]};
  const double distance = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  const double s = std::clamp((distance - t.near) / (t.far - t.near), 0.0, 1.0);
  return t.maxFactor + (t.minFactor - t.maxFactor) * s;
}

// One patch's corners, and the displaced surface on it (the evaluation stage's surfaceAt).
struct Patch {
  Vec3 position[3], normal[3];
  double uv[3][2];
  Interpreter* displacement;

  Vec3 interpolated(const Vec3 (&v)[3], const Vec3& b) const {
    Vec3 r{};
    for (int c = 0; c < 3; ++c)
      r[size_t(c)] = b[0] * v[0][size_t(c)] + b[1] * v[1][size_t(c)] + b[2] * v[2][size_t(c)];
    return r;
  }
  std::array<double, 2> uvAt(const Vec3& b) const {
    return {b[0] * uv[0][0] + b[1] * uv[1][0] + b[2] * uv[2][0],
            b[0] * uv[0][1] + b[1] * uv[1][1] + b[2] * uv[2][1]};
  }
  Vec3 surfaceAt(const Vec3& b) const {
    Vec3 p = interpolated(position, b);
    if (!displacement) return p;
    const Vec3 n = interpolated(normal, b);
    FragmentInputs in;
    in.worldPosition = p;
    in.worldNormal = n;
    in.uv = uvAt(b);
    const double d = displacement->shade(in)[0];
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int c = 0; c < 3; ++c) p[size_t(c)] += n[size_t(c)] / len * d;
    return p;
  }
};

}  // namespace

uint32_t tessellationFactor(const TessellationConfig& t, const std::vector<RasterVertex>& vertices,
                            const std::vector<uint32_t>& indices, const math::Vec3& eye) {
  double f = t.factor;
  if (t.lod) {
    f = 1;
    for (size_t k = 0; k + 2 < indices.size(); k += 3)
      for (int e = 0; e < 3; ++e)
        f = std::max(f, edgeFactor(t, at(vertices.at(indices[k + size_t(e)]), 0),
                                   at(vertices.at(indices[k + size_t((e + 1) % 3)]), 0), eye));
  }
  return uint32_t(std::clamp(std::ceil(f), 1.0, 64.0));
}

void tessellate(const TessellationConfig& t, const ShadingInputs* displacement,
                const math::Mat4& viewProjection, const math::Vec3& eye, std::vector<RasterVertex>& vertices,
                std::vector<uint32_t>& indices) {
  const uint32_t n = tessellationFactor(t, vertices, indices, eye);
  std::optional<Interpreter> interpreter;
  if (displacement) interpreter.emplace(*displacement);
  const double step = 0.5 / n;  // half a segment, as the generated evaluation stage (0.5 / inner factor)
  std::vector<RasterVertex> out;
  std::vector<uint32_t> outIndices;
  for (size_t k = 0; k + 2 < indices.size(); k += 3) {
    Patch patch{};
    patch.displacement = interpreter ? &*interpreter : nullptr;
    const RasterVertex* corner[3];
    for (int i = 0; i < 3; ++i) {
      const RasterVertex& v = vertices.at(indices[k + size_t(i)]);
      corner[i] = &v;
      patch.position[i] = at(v, 0);
      patch.normal[i] = at(v, 3);
      patch.uv[i][0] = v.varyings[6];
      patch.uv[i][1] = v.varyings[7];
    }
    // Grid vertex (i, j): barycentric (1 - (i + j) / n, i / n, j / n).
    const uint32_t base = uint32_t(out.size());
    auto indexOf = [&](uint32_t i, uint32_t j) { return base + i * (n + 1) - i * (i - 1) / 2 + j; };
    for (uint32_t i = 0; i <= n; ++i)
      for (uint32_t j = 0; i + j <= n; ++j) {
        const Vec3 b{1.0 - double(i + j) / n, double(i) / n, double(j) / n};
        const Vec3 p = patch.surfaceAt(b);
        const Vec3 interpolatedNormal = patch.interpolated(patch.normal, b);
        Vec3 normal = interpolatedNormal;
        if (displacement) {
          using namespace math;
          const Vec3 second = patch.surfaceAt(Vec3{b[0] - step, b[1] + step, b[2]}) -
                              patch.surfaceAt(Vec3{b[0] + step, b[1] - step, b[2]});
          const Vec3 third = patch.surfaceAt(Vec3{b[0] - step, b[1], b[2] + step}) -
                             patch.surfaceAt(Vec3{b[0] + step, b[1], b[2] - step});
          normal = normalize(cross(second, third));
          if (dot(normal, interpolatedNormal) < 0) normal = normal * -1.0;
        }
        const std::array<double, 2> uv = patch.uvAt(b);
        RasterVertex r;
        r.clip = viewProjection * math::Vec4{p[0], p[1], p[2], 1.0};
        r.varyings = {p[0], p[1], p[2], normal[0], normal[1], normal[2], uv[0], uv[1]};
        // The other attributes (tangent, colour, uv1): interpolated as they are, as the evaluation stage
        // does.
        for (size_t k = r.varyings.size(); k < corner[0]->varyings.size(); ++k)
          r.varyings.push_back(b[0] * corner[0]->varyings[k] + b[1] * corner[1]->varyings[k] +
                               b[2] * corner[2]->varyings[k]);
        out.push_back(std::move(r));
      }
    for (uint32_t i = 0; i < n; ++i)
      for (uint32_t j = 0; i + j < n; ++j) {
        outIndices.insert(outIndices.end(), {indexOf(i, j), indexOf(i + 1, j), indexOf(i, j + 1)});
        if (i + j + 1 < n)
          outIndices.insert(outIndices.end(), {indexOf(i + 1, j), indexOf(i + 1, j + 1), indexOf(i, j + 1)});
      }
  }
  vertices = std::move(out);
  indices = std::move(outIndices);
}

}  // namespace fenyx::reference
