#include "types.h"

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
    case Type::Texture2D:
      return "texture2d";
    case Type::Surface:
      return "surface";
    case Type::Bool:
      return "bool";
  }
  return "?";
}

std::optional<Type> parseTypeName(std::string_view name) {
  for (Type t : {Type::Float, Type::Float2, Type::Float3, Type::Float4, Type::Texture2D, Type::Surface})
    if (typeName(t) == name) return t;
  return std::nullopt;
}

}  // namespace fenyx
