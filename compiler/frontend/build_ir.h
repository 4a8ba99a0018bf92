// Lowers a typed graph to the IR: compounds of the node library inlined, broadcasts made explicit,
// per-light nodes placed in the block of the light_sum that consumes them.
#pragma once

#include "frontend/graph_document.h"
#include "frontend/type_check.h"
#include "ir/ir.h"

namespace fenyx {

ir::Module buildIr(const GraphDoc& graph, const GraphTyping& typing);

// The typing of a compound's body, computed once per op (thread-safe). An error there is a bug
// in the node library: it aborts with the diagnostics.
const GraphTyping& compoundTyping(const OpDef& op);

}  // namespace fenyx
