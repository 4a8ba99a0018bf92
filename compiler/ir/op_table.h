// The one table of IR ops. Each row says everything the compiler and the CPU reference need to
// know about an op: its names, its kind (leaf, pure or effect), what a leaf reads, how each
// language spells it, and how to evaluate it on constants. The IR builder, the printers, the
// constant folder, the CPU interpreter and the layout all read it, so adding a primitive op is one
// entry in stdlib/nodes.json, one enumerator in ir.h and one row in op_table.cpp (a test walks the
// table against stdlib/nodes.json).
#pragma once

#include <span>
#include <string_view>

#include "ir/ir.h"
#include "ir/ir_eval.h"

namespace fenyx::ir {

enum class OpKind : uint8_t {
  Leaf,    // reads a stage input, a constant or a resource: printed inline, never folded
  Pure,    // a function of its arguments alone: folded on constants, merged by CSE
  Effect,  // a statement with inputs beyond its arguments (a texture sample, a light loop)
};

// What an op reads beyond its arguments, which decides the resources and varyings the layout
// declares for it.
enum class Reads : uint8_t { Nothing, Parameter, Frame, Lights, Varying, Image, FragmentBuiltin };

// How a printer writes an op.
enum class Form : uint8_t {
  Call,   // text(args...)
  Infix,  // a text b
  Hook,   // the printer writes it itself (a leaf, or a shape that differs between languages)
};

struct Spelling {
  Form form = Form::Hook;
  const char* text = nullptr;
};

using Unary = double (*)(double);
using Binary = double (*)(double, double);
// Evaluates an op that is neither componentwise unary nor binary (dot, select, swizzle...).
using Evaluator = void (*)(const Inst& inst, const Value* args, const Module& m, Value& out);

struct OpInfo {
  Op op;
  std::string_view name;       // in IR dumps
  std::string_view primitive;  // the stdlib/nodes.json primitive lowered to it; empty: internal
  OpKind kind;
  Spelling glsl, hlsl;
  Unary unary = nullptr;         // pure componentwise ops of one argument: out[i] = unary(a[i])
  Binary binary = nullptr;       // pure componentwise ops of two arguments: out[i] = binary(a[i], b[i])
  Evaluator evaluate = nullptr;  // the other pure ops
  Reads reads = Reads::Nothing;
  Varying varying = Varying::Count;  // with Reads::Varying
};

const OpInfo& opInfo(Op op);
std::span<const OpInfo> opTable();
// The op a stdlib primitive lowers to, or null (parameter, constant and compounds have none).
const OpInfo* findPrimitive(std::string_view stdlibName);

inline bool isLeaf(Op op) {
  return opInfo(op).kind == OpKind::Leaf;
}

}  // namespace fenyx::ir
