// A static parameter's fields (docs/formats.md, "Static switches and variants"): "static": true on
// a parameter of type bool, or of type enum with its named "values"; its "default" is the value a
// compile takes unless a variant says otherwise.
#pragma once

#include <string>

#include "base/diagnostics.h"
#include "base/json.h"
#include "frontend/graph_document.h"

namespace fenyx {

// True when the parameter node says "static": true (the field's own errors are readStaticParameter's).
bool declaresStatic(const JsonValue& node);

// Reads a static parameter's type, values and default into doc (isStatic, staticValues,
// staticDefault; parameterType bool). Each bad field gets one diagnostic at its own JSON pointer;
// returns false when any was reported.
bool readStaticParameter(const JsonValue& node, NodeDoc& doc, const std::string& file, DiagnosticList& diags);

// "values" belongs to a static enum: on any other parameter it is reported here. Returns false then.
bool checkNotStaticFields(const JsonValue& node, const NodeDoc& doc, const std::string& file,
                          DiagnosticList& diags);

}  // namespace fenyx
