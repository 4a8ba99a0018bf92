#include <algorithm>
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

// The value of a constant, or of a constant matrix: one built from constant columns (an IR constant
// holds a vector, so a matrix constant is matrix_from_columns of its columns).
bool constantValue(const ir::Module& m, ir::ValueId v, ir::Value& out) {
  const ir::Inst& inst = m.insts[v];
  if (inst.op == ir::Op::Constant) {
    std::copy(inst.value.begin(), inst.value.end(), out.v.begin());
    return true;
  }
  const int n = matrixSize(inst.type);
  if (inst.op != ir::Op::MatrixFromColumns || inst.argc != n) return false;
  for (int c = 0; c < n; ++c) {
    const ir::Inst& column = m.insts[inst.args[c]];
    if (column.op != ir::Op::Constant) return false;
    std::copy_n(column.value.begin(), n, out.v.begin() + c * n);
  }
  return true;
}

// A folded matrix: its constant columns and the matrix of them.
ir::ValueId emitMatrix(Rewrite& r, const ir::Inst& inst, const ir::Value& value, uint32_t block) {
  const int n = matrixSize(inst.type);
  ir::Inst m;
  m.op = ir::Op::MatrixFromColumns;
  m.type = inst.type;
  m.argc = uint8_t(n);
  m.origin = inst.origin;
  for (int c = 0; c < n; ++c) {
    ir::Inst column;
    column.op = ir::Op::Constant;
    column.type = numericType(n);
    std::copy_n(value.v.begin() + c * n, n, column.value.begin());
    column.origin = inst.origin;
    m.args[size_t(c)] = r.emit(column, block);
  }
  return r.emit(m, block);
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
    if (!ir::isPure(inst.op) || inst.op == ir::Op::MatrixFromColumns) return r.emit(inst, block);
    ir::Value args[4];
    for (int a = 0; a < inst.argc; ++a)
      if (!constantValue(out, inst.args[a], args[a])) return r.emit(inst, block);
    ir::Value result;
    if (!ir::evaluate(inst, args, out, result)) return r.emit(inst, block);
    for (int i = 0; i < std::max(1, valueComponents(inst.type)); ++i)
      // Leave NaN, inf and values beyond float's range to the GPU's rules: they have no literal.
      if (!std::isfinite(result.v[i]) || std::abs(result.v[i]) > double(FLT_MAX)) return r.emit(inst, block);
    if (isMatrix(inst.type)) return emitMatrix(r, inst, result, block);
    ir::Inst c;
    c.op = ir::Op::Constant;
    c.type = inst.type;
    std::copy_n(result.v.begin(), c.value.size(), c.value.begin());
    c.origin = inst.origin;
    return r.emit(c, block);
  });
  return r.out;
}

}  // namespace fenyx::passes
