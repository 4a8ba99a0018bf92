// transform's fields (docs/formats.md, "Matrices and spaces"): "from" and "to", each one of object,
// world, view and tangent, and "kind", one of point, vector and normal; and the chain of stdlib
// steps (stdlib/nodes.json: object_to_world_point...) that the IR builder expands a transform into.
#pragma once

#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "base/json.h"
#include "frontend/graph_document.h"

namespace fenyx {

// Reads the three fields, all required; one diagnostic at the field's pointer for each bad one.
bool readTransformFields(const JsonValue& node, NodeDoc& doc, const std::string& file, DiagnosticList& diags);

// The stdlib compounds that take a value from `from` to `to` through world space: none when the
// spaces are the same, one when either is world, else two (from_to_world, then world_to_to).
std::vector<std::string> transformSteps(const TransformFields& t);

// Whether the transform reads the surface's tangent frame (a mesh attribute).
inline bool readsTangentFrame(const TransformFields& t) {
  return t.from != t.to && (t.from == Space::Tangent || t.to == Space::Tangent);
}

}  // namespace fenyx
