#include "ir/ir_eval.h"

#include <algorithm>

#include "ir/integer_math.h"
#include "ir/op_table.h"

namespace fenyx::ir {

bool isPure(Op op) {
  return opInfo(op).kind == OpKind::Pure;
}

bool evaluate(const Inst& inst, const Value* a, const Module& m, Value& out) {
  const OpInfo& info = opInfo(inst.op);
  out = Value{};
  if (info.kind != OpKind::Pure) return false;
  const int n = std::max(1, widthOf(inst.type));
  // On int and uint operands the ops that wrap or are defined at 0 compute on the bits.
  const Scalar operand = inst.argc ? scalarOf(m.insts[inst.args[0]].type) : Scalar::None;
  if (operand == Scalar::Int || operand == Scalar::Uint) {
    bool integer = true;
    for (int i = 0; i < n && integer; ++i)
      integer = integerOp(inst.op, operand, a[0].v[i], inst.argc > 1 ? a[1].v[i] : 0.0, out.v[i]);
    if (integer) return true;
    out = Value{};
  }
  if (info.unary) {
    for (int i = 0; i < n; ++i) out.v[i] = info.unary(a[0].v[i]);
    return true;
  }
  if (info.binary) {
    for (int i = 0; i < n; ++i) out.v[i] = info.binary(a[0].v[i], a[1].v[i]);
    return true;
  }
  if (!info.evaluate) return false;
  info.evaluate(inst, a, m, out);
  return true;
}

}  // namespace fenyx::ir
