// What GLSL 440 and HLSL spell differently, behind one interface (MaterialX's Syntax classes, Tint's
// per-backend printers): type names, literals and builtins, resource and varying declarations,
// entry point signatures. The stage templates and the expression printer ask the dialect and never
// branch on the language. Where the languages differ in structure, not just in spelling (HLSL
// passes varyings in structs and returns them, GLSL declares globals and writes builtins), the
// method names the job and each dialect writes its own lines.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "backend/decide_layout.h"
#include "backend/printer.h"
#include "base/types.h"
#include "ir/op_table.h"
#include "varyings.h"
#include "writer.h"

namespace fenyx {

// The entry points whose signatures differ between the languages.
enum class EntryPoint { Vertex, Fragment, Geometry, Sprite, TessEvaluation, Compute };

class Dialect {
 public:
  virtual ~Dialect() = default;
  static const Dialect& of(Language language);

  // --- Spellings ---
  virtual std::string vector(int components) const = 0;  // vec3, float3
  virtual std::string matrix4() const = 0;               // mat4, float4x4
  virtual std::string matrix3() const = 0;               // mat3, float3x3
  virtual std::string intVector2() const = 0;            // ivec2, int2
  // A scalar or vector of any element: int, ivec3, uint3, bool2.
  virtual std::string vectorName(Scalar s, int components) const = 0;
  virtual std::string intVector2Zero() const = 0;
  std::string typeName(Type t) const;
  // A vector constant; `same`: all its components are the same value (GLSL has a short form).
  virtual std::string vectorConstant(Type t, const std::vector<std::string>& components, bool same) const = 0;
  std::string zero(Type t) const;
  // A float from its IEEE bits (`bits` is a uint literal): there is no infinity or NaN literal.
  virtual std::string floatFromBits(const std::string& bits) const = 0;
  // `{a, b, c}` as an initializer of an array of `element`.
  virtual std::string arrayOf(const std::string& element, const std::vector<std::string>& items) const = 0;
  virtual const ir::Spelling& spelling(const ir::OpInfo& info) const = 0;
  virtual std::string splat(Type t, const std::string& x) const = 0;
  virtual std::string saturate(const std::string& x) const = 0;
  virtual std::string lerp() const = 0;  // the function's name
  virtual std::string normalize(const std::string& x, int components) const = 0;
  virtual std::string reflect(const std::string& i, const std::string& n, int components) const = 0;
  // a < b and the other comparisons (`infix` is the operator), componentwise: a bool as wide as
  // the operands (GLSL compares vectors with lessThan and its kin).
  virtual std::string compare(const char* infix, const std::string& a, const std::string& b,
                              int components) const = 0;
  // a and b, a or b (`infix` "&&" or "||") of bools or bool vectors, componentwise.
  virtual std::string logical(const char* infix, const std::string& a, const std::string& b,
                              int components) const = 0;
  virtual std::string logicalNot(const std::string& a, int components) const = 0;
  // a where condition, else b, per component of a bool vector condition; `t` is a's type.
  virtual std::string selectEach(const std::string& condition, const std::string& a, const std::string& b,
                                 Type t) const = 0;
  // The bits of a (of element `from`) read as `to` (as_float, as_int, as_uint).
  virtual std::string bitcast(Scalar from, Type to, const std::string& a) const = 0;
  // matrix * vector; `primary`: the result is followed by a swizzle, so it needs to be one term.
  virtual std::string transform(const std::string& matrix, const std::string& vector, bool primary) const = 0;
  // The matrices of docs/formats.md, "Matrices and spaces": the same matrix in both languages
  // (HLSL's constructor takes rows, GLSL's columns). A matrix of its columns, and column i of one.
  virtual std::string matrixFromColumns(Type matrix, const std::vector<std::string>& columns) const = 0;
  virtual std::string matrixColumn(const std::string& matrix, int column) const = 0;
  // Whether the language has inverse() (HLSL does not: backend/matrix_helpers.cpp writes one).
  virtual bool hasInverse() const = 0;
  // Fragment-stage builtins: the pixel centre (float2) and 1.0 / 0.0 for a front / back face.
  virtual std::string fragCoord() const = 0;
  virtual std::string frontFacing() const = 0;
  virtual std::string frontFacingBool() const = 0;  // a bool expression
  // The fragment stage's inputs: the varyings of mask and, where it reads them, the front-facing
  // flag and the pixel's coordinates.
  virtual void declarePixelInputs(Writer& w, const VaryingMask& mask, bool frontFacing,
                                  bool fragCoord) const = 0;
  // The upper-left 3x3 of a float4x4 (a primary expression).
  virtual std::string upper3x3(const std::string& matrix) const = 0;
  virtual std::string sample(const std::string& texture, const std::string& sampler,
                             const std::string& uv) const = 0;
  // Outside the fragment stage there are no derivatives: mip level 0.
  virtual std::string sampleLevelZero(const std::string& texture, const std::string& sampler,
                                      const std::string& uv) const = 0;
  virtual std::string imageLoad(const std::string& image, const std::string& at) const = 0;
  virtual std::string imageStore(const std::string& image, const std::string& at,
                                 const std::string& value) const = 0;  // a statement
  // `for` over i = 0 .. count - 1, with the opening brace.
  virtual std::string countedLoop(const char* i, int count) const = 0;

  // --- Inputs and outputs of a stage ---
  virtual std::string vertexAttribute(const std::string& name) const = 0;  // "position"
  virtual std::string varyingIn(int varying) const = 0;                    // interpolated
  virtual std::string varyingOut(int varying) const = 0;
  // A varying of vertex `index` of the input primitive (geometry) or patch (tessellation).
  virtual std::string primitiveInput(int varying, const std::string& index) const = 0;
  virtual std::string patchInput(int varying, const std::string& index) const = 0;
  virtual std::string clipPositionIn(const std::string& index) const = 0;
  virtual std::string clipPositionOut() const = 0;
  virtual std::string tessLevelOuter(int edge) const = 0;
  virtual std::string tessLevelInner() const = 0;
  virtual std::string tessLevelInnerIn() const = 0;  // the evaluation stage's view of it

  // --- Declarations ---
  // The comment at the top of every stage (and GLSL's #version).
  void header(Writer& w, const std::string& material, const char* stage) const;
  virtual void declareBlock(Writer& w, const UniformBlock& b) const = 0;
  virtual void declareTexture(Writer& w, const TextureBinding& t) const = 0;
  virtual void declareStorageImage(Writer& w, const StorageImage& s) const = 0;
  // The per-vertex attributes of the mesh (position always).
  // The mesh attributes the vertex stage reads, at their layout locations.
  virtual void declareVertexAttributes(Writer& w, const std::vector<VertexInput>& inputs) const = 0;
  // The varyings a stage reads (`arrayed`: one per vertex of its primitive) and writes; HLSL
  // names a struct for each.
  virtual void declareInputs(Writer& w, const char* structName, const VaryingMask& mask,
                             bool arrayed) const = 0;
  virtual void declareOutputs(Writer& w, const char* structName, const VaryingMask& mask) const = 0;
  // The geometry stage's primitive types in and out.
  virtual void declarePrimitives(Writer& w, const char* in, const char* out, int maxVertices) const = 0;
  virtual void declareFragmentOutput(Writer& w) const = 0;
  virtual void declareWorkgroupSize(Writer& w) const = 0;
  // The hull's control points in and out, and the evaluation stage's patch, tessellation
  // factors and outputs.
  virtual void declareControlPointInterface(Writer& w, const VaryingMask& points) const = 0;
  virtual void declareTessEvaluationInterface(Writer& w, const VaryingMask& points,
                                              const VaryingMask& out) const = 0;

  // --- Entry points ---
  // The signature and its opening brace, indented into the body.
  virtual void beginEntryPoint(Writer& w, EntryPoint e) const = 0;
  // HLSL's output struct, declared in the body and returned at its end.
  virtual void beginOutput(Writer& w, const char* structName) const = 0;
  virtual void returnOutput(Writer& w) const = 0;
  virtual std::string fragmentResult(const std::string& color) const = 0;  // a statement
  virtual void emitVertex(Writer& w) const = 0;
  virtual void endPrimitive(Writer& w) const = 0;
  // The compute stage's `pixel` and the image's `size`, both integer vectors.
  virtual void declarePixelAndSize(Writer& w, const std::string& image) const = 0;
  // The barycentric coordinate the tessellator produced, as `b` (HLSL: a parameter already).
  virtual void declareTessCoord(Writer& w) const = 0;
  // The hull: control points passed through and the patch's factors, which `factors` writes
  // with tessLevelOuter and tessLevelInner. Writes everything up to the closing brace.
  virtual void tessControlEntryPoints(Writer& w, const VaryingMask& points,
                                      const std::function<void(Writer&)>& factors) const = 0;

 protected:
  virtual const char* versionDirective() const = 0;  // empty: none
  virtual const char* description() const = 0;
  // Lines after the header comment (HLSL: the macros that guard glslang-only attributes).
  virtual void prelude(Writer&) const {}
};

}  // namespace fenyx
