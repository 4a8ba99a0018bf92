// Lowers a typed graph to the IR: compounds of the node library and node definitions inlined (a
// definition's outputs each a value), broadcasts made explicit,
// per-light nodes placed in the block of the light_sum that consumes them.
#pragma once

#include "frontend/graph_document.h"
#include "frontend/type_check.h"
#include "ir/ir.h"

namespace fenyx {

ir::Module buildIr(const GraphDoc& graph, const GraphTyping& typing);

// The typing of a compound's body with its generic ("T") ports of type `generic`, computed once per
// op and type (thread-safe): a compound over T (mod, remap...) is typed anew for each width it is
// used at. An error there is a bug in the node library: it aborts with the diagnostics. A node
// definition's is definitionTyping's (type_check.h), which its uses were checked with.
const GraphTyping& compoundTyping(const OpDef& op, Type generic = Type::Float);

}  // namespace fenyx
