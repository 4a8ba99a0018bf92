// An fbm node's "octaves" and "noise" fields (docs/formats.md, "Noise").
#pragma once

#include <string>

#include "base/diagnostics.h"
#include "base/json.h"
#include "frontend/graph_document.h"

namespace fenyx {

// Reads `octaves` (an integer from 1 to ir::kMaxFbmOctaves, required: the count is unrolled into a
// loop of constant length) and `noise` ("value", "perlin" or "cellular", required) of the fbm node
// `node` into doc. Each bad field gets one diagnostic at its own JSON pointer; returns false when any
// was reported.
bool readFbmFields(const JsonValue& node, NodeDoc& doc, const std::string& file, DiagnosticList& diags);

}  // namespace fenyx
