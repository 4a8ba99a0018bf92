#include "frontend/matrix_rules.h"

namespace fenyx {

namespace {

std::string text(Type t) {
  return std::string(typeName(t));
}

const std::string& pointerOf(const NodeDoc& node, const PortTyping& pt) {
  return pt.value ? pt.value->pointer : node.pointer;
}

}  // namespace

bool checkMatrixPort(const GraphDoc& graph, PortTyping& pt, const std::string& where, const std::string& from,
                     DiagnosticList& diags) {
  pt.target = pt.actual;
  const bool vector = pt.actual == Type::Float3 || pt.actual == Type::Float4;
  if (isMatrix(pt.actual) || (pt.port->kind == PortKind::MatrixOperand && vector)) return true;
  const char* expected = pt.port->kind == PortKind::Matrix
                             ? "expected a float3x3 or a float4x4"
                             : "expected a float3x3, a float4x4, a float3 or a float4";
  diags.error(graph.file, where, std::string(expected) + ", got " + text(pt.actual) + from);
  return false;
}

std::optional<Type> matrixResult(const GraphDoc& graph, const NodeDoc& node, OutputRule rule,
                                 const std::vector<PortTyping>& ports, DiagnosticList& diags) {
  switch (rule) {
    case OutputRule::MatrixProduct: {
      // a * b: a matrix times a matrix of its own size, or times a column vector of its width.
      const Type a = ports[0].actual, b = ports[1].actual;
      const int n = matrixSize(a);
      if (b == a) return a;
      if (componentCount(b) == n) return numericType(n);
      diags.error(graph.file, pointerOf(node, ports[1]),
                  "mul of a " + text(a) + " takes a " + text(numericType(n)) + " or a " + text(a) + ", got " +
                      text(b));
      return std::nullopt;
    }
    case OutputRule::SameMatrix:
      return ports[0].actual;
    case OutputRule::MatrixColumns: {
      // x, y, z (and w): three float3 columns or four float4 columns.
      const int n = int(ports.size());
      if (n != 3 && n != 4) {
        diags.error(graph.file, node.pointer,
                    "matrix_from_columns needs the columns x, y, z (a float3x3) or x, y, z, w (a float4x4), "
                    "got " +
                        std::to_string(n) + " of them");
        return std::nullopt;
      }
      bool ok = true;
      for (const PortTyping& pt : ports)
        if (componentCount(pt.actual) != n) {
          diags.error(graph.file, pointerOf(node, pt),
                      "a column of a " + text(matrixType(n)) + " is a " + text(numericType(n)) + ", got " +
                          text(pt.actual));
          ok = false;
        }
      if (!ok) return std::nullopt;
      return matrixType(n);
    }
    case OutputRule::MatrixColumn: {
      const int n = matrixSize(ports[0].actual);
      if (node.column >= n) {
        diags.error(graph.file, node.pointer + "/column",
                    "column " + std::to_string(node.column) + " is out of range for a " +
                        text(ports[0].actual) + " (0 to " + std::to_string(n - 1) + ")");
        return std::nullopt;
      }
      return numericType(n);
    }
    default:
      return std::nullopt;
  }
}

}  // namespace fenyx
