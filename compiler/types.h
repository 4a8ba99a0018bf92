// The value types of a material graph (formats-v1 section 1), plus Bool, which only the stdlib's
// internal comparison ops produce.
#pragma once

#include <optional>
#include <string_view>

namespace fenyx {

enum class Type { Float, Float2, Float3, Float4, Texture2D, Surface, Bool };

// Number of float components of a numeric type (Float..Float4), 0 otherwise.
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

std::string_view typeName(Type t);
std::optional<Type> parseTypeName(std::string_view name);

}  // namespace fenyx
