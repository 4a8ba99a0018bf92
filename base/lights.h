// The light types and light counts, in one place for the compiler, the scene loader, the renderers
// and the CLI (the public API, include/fenyx/compiler.h, mirrors them and checks that it does).
#pragma once

#include <cstdint>

namespace fenyx {

// Each type's value is the code that the light_field op `type` reads in generated code and in the
// IR (static lights are unrolled with it as a constant).
enum class LightType : uint8_t { Directional = 0, Point = 1, Spot = 2 };

inline constexpr int lightTypeCode(LightType t) {
  return int(t);
}

// "directional", "point", "spot": the names scenes and layouts use.
inline constexpr const char* lightTypeName(LightType t) {
  return t == LightType::Directional ? "directional" : t == LightType::Point ? "point" : "spot";
}
inline constexpr LightType kLightTypes[] = {LightType::Directional, LightType::Point, LightType::Spot};

// The size of the dynamic light array when none is asked for, and the most lights a scene, a
// dynamic array or a static list may have.
inline constexpr uint32_t kDefaultMaxLights = 8;
inline constexpr uint32_t kMaxLights = 64;

}  // namespace fenyx
