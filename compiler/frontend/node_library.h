// The node library: every op a graph may use, read from stdlib/nodes.json (embedded at build
// time). Primitives are implemented by the backends; compounds are graphs of other ops that the
// compiler inlines, so the HLSL and GLSL printers and the CPU reference implement primitives only.
#pragma once

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "base/types.h"

namespace fenyx {

struct GraphDoc;
struct DefinitionTypings;  // type_check.cpp: a definition's body typed at each T it is used at

// How a port's type is constrained.
enum class PortKind {
  // "T": one type shared by every Generic port of the op, its element one of the op's "types"
  // (float unless it says); scalars broadcast
  Generic,
  AnyNumeric,  // "N": any scalar or vector, independent of the other ports
  Condition,   // "B": a bool, or a bool vector as wide as T (select's condition)
  AnyValue,    // "A": any scalar or vector, whose width the output keeps (conversions)
  Concrete,    // a fixed type; a float broadcasts into a vector type
  // "color": a float3 or a float4 colour (a float broadcasts to a float4). The compound's body sees
  // a float4: a float3 is given alpha 1 on the way in and loses it again on the way out.
  Color,
  Point,          // "float2|float3": a 2D or a 3D point, independent of the other ports (noise)
  Matrix,         // "matrix": a float3x3 or a float4x4, independent of the other ports
  MatrixOperand,  // "matrix|vector": a matrix, a float3 or a float4 (mul's right-hand side)
};

struct ConstValue {
  int width = 1;  // 1..4 components; 9 or 16 for a float3x3 or float4x4, its columns one after another
  std::array<double, kMaxValueComponents> v{};
  // Float for numbers (an integral one may still become an int or uint where T is one) and for
  // matrices, Bool for true and false, Int or Uint for a constant node or parameter default of that
  // type.
  Scalar scalar = Scalar::Float;
};

// A constant's type: 9 and 16 values are the matrices, else its element and width.
inline Type constantType(const ConstValue& c) {
  return c.width == 9 ? Type::Float3x3 : c.width == 16 ? Type::Float4x4 : vectorType(c.scalar, c.width);
}

struct PortDef {
  std::string name;
  PortKind kind = PortKind::Concrete;
  Type type = Type::Float;  // for Concrete
  bool optional = false;
  std::optional<ConstValue> defaultConstant;  // compounds: a constant default
  std::string defaultOp;                      // compounds: an op instantiated as the default
};

enum class OutputRule {
  Generic,        // the unified type of the Generic ports
  Concrete,       // outputType
  Swizzle,        // as many components as the `components` field names
  Concat,         // the inputs' components concatenated
  LightField,     // the type of the `field` it reads
  Color,          // "color": the width of the op's colour port (float3 or float4)
  BoolOfGeneric,  // "bool_T": a bool vector as wide as T (comparisons)
  Convert,        // "float_A", "int_A", "uint_A": the A port's width, of outputScalar
  Components,     // "components": one output per component of the A port, its element (separate)
  // Matrices (matrix_rules.cpp checks them):
  MatrixProduct,  // "mul": a matrix times a matrix of its type, or times a vector of its width
  SameMatrix,     // "matrix": the type of the op's first (matrix) port
  MatrixColumns,  // "columns": three float3 or four float4 columns make a float3x3 or float4x4
  MatrixColumn,   // "column": a column of the matrix, the one the `column` field names
};

// A named output of a node definition (node_definitions.h): its declared type ("T": the
// definition's generic type) and the body node (or "$input") it takes its value from.
struct OutputDef {
  std::string name;
  bool generic = false;
  Type type = Type::Float;  // when not generic
  std::string result;       // as written: "node", "node.output" or "$input"
  std::string pointer;      // /outputs/<name> in the definition's file
  int node = -1;            // the result resolved: a body node and its output, or -1 for "$input"
  int output = 0;
};

// Where an op can be evaluated: anywhere, only on a surface (a material's fragment: interpolated
// varyings, lights), or only in a post-process (a pixel of the rendered image).
enum class OpDomain { Any, Surface, PostProcess };

// What of the mesh an op reads besides positions, normals and uvs: what the tessellation stages do
// not carry into a displacement, and what a sprite material's points do not have.
enum class MeshData { None, Triangles, Attributes };

struct OpDef {
  std::string name;
  OpDomain domain = OpDomain::Any;  // compounds: the domain of the ops their body uses
  bool primitive = false;
  bool internal = false;  // only the stdlib may use it
  bool expanded = false;  // a primitive the IR builder expands into other ops (transform): no IR op
  bool perLight = false;  // its value differs per light (it must end up inside a light_sum)
  MeshData meshData = MeshData::None;  // compounds: the first their body reads
  bool fragmentOnly = false;           // a fragment-stage builtin (compounds: their body uses one)
  std::vector<PortDef> inputs;
  OutputRule outputRule = OutputRule::Concrete;
  Type outputType = Type::Float;
  Scalar outputScalar = Scalar::Float;                // OutputRule::Convert
  std::vector<Scalar> genericScalars{Scalar::Float};  // what T's element may be ("types")
  std::shared_ptr<const GraphDoc> body;               // compounds only
  std::string result;                                 // compounds: a node id of body, or "$port"
  // A user node definition (a "kind": "node" document, node_definitions.h): its qualified name
  // ("mylib.brick") is `name`, `file` the document as the importer found it, and `outputs` its
  // named outputs (a plain reference reads the first). The stdlib's ops have one output, "out",
  // and no file, but for those with "outputs" (separate: x, y, z, w), whose names alone are used.
  std::string file;
  std::vector<OutputDef> outputs;
  std::shared_ptr<DefinitionTypings> typings;  // filled as uses type-check the body
  uint64_t inlinedNodes = 1;                   // definitions: body nodes once fully inlined (saturating)

  bool isDefinition() const { return !file.empty(); }

  const PortDef* port(const std::string& portName) const;
};

// The index of an op's output called `name` ("out" for an op with one output; `def` null for
// parameter and constant), or -1; and the names, for a diagnostic.
int outputIndex(const OpDef* def, const std::string& name);
std::vector<std::string> outputNames(const OpDef* def);

class NodeLibrary {
 public:
  // The library built into fenyx. Loaded once; an error in it is an internal error (it aborts).
  static const NodeLibrary& builtin();

  const OpDef* find(const std::string& name) const;
  // The ops a user graph may name, sorted by name.
  std::vector<std::string> publicOpNames() const;
  // The primitives (public and internal) but the expanded ones, sorted by name: each has a row in
  // the IR's op table.
  std::vector<std::string> primitiveNames() const;

  // Builds a library from a document (tests use this on variations of nodes.json).
  static std::unique_ptr<NodeLibrary> fromJson(const std::string& text, std::string& error);

  // What one document (a graph or a definition) may name: `parent`'s ops plus the definitions it
  // imports (node_definitions.h). `parent` must outlive the scope.
  static std::shared_ptr<NodeLibrary> scopeOver(const NodeLibrary& parent);
  void addDefinition(std::shared_ptr<const OpDef> op);
  // An import of the document failed (and was reported): an unknown qualified op is not reported
  // again, as the file that failed may have defined it.
  void markIncomplete() { incomplete_ = true; }
  bool incomplete() const { return incomplete_ || (parent_ && parent_->incomplete()); }

 private:
  std::map<std::string, std::unique_ptr<OpDef>> ops_;
  const NodeLibrary* parent_ = nullptr;
  std::map<std::string, std::shared_ptr<const OpDef>> definitions_;
  bool incomplete_ = false;
};

// The light fields that light_field reads, in the order of lightFields() (an IR LightField's index).
enum class LightField : uint8_t {
  Type,
  Position,
  Direction,
  Diffuse,
  Specular,
  Attenuation,
  CosOuter,
  CosInner
};

// A light field's name and type, and where the light block keeps it: a float4 array member and
// the components of its element that hold the field (lightPosition[i].xyz).
struct LightFieldInfo {
  const char* name;
  Type type;
  const char* member;
  const char* swizzle;
};
const std::vector<LightFieldInfo>& lightFields();
std::optional<int> findLightField(const std::string& name);

}  // namespace fenyx
