#include "frontend/type_check.h"

#include <algorithm>
#include <functional>
#include <map>
#include <mutex>
#include <queue>
#include <set>

#include "frontend/generic_type.h"
#include "frontend/matrix_rules.h"
#include "frontend/transform_fields.h"

namespace fenyx {

namespace {

std::string typeText(Type t) {
  return std::string(typeName(t));
}

// "from node 'n'" or "(constant)": where a mismatching value comes from.
std::string source(const GraphDoc& graph, const InputValue& v) {
  switch (v.kind) {
    case InputValue::Kind::Node: {
      const NodeDoc& n = graph.nodes[size_t(v.node)];
      return " from node '" + n.id +
             (v.output > 0 && n.def ? "." + n.def->outputs[size_t(v.output)].name : std::string()) + "'";
    }
    case InputValue::Kind::Port:
      return " from input '$" + v.port + "'";
    case InputValue::Kind::Constant:
      return " (constant)";
  }
  return {};
}

// Kahn's algorithm; on a cycle, reports each distinct cycle once, naming its nodes in order.
bool topologicalOrder(const GraphDoc& graph, std::vector<int>& order, DiagnosticList& diags) {
  const size_t n = graph.nodes.size();
  std::vector<int> pending(n, 0);
  std::vector<std::vector<int>> readers(n);
  for (size_t i = 0; i < n; ++i)
    for (const auto& [port, v] : graph.nodes[i].inputs)
      if (v.kind == InputValue::Kind::Node && v.node >= 0) {
        ++pending[i];
        readers[v.node].push_back(int(i));
      }
  // Among the nodes that are ready, take the earliest in the document, so generated code follows
  // the document where the data flow allows.
  std::priority_queue<int, std::vector<int>, std::greater<int>> ready;
  for (size_t i = 0; i < n; ++i)
    if (pending[i] == 0) ready.push(int(i));
  order.clear();
  order.reserve(n);
  while (!ready.empty()) {
    int i = ready.top();
    ready.pop();
    order.push_back(i);
    for (int r : readers[i])
      if (--pending[r] == 0) ready.push(r);
  }
  if (order.size() == n) return true;
  // Every node left has an unordered input. Walk inputs from each such node until a node repeats.
  std::vector<int> state(n, 0);  // 0 unvisited, 1 on the current walk, 2 done
  for (size_t start = 0; start < n; ++start) {
    if (pending[start] == 0 || state[start] != 0) continue;
    std::vector<int> walk;
    int cur = int(start);
    while (state[cur] == 0) {
      state[cur] = 1;
      walk.push_back(cur);
      int next = -1;
      for (const auto& [port, v] : graph.nodes[cur].inputs)
        if (v.kind == InputValue::Kind::Node && v.node >= 0 && pending[v.node] > 0) {
          next = v.node;
          break;
        }
      cur = next;
      if (cur < 0) break;
    }
    if (cur >= 0 && state[cur] == 1) {
      // The cycle is walk[pos..]; the walk follows inputs, so print it in data-flow order.
      auto pos = std::find(walk.begin(), walk.end(), cur);
      std::vector<int> cycle(pos, walk.end());
      std::reverse(cycle.begin(), cycle.end());
      // Start the description at the cycle's first node in document order.
      auto first = std::min_element(cycle.begin(), cycle.end());
      std::rotate(cycle.begin(), first, cycle.end());
      std::string text;
      for (int c : cycle) text += "'" + graph.nodes[c].id + "' -> ";
      text += "'" + graph.nodes[cycle[0]].id + "'";
      diags.error(graph.file, graph.nodes[cycle[0]].pointer, "cycle: " + text);
    }
    for (int w : walk) state[w] = 2;
  }
  return false;
}

class Checker {
 public:
  // `reported`: the definitions whose body errors this graph has reported (once, at the first use).
  Checker(const GraphDoc& graph, DiagnosticList& diags, const OpDef* compound, Type generic,
          std::set<const OpDef*>& reported)
      : graph_(graph), diags_(diags), compound_(compound), generic_(generic), reported_(reported) {}

  NodeTyping check(const NodeDoc& node, const std::vector<NodeTyping>& typed) {
    NodeTyping t;
    if (node.op == "parameter") {
      t.ok = true;
      t.result = *node.parameterType;
      return t;
    }
    if (node.op == "constant") {
      t.ok = true;
      t.result = constantType(*node.constant);
      return t;
    }
    if (node.op == "static_switch") return checkStaticSwitch(node, typed);
    const OpDef& op = *node.def;
    bool ok = true, upstreamOk = true;
    // Connected types, port by port.
    for (const PortDef& port : op.inputs) {
      PortTyping pt;
      pt.port = &port;
      pt.value = node.input(port.name);
      if (pt.value) {
        std::optional<Type> actual = valueType(*pt.value, typed);
        if (!actual) {
          upstreamOk = false;
          continue;
        }
        pt.actual = *actual;
      } else if (!port.optional) {
        diags_.error(graph_.file, jsonPointerAppend(node.pointer + "/inputs", port.name),
                     "missing input '" + port.name + "' of op '" + op.name + "'");
        ok = false;
        continue;
      } else if (port.defaultConstant) {
        pt.actual = vectorType(port.defaultConstant->scalar, port.defaultConstant->width);
      } else if (!port.defaultOp.empty()) {
        // The default op's own type: a colour port's default may be a float4 input.
        const OpDef* def = NodeLibrary::builtin().find(port.defaultOp);
        pt.actual = def && def->outputRule == OutputRule::Concrete ? def->outputType : port.type;
      } else {
        continue;  // an absent optional port (combine)
      }
      t.ports.push_back(pt);
    }
    // With an input of unknown type (an upstream error) or a missing one, the other ports are still
    // checked where that needs no generic type: their errors are independent of the unknown one.
    const bool partial = !upstreamOk || !ok;
    // The generic type T (generic_type.h's rule): its element from the first generic input that
    // is not a number literal, its width from the first vector among them.
    const Type generic = genericType(op, t.ports);
    const Scalar genericScalar = scalarOf(generic);
    const bool scalarAllowed = std::find(op.genericScalars.begin(), op.genericScalars.end(), genericScalar) !=
                               op.genericScalars.end();
    bool reportedScalar = false;
    for (PortTyping& pt : t.ports) {
      const std::string where = pt.value ? pt.value->pointer : node.pointer;
      const std::string from = pt.value ? source(graph_, *pt.value) : std::string(" (default)");
      switch (pt.port->kind) {
        case PortKind::Generic:
          pt.target = generic;
          if (!isValue(pt.actual)) {
            diags_.error(graph_.file, where, "expected a numeric value, got " + typeText(pt.actual) + from);
            ok = false;
            break;
          }
          if (partial) break;  // T is not known: the other inputs' errors are reported alone
          if (!scalarAllowed) {
            if (!reportedScalar)
              diags_.error(graph_.file, where,
                           "'" + op.name + "' takes " + scalarList(op.genericScalars) + " values, got " +
                               typeText(pt.actual) + from);
            reportedScalar = true;
            ok = false;
          } else if (const std::string problem = literalProblem(pt, generic); !problem.empty()) {
            diags_.error(graph_.file, where, problem);
            ok = false;
          } else if (const Type as = adoptedType(pt, generic);
                     as != generic && !(widthOf(as) == 1 && scalarOf(as) == genericScalar)) {
            diags_.error(graph_.file, where,
                         "expected " + typeText(generic) + ", got " + typeText(pt.actual) + from);
            ok = false;
          }
          break;
        case PortKind::Condition:
          if (pt.actual != Type::Bool && pt.actual != vectorType(Scalar::Bool, widthOf(generic))) {
            diags_.error(graph_.file, where,
                         "expected bool or " + typeText(vectorType(Scalar::Bool, widthOf(generic))) +
                             ", got " + typeText(pt.actual) + from);
            ok = false;
          }
          pt.target = pt.actual;
          break;
        case PortKind::Point:
          if (pt.actual != Type::Float2 && pt.actual != Type::Float3) {
            diags_.error(graph_.file, where, "expected float2 or float3, got " + typeText(pt.actual) + from);
            ok = false;
          }
          pt.target = pt.actual;
          break;
        case PortKind::AnyNumeric:
        case PortKind::AnyValue:
          if (!isValue(pt.actual)) {
            diags_.error(graph_.file, where, "expected a numeric value, got " + typeText(pt.actual) + from);
            ok = false;
          }
          pt.target = pt.actual;
          break;
        case PortKind::Color:
          if (pt.actual != Type::Float && pt.actual != Type::Float3 && pt.actual != Type::Float4) {
            diags_.error(graph_.file, where,
                         "expected a float3 or float4 colour, got " + typeText(pt.actual) + from);
            ok = false;
          }
          pt.target = pt.actual == Type::Float3 ? Type::Float3 : Type::Float4;
          break;
        case PortKind::Matrix:
        case PortKind::MatrixOperand:
          ok &= checkMatrixPort(graph_, pt, where, from, diags_);
          break;
        case PortKind::Concrete:
          if (pt.actual != pt.port->type && !(pt.actual == Type::Float && isNumeric(pt.port->type))) {
            diags_.error(graph_.file, where,
                         "expected " + typeText(pt.port->type) + ", got " + typeText(pt.actual) + from);
            ok = false;
          }
          pt.target = pt.port->type;
          break;
      }
    }
    if (!ok || partial) return t;
    if (op.isDefinition()) return checkDefinitionUse(node, op, generic, t);
    switch (op.outputRule) {
      case OutputRule::Generic:
        t.result = generic;
        break;
      case OutputRule::Concrete:
        t.result = op.outputType;
        break;
      case OutputRule::BoolOfGeneric:
        t.result = vectorType(Scalar::Bool, widthOf(generic));
        break;
      case OutputRule::Convert:
        t.result = vectorType(op.outputScalar, widthOf(t.ports[0].actual));
        break;
      case OutputRule::LightField:
        t.result = lightFields()[node.lightField].type;
        break;
      case OutputRule::Color:
        t.result = Type::Float4;
        for (const PortTyping& pt : t.ports)
          if (pt.port->kind == PortKind::Color) {
            t.result = pt.target;
            break;
          }
        break;
      case OutputRule::Components: {  // separate: x, y, z, w as far as the input is wide
        const Type in = t.ports[0].actual;
        t.outputs.assign(size_t(widthOf(in)), vectorType(scalarOf(in), 1));
        t.result = t.outputs[0];
        if (!componentsRead(node, in)) return t;
        break;
      }
      case OutputRule::Swizzle: {
        const int width = widthOf(t.ports[0].actual);
        for (char c : node.components) {
          const int index = c == 'x' || c == 'r'   ? 0
                            : c == 'y' || c == 'g' ? 1
                            : c == 'z' || c == 'b' ? 2
                                                   : 3;
          if (index >= width) {
            diags_.error(
                graph_.file, node.pointer + "/components",
                std::string("component '") + c + "' is out of range for " + typeText(t.ports[0].actual));
            return t;
          }
        }
        t.result = vectorType(scalarOf(t.ports[0].actual), int(node.components.size()));
        break;
      }
      case OutputRule::Concat: {
        int width = 0;
        for (const PortTyping& pt : t.ports) width += widthOf(pt.actual);
        if (t.ports.empty()) {
          diags_.error(graph_.file, node.pointer, "combine needs at least one of the inputs x, y, z, w");
          return t;
        }
        if (width < 2 || width > 4) {
          diags_.error(graph_.file, node.pointer,
                       "combine makes " + std::to_string(width) +
                           (width == 1 ? " component" : " components") + "; it needs 2 to 4");
          return t;
        }
        // The element of the first input that is not a number literal: literals adopt it.
        Scalar element = Scalar::Float;
        for (const PortTyping& pt : t.ports)
          if (!isNumberLiteral(pt)) {
            element = scalarOf(pt.actual);
            break;
          }
        for (const PortTyping& pt : t.ports) {
          const std::string problem = literalProblem(pt, vectorType(element, 1));
          const bool literal = isNumberLiteral(pt) && problem.empty();
          if (!problem.empty() || (!literal && scalarOf(pt.actual) != element)) {
            diags_.error(graph_.file, pt.value ? pt.value->pointer : node.pointer,
                         !problem.empty() ? problem
                                          : "combine's inputs share one element type: expected " +
                                                std::string(scalarName(element)) + " components, got " +
                                                typeText(pt.actual) + source(graph_, *pt.value));
            return t;
          }
        }
        for (PortTyping& pt : t.ports) pt.target = vectorType(element, widthOf(pt.actual));
        t.result = vectorType(element, width);
        break;
      }
      case OutputRule::MatrixProduct:
      case OutputRule::SameMatrix:
      case OutputRule::MatrixColumns:
      case OutputRule::MatrixColumn: {
        std::optional<Type> result = matrixResult(graph_, node, op.outputRule, t.ports, diags_);
        if (!result) return t;
        t.result = *result;
        break;
      }
    }
    t.ok = true;
    return t;
  }

 private:
  // A use of a node definition: its outputs have the types its body gives them at this T; the
  // body's errors are reported through the first use only.
  NodeTyping checkDefinitionUse(const NodeDoc& node, const OpDef& op, Type generic, NodeTyping t) {
    const DiagnosticList* errors = nullptr;
    const GraphTyping* body = definitionTyping(op, generic, &errors);
    if (!body) {
      if (reported_.insert(&op).second)
        diags_.appendThrough(*errors, graph_.file, node.pointer,
                             "in node '" + node.id + "' (op " + op.name + ")");
      return t;
    }
    for (const OutputDef& o : op.outputs)
      t.outputs.push_back(o.generic ? generic : o.type);  // definitionTyping checked the body gives these
    t.result = t.outputs[0];
    t.ok = true;
    return t;
  }

  // A static_switch (static_variants.h): its switch a static parameter, one branch per value of
  // it, all of one type (no broadcast: the branch chosen replaces the switch as it is).
  NodeTyping checkStaticSwitch(const NodeDoc& node, const std::vector<NodeTyping>& typed) {
    NodeTyping t;
    const std::string inputs = node.pointer + "/inputs";
    const InputValue* sw = node.input("switch");
    if (!sw) {
      diags_.error(graph_.file, jsonPointerAppend(inputs, "switch"),
                   "missing input 'switch' of op 'static_switch' (a static parameter)");
      return t;
    }
    if (sw->kind == InputValue::Kind::Node && sw->node < 0) return t;  // unknown: reported by the loader
    const NodeDoc* param = sw->kind == InputValue::Kind::Node ? &graph_.nodes[size_t(sw->node)] : nullptr;
    if (!param || !param->isStatic) {
      diags_.error(
          graph_.file, sw->pointer,
          "a static_switch's 'switch' is a static parameter (\"static\": true), got " +
              (param ? "node '" + param->id + "' (op " + param->op + ")" : std::string("a constant")));
      return t;
    }
    std::string values;
    for (const std::string& v : param->staticValues) values += (values.empty() ? "" : ", ") + v;
    bool ok = true, upstreamOk = true;
    std::optional<Type> type;
    std::string first;
    for (const auto& [port, v] : node.inputs) {
      if (port == "switch") continue;
      if (std::find(param->staticValues.begin(), param->staticValues.end(), port) ==
          param->staticValues.end()) {
        diags_.error(
            graph_.file, v.pointer,
            "'" + port + "' is not a value of static parameter '" + param->id + "' (values: " + values + ")");
        ok = false;
        continue;
      }
      const std::optional<Type> actual = valueType(v, typed);
      if (!actual) {
        upstreamOk = false;
      } else if (!type) {
        type = actual;
        first = port;
      } else if (*actual != *type) {
        diags_.error(graph_.file, v.pointer,
                     "expected " + typeText(*type) + " (the type of branch '" + first + "'), got " +
                         typeText(*actual) + source(graph_, v) +
                         ": every branch of a static_switch has one type");
        ok = false;
      }
    }
    for (const std::string& value : param->staticValues)
      if (!node.input(value)) {
        diags_.error(graph_.file, jsonPointerAppend(inputs, value),
                     "missing branch '" + value + "' of static parameter '" + param->id +
                         "' (values: " + values + ")");
        ok = false;
      }
    t.ok = ok && upstreamOk && type.has_value();
    t.result = type.value_or(Type::Float);
    return t;
  }

  // Every reference to a component output of `node` (a separate) names a component its input
  // has: "n.z" of a float2 is one error at the reference.
  bool componentsRead(const NodeDoc& node, Type in) {
    const int self = graph_.index.at(node.id);
    bool ok = true;
    auto check = [&](const InputValue& v) {
      if (v.kind != InputValue::Kind::Node || v.node != self || v.output < widthOf(in)) return;
      diags_.error(graph_.file, v.pointer,
                   "node '" + node.id + "' separates a " + typeText(in) + ": it has no output '" +
                       node.def->outputs[size_t(v.output)].name + "'");
      ok = false;
    };
    for (const NodeDoc& n : graph_.nodes)
      for (const auto& [port, v] : n.inputs) check(v);
    check(graph_.output);
    if (graph_.displacement) check(*graph_.displacement);
    if (compound_)
      for (const OutputDef& o : compound_->outputs)
        if (o.node == self && o.output >= widthOf(in)) {
          diags_.error(compound_->file, o.pointer,
                       "output '" + o.name + "' reads '" + o.result + "', but node '" + node.id +
                           "' separates a " + typeText(in));
          ok = false;
        }
    return ok;
  }

  std::optional<Type> valueType(const InputValue& v, const std::vector<NodeTyping>& typed) {
    switch (v.kind) {
      case InputValue::Kind::Constant:
        return vectorType(v.constant.scalar, v.constant.width);
      case InputValue::Kind::Node:
        // An unresolved reference (already reported by the loader) has no type, like an erroneous node.
        if (v.node < 0 || !typed[v.node].ok) return std::nullopt;
        return outputType(typed[v.node], v.output);
      case InputValue::Kind::Port: {
        const PortDef* p = compound_ ? compound_->port(v.port) : nullptr;
        if (!p) return std::nullopt;
        return p->kind == PortKind::Generic ? generic_ : p->type;
      }
    }
    return std::nullopt;
  }

  const GraphDoc& graph_;
  DiagnosticList& diags_;
  const OpDef* compound_;
  Type generic_;  // the type of the compound's generic ports in this instance
  std::set<const OpDef*>& reported_;
};

// An op of the wrong domain for the graph's kind (formats: post-process graphs): a material has no
// rendered image to read, a post-process no surface.
void checkDomain(const GraphDoc& graph, const NodeDoc& n, const NodeTyping& typed, DiagnosticList& diags) {
  const bool post = graph.kind == GraphKind::PostProcess;
  if (post && n.op == "parameter" && typed.ok && typed.result == Type::Texture2D)
    diags.error(graph.file, n.pointer, "a post-process graph cannot have texture parameters yet");
  if (!n.def) return;  // parameter and constant
  if (!post && n.def->domain == OpDomain::PostProcess)
    diags.error(
        graph.file, n.pointer,
        "'" + n.op +
            "' works on the rendered image: only a post-process graph (\"kind\": \"post_process\") has one");
  const bool derivative = n.op == "ddx" || n.op == "ddy" || n.op == "fwidth";
  if (post && derivative)
    diags.error(graph.file, n.pointer,
                "'" + n.op +
                    "' is a screen-space derivative, which only the fragment stage has; a post-process "
                    "runs in a compute stage");
  else if (post && n.def->domain == OpDomain::Surface)
    diags.error(
        graph.file, n.pointer,
        "'" + n.op + "' reads a surface (its varyings or lights), which a post-process graph does not have");
}

// A transform to or from tangent space reads the mesh's tangents, as the mesh_data "attributes"
// ops do (its def cannot say so: the spaces are fields).
bool readsTangentFrame(const NodeDoc& n) {
  return n.op == "transform" && readsTangentFrame(n.transform);
}

// The nodes `from` reads, itself included.
std::vector<char> reachableFrom(const GraphDoc& graph, int from) {
  std::vector<char> seen(graph.nodes.size(), 0);
  if (from < 0) return seen;
  std::vector<int> stack{from};
  seen[size_t(from)] = 1;
  while (!stack.empty()) {
    const NodeDoc& n = graph.nodes[size_t(stack.back())];
    stack.pop_back();
    for (const auto& [port, v] : n.inputs)
      if (v.kind == InputValue::Kind::Node && v.node >= 0 && !seen[size_t(v.node)]) {
        seen[size_t(v.node)] = 1;
        stack.push_back(v.node);
      }
  }
  return seen;
}

// The displacement is evaluated per vertex of the tessellated surface (in the domain stage): a float
// of the undisplaced surface, before lights and before the geometry stage.
void checkDisplacement(const GraphDoc& graph, const GraphTyping& typing, DiagnosticList& diags) {
  const InputValue& d = *graph.displacement;
  if (graph.kind == GraphKind::PostProcess) {
    diags.error(graph.file, d.pointer, "a post-process graph has no surface to displace");
    return;
  }
  if (d.node < 0) return;  // an unknown node: reported by the loader
  const NodeTyping& t = typing.nodes[size_t(d.node)];
  if (t.ok && outputType(t, d.output) != Type::Float)
    diags.error(graph.file, d.pointer,
                "expected a float, got " + typeText(outputType(t, d.output)) + source(graph, d));
  const std::vector<char> feeds = reachableFrom(graph, d.node);
  for (size_t i = 0; i < graph.nodes.size(); ++i) {
    const NodeDoc& n = graph.nodes[i];
    if (!feeds[i] || !n.def) continue;
    if (n.def->meshData == MeshData::Triangles || n.op == "light_sum" || n.def->perLight)
      diags.error(graph.file, n.pointer,
                  "'" + n.op +
                      "' cannot feed the displacement: it is evaluated per vertex of the tessellated "
                      "surface, before the lights and the geometry stage");
    else if (n.def->meshData == MeshData::Attributes || readsTangentFrame(n))
      diags.error(graph.file, n.pointer,
                  "'" + n.op +
                      "' cannot feed the displacement: it reads a mesh attribute (tangent, color or uv1) "
                      "that the tessellation stages interpolate only after displacing");
    else if (n.op == "ddx" || n.op == "ddy" || n.op == "fwidth")
      diags.error(graph.file, n.pointer,
                  "'" + n.op +
                      "' cannot feed the displacement: screen-space derivatives exist only in the "
                      "fragment stage, and the displacement is evaluated per vertex");
    else if (n.def->fragmentOnly)  // frag_coord, front_facing, and compounds over them or derivatives
      diags.error(graph.file, n.pointer,
                  "'" + n.op + "' cannot feed the displacement: it exists only in the fragment stage");
  }
  // Displacement moves the surface along its normal and recomputes the normal for lighting; an unlit
  // output that reads no normal would show none of it but the silhouette.
  if (graph.output.node >= 0) {
    const std::vector<char> shades = reachableFrom(graph, graph.output.node);
    bool readsNormal = false;
    for (size_t i = 0; i < graph.nodes.size(); ++i)
      readsNormal |= shades[i] && (graph.nodes[i].op == "world_normal" ||
                                   graph.nodes[i].op == "face_normal" || graph.nodes[i].op == "phong");
    if (!readsNormal)
      diags.error(graph.file, d.pointer,
                  "the output '" + graph.nodes[size_t(graph.output.node)].id +
                      "' is unlit and reads no normal, so the displaced normal would go unused: light it "
                      "(phong, or world_normal) or drop the displacement");
  }
}

// A static parameter is fixed at compile time: only a static_switch's 'switch' reads it. The
// output and the displacement, read through static switches, end at nodes (a constant branch there
// would leave the graph's output a constant, which a graph cannot name).
void checkStaticReads(const GraphDoc& graph, DiagnosticList& diags) {
  auto isStatic = [&](const InputValue& v) {
    return v.kind == InputValue::Kind::Node && v.node >= 0 && graph.nodes[size_t(v.node)].isStatic;
  };
  for (const NodeDoc& n : graph.nodes)
    for (const auto& [port, v] : n.inputs)
      if (isStatic(v) && !(n.op == "static_switch" && port == "switch"))
        diags.error(graph.file, v.pointer,
                    "static parameter '" + graph.nodes[size_t(v.node)].id +
                        "' is fixed at compile time: only a static_switch's 'switch' reads it");
  std::vector<const InputValue*> ends;  // the values the output and the displacement may become
  if (graph.output.kind == InputValue::Kind::Node) ends.push_back(&graph.output);
  if (graph.displacement && graph.displacement->kind == InputValue::Kind::Node)
    ends.push_back(&*graph.displacement);
  std::set<int> seen;
  while (!ends.empty()) {
    const InputValue& v = *ends.back();
    ends.pop_back();
    if (v.kind == InputValue::Kind::Constant) {
      diags.error(graph.file, v.pointer,
                  "this branch becomes the graph's output (or displacement), which is a node: make the "
                  "constant a node (\"op\": \"constant\")");
      continue;
    }
    if (isStatic(v)) {
      diags.error(graph.file, v.pointer,
                  "static parameter '" + graph.nodes[size_t(v.node)].id +
                      "' is fixed at compile time: it cannot be the output");
      continue;
    }
    if (v.kind != InputValue::Kind::Node || v.node < 0 || !seen.insert(v.node).second) continue;
    const NodeDoc& n = graph.nodes[size_t(v.node)];
    if (n.op == "static_switch")
      for (const auto& [port, branch] : n.inputs)
        if (port != "switch") ends.push_back(&branch);
  }
}

}  // namespace

std::optional<GraphTyping> typeCheck(const GraphDoc& graph, DiagnosticList& diags, const OpDef* compound,
                                     Type generic) {
  const size_t errorsBefore = diags.errorCount();
  GraphTyping result;
  if (!topologicalOrder(graph, result.order, diags)) return std::nullopt;
  result.nodes.resize(graph.nodes.size());
  // Type in topological order, but report in document order.
  std::vector<DiagnosticList> perNode(graph.nodes.size());
  std::set<const OpDef*> reported;
  for (int i : result.order) {
    Checker checker(graph, perNode[i], compound, generic, reported);
    result.nodes[i] = checker.check(graph.nodes[i], result.nodes);
    if (!compound) checkDomain(graph, graph.nodes[i], result.nodes[i], perNode[i]);
  }
  // An input that reads a static parameter is reported once, by checkStaticReads: its type (a
  // bool, or an enum's index) is no value to check against the port.
  std::set<std::string> staticReads;
  if (!compound)
    for (const NodeDoc& n : graph.nodes)
      for (const auto& [port, v] : n.inputs)
        if (v.kind == InputValue::Kind::Node && v.node >= 0 && graph.nodes[size_t(v.node)].isStatic &&
            !(n.op == "static_switch" && port == "switch"))
          staticReads.insert(v.pointer);
  for (const DiagnosticList& d : perNode)
    for (const Diagnostic& item : d.all()) {
      if (staticReads.count(item.pointer)) continue;
      if (item.severity == Severity::Error)
        diags.error(item.file, item.pointer, item.message, item.trace);
      else
        diags.warning(item.file, item.pointer, item.message);
    }
  if (!compound) checkStaticReads(graph, diags);
  // Per-light values: light_sum ends them.
  for (int i : result.order) {
    const NodeDoc& n = graph.nodes[i];
    if (n.op == "light_sum") continue;
    bool p = n.def && n.def->perLight;
    for (const auto& [port, v] : n.inputs)
      p |= v.kind == InputValue::Kind::Node && v.node >= 0 && result.nodes[v.node].perLight;
    result.nodes[i].perLight = p;
  }
  // A per-light value that reaches the output without passing a light_sum is an error, reported at
  // the per-light ops it comes from.
  if (graph.output.node >= 0) {
    std::vector<char> seen(graph.nodes.size(), 0);
    std::vector<int> stack{graph.output.node};
    seen[graph.output.node] = 1;
    while (!stack.empty()) {
      int i = stack.back();
      stack.pop_back();
      const NodeDoc& n = graph.nodes[i];
      if (n.op == "light_sum" || !result.nodes[i].perLight) continue;
      for (const auto& [port, v] : n.inputs)
        if (v.kind == InputValue::Kind::Node && v.node >= 0 && !seen[v.node]) {
          seen[v.node] = 1;
          stack.push_back(v.node);
        }
    }
    for (size_t i = 0; i < graph.nodes.size(); ++i) {
      const NodeDoc& n = graph.nodes[i];
      if (seen[i] && n.def && n.def->perLight)
        diags.error(graph.file, n.pointer,
                    "'" + n.op + "' is a per-light op: it can only be used inside a light_sum");
    }
    const NodeTyping& out = result.nodes[graph.output.node];
    const Type outType = outputType(out, graph.output.output);
    if (graph.kind == GraphKind::PostProcess && out.ok && outType != Type::Float4)
      diags.error(graph.file, graph.output.pointer,
                  "a post-process graph's output is a float4 colour, got " + typeText(outType) +
                      source(graph, graph.output));
    else if (out.ok && outType != Type::Surface && outType != Type::Float4)
      diags.error(graph.file, graph.output.pointer,
                  "expected a surface or a float4, got " + typeText(outType) + source(graph, graph.output));
    result.outputType = outType;
  }
  if (!compound && graph.displacement) checkDisplacement(graph, result, diags);
  if (!compound && graph.spriteSize)  // the sprite geometry stage makes squares, not the mesh's triangles
    for (const NodeDoc& n : graph.nodes) {
      if (!n.def) continue;
      if (n.def->meshData == MeshData::Triangles)
        diags.error(graph.file, n.pointer,
                    "'" + n.op + "' reads the mesh's triangles, and a sprite material draws points");
      else if (n.def->meshData == MeshData::Attributes || readsTangentFrame(n))
        diags.error(graph.file, n.pointer,
                    "'" + n.op +
                        "' reads a mesh attribute (tangent, color or uv1), and a sprite material's "
                        "points have none");
    }
  if (diags.errorCount() != errorsBefore) return std::nullopt;
  return result;
}

// One definition's body typings, by the type of its "T" inputs.
struct DefinitionTypings {
  struct Entry {
    std::optional<GraphTyping> typing;
    DiagnosticList errors;
  };
  std::mutex mutex;
  std::map<Type, Entry> byGeneric;
};

std::shared_ptr<DefinitionTypings> makeDefinitionTypings() {
  return std::make_shared<DefinitionTypings>();
}

const GraphTyping* definitionTyping(const OpDef& def, Type generic, const DiagnosticList** errors) {
  DefinitionTypings& cache = *def.typings;
  std::lock_guard<std::mutex> lock(cache.mutex);
  auto it = cache.byGeneric.find(generic);
  if (it == cache.byGeneric.end()) {
    DefinitionTypings::Entry entry;
    entry.typing = typeCheck(*def.body, entry.errors, &def, generic);
    // The results have the declared types (at this T).
    for (const OutputDef& o : def.outputs) {
      if (!entry.typing) break;
      Type actual = generic;
      if (o.node >= 0) {
        const NodeTyping& n = entry.typing->nodes[size_t(o.node)];
        actual = outputType(n, o.output);
      } else if (const PortDef* p = def.port(o.result.substr(1)); p && p->kind != PortKind::Generic) {
        actual = p->type;
      }
      const Type declared = o.generic ? generic : o.type;
      if (actual != declared)
        entry.errors.error(def.file, o.pointer,
                           "output '" + o.name + "' is declared " +
                               (o.generic ? "T (" + typeText(generic) + " here)" : typeText(declared)) +
                               ", but its result '" + o.result + "' is " + typeText(actual));
    }
    if (entry.errors.hasErrors()) entry.typing.reset();
    it = cache.byGeneric.emplace(generic, std::move(entry)).first;
  }
  if (errors) *errors = &it->second.errors;
  return it->second.typing ? &*it->second.typing : nullptr;
}

}  // namespace fenyx
