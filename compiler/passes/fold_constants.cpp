#include <cfloat>
#include <cmath>

#include "ir/ir_eval.h"
#include "passes.h"
#include "rewrite.h"

namespace fenyx::passes {

namespace {

bool isConstant(const ir::Module& m, ir::ValueId v) {
  return m.insts[v].op == ir::Op::Constant;
}

// Every component of constant `v` equals x.
bool isSplatOf(const ir::Module& m, ir::ValueId v, double x) {
  const ir::Inst& c = m.insts[v];
  if (c.op != ir::Op::Constant) return false;
  for (int i = 0; i < std::max(1, widthOf(c.type)); ++i)
    if (c.value[i] != x) return false;
  return true;
}

}  // namespace

ir::Module foldConstants(const ir::Module& m) {
  Rewrite r(m);
  r.run([&](ir::ValueId, ir::Inst inst, uint32_t block) -> ir::ValueId {
    const ir::Module& out = r.out;
    // A bool condition picks a whole value; a bool vector's is folded below, per component.
    if (inst.op == ir::Op::Select && isConstant(out, inst.args[0]) &&
        out.insts[inst.args[0]].type == Type::Bool)
      return out.insts[inst.args[0]].value[0] != 0.0 ? inst.args[1] : inst.args[2];
    // x * 1, 1 * x, x + 0, 0 + x, x - 0, x / 1: the other operand, when it has the result's type.
    auto same = [&](ir::ValueId v) { return out.insts[v].type == inst.type; };
    switch (inst.op) {
      case ir::Op::Multiply:
        if (isSplatOf(out, inst.args[1], 1.0) && same(inst.args[0])) return inst.args[0];
        if (isSplatOf(out, inst.args[0], 1.0) && same(inst.args[1])) return inst.args[1];
        break;
      case ir::Op::Add:
        if (isSplatOf(out, inst.args[1], 0.0) && same(inst.args[0])) return inst.args[0];
        if (isSplatOf(out, inst.args[0], 0.0) && same(inst.args[1])) return inst.args[1];
        break;
      case ir::Op::Subtract:
        if (isSplatOf(out, inst.args[1], 0.0) && same(inst.args[0])) return inst.args[0];
        break;
      case ir::Op::Divide:
        if (isSplatOf(out, inst.args[1], 1.0) && same(inst.args[0])) return inst.args[0];
        break;
      case ir::Op::Negate:  // -(-x) == x
        if (out.insts[inst.args[0]].op == ir::Op::Negate) return out.insts[inst.args[0]].args[0];
        break;
      case ir::Op::Normalize:  // normalize(normalize(x)) == normalize(x)
      case ir::Op::Saturate:   // saturate(saturate(x)) == saturate(x)
        if (out.insts[inst.args[0]].op == inst.op) return inst.args[0];
        break;
      default:
        break;
    }
    if (!ir::isPure(inst.op)) return r.emit(inst, block);
    ir::Value args[4];
    for (int a = 0; a < inst.argc; ++a) {
      const ir::Inst& arg = out.insts[inst.args[a]];
      if (arg.op != ir::Op::Constant) return r.emit(inst, block);
      args[a].v = arg.value;
    }
    ir::Value result;
    if (!ir::evaluate(inst, args, out, result)) return r.emit(inst, block);
    for (int i = 0; i < std::max(1, widthOf(inst.type)); ++i)
      // Leave NaN, inf and values beyond float's range to the GPU's rules: they have no literal.
      if (!std::isfinite(result.v[i]) || std::abs(result.v[i]) > double(FLT_MAX)) return r.emit(inst, block);
    ir::Inst c;
    c.op = ir::Op::Constant;
    c.type = inst.type;
    c.value = result.v;
    c.origin = inst.origin;
    return r.emit(c, block);
  });
  return r.out;
}

}  // namespace fenyx::passes
