// The document side of the matrix types (docs/formats.md, "Matrices and spaces"): a matrix value
// of a constant node or a parameter default, and matrix_column's "column" field.
#pragma once

#include <string>

#include "base/diagnostics.h"
#include "base/json.h"
#include "frontend/graph_document.h"

namespace fenyx {

// Reads a float3x3 (9 numbers) or float4x4 (16 numbers) in column order: the first column's
// rows, then the second column's... There is no scalar broadcast into a matrix. One diagnostic at
// `pointer` (or at the bad element's) on failure.
bool readMatrixValue(const JsonValue& v, Type type, const std::string& pointer, const std::string& file,
                     ConstValue& out, DiagnosticList& diags);

// The identity matrix of `type`: a matrix parameter's value when it has no default.
ConstValue identityMatrix(Type type);

// matrix_column's "column": an integer from 0 to 3 (whether it is in range for the matrix's size is
// the type checker's: the size is known only there).
bool readMatrixColumnField(const JsonValue& node, NodeDoc& doc, const std::string& file,
                           DiagnosticList& diags);

}  // namespace fenyx
