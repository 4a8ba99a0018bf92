// fenyx's one value type: the types of a material graph (formats-v1 section 1), plus Bool, which
// only the stdlib's internal comparison ops produce, and Float4x4 and Uint, which only the fixed
// blocks of a binding layout hold (matrices, light type codes). The public API and the generated
// embedding headers have types of their own; they convert at that boundary.
#pragma once

#include <optional>
#include <string_view>

namespace fenyx {

enum class Type { Float, Float2, Float3, Float4, Float4x4, Uint, Texture2D, Surface, Bool };

// Number of float components of a graph's numeric type (Float..Float4), 0 otherwise.
inline int componentCount(Type t) {
  switch (t) {
    case Type::Float:
      return 1;
    case Type::Float2:
      return 2;
    case Type::Float3:
      return 3;
    case Type::Float4:
      return 4;
    default:
      return 0;
  }
}

inline bool isNumeric(Type t) {
  return componentCount(t) > 0;
}

// The numeric type with n components (1..4).
inline Type numericType(int n) {
  static constexpr Type kTypes[] = {Type::Float, Type::Float, Type::Float2, Type::Float3, Type::Float4};
  return kTypes[n < 1 ? 1 : (n > 4 ? 4 : n)];
}

// The 32-bit values one element of a uniform block member takes: 1..4, 16 for Float4x4, 1 for Uint;
// 0 for a type no block holds.
inline int memberComponents(Type t) {
  return t == Type::Float4x4 ? 16 : t == Type::Uint ? 1 : componentCount(t);
}

// "float", "float4x4", "texture2d"...: the names documents use.
std::string_view typeName(Type t);
// A type a graph may name (float..float4, texture2d, surface); nullopt for any other name.
std::optional<Type> parseTypeName(std::string_view name);
// A type a uniform block member may have (float..float4, float4x4, uint); nullopt otherwise.
std::optional<Type> parseMemberTypeName(std::string_view name);

}  // namespace fenyx
