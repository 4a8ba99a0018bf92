// fenyx's one value type: the types of a material graph (formats-v1 section 1, and the matrices
// float3x3 and float4x4 of docs/formats.md, "Matrices and spaces"), plus Bool, which only the
// stdlib's internal comparison ops produce, and Uint, which only the fixed blocks of a binding
// layout hold (light type codes). The public API and the generated
// embedding headers have types of their own; they convert at that boundary.
#pragma once

#include <optional>
#include <string_view>

namespace fenyx {

// New types are appended: the public ValueType and the embedding headers mirror the numbering.
enum class Type { Float, Float2, Float3, Float4, Float4x4, Uint, Texture2D, Surface, Bool, Float3x3 };

// The most values one graph value holds: a float4x4's 16.
constexpr int kMaxValueComponents = 16;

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

// The values a graph value of type t holds: 1..4 for vectors, 9 and 16 for matrices.
inline int valueComponents(Type t) {
  const int n = matrixSize(t);
  return n ? n * n : componentCount(t);
}

// The 32-bit values one element of a uniform block member takes: 1..4, 9 for Float3x3, 16 for
// Float4x4, 1 for Uint; 0 for a type no block holds.
inline int memberComponents(Type t) {
  return t == Type::Uint ? 1 : valueComponents(t);
}

// The bytes one element of a uniform block member takes: a matrix is 3 or 4 rows (or columns) of
// 16 bytes each (std140 and HLSL registers alike), so a float3x3 takes 48; the rest 4 per value.
inline int memberBytes(Type t) {
  const int n = matrixSize(t);
  return n ? 16 * n : 4 * memberComponents(t);
}

// "float", "float4x4", "texture2d"...: the names documents use.
std::string_view typeName(Type t);
// A type a graph may name (float..float4, float3x3, float4x4, texture2d, surface); nullopt otherwise.
std::optional<Type> parseTypeName(std::string_view name);
// A type a uniform block member may have (float..float4, float3x3, float4x4, uint); nullopt otherwise.
std::optional<Type> parseMemberTypeName(std::string_view name);

}  // namespace fenyx
