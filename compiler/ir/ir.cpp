#include "ir/ir.h"

#include <algorithm>
#include <charconv>

#include "ir/noise.h"
#include "ir/op_table.h"

namespace fenyx::ir {

std::string_view opName(Op op) {
  return opInfo(op).name;
}

ValueId Module::emit(Inst inst, uint32_t block) {
  inst.block = block;
  const ValueId id = ValueId(insts.size());
  insts.push_back(inst);
  blocks[block].insts.push_back(id);
  return id;
}

uint32_t packSwizzle(const std::string& components) {
  uint32_t packed = 0;
  for (size_t i = 0; i < components.size(); ++i) {
    const char c = components[i];
    const uint32_t index = c == 'x' || c == 'r' ? 0 : c == 'y' || c == 'g' ? 1 : c == 'z' || c == 'b' ? 2 : 3;
    packed |= index << (2 * i);
  }
  return packed;
}

namespace {

void dumpBlock(const Module& m, uint32_t block, int depth, std::string& out) {
  for (ValueId v : m.blocks[block].insts) {
    const Inst& inst = m.insts[v];
    out.append(size_t(depth) * 2, ' ');
    out += "%" + std::to_string(v) + ": " + std::string(typeName(inst.type)) + " = " +
           std::string(opName(inst.op));
    for (int i = 0; i < inst.argc; ++i) out += (i ? ", %" : " %") + std::to_string(inst.args[i]);
    if (inst.op == Op::Constant) {
      out += " [";
      for (int i = 0; i < std::max(1, componentCount(inst.type)); ++i) {  // a bool has one
        char buf[32];
        auto r = std::to_chars(buf, buf + sizeof buf, inst.value[i]);
        out += (i ? ", " : "") + std::string(buf, r.ptr);
      }
      out += "]";
    } else if (inst.op == Op::Parameter || inst.op == Op::Texture) {
      out += " " + m.parameters[inst.index].name;
    } else if (inst.op == Op::LightField) {
      out += std::string(" ") + lightFields()[inst.index].name;
    } else if (inst.op == Op::LightUniform) {
      out += " light" + std::to_string(inst.index) + "." + lightFields()[inst.field].name;
    } else if (inst.op == Op::Swizzle) {
      out += " ";
      for (uint32_t i = 0; i < inst.field; ++i) out += "xyzw"[swizzleComponent(inst.index, int(i))];
    } else if (inst.op == Op::Fbm) {  // "octaves 4 perlin"
      out += " octaves " + std::to_string(inst.index) + " " + noiseKindName(NoiseKind(inst.field));
    } else if (inst.op == Op::MatrixColumn) {  // "column 2"
      out += " column " + std::to_string(inst.index);
    }
    out += "\n";
    if (inst.op == Op::LightSum) dumpBlock(m, inst.index, depth + 1, out);
  }
}

}  // namespace

std::string dump(const Module& m) {
  std::string out;
  dumpBlock(m, 0, 0, out);
  out += "output %" + std::to_string(m.output) + "\n";
  return out;
}

}  // namespace fenyx::ir
