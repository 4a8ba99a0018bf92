// fenyx's one value type: the types of a material graph (formats-v1 section 1, and docs/formats.md
// "Integer and boolean types"): float, int, uint and bool scalars and 2-4 vectors, texture2d and
// surface, plus Float4x4, which only the fixed blocks of a binding layout hold (matrices). The
// public API and the generated embedding headers have types of their own; they convert at that
// boundary.
#pragma once

#include <optional>
#include <string_view>

namespace fenyx {

// Uint and Bool keep their places from before the integer types (the public ValueType mirrors the
// first six); the other integer and boolean vectors follow.
enum class Type {
  Float,
  Float2,
  Float3,
  Float4,
  Float4x4,
  Uint,
  Texture2D,
  Surface,
  Bool,
  Int,
  Int2,
  Int3,
  Int4,
  Uint2,
  Uint3,
  Uint4,
  Bool2,
  Bool3,
  Bool4,
};

// The element of a scalar or vector type.
enum class Scalar { Float, Int, Uint, Bool, None };

Scalar scalarOf(Type t);
// Number of components of a scalar or vector type of any element (1..4), 0 otherwise.
int widthOf(Type t);
// The scalar or vector of `s` with n components (1..4, clamped); Float for Scalar::None.
Type vectorType(Scalar s, int n);

// Number of components of a float scalar or vector (Float..Float4), 0 otherwise.
inline int componentCount(Type t) {
  return scalarOf(t) == Scalar::Float ? widthOf(t) : 0;
}

// A float scalar or vector: what arithmetic on colours and positions works on.
inline bool isNumeric(Type t) {
  return componentCount(t) > 0;
}

// An int or uint scalar or vector.
inline bool isInteger(Type t) {
  return scalarOf(t) == Scalar::Int || scalarOf(t) == Scalar::Uint;
}

// A scalar or vector of any element: a value a component-wise op, a parameter or a constant holds.
inline bool isValue(Type t) {
  return widthOf(t) > 0;
}

// The float scalar or vector with n components (1..4).
inline Type numericType(int n) {
  return vectorType(Scalar::Float, n);
}

// The 32-bit values one element of a uniform block member takes: 1..4, 16 for Float4x4.
inline int memberComponents(Type t) {
  return t == Type::Float4x4 ? 16 : widthOf(t);
}

// "float", "int3", "bool2", "texture2d"...: the names documents use.
std::string_view typeName(Type t);
std::string_view scalarName(Scalar s);
// A type a graph may name (float/int/uint/bool scalars and vectors, texture2d, surface); nullopt for
// any other name.
std::optional<Type> parseTypeName(std::string_view name);
// A type a uniform block member may have (float/int/uint/bool scalars and vectors, float4x4);
// nullopt otherwise.
std::optional<Type> parseMemberTypeName(std::string_view name);

}  // namespace fenyx
