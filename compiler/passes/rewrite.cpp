#include "rewrite.h"

namespace fenyx::passes {

Rewrite::Rewrite(const ir::Module& source) : in(source), map(source.insts.size(), ir::kNone) {
  out.name = in.name;
  out.file = in.file;
  out.origins = in.origins;
  out.parameters = in.parameters;
  out.outputIsSurface = in.outputIsSurface;
  out.postProcess = in.postProcess;
  out.insts.reserve(in.insts.size());
  out.blocks.push_back({});
}

void Rewrite::run(const Visitor& visit, const std::function<bool(ir::ValueId)>& keep) {
  copyBlock(0, 0, visit, keep);
  out.output = map[in.output];
}

void Rewrite::copyBlock(uint32_t oldBlock, uint32_t newBlock, const Visitor& visit,
                        const std::function<bool(ir::ValueId)>& keep) {
  for (ir::ValueId old : in.blocks[oldBlock].insts) {
    if (keep && !keep(old)) continue;
    ir::Inst inst = in.insts[old];
    if (inst.op == ir::Op::LightSum) {
      const uint32_t body = uint32_t(out.blocks.size());
      out.blocks.push_back({});
      copyBlock(inst.index, body, visit, keep);
      inst.index = body;
    }
    for (int a = 0; a < inst.argc; ++a) inst.args[a] = map[inst.args[a]];
    const ir::ValueId now = visit(old, inst, newBlock);
    map[old] = now;
    if (inst.op == ir::Op::LightSum && now < out.insts.size() && out.insts[now].op == ir::Op::LightSum)
      out.blocks[out.insts[now].index].owner = now;
  }
}

}  // namespace fenyx::passes
