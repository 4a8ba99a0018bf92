// A "world" member: a row-major matrix or translate / rotate_deg / scale (M = T * Rz * Ry * Rx * S).
#include <cmath>

#include "scene/scene_sections.h"
#include "scene/transform.h"

namespace fenyx::sceneio {
namespace {

using json::Json;

// Scale factors (the lengths of the 3x3 part's columns: how far a unit step along a model axis goes
// in the world) from 1e-6 to 1e6, and translations up to 1e6: beyond them float precision is lost
// (a world scale of 1e9 drew the CPU and GPU images 255/255 apart). A relative slack of 1e-9 keeps
// a scale written as exactly 1e-6 or 1e6 inside whatever the rotation's rounding does to it.
constexpr double kMinScale = 1e-6, kMaxScale = 1e6, kMaxTranslation = 1e6;

bool withinPrecisionRange(const math::Mat4& m, const std::string& pointer, json::Reporter& r) {
  for (int c = 0; c < 3; ++c) {
    const double s = math::length({m.at(0, c), m.at(1, c), m.at(2, c)});
    if (!(s >= kMinScale * (1 - 1e-9) && s <= kMaxScale * (1 + 1e-9))) {
      r.error(pointer, "the transform scales model axis " + std::string(1, char('x' + c)) + " by " +
                           json::formatNumber(s) + "; scale factors must be from 1e-6 to 1e6");
      return false;
    }
  }
  for (int row = 0; row < 3; ++row)
    if (!(std::abs(m.at(row, 3)) <= kMaxTranslation)) {
      r.error(pointer, "the transform translates by " + json::formatNumber(m.at(row, 3)) +
                           "; translations must be at most 1e6 in magnitude");
      return false;
    }
  return true;
}

// |det| against the product of the row lengths (Hadamard's bound): 1 for orthogonal rows, 0 for
// dependent ones, and independent of scale, so a tiny but honest scale is not called singular.
bool invertible3(const math::Mat4& m) {
  double rows = 1.0;
  for (int i = 0; i < 3; ++i) rows *= math::length({m.at(i, 0), m.at(i, 1), m.at(i, 2)});
  const double ratio = std::abs(math::determinant3(m)) / rows;
  return rows > 0 && std::isfinite(ratio) && ratio >= 1e-12;
}

std::optional<math::Mat4> readMatrix(const Json& v, const std::string& pointer, json::Reporter& r) {
  auto xs = json::readNumbers(v, pointer, 16, r);
  if (!xs) return std::nullopt;
  math::Mat4 m;
  for (size_t i = 0; i < 16; ++i) m.m[i] = (*xs)[i];
  // A projective bottom row would make world positions need a divide that no stage does.
  if (m.at(3, 0) != 0 || m.at(3, 1) != 0 || m.at(3, 2) != 0 || m.at(3, 3) != 1) {
    r.error(pointer, "the last row must be [0, 0, 0, 1] (an affine transform)");
    return std::nullopt;
  }
  if (!invertible3(m)) {
    r.error(pointer, "the matrix is singular, so normals are undefined");
    return std::nullopt;
  }
  return m;
}

std::optional<math::Mat4> readTrs(const Json& v, const std::string& pointer, json::Reporter& r) {
  auto t = json::optionalMember(v, pointer, "translate", math::Vec3{0, 0, 0}, json::readVec3, r);
  auto rot = json::optionalMember(v, pointer, "rotate_deg", math::Vec3{0, 0, 0}, json::readVec3, r);
  auto s = json::optionalMember(v, pointer, "scale", math::Vec3{1, 1, 1}, json::readVec3, r);
  if (!t || !rot || !s) return std::nullopt;
  bool ok = true;
  for (size_t i = 0; i < 3; ++i)
    if ((*s)[i] == 0) {
      r.error(jsonPointerAppend(pointer + "/scale", i),
              "scale must not be zero (normals would be undefined)");
      ok = false;
    }
  for (size_t i = 0; i < 3 && ok; ++i) {
    if (!(std::abs((*s)[i]) >= kMinScale && std::abs((*s)[i]) <= kMaxScale)) {
      r.error(jsonPointerAppend(pointer + "/scale", i),
              "scale must be from 1e-6 to 1e6 in magnitude, got " + json::formatNumber((*s)[i]));
      ok = false;
    }
    if (!(std::abs((*t)[i]) <= kMaxTranslation)) {
      r.error(jsonPointerAppend(pointer + "/translate", i),
              "translate must be at most 1e6 in magnitude, got " + json::formatNumber((*t)[i]));
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  const math::Mat4 m = trsMatrix(*t, *rot, *s);
  if (!invertible3(m)) {
    r.error(pointer + "/scale", "the transform is singular, so normals are undefined");
    return std::nullopt;
  }
  return m;
}

}  // namespace

std::optional<World> readWorld(const Json& v, const std::string& pointer, json::Reporter& r) {
  if (!json::checkObject(v, pointer, {"matrix", "translate", "rotate_deg", "scale"}, r)) return std::nullopt;
  std::optional<math::Mat4> m;
  if (const Json* matrix = json::member(v, "matrix")) {
    const bool mixed =
        json::member(v, "translate") || json::member(v, "rotate_deg") || json::member(v, "scale");
    m = readMatrix(*matrix, pointer + "/matrix", r);
    if (mixed) {
      r.error(pointer, "'matrix' cannot be combined with translate, rotate_deg or scale");
      return std::nullopt;
    }
  } else {
    m = readTrs(v, pointer, r);
  }
  if (!m) return std::nullopt;
  if (json::member(v, "matrix") && !withinPrecisionRange(*m, pointer + "/matrix", r)) return std::nullopt;
  return World{*m, math::normalMatrix(*m)};
}

}  // namespace fenyx::sceneio
