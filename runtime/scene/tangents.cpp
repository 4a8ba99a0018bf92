#include "scene/tangents.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <unordered_map>
#include <vector>

#include "math/linalg.h"

namespace fenyx {

using math::operator+;
using math::operator-;
using math::operator*;

namespace {

math::Vec3 vec3(const float* f) {
  return {f[0], f[1], f[2]};
}

// The vertices that share position, normal and uv bit for bit: one smooth-shading vertex.
std::vector<uint32_t> groupsOf(const Mesh& mesh) {
  std::unordered_map<std::string, uint32_t> groups;
  groups.reserve(mesh.vertices.size());
  std::vector<uint32_t> group(mesh.vertices.size());
  constexpr size_t kKeyBytes = sizeof(float) * 8;
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vertex& v = mesh.vertices[i];
    std::string key(kKeyBytes, '\0');
    std::memcpy(key.data(), v.position, sizeof v.position);
    std::memcpy(key.data() + 12, v.normal, sizeof v.normal);
    std::memcpy(key.data() + 24, v.uv, sizeof v.uv);
    group[i] = groups.try_emplace(std::move(key), uint32_t(groups.size())).first->second;
  }
  return group;
}

// A unit vector perpendicular to n: the fallback where uvs give no direction.
math::Vec3 perpendicular(const math::Vec3& n) {
  const math::Vec3 axis = std::abs(n[0]) < 0.9 ? math::Vec3{1, 0, 0} : math::Vec3{0, 1, 0};
  const math::Vec3 t = axis - n * math::dot(n, axis);
  const double len = math::length(t);
  return len > 0 ? t * (1.0 / len) : math::Vec3{1, 0, 0};
}

double cornerAngle(const math::Vec3& a, const math::Vec3& b) {
  const double la = math::length(a), lb = math::length(b);
  if (!(la > 0) || !(lb > 0)) return 0;
  return std::acos(std::fmax(-1.0, std::fmin(1.0, math::dot(a, b) / (la * lb))));
}

}  // namespace

void generateTangents(Mesh& mesh) {
  if (mesh.points) return;
  const std::vector<uint32_t> group = groupsOf(mesh);
  size_t groupCount = 0;
  for (uint32_t g : group) groupCount = std::max<size_t>(groupCount, size_t(g) + 1);
  std::vector<math::Vec3> alongU(groupCount, math::Vec3{0, 0, 0}), alongV(groupCount, math::Vec3{0, 0, 0});
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const uint32_t c[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
    const Vertex* v[3] = {&mesh.vertices.at(c[0]), &mesh.vertices.at(c[1]), &mesh.vertices.at(c[2])};
    const math::Vec3 p[3] = {vec3(v[0]->position), vec3(v[1]->position), vec3(v[2]->position)};
    const math::Vec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
    const double du1 = double(v[1]->uv[0]) - v[0]->uv[0], dv1 = double(v[1]->uv[1]) - v[0]->uv[1];
    const double du2 = double(v[2]->uv[0]) - v[0]->uv[0], dv2 = double(v[2]->uv[1]) - v[0]->uv[1];
    const double area = du1 * dv2 - du2 * dv1;
    if (!(std::abs(area) > 0) || !std::isfinite(area)) continue;
    // Solving e1 = du1 dP/du + dv1 dP/dv and e2 = du2 dP/du + dv2 dP/dv.
    math::Vec3 dPdu = (e1 * dv2 - e2 * dv1) * (1.0 / area), dPdv = (e2 * du1 - e1 * du2) * (1.0 / area);
    const double lu = math::length(dPdu), lv = math::length(dPdv);
    if (!(lu > 0) || !(lv > 0) || !std::isfinite(lu) || !std::isfinite(lv)) continue;
    dPdu = dPdu * (1.0 / lu);
    dPdv = dPdv * (1.0 / lv);
    for (int k = 0; k < 3; ++k) {
      const double w = cornerAngle(p[(k + 1) % 3] - p[k], p[(k + 2) % 3] - p[k]);
      alongU[group[c[k]]] = alongU[group[c[k]]] + dPdu * w;
      alongV[group[c[k]]] = alongV[group[c[k]]] + dPdv * w;
    }
  }
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    Vertex& v = mesh.vertices[i];
    math::Vec3 n = vec3(v.normal);
    const double ln = math::length(n);
    n = ln > 0 ? n * (1.0 / ln) : math::Vec3{0, 0, 1};
    const math::Vec3 u = alongU[group[i]];
    math::Vec3 t = u - n * math::dot(n, u);
    const double lt = math::length(t);
    double w = 1;
    if (lt > 1e-12 && std::isfinite(lt)) {
      t = t * (1.0 / lt);
      // The texture's up is -dP/dv.
      if (math::dot(math::cross(n, t), alongV[group[i]]) > 0) w = -1;
    } else {
      t = perpendicular(n);
    }
    for (int a = 0; a < 3; ++a) v.tangent[a] = float(t[a]);
    v.tangent[3] = float(w);
  }
}

}  // namespace fenyx
