// Types every node of a graph, orders the graph and checks the rules of formats-v1 section 1:
// a DAG (a cycle is named), known ports, required inputs, types (scalar broadcast the only implicit
// conversion), per-light ops only inside a light_sum, and a surface or float4 output.
#pragma once

#include <optional>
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
  bool ok = false;  // false: the node or something it reads has an error; its type is unknown
  Type result = Type::Float;
  std::vector<PortTyping> ports;  // in the op's port order; absent optional ports are left out
  bool perLight = false;
};

struct GraphTyping {
  std::vector<NodeTyping> nodes;  // by node index
  std::vector<int> order;         // topological order (inputs before the nodes that read them)
  Type outputType = Type::Surface;
};

// Types `graph`. `compound` gives the types of "$port" values (compound bodies only); its generic
// ("T") ports have the type `generic`, the one this instance of the compound is expanded at.
std::optional<GraphTyping> typeCheck(const GraphDoc& graph, DiagnosticList& diags,
                                     const OpDef* compound = nullptr, Type generic = Type::Float);

}  // namespace fenyx
