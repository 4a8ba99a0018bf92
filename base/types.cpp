#include "base/types.h"

#include <initializer_list>

namespace fenyx {

std::string_view typeName(Type t) {
  switch (t) {
    case Type::Float:
      return "float";
    case Type::Float2:
      return "float2";
    case Type::Float3:
      return "float3";
    case Type::Float4:
      return "float4";
    case Type::Float4x4:
      return "float4x4";
    case Type::Uint:
      return "uint";
    case Type::Texture2D:
      return "texture2d";
    case Type::Surface:
      return "surface";
    case Type::Bool:
      return "bool";
    case Type::Float3x3:
      return "float3x3";
  }
  return "?";
}

namespace {

std::optional<Type> parseOneOf(std::string_view name, std::initializer_list<Type> types) {
  for (Type t : types)
    if (typeName(t) == name) return t;
  return std::nullopt;
}

}  // namespace

std::optional<Type> parseTypeName(std::string_view name) {
  return parseOneOf(name, {Type::Float, Type::Float2, Type::Float3, Type::Float4, Type::Float3x3,
                           Type::Float4x4, Type::Texture2D, Type::Surface});
}

std::optional<Type> parseMemberTypeName(std::string_view name) {
  return parseOneOf(name, {Type::Float, Type::Float2, Type::Float3, Type::Float4, Type::Float3x3,
                           Type::Float4x4, Type::Uint});
}

}  // namespace fenyx
