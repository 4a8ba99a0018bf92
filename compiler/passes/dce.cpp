#include "passes.h"
#include "rewrite.h"

namespace fenyx::passes {

ir::Module eliminateDeadCode(const ir::Module& m) {
  std::vector<char> live(m.insts.size(), 0);
  std::vector<ir::ValueId> stack{m.output};
  live[m.output] = 1;
  while (!stack.empty()) {
    const ir::Inst& inst = m.insts[stack.back()];
    stack.pop_back();
    for (int a = 0; a < inst.argc; ++a)
      if (!live[inst.args[a]]) {
        live[inst.args[a]] = 1;
        stack.push_back(inst.args[a]);
      }
  }
  Rewrite r(m);
  r.run([&](ir::ValueId, ir::Inst inst, uint32_t block) { return r.emit(inst, block); },
        [&](ir::ValueId v) { return live[v] != 0; });
  return r.out;
}

}  // namespace fenyx::passes
