// fenyx's one value type: the types of a material graph (formats-v1 section 1, and docs/formats.md
// "Integer and boolean types" and "Matrices and spaces"): float, int, uint and bool scalars and 2-4
// vectors, the matrices float3x3 and float4x4, texture2d and surface. The public API and the
// generated embedding headers have types of their own; they convert at that boundary.
#pragma once

#include <optional>
#include <string_view>

namespace fenyx {

// Uint and Bool keep their places from before the integer types (the public ValueType mirrors the
// first six); the other types are appended.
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
  Float3x3,
};

// The most values one graph value holds: a float4x4's 16.
constexpr int kMaxValueComponents = 16;

// The element of a scalar or vector type.
enum class Scalar { Float, Int, Uint, Bool, None };

Scalar scalarOf(Type t);
// Number of components of a scalar or vector type of any element (1..4), 0 otherwise (matrices
// included).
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

inline bool isMatrix(Type t) {
  return t == Type::Float3x3 || t == Type::Float4x4;
}

// The rows (= columns) of a matrix type: 3 or 4; 0 for any other type.
inline int matrixSize(Type t) {
  return t == Type::Float3x3 ? 3 : t == Type::Float4x4 ? 4 : 0;
}

// The square matrix type of size n (3 or 4).
inline Type matrixType(int n) {
  return n == 3 ? Type::Float3x3 : Type::Float4x4;
}

// The values a graph value of type t holds: 1..4 for scalars and vectors, 9 and 16 for matrices.
inline int valueComponents(Type t) {
  const int n = matrixSize(t);
  return n ? n * n : widthOf(t);
}

// The 32-bit values one element of a uniform block member takes: 1..4, 9 for Float3x3, 16 for
// Float4x4; 0 for a type no block holds.
inline int memberComponents(Type t) {
  return valueComponents(t);
}

// The bytes one element of a uniform block member takes: a matrix is 3 or 4 rows (or columns) of
// 16 bytes each (std140 and HLSL registers alike), so a float3x3 takes 48; the rest 4 per value.
inline int memberBytes(Type t) {
  const int n = matrixSize(t);
  return n ? 16 * n : 4 * memberComponents(t);
}

// "float", "int3", "bool2", "float3x3", "texture2d"...: the names documents use.
std::string_view typeName(Type t);
std::string_view scalarName(Scalar s);
// A type a graph may name (float/int/uint/bool scalars and vectors, float3x3, float4x4, texture2d,
// surface); nullopt for any other name.
std::optional<Type> parseTypeName(std::string_view name);
// A type a uniform block member may have (float/int/uint/bool scalars and vectors, float3x3,
// float4x4); nullopt otherwise.
std::optional<Type> parseMemberTypeName(std::string_view name);

}  // namespace fenyx
