#include "frontend/build_ir.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <mutex>

#include "frontend/generic_type.h"
#include "frontend/transform_fields.h"
#include "ir/op_table.h"

namespace fenyx {

using ir::Inst;
using ir::Op;
using ir::ValueId;

const GraphTyping& compoundTyping(const OpDef& op, Type generic) {
  if (op.isDefinition()) {  // a user node definition: typed (and its errors reported) by type_check
    if (const GraphTyping* typing = definitionTyping(op, generic)) return *typing;
    std::fprintf(stderr, "fenyx: internal error: node definition '%s' inlined with errors\n",
                 op.name.c_str());
    std::abort();
  }
  static std::mutex mutex;
  static std::map<std::pair<const OpDef*, Type>, GraphTyping> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find({&op, generic});
  if (it != cache.end()) return it->second;
  DiagnosticList diags;
  std::optional<GraphTyping> typing = typeCheck(*op.body, diags, &op, generic);
  if (!typing) {
    std::fprintf(stderr, "fenyx: internal error: stdlib op '%s' does not type-check at %s:\n%s",
                 op.name.c_str(), std::string(typeName(generic)).c_str(), diags.format().c_str());
    std::abort();
  }
  return cache.emplace(std::pair{&op, generic}, std::move(*typing)).first->second;
}

namespace {

Op primitiveOp(const std::string& name) {
  const ir::OpInfo* info = ir::findPrimitive(name);
  if (!info) {
    std::fprintf(stderr, "fenyx: internal error: primitive '%s' has no IR op\n", name.c_str());
    std::abort();
  }
  return info->op;
}

// A node's values, one per output (a node definition's use may have several).
using Outputs = std::vector<ValueId>;
using Lookup = std::function<ValueId(const InputValue&)>;

// Where the nodes being instantiated lie, for their origins' traces (ir::Origin::trace). A node
// definition's body node has the trace `prefix` + its pointer; a stdlib compound's body nodes all
// have the trace of the node it expands (`fixed`); a graph's own nodes have none.
struct TraceScope {
  std::string prefix;
  std::string fixed;
};

// The value of a compound's or definition's "$port".
ValueId portValue(const OpDef& compound, const std::vector<ValueId>& iface, const std::string& port) {
  for (size_t p = 0; p < compound.inputs.size(); ++p)
    if (compound.inputs[p].name == port) return iface[p];
  return ir::kNone;
}

class Builder {
 public:
  Builder(const GraphDoc& user, ir::Module& m) : user_(user), m_(m) {}

  // Instantiates `graph` into `block`; returns its outputs' values (the graph's output, or the
  // compound's results). `iface` holds the values of a compound's ports (by port index); `userNode`
  // is the user node being expanded (-1 at the top level).
  Outputs instantiate(const GraphDoc& graph, const GraphTyping& typing, const OpDef* compound,
                      const std::vector<ValueId>& iface, uint32_t block, int userNode,
                      const std::string& path, const TraceScope& scope) {
    const bool inBody = block != 0;
    std::vector<Outputs> values(graph.nodes.size());
    const Lookup lookup = [&](const InputValue& v) {
      const Outputs& o = values[size_t(v.node)];
      return o.empty() ? ir::kNone : o[size_t(v.output)];
    };
    for (int i : typing.order) {
      // Per-light nodes are built inside the block of each light_sum that reads them.
      if (!inBody && typing.nodes[i].perLight) continue;
      values[i] = buildNode(graph, typing, compound, iface, i, lookup, block, userNode, path, scope);
    }
    if (!compound) return {lookup(graph.output)};
    if (compound->isDefinition()) {
      Outputs results;
      for (const OutputDef& o : compound->outputs)
        results.push_back(o.node >= 0 ? values[size_t(o.node)][size_t(o.output)]
                                      : portValue(*compound, iface, o.result.substr(1)));
      return results;
    }
    const std::string& result = compound->result;
    if (result[0] == '$') return {portValue(*compound, iface, result.substr(1))};
    return {values[size_t(graph.index.at(result))][0]};
  }

 private:
  uint32_t origin(int userNode, const std::string& path, const std::string& trace = {},
                  const std::string& nameHint = {}) {
    const std::string key = std::to_string(userNode) + "|" + path;
    auto it = originIds_.find(key);
    if (it != originIds_.end()) return it->second;
    ir::Origin o;
    o.node = userNode;
    if (userNode >= 0) {
      o.op = user_.nodes[userNode].op;
      o.pointer = user_.nodes[userNode].pointer;
    }
    o.detail = path;
    o.trace = trace;
    o.nameHint = nameHint;
    m_.origins.push_back(o);
    const uint32_t id = uint32_t(m_.origins.size() - 1);
    originIds_.emplace(key, id);
    return id;
  }

  // `as`: the element a number literal takes (an int or uint T), else the constant's own.
  ValueId constant(const ConstValue& c, uint32_t block, uint32_t org, Scalar as = Scalar::None) {
    const Type type = as == Scalar::None ? constantType(c) : vectorType(as, c.width);
    if (isMatrix(type)) return matrixConstant(c, type, block, org);
    Inst inst;
    inst.op = Op::Constant;
    inst.type = type;
    std::copy_n(c.v.begin(), inst.value.size(), inst.value.begin());
    inst.origin = org;
    return m_.emit(inst, block);
  }

  // An IR constant holds a vector: a matrix constant is built from its constant columns.
  ValueId matrixConstant(const ConstValue& c, Type type, uint32_t block, uint32_t org) {
    const int n = matrixSize(type);
    Inst inst;
    inst.op = Op::MatrixFromColumns;
    inst.type = type;
    inst.argc = uint8_t(n);
    for (int k = 0; k < n; ++k) {
      ConstValue column;
      column.width = n;
      std::copy_n(c.v.begin() + k * n, n, column.v.begin());
      inst.args[size_t(k)] = constant(column, block, org);
    }
    inst.origin = org;
    return m_.emit(inst, block);
  }

  ValueId convert(ValueId v, Type target, uint32_t block, uint32_t org) {
    if (m_.insts[v].type == target || !isValue(target) || widthOf(m_.insts[v].type) != 1) return v;
    Inst inst;
    inst.op = Op::Splat;
    inst.type = target;
    inst.argc = 1;
    inst.args[0] = v;
    inst.origin = org;
    return m_.emit(inst, block);
  }

  // The value of an input as written, before conversion.
  ValueId inputValue(const InputValue& v, const std::vector<ValueId>& iface, const OpDef* compound,
                     const Lookup& lookup, uint32_t block, uint32_t org) {
    switch (v.kind) {
      case InputValue::Kind::Constant:
        return constant(v.constant, block, org);
      case InputValue::Kind::Node:
        return lookup(v);
      case InputValue::Kind::Port:
        return portValue(*compound, iface, v.port);
    }
    return ir::kNone;
  }

  Outputs buildNode(const GraphDoc& graph, const GraphTyping& typing, const OpDef* compound,
                    const std::vector<ValueId>& iface, int i, const Lookup& lookup, uint32_t block,
                    int userNode, const std::string& path, const TraceScope& scope) {
    const NodeDoc& node = graph.nodes[i];
    const NodeTyping& t = typing.nodes[i];
    // At the top level each user node is its own origin; inside a compound the user node being
    // expanded stays the origin and the path grows.
    const int owner = compound ? userNode : i;
    const std::string here = compound ? (path.empty() ? node.id : path + "." + node.id) : std::string();
    const std::string trace = !scope.fixed.empty()   ? scope.fixed
                              : scope.prefix.empty() ? std::string()
                                                     : scope.prefix + node.pointer;
    // A definition's body node is named as the same node in a graph would be: after its op.
    const bool definitionBody = compound && compound->isDefinition();
    const uint32_t org = origin(owner, here, trace, definitionBody ? node.op : std::string());
    const TraceScope inner{"", trace};  // what a stdlib compound or step this node expands to inherits
    if (node.op == "parameter") {
      ir::Parameter p;
      p.name = node.id;
      p.type = *node.parameterType;
      if (node.numberDefault) p.defaultValue = *node.numberDefault;
      p.defaultValue.width = std::max(1, valueComponents(p.type));
      p.defaultValue.scalar = isMatrix(p.type) ? Scalar::Float : scalarOf(p.type);
      p.textureDefault = node.textureDefault;
      p.textureDefaultAsWritten = node.textureDefaultAsWritten;
      p.sampling = node.sampling;
      p.pointer = node.pointer;
      m_.parameters.push_back(p);
      Inst inst;
      inst.op = p.type == Type::Texture2D ? Op::Texture : Op::Parameter;
      inst.type = p.type;
      inst.index = uint32_t(m_.parameters.size() - 1);
      inst.origin = org;
      return {m_.emit(inst, block)};
    }
    if (node.op == "constant") return {constant(*node.constant, block, org)};
    const OpDef& op = *node.def;
    // Argument values, converted to what the op reads.
    std::vector<ValueId> args;
    auto argFor = [&](const PortTyping& pt, const Lookup& look, uint32_t where) {
      ValueId v;
      const Scalar literalAs =
          isNumberLiteral(pt) && isInteger(pt.target) ? scalarOf(pt.target) : Scalar::None;
      if (pt.value && pt.value->kind == InputValue::Kind::Constant) {
        v = constant(pt.value->constant, where, org, literalAs);
      } else if (pt.value) {
        v = inputValue(*pt.value, iface, compound, look, where, org);
      } else if (pt.port->defaultConstant) {
        v = constant(*pt.port->defaultConstant, where, org, literalAs);
      } else {
        const OpDef* def = NodeLibrary::builtin().find(pt.port->defaultOp);
        if (def->primitive) {
          // A builtin input such as ambient_light: no ports, a fixed type.
          Inst input;
          input.op = primitiveOp(def->name);
          input.type = def->outputType;
          input.origin = org;
          v = m_.emit(input, where);
        } else {
          v = expand(*def, {}, where, owner, here.empty() ? pt.port->name : here + "." + pt.port->name,
                     inner)[0];
        }
      }
      return convert(v, pt.target, where, org);
    };
    if (node.op == "light_sum") {
      // Build the per-light part of the value, and only that, into a new block.
      const uint32_t body = uint32_t(m_.blocks.size());
      m_.blocks.push_back({});
      std::vector<Outputs> bodyValues(graph.nodes.size());
      std::vector<int> subset;
      std::vector<char> seen(graph.nodes.size(), 0);
      std::vector<int> stack;
      auto push = [&](const InputValue& v) {
        if (v.kind == InputValue::Kind::Node && typing.nodes[v.node].perLight && !seen[v.node]) {
          seen[v.node] = 1;
          stack.push_back(v.node);
        }
      };
      for (const auto& [port, v] : node.inputs) push(v);
      while (!stack.empty()) {
        int j = stack.back();
        stack.pop_back();
        subset.push_back(j);
        for (const auto& [port, v] : graph.nodes[j].inputs) push(v);
      }
      std::vector<int> position(graph.nodes.size(), 0);
      for (size_t k = 0; k < typing.order.size(); ++k) position[typing.order[k]] = int(k);
      std::sort(subset.begin(), subset.end(), [&](int a, int b) { return position[a] < position[b]; });
      const Lookup bodyLookup = [&](const InputValue& v) {
        const Outputs& o = bodyValues[size_t(v.node)];
        return o.empty() ? lookup(v) : o[size_t(v.output)];
      };
      for (int j : subset)
        bodyValues[j] = buildNode(graph, typing, compound, iface, j, bodyLookup, body, userNode, path, scope);
      const ValueId perLight = argFor(t.ports[0], bodyLookup, body);
      Inst inst;
      inst.op = Op::LightSum;
      inst.type = t.result;
      inst.argc = 1;
      inst.args[0] = perLight;
      inst.index = body;
      inst.origin = org;
      const ValueId sum = m_.emit(inst, block);
      m_.blocks[body].owner = sum;
      return {sum};
    }
    if (op.outputRule == OutputRule::Components) {  // separate: a swizzle per component, each an output
      const ValueId v = argFor(t.ports[0], lookup, block);
      if (t.outputs.size() == 1) return {v};  // a scalar is its own x
      Outputs parts;
      for (size_t k = 0; k < t.outputs.size(); ++k) {
        Inst inst;
        inst.op = Op::Swizzle;
        inst.type = t.outputs[k];
        inst.argc = 1;
        inst.args[0] = v;
        inst.index = ir::packSwizzle(std::string(1, "xyzw"[k]));
        inst.field = 1;
        inst.origin = org;
        parts.push_back(m_.emit(inst, block));
      }
      return parts;
    }
    if (op.expanded) {  // transform: its steps through world space (frontend/transform_fields.h)
      ValueId v = argFor(t.ports[0], lookup, block);
      for (const std::string& step : transformSteps(node.transform))
        v = expand(*NodeLibrary::builtin().find(step), {v}, block, owner,
                   here.empty() ? step : here + "." + step, inner)[0];
      return {v};
    }
    for (const PortTyping& pt : t.ports) args.push_back(argFor(pt, lookup, block));
    if (op.isDefinition()) {
      // Its body's nodes trace back to this node: "in node 'n' (op lib.x): lib/x.json: /nodes/m".
      const TraceScope body{(trace.empty() ? "" : trace + ": ") + "in node '" + node.id + "' (op " + op.name +
                                "): " + op.file + ": ",
                            ""};
      return expand(op, args, block, owner, here, body);
    }
    if (!op.primitive) return expand(op, args, block, owner, here, inner);
    Inst inst;
    inst.op = primitiveOp(op.name);
    inst.type = t.result;
    inst.argc = uint8_t(args.size());
    for (size_t k = 0; k < args.size(); ++k) inst.args[k] = args[k];
    inst.origin = org;
    if (inst.op == Op::Swizzle) {
      inst.index = ir::packSwizzle(node.components);
      inst.field = uint32_t(node.components.size());
    } else if (inst.op == Op::LightField) {
      inst.index = uint32_t(node.lightField);
    } else if (inst.op == Op::Fbm) {
      inst.index = uint32_t(node.octaves);
      inst.field = uint32_t(node.noise);
    } else if (inst.op == Op::MatrixColumn) {
      inst.index = uint32_t(node.column);
    }
    return {m_.emit(inst, block)};
  }

  // Inlines a compound. `args` holds a value for every port, in port order (the type checker
  // materializes defaults); a default op instance has no ports at all.
  Outputs expand(const OpDef& op, const std::vector<ValueId>& args, uint32_t block, int userNode,
                 const std::string& path, const TraceScope& scope) {
    if (args.size() != op.inputs.size()) {
      std::fprintf(stderr, "fenyx: internal error: '%s' expanded with %zu of %zu ports\n", op.name.c_str(),
                   args.size(), op.inputs.size());
      std::abort();
    }
    // The generic ports' arguments were all converted to the node's generic type: the first of
    // them says which (a compound without generic ports is typed at float).
    Type generic = Type::Float;
    for (size_t p = 0; p < op.inputs.size(); ++p)
      if (op.inputs[p].kind == PortKind::Generic) {
        generic = m_.insts[args[p]].type;
        break;
      }
    // The body reads a float4 colour: a float3 one gets alpha 1 here, and a colour result loses it.
    std::vector<ValueId> ports = args;
    bool narrow = false;
    uint32_t org = 0;
    for (size_t p = 0; p < op.inputs.size(); ++p)
      if (op.inputs[p].kind == PortKind::Color && m_.insts[args[p]].type == Type::Float3) {
        org = origin(userNode, path);  // only here: an origin nothing uses would still be listed
        Inst widen;
        widen.op = Op::Combine;
        widen.type = Type::Float4;
        widen.argc = 2;
        widen.args[0] = args[p];
        widen.args[1] = constant(ConstValue{1, {1, 0, 0, 0}}, block, org);
        widen.origin = org;
        ports[p] = m_.emit(widen, block);
        narrow = true;
      }
    Outputs results =
        instantiate(*op.body, compoundTyping(op, generic), &op, ports, block, userNode, path, scope);
    if (!narrow || op.outputRule != OutputRule::Color) return results;
    const ValueId result = results[0];
    Inst rgb;
    rgb.op = Op::Swizzle;
    rgb.type = Type::Float3;
    rgb.argc = 1;
    rgb.args[0] = result;
    rgb.index = ir::packSwizzle("xyz");
    rgb.field = 3;
    rgb.origin = org;
    return {m_.emit(rgb, block)};
  }

  const GraphDoc& user_;
  ir::Module& m_;
  std::map<std::string, uint32_t> originIds_;
};

}  // namespace

ir::Module buildIr(const GraphDoc& graph, const GraphTyping& typing) {
  ir::Module m;
  m.name = graph.name;
  m.file = graph.file;
  m.blocks.push_back({});
  Builder builder(graph, m);
  m.output = builder.instantiate(graph, typing, nullptr, {}, 0, -1, "", {})[0];
  m.outputIsSurface = typing.outputType == Type::Surface;
  m.postProcess = graph.kind == GraphKind::PostProcess;
  return m;
}

}  // namespace fenyx
