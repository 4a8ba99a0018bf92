// A material graph as written (formats-v1 section 1): nodes with their inputs and fields, every
// value with its JSON pointer. Loading checks the document's structure; typing is type_check's.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "base/names.h"
#include "base/path_policy.h"
#include "base/texture_sampling.h"
#include "base/types.h"
#include "frontend/node_library.h"
#include "layout/render_state.h"

namespace fenyx {

struct InputValue {
  enum class Kind { Constant, Node, Port };
  Kind kind = Kind::Constant;
  ConstValue constant;  // Constant
  int node = -1;        // Node: index into GraphDoc::nodes
  std::string nodeId;   // Node: as written
  std::string port;     // Port ("$name" inside a compound body)
  int output = 0;       // Node: which of the node's outputs ("node.output"; a node definition's)
  std::string pointer;  // where the value is written
};

// transform's fields: the spaces a point, vector or normal goes between.
enum class Space : uint8_t { Object, World, View, Tangent };
enum class TransformKind : uint8_t { Point, Vector, Normal };
struct TransformFields {
  Space from = Space::World, to = Space::World;
  TransformKind kind = TransformKind::Vector;
};

struct NodeDoc {
  std::string id;
  std::string op;
  std::string pointer;  // /nodes/<id>
  const OpDef* def = nullptr;
  std::vector<std::pair<std::string, InputValue>> inputs;  // in document order
  // Fields of particular ops.
  std::optional<Type> parameterType;        // parameter
  std::optional<ConstValue> numberDefault;  // parameter (numeric)
  std::string textureDefault;               // parameter (texture2d): resolved against the graph's folder
  std::string textureDefaultAsWritten;      // parameter (texture2d): relative to the graph file
  TextureSampling sampling;                 // parameter (texture2d): "sampler" and "color_space"
  std::optional<ConstValue> constant;       // constant
  std::string components;                   // swizzle
  int lightField = -1;                      // light_field
  int octaves = 0;                          // fbm: 1 to 8 (frontend/fbm_fields.h)
  int noise = 0;                            // fbm: the ir::NoiseKind it sums
  int column = -1;                          // matrix_column: 0 to 3
  TransformFields transform;                // transform: from, to, kind (frontend/transform_fields.h)
  // A static parameter ("static": true; frontend/static_fields.h): fixed at compile time, one of
  // `staticValues` ("false", "true" for a bool; an enum's names), `staticDefault` its index;
  // parameterType is bool for a bool, uint for an enum.
  bool isStatic = false;
  std::vector<std::string> staticValues;
  int staticDefault = 0;

  const InputValue* input(const std::string& port) const;
};

// What a graph describes: a material (shades a surface), or a post-process (shades the pixels of a
// rendered image, in a compute stage).
enum class GraphKind { Material, PostProcess };

// How finely a displaced material's triangles are tessellated: one factor for every edge, or a
// factor per edge from its distance to the eye (view-dependent LOD): maxFactor up to `near`,
// minFactor from `far` on, linear between. Integer partitioning: a factor is rounded up.
struct TessellationDoc {
  bool lod = false;
  double factor = 1;                     // constant
  double near = 1, far = 10;             // lod
  double maxFactor = 16, minFactor = 1;  // lod
  std::string pointer = "/tessellation";
};

struct GraphDoc {
  std::string file;  // as the user named it, for diagnostics
  GraphKind kind = GraphKind::Material;
  // A displaced material: `displacement` (a float node) moves the surface along its normal, on
  // triangles tessellated as `tessellation` says.
  std::optional<InputValue> displacement;
  std::optional<TessellationDoc> tessellation;
  // A particle material ("sprites": {"size": s}): drawn from a points mesh, each point expanded by a
  // geometry stage into a camera-facing square of s world units whose uv covers [0, 1]^2.
  std::optional<double> spriteSize;
  // "render_state": blending, culling and depth (layout/render_state.h); absent: the defaults.
  std::optional<RenderState> renderState;
  std::string directory;
  std::string name;
  std::vector<NodeDoc> nodes;  // in document order
  std::map<std::string, int> index;
  InputValue output;
  // The ops its nodes may name: the stdlib and the definitions it imports (node_definitions.h);
  // null without imports. Node definitions' OpDefs live as long as this does.
  std::shared_ptr<const NodeLibrary> scope;
  // Every node definition file its imports loaded (theirs included), as found, each after the files
  // it imports: what a build step depends on besides the graph (`fenyx compile --depfile`).
  std::vector<std::string> importedFiles;
};

struct GraphLimits {
  size_t maxFileBytes = 64u << 20;
  size_t maxNodes = 200000;
  size_t maxIdentifierLength = 256;
  size_t maxMaterialNameLength = kMaxMaterialNameLength;  // base/names.h says why
  PathPolicy paths;  // where texture defaults may lie (path_policy.h); not a size limit, but checked as one
  // Imports (node_definitions.h): the files one graph may load, how deep imports may nest, and the
  // nodes a use of a definition may become once inlined (definitions using definitions multiply).
  size_t maxImportedFiles = 256;
  size_t maxImportDepth = 32;
  uint64_t maxInlinedNodes = 200000;
  // False for a graph that another document named (a scene's material or post): the file may be
  // anything (a secret, a PNG), so an invalid-JSON message quotes none of its bytes.
  bool quoteInvalidText = true;
};

// Loads and structurally checks a user graph. Returns nullopt when any error was reported.
std::optional<GraphDoc> loadGraphFile(const std::string& path, DiagnosticList& diags,
                                      const NodeLibrary& library = NodeLibrary::builtin(),
                                      const GraphLimits& limits = {});
std::optional<GraphDoc> parseGraph(const std::string& text, const std::string& path, DiagnosticList& diags,
                                   const NodeLibrary& library = NodeLibrary::builtin(),
                                   const GraphLimits& limits = {});

struct JsonValue;
// Whose node table readNodes reads: a graph's, a stdlib compound's body (internal ops and "$port"
// references) or a node definition's body ("$port" references; no parameters: a definition takes
// its values through its inputs, and parameters belong to the material).
enum class NodeTable { Graph, Stdlib, Definition };
// The shared node-table reader, also used for compound and definition bodies.
bool readNodes(const JsonValue& nodes, const std::string& pointer, const std::string& file, NodeTable table,
               const NodeLibrary* library, GraphDoc& graph, DiagnosticList& diags);
bool readValue(const JsonValue& v, const std::string& pointer, const std::string& file, bool libraryMode,
               InputValue& out, DiagnosticList& diags);
bool resolveReference(GraphDoc& graph, InputValue& value, DiagnosticList& diags);
// A numeric parameter's value of type t (a `default`, a material instance's override): the same
// spellings and type rules everywhere (a scalar broadcasts to a vector; a matrix takes all its
// numbers, columns one after another).
bool readParameterValue(const JsonValue& v, Type t, const std::string& pointer, const std::string& file,
                        ConstValue& out, DiagnosticList& diags);

}  // namespace fenyx
