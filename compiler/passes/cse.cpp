#include <bit>
#include <cstdint>
#include <map>
#include <tuple>

#include "passes.h"
#include "rewrite.h"

namespace fenyx::passes {

namespace {

using Key = std::tuple<ir::Op, Type, std::array<ir::ValueId, 4>, std::array<uint64_t, 4>, uint32_t, uint32_t>;

// Constants are the same value only when their bits are: 0 and -0 compare equal but differ under
// division (1 / -0 is -inf), and a NaN equals nothing, not even itself.
Key keyOf(const ir::Inst& inst) {
  std::array<uint64_t, 4> bits{};
  if (inst.op == ir::Op::Constant)
    for (size_t i = 0; i < bits.size(); ++i) bits[i] = std::bit_cast<uint64_t>(inst.value[i]);
  return {inst.op, inst.type, inst.args, bits, inst.index, inst.field};
}

}  // namespace

ir::Module eliminateCommonSubexpressions(const ir::Module& m) {
  Rewrite r(m);
  // One table per block; a light block also looks in main (only values defined before it).
  std::vector<std::map<Key, ir::ValueId>> tables(1);
  r.run([&](ir::ValueId, ir::Inst inst, uint32_t block) -> ir::ValueId {
    if (tables.size() <= block) tables.resize(block + 1);
    if (inst.op == ir::Op::LightSum) return r.emit(inst, block);  // each sum owns its block
    const Key key = keyOf(inst);
    auto hit = tables[block].find(key);
    if (hit != tables[block].end()) return hit->second;
    if (block != 0) {
      auto outer = tables[0].find(key);
      if (outer != tables[0].end()) return outer->second;
    }
    const ir::ValueId v = r.emit(inst, block);
    tables[block].emplace(key, v);
    return v;
  });
  return r.out;
}

}  // namespace fenyx::passes
