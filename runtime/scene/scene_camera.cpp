// "/camera": eye, target, up, exactly one of orthographic / perspective, near, far.
#include <cmath>

#include "scene/scene_sections.h"

namespace fenyx::sceneio {

// linalg.h's operators are in fenyx::math, which argument-dependent lookup on std::array misses.
using math::operator+;
using math::operator-;
using math::operator*;
namespace {

using json::Json;

// Ranges that keep float precision meaningful on every path (docs/formats.md): beyond them the CPU
// reference and the GPU paths, which round differently, drew images up to 255/255 apart.
constexpr double kMinFovYDeg = 0.01, kMaxFovYDeg = 179;
constexpr double kMinHalfHeight = 1e-6, kMaxHalfHeight = 1e6;
constexpr double kMinNear = kMinCameraNear, kMaxFarOverNear = 1e6;

// The projection block, {"half_height": h} or {"fov_y_deg": f}; absent members keep Camera's
// defaults (1 and 60 degrees), an extension of the spec.
void readProjection(const Json& v, Camera& cam, json::Reporter& r) {
  if (cam.perspective) {
    const std::string p = "/camera/perspective";
    if (!json::checkObject(v, p, {"fov_y_deg"}, r)) return;
    auto fov = json::optionalMember(v, p, "fov_y_deg", cam.fovYDeg, json::readNumber, r);
    if (fov && !(*fov >= kMinFovYDeg && *fov <= kMaxFovYDeg))
      r.error(p + "/fov_y_deg",
              "fov_y_deg must be from 0.01 to 179 degrees, got " + json::formatNumber(*fov));
    cam.fovYDeg = fov.value_or(cam.fovYDeg);
  } else {
    const std::string p = "/camera/orthographic";
    if (!json::checkObject(v, p, {"half_height"}, r)) return;
    auto h = json::optionalMember(v, p, "half_height", cam.halfHeight, json::readNumber, r);
    if (h && !(*h >= kMinHalfHeight && *h <= kMaxHalfHeight))
      r.error(p + "/half_height", "half_height must be from 1e-6 to 1e6, got " + json::formatNumber(*h));
    cam.halfHeight = h.value_or(cam.halfHeight);
  }
}

}  // namespace

std::optional<Camera> readCamera(const Json& v, json::Reporter& r) {
  const std::string p = "/camera";
  if (!json::checkObject(v, p, {"eye", "target", "up", "orthographic", "perspective", "near", "far"}, r))
    return std::nullopt;
  const size_t errorsBefore = r.errorCount();
  Camera cam;
  auto eye = json::requiredMember(v, p, "eye", json::readVec3, r);
  auto target = json::optionalMember(v, p, "target", cam.target, json::readVec3, r);
  auto up = json::optionalMember(v, p, "up", cam.up, json::readVec3, r);
  auto nearPlane = json::optionalMember(v, p, "near", cam.nearPlane, json::readNumber, r);
  auto farPlane = json::optionalMember(v, p, "far", cam.farPlane, json::readNumber, r);

  const Json* ortho = json::member(v, "orthographic");
  const Json* persp = json::member(v, "perspective");
  if (ortho && persp) {
    r.error(p, "'orthographic' and 'perspective' cannot both be given");
  } else if (!ortho && !persp) {
    r.errorAtEnd(p, "missing 'orthographic' or 'perspective' (exactly one is required)");
  } else {
    cam.perspective = persp != nullptr;
    readProjection(persp ? *persp : *ortho, cam, r);
  }

  // Cross-field checks, each only when the fields it compares are themselves valid.
  const bool nearValid = nearPlane && *nearPlane > 0;
  if (nearPlane && !nearValid)
    r.error(p + "/near", "near must be positive, got " + json::formatNumber(*nearPlane));
  if (nearValid && *nearPlane < kMinNear)
    r.error(p + "/near", "near must be at least 1e-6, got " + json::formatNumber(*nearPlane));
  if (nearValid && farPlane && !(*farPlane > *nearPlane))
    r.error(p + "/far", "far must be greater than near (" + json::formatNumber(*nearPlane) + "), got " +
                            json::formatNumber(*farPlane));
  else if (nearValid && farPlane && *farPlane / *nearPlane > kMaxFarOverNear * (1 + 1e-9))
    r.error(p + "/far", "far must be at most 1e6 times near (" + json::formatNumber(*nearPlane) + "), got " +
                            json::formatNumber(*farPlane) +
                            ": the depth buffer's float precision would be lost");
  const bool upValid = up && math::length(*up) >= 1e-9;
  if (up && !upValid) r.error(p + "/up", "up must not be zero");
  if (eye && target) {
    const math::Vec3 forward = *target - *eye;
    if (math::length(forward) < 1e-9)
      r.error(p + "/eye", "eye must differ from target");
    else if (upValid && math::length(math::cross(math::normalize(forward), math::normalize(*up))) < 1e-6)
      r.error(p + "/up", "up must not be parallel to the view direction (target - eye)");
  }
  if (r.errorCount() != errorsBefore) return std::nullopt;
  cam.eye = *eye;
  cam.target = *target;
  cam.up = *up;
  cam.nearPlane = *nearPlane;
  cam.farPlane = *farPlane;
  return cam;
}

}  // namespace fenyx::sceneio
