// "/lights": an array of directional, point and spot lights.
#include <cmath>

#include "scene/scene_sections.h"

namespace fenyx::sceneio {
namespace {

using json::Json;

struct TypeInfo {
  const char* name;
  LightType type;
  const char* what;  // for "unknown key ... for a point light"
  std::initializer_list<std::string_view> keys;
};

// Every light accepts every light key: a light template shared across types ("direction" left on a
// point light) is common, and the keys a type does not use are ignored (runtime/scene/README.md).
// Keys no light has are still errors, so typos are caught.
#define FENYX_LIGHT_KEYS \
  { "type", "position", "direction", "cos_inner", "cos_outer", "diffuse", "specular", "attenuation" }
const TypeInfo kTypes[] = {
    {"directional", LightType::Directional, "a directional light", FENYX_LIGHT_KEYS},
    {"point", LightType::Point, "a point light", FENYX_LIGHT_KEYS},
    {"spot", LightType::Spot, "a spot light", FENYX_LIGHT_KEYS},
};
#undef FENYX_LIGHT_KEYS

std::optional<math::Vec3> readDirection(const Json& v, const std::string& pointer, json::Reporter& r) {
  auto d = json::readVec3(v, pointer, r);
  if (d && math::length(*d) < 1e-9) {
    r.error(pointer, "direction must not be zero");
    return std::nullopt;
  }
  if (d) d = math::normalize(*d);
  return d;
}

std::optional<math::Vec3> readAttenuation(const Json& v, const std::string& pointer, json::Reporter& r) {
  auto a = json::readVec3(v, pointer, r);
  if (!a) return std::nullopt;
  bool ok = true;
  for (size_t i = 0; i < 3; ++i)
    if ((*a)[i] < 0) {
      r.error(jsonPointerAppend(pointer, i),
              "attenuation must not be negative, got " + json::formatNumber((*a)[i]));
      ok = false;
    }
  if (ok && (*a)[0] == 0 && (*a)[1] == 0 && (*a)[2] == 0) {
    r.error(pointer, "attenuation must not be all zero (the light would be infinitely bright)");
    ok = false;
  }
  if (!ok) return std::nullopt;
  return a;
}

std::optional<double> readCosine(const Json& v, const std::string& pointer, json::Reporter& r) {
  auto c = json::readNumber(v, pointer, r);
  if (c && !(*c >= -1 && *c <= 1)) {
    const std::string name = pointer.substr(pointer.rfind('/') + 1);
    r.error(pointer, name + " must be between -1 and 1, got " + json::formatNumber(*c));
    return std::nullopt;
  }
  return c;
}

std::optional<Light> readLight(const Json& v, const std::string& p, json::Reporter& r) {
  if (!v.isObject()) {
    r.error(p, "expected a light object, got " + std::string(jsonKindName(v.kind)));
    return std::nullopt;
  }
  auto typeName = json::requiredMember(v, p, "type", json::readString, r);
  if (!typeName) return std::nullopt;
  const TypeInfo* info = nullptr;
  for (const TypeInfo& t : kTypes)
    if (*typeName == t.name) info = &t;
  if (!info) {
    r.error(p + "/type",
            "unknown light type " + json::quote(*typeName) + " (expected directional, point or spot)");
    return std::nullopt;
  }
  const size_t errorsBefore = r.errorCount();
  json::checkObject(v, p, info->keys, r, info->what);

  Light light;
  light.type = info->type;
  light.pointer = p;
  auto diffuse = json::optionalMember(v, p, "diffuse", light.diffuse, json::readColor, r);
  auto specular = json::optionalMember(v, p, "specular", light.specular, json::readColor, r);
  if (diffuse) light.diffuse = *diffuse;
  if (specular) light.specular = *specular;
  if (light.type != LightType::Point) {
    if (auto d = json::requiredMember(v, p, "direction", readDirection, r)) light.direction = *d;
  }
  if (light.type != LightType::Directional) {
    if (auto pos = json::requiredMember(v, p, "position", json::readVec3, r)) light.position = *pos;
    auto att = json::optionalMember(v, p, "attenuation", light.attenuation, readAttenuation, r);
    if (att) light.attenuation = *att;
  }
  if (light.type == LightType::Spot) {
    auto inner = json::requiredMember(v, p, "cos_inner", readCosine, r);
    auto outer = json::requiredMember(v, p, "cos_outer", readCosine, r);
    // smoothstep(cos_outer, cos_inner, x) needs a non-empty edge interval.
    if (inner && outer && !(*outer < *inner))
      r.error(p + "/cos_outer", "cos_outer (" + json::formatNumber(*outer) +
                                    ") must be less than cos_inner (" + json::formatNumber(*inner) + ")");
    if (inner) light.cosInner = *inner;
    if (outer) light.cosOuter = *outer;
  }
  if (r.errorCount() != errorsBefore) return std::nullopt;
  return light;
}

}  // namespace

std::optional<std::vector<Light>> readLights(const Json& v, uint32_t maxLights, json::Reporter& r) {
  if (!v.isArray()) {
    r.error("/lights", "expected an array of lights, got " + std::string(jsonKindName(v.kind)));
    return std::nullopt;
  }
  const size_t errorsBefore = r.errorCount();
  if (v.items.size() > maxLights)
    r.error("/lights", "too many lights: " + std::to_string(v.items.size()) + " (the limit is " +
                           std::to_string(maxLights) + ")");
  std::vector<Light> lights;
  for (size_t i = 0; i < v.items.size(); ++i)
    if (auto light = readLight(v.items[i], jsonPointerAppend("/lights", i), r))
      lights.push_back(std::move(*light));
  if (r.errorCount() != errorsBefore) return std::nullopt;
  return lights;
}

}  // namespace fenyx::sceneio
