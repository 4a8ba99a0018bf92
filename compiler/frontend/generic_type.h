// How an op's generic type T is found from what its ports are given, and how a number literal
// takes an integer type (docs/formats.md "Integer and boolean types"): T's element is that of the
// first generic input that is not a number literal (float when all are literals, or the op's first
// type when it takes no float), its width that of the first vector among them; a whole number
// literal within range becomes an int or uint where T is one. Nothing else converts implicitly.
#pragma once

#include <string>
#include <vector>

#include "frontend/node_library.h"
#include "frontend/type_check.h"

namespace fenyx {

// A number written in the document (or a port's numeric default), which adopts an integer T.
bool isNumberLiteral(const PortTyping& pt);
Type genericType(const OpDef& op, const std::vector<PortTyping>& ports);
// Why a number literal cannot become `as`'s element (not whole, out of range, not a bool), or "".
std::string literalProblem(const PortTyping& pt, Type as);
// The type the value has once a literal has adopted `generic`'s element.
Type adoptedType(const PortTyping& pt, Type generic);
// "float, int or uint".
std::string scalarList(const std::vector<Scalar>& scalars);

}  // namespace fenyx
