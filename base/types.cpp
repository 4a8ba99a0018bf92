#include "base/types.h"

#include <algorithm>
#include <array>

namespace fenyx {

namespace {

struct TypeRow {
  Type type;
  std::string_view name;
  Scalar scalar;
  int width;
};

constexpr std::array kTypes = {
    TypeRow{Type::Float, "float", Scalar::Float, 1},
    TypeRow{Type::Float2, "float2", Scalar::Float, 2},
    TypeRow{Type::Float3, "float3", Scalar::Float, 3},
    TypeRow{Type::Float4, "float4", Scalar::Float, 4},
    TypeRow{Type::Float4x4, "float4x4", Scalar::None, 0},
    TypeRow{Type::Uint, "uint", Scalar::Uint, 1},
    TypeRow{Type::Texture2D, "texture2d", Scalar::None, 0},
    TypeRow{Type::Surface, "surface", Scalar::None, 0},
    TypeRow{Type::Bool, "bool", Scalar::Bool, 1},
    TypeRow{Type::Int, "int", Scalar::Int, 1},
    TypeRow{Type::Int2, "int2", Scalar::Int, 2},
    TypeRow{Type::Int3, "int3", Scalar::Int, 3},
    TypeRow{Type::Int4, "int4", Scalar::Int, 4},
    TypeRow{Type::Uint2, "uint2", Scalar::Uint, 2},
    TypeRow{Type::Uint3, "uint3", Scalar::Uint, 3},
    TypeRow{Type::Uint4, "uint4", Scalar::Uint, 4},
    TypeRow{Type::Bool2, "bool2", Scalar::Bool, 2},
    TypeRow{Type::Bool3, "bool3", Scalar::Bool, 3},
    TypeRow{Type::Bool4, "bool4", Scalar::Bool, 4},
    TypeRow{Type::Float3x3, "float3x3", Scalar::None, 0},
};

constexpr bool inTypeOrder() {
  for (size_t i = 0; i < kTypes.size(); ++i)
    if (kTypes[i].type != Type(i)) return false;
  return true;
}
static_assert(inTypeOrder(), "kTypes follows the order of enum Type");

const TypeRow* row(Type t) {
  const size_t i = size_t(t);
  return i < kTypes.size() ? &kTypes[i] : nullptr;
}

}  // namespace

Scalar scalarOf(Type t) {
  const TypeRow* r = row(t);
  return r ? r->scalar : Scalar::None;
}

int widthOf(Type t) {
  const TypeRow* r = row(t);
  return r ? r->width : 0;
}

Type vectorType(Scalar s, int n) {
  n = std::clamp(n, 1, 4);
  for (const TypeRow& r : kTypes)
    if (r.scalar == s && r.width == n) return r.type;
  return Type::Float;
}

std::string_view typeName(Type t) {
  const TypeRow* r = row(t);
  return r ? r->name : "?";
}

std::string_view scalarName(Scalar s) {
  switch (s) {
    case Scalar::Float:
      return "float";
    case Scalar::Int:
      return "int";
    case Scalar::Uint:
      return "uint";
    case Scalar::Bool:
      return "bool";
    case Scalar::None:
      break;
  }
  return "?";
}

std::optional<Type> parseTypeName(std::string_view name) {
  for (const TypeRow& r : kTypes)
    if (r.name == name) return r.type;
  return std::nullopt;
}

std::optional<Type> parseMemberTypeName(std::string_view name) {
  for (const TypeRow& r : kTypes)
    if (r.name == name && (r.width > 0 || isMatrix(r.type))) return r.type;
  return std::nullopt;
}

}  // namespace fenyx
