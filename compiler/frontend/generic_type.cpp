#include "frontend/generic_type.h"

#include <cmath>
#include <cstdio>

#include "frontend/graph_document.h"

namespace fenyx {

namespace {

const ConstValue* literalOf(const PortTyping& pt) {
  if (pt.value) return pt.value->kind == InputValue::Kind::Constant ? &pt.value->constant : nullptr;
  return pt.port->defaultConstant ? &*pt.port->defaultConstant : nullptr;
}

}  // namespace

bool isNumberLiteral(const PortTyping& pt) {
  const ConstValue* c = literalOf(pt);
  return c && c->scalar == Scalar::Float;
}

Type genericType(const OpDef& op, const std::vector<PortTyping>& ports) {
  Scalar element = Scalar::None;
  int width = 1;
  for (const PortTyping& pt : ports) {
    if (pt.port->kind != PortKind::Generic || !isValue(pt.actual)) continue;
    if (element == Scalar::None && !isNumberLiteral(pt)) element = scalarOf(pt.actual);
    if (width == 1 && widthOf(pt.actual) > 1) width = widthOf(pt.actual);
  }
  if (element == Scalar::None) {
    bool takesFloat = false;
    for (Scalar s : op.genericScalars) takesFloat |= s == Scalar::Float;
    element = takesFloat ? Scalar::Float : op.genericScalars.front();
  }
  return vectorType(element, width);
}

std::string literalProblem(const PortTyping& pt, Type as) {
  if (!isNumberLiteral(pt)) return {};
  const ConstValue& c = *literalOf(pt);
  const Scalar s = scalarOf(as);
  const std::string from = pt.value ? " (constant)" : " (default)";
  if (s == Scalar::Bool)
    return "expected " + std::string(typeName(as)) + ", got a number" + from + ": write true or false";
  if (s != Scalar::Int && s != Scalar::Uint) return {};
  const double low = s == Scalar::Int ? -2147483648.0 : 0.0;
  const double high = s == Scalar::Int ? 2147483647.0 : 4294967295.0;
  for (int i = 0; i < c.width; ++i)
    if (!(c.v[i] == std::floor(c.v[i]) && c.v[i] >= low && c.v[i] <= high)) {
      char number[32];
      const bool whole = c.v[i] == std::floor(c.v[i]) && std::abs(c.v[i]) < 1e15;
      std::snprintf(number, sizeof number, whole ? "%.0f" : "%.9g", c.v[i]);
      return "expected " + std::string(typeName(vectorType(s, c.width))) + ", got " + number + from +
             (s == Scalar::Int
                  ? ": a number is an int only when it is whole and within -2147483648 to 2147483647"
                  : ": a number is a uint only when it is whole and within 0 to 4294967295");
    }
  return {};
}

Type adoptedType(const PortTyping& pt, Type generic) {
  if (!isNumberLiteral(pt)) return pt.actual;
  return vectorType(scalarOf(generic), widthOf(pt.actual));
}

std::string scalarList(const std::vector<Scalar>& scalars) {
  std::string out;
  for (size_t i = 0; i < scalars.size(); ++i) {
    if (i) out += i + 1 == scalars.size() ? " or " : ", ";
    out += scalarName(scalars[i]);
  }
  return out;
}

}  // namespace fenyx
