// The shared walk of every pass: copies a module block by block into a new one, remapping
// arguments, and lets the pass replace each instruction. A LightSum's block is copied right before
// the LightSum itself, so values keep their order.
#pragma once

#include <functional>

#include "ir/ir.h"

namespace fenyx::passes {

struct Rewrite {
  const ir::Module& in;
  ir::Module out;
  std::vector<ir::ValueId> map;  // old value -> new value

  explicit Rewrite(const ir::Module& source);

  // `visit(old, inst, block)` gets the instruction with its arguments already remapped and the
  // block it goes into, and returns its new value (emitting zero or more instructions).
  using Visitor = std::function<ir::ValueId(ir::ValueId old, ir::Inst inst, uint32_t block)>;
  void run(const Visitor& visit, const std::function<bool(ir::ValueId)>& keep = nullptr);

  ir::ValueId emit(const ir::Inst& inst, uint32_t block) { return out.emit(inst, block); }

 private:
  void copyBlock(uint32_t oldBlock, uint32_t newBlock, const Visitor& visit,
                 const std::function<bool(ir::ValueId)>& keep);
};

// The default visit: emit the instruction unchanged.
inline ir::ValueId keepInst(Rewrite& r, const ir::Inst& inst, uint32_t block) {
  return r.emit(inst, block);
}

}  // namespace fenyx::passes
