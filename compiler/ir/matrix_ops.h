// The op table's evaluators of the matrix ops, in double precision (constant folding never folds a
// matrix, so these serve the CPU reference). A matrix Value holds its columns one after another:
// element (row r, column c) of an n x n matrix is v[c * n + r].
#pragma once

#include "ir/ir.h"
#include "ir/ir_eval.h"

namespace fenyx::ir {

void evaluateMatrixFromColumns(const Inst& inst, const Value* args, const Module& m, Value& out);
void evaluateMatrixColumn(const Inst& inst, const Value* args, const Module& m, Value& out);
void evaluateMul(const Inst& inst, const Value* args, const Module& m, Value& out);
void evaluateTranspose(const Inst& inst, const Value* args, const Module& m, Value& out);
// The adjugate over the determinant; a singular matrix divides by zero (infinities and NaNs).
void evaluateInverse(const Inst& inst, const Value* args, const Module& m, Value& out);
void evaluateDeterminant(const Inst& inst, const Value* args, const Module& m, Value& out);

}  // namespace fenyx::ir
