// The type rules of the matrix ops (docs/formats.md, "Matrices and spaces"), apart from the
// numeric ones in type_check.cpp: no implicit conversion into or out of a matrix.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "frontend/graph_document.h"
#include "frontend/type_check.h"

namespace fenyx {

// A "matrix" port takes a float3x3 or a float4x4, a "matrix|vector" port also a float3 or a
// float4. Reports a mismatch at `where` (`from` says where the value comes from); sets pt.target.
bool checkMatrixPort(const GraphDoc& graph, PortTyping& pt, const std::string& where, const std::string& from,
                     DiagnosticList& diags);

// The result type of a matrix op whose ports have passed their checks, or nullopt with a
// diagnostic: mul's operands must agree in size, matrix_from_columns' columns in width, and
// matrix_column's column must be in range.
std::optional<Type> matrixResult(const GraphDoc& graph, const NodeDoc& node, OutputRule rule,
                                 const std::vector<PortTyping>& ports, DiagnosticList& diags);

}  // namespace fenyx
