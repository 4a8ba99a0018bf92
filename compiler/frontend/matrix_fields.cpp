#include "frontend/matrix_fields.h"

#include <cfloat>
#include <cmath>

namespace fenyx {

bool readMatrixValue(const JsonValue& v, Type type, const std::string& pointer, const std::string& file,
                     ConstValue& out, DiagnosticList& diags) {
  const int want = valueComponents(type);
  const std::string name(typeName(type));
  if (!v.isArray() || int(v.items.size()) != want) {
    const std::string got =
        v.isArray() ? std::to_string(v.items.size()) + " numbers" : std::string(jsonKindName(v.kind));
    diags.error(file, pointer,
                "expected " + std::to_string(want) + " numbers for a " + name +
                    " (its columns one after another; no scalar broadcast into a matrix), got " + got);
    return false;
  }
  bool ok = true;
  for (int i = 0; i < want; ++i) {
    const JsonValue& x = v.items[size_t(i)];
    if (!x.isNumber() || !std::isfinite(x.number) || std::abs(x.number) > double(FLT_MAX)) {
      diags.error(file, jsonPointerAppend(pointer, size_t(i)), "expected a finite float");
      ok = false;
      continue;
    }
    out.v[size_t(i)] = x.number;
  }
  out.width = want;
  return ok;
}

ConstValue identityMatrix(Type type) {
  ConstValue c;
  const int n = matrixSize(type);
  c.width = n * n;
  for (int i = 0; i < n; ++i) c.v[size_t(i * n + i)] = 1.0;
  return c;
}

bool readMatrixColumnField(const JsonValue& node, NodeDoc& doc, const std::string& file,
                           DiagnosticList& diags) {
  const JsonValue* column = node.find("column");
  const std::string pointer = doc.pointer + "/column";
  if (!column) {
    diags.error(file, pointer, "matrix_column needs 'column' (an integer from 0 to 3)");
    return false;
  }
  if (!column->isNumber() || !column->isInteger || column->number < 0 || column->number > 3) {
    const std::string got = column->isNumber() ? column->string : std::string(jsonKindName(column->kind));
    diags.error(file, pointer, "column must be an integer from 0 to 3, got " + got);
    return false;
  }
  doc.column = int(column->number);
  return true;
}

}  // namespace fenyx
