// Types every node of a graph, orders the graph and checks the rules of formats-v1 section 1:
// a DAG (a cycle is named), known ports, required inputs, types (scalar broadcast the only implicit
// conversion), per-light ops only inside a light_sum, and a surface or float4 output.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "frontend/graph_document.h"

namespace fenyx {

struct PortTyping {
  const PortDef* port = nullptr;
  const InputValue* value = nullptr;  // null: the port's default (or an absent optional port)
  Type actual = Type::Float;          // the type of what is connected
  Type target = Type::Float;          // the type the op reads it as (a broadcast when they differ)
};

struct NodeTyping {
  bool ok = false;                // false: the node or something it reads has an error; its type is unknown
  Type result = Type::Float;      // its (first) output's type
  std::vector<Type> outputs;      // a node definition's use: every output's type (outputs[0] == result)
  std::vector<PortTyping> ports;  // in the op's port order; absent optional ports are left out
  bool perLight = false;
};

struct GraphTyping {
  std::vector<NodeTyping> nodes;  // by node index
  std::vector<int> order;         // topological order (inputs before the nodes that read them)
  Type outputType = Type::Surface;
};

// The type of output `output` of a typed node (InputValue::output).
inline Type outputType(const NodeTyping& t, int output) {
  return output == 0 || size_t(output) >= t.outputs.size() ? t.result : t.outputs[size_t(output)];
}

// The typing of a node definition's body (node_definitions.h) with its "T" inputs of type
// `generic`, computed once per definition and type (thread-safe), its outputs checked against their
// declared types. Null when the body has errors: `errors` then points to them, in the definition's
// own terms (its file and pointers), for the first use to report through itself.
const GraphTyping* definitionTyping(const OpDef& def, Type generic, const DiagnosticList** errors = nullptr);
// The empty cache a new definition's OpDef::typings starts with.
std::shared_ptr<DefinitionTypings> makeDefinitionTypings();

// Types `graph`. `compound` gives the types of "$port" values (compound bodies only); its generic
// ("T") ports have the type `generic`, the one this instance of the compound is expanded at.
std::optional<GraphTyping> typeCheck(const GraphDoc& graph, DiagnosticList& diags,
                                     const OpDef* compound = nullptr, Type generic = Type::Float);

}  // namespace fenyx
