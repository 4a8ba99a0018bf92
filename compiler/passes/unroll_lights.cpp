#include "passes.h"
#include "rewrite.h"

namespace fenyx::passes {

ir::Module unrollLights(const ir::Module& m, const std::vector<LightType>& lightTypes) {
  Rewrite r(m);
  // Light blocks are visited as part of the walk; clone them per light at the LightSum instead.
  // So: skip body instructions during the walk and unroll from the old module directly.
  auto inBody = [&](ir::ValueId v) { return m.insts[v].block == 0; };
  r.run(
      [&](ir::ValueId old, ir::Inst inst, uint32_t block) -> ir::ValueId {
        if (inst.op != ir::Op::LightSum) return r.emit(inst, block);
        const ir::Inst& sumInst = m.insts[old];
        const uint32_t oldBody = sumInst.index;
        ir::ValueId total = ir::kNone;
        for (size_t light = 0; light < lightTypes.size(); ++light) {
          std::vector<ir::ValueId> local(m.insts.size(), ir::kNone);
          auto mapped = [&](ir::ValueId v) { return local[v] != ir::kNone ? local[v] : r.map[v]; };
          for (ir::ValueId b : m.blocks[oldBody].insts) {
            ir::Inst c = m.insts[b];
            for (int a = 0; a < c.argc; ++a) c.args[a] = mapped(c.args[a]);
            if (c.op == ir::Op::LightField) {
              if (LightField(c.index) == LightField::Type) {
                c.op = ir::Op::Constant;
                c.value = {double(lightTypeCode(lightTypes[light])), 0, 0, 0};
              } else {
                c.op = ir::Op::LightUniform;
                c.field = c.index;
                c.index = uint32_t(light);
              }
            }
            local[b] = r.emit(c, block);
          }
          const ir::ValueId value = mapped(sumInst.args[0]);
          if (total == ir::kNone) {
            total = value;
          } else {
            ir::Inst add;
            add.op = ir::Op::Add;
            add.type = sumInst.type;
            add.argc = 2;
            add.args = {total, value, ir::kNone, ir::kNone};
            add.origin = sumInst.origin;
            total = r.emit(add, block);
          }
        }
        if (total == ir::kNone) {  // no lights: the sum is zero
          ir::Inst zero;
          zero.op = ir::Op::Constant;
          zero.type = sumInst.type;
          zero.origin = sumInst.origin;
          total = r.emit(zero, block);
        }
        return total;
      },
      inBody);
  return r.out;
}

}  // namespace fenyx::passes
