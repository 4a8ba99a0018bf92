#include "frontend/node_library.h"

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <set>

#include "base/json.h"
#include "frontend/graph_document.h"
#include "ir/op_table.h"

namespace fenyx {

extern const char kStdlibNodesJson[];

namespace {

constexpr const char* kLibraryFile = "stdlib/nodes.json";

bool parsePortSpec(const std::string& spec, PortDef& port) {
  std::string s = spec;
  if (!s.empty() && s.back() == '?') {
    port.optional = true;
    s.pop_back();
  }
  if (s == "T") {
    port.kind = PortKind::Generic;
    return true;
  }
  if (s == "N") {
    port.kind = PortKind::AnyNumeric;
    return true;
  }
  if (s == "B") {
    port.kind = PortKind::Condition;
    return true;
  }
  if (s == "A") {
    port.kind = PortKind::AnyValue;
    return true;
  }
  if (s == "color") {
    port.kind = PortKind::Color;
    port.type = Type::Float4;  // what the compound's body reads
    return true;
  }
  if (s == "float2|float3") {
    port.kind = PortKind::Point;
    return true;
  }
  if (s == "matrix") {
    port.kind = PortKind::Matrix;
    return true;
  }
  if (s == "matrix|vector") {
    port.kind = PortKind::MatrixOperand;
    return true;
  }
  std::optional<Type> t = parseTypeName(s);
  if (!t) return false;
  port.kind = PortKind::Concrete;
  port.type = *t;
  return true;
}

bool parseOutputSpec(const std::string& spec, OpDef& op) {
  if (spec == "T")
    op.outputRule = OutputRule::Generic;
  else if (spec == "swizzle")
    op.outputRule = OutputRule::Swizzle;
  else if (spec == "concat")
    op.outputRule = OutputRule::Concat;
  else if (spec == "light_field")
    op.outputRule = OutputRule::LightField;
  else if (spec == "color")
    op.outputRule = OutputRule::Color;
  else if (spec == "bool_T")
    op.outputRule = OutputRule::BoolOfGeneric;
  else if (spec == "float_A" || spec == "int_A" || spec == "uint_A") {
    op.outputRule = OutputRule::Convert;
    op.outputScalar = spec[0] == 'f' ? Scalar::Float : spec[0] == 'i' ? Scalar::Int : Scalar::Uint;
  } else if (spec == "components")
    op.outputRule = OutputRule::Components;
  else if (spec == "mul")
    op.outputRule = OutputRule::MatrixProduct;
  else if (spec == "matrix")
    op.outputRule = OutputRule::SameMatrix;
  else if (spec == "columns")
    op.outputRule = OutputRule::MatrixColumns;
  else if (spec == "column")
    op.outputRule = OutputRule::MatrixColumn;
  else if (std::optional<Type> t = parseTypeName(spec))
    op.outputType = *t;
  else
    return false;
  return true;
}

}  // namespace

const PortDef* OpDef::port(const std::string& portName) const {
  for (const PortDef& p : inputs)
    if (p.name == portName) return &p;
  return nullptr;
}

const std::vector<LightFieldInfo>& lightFields() {
  static const std::vector<LightFieldInfo> fields = {
      {"type", Type::Float, "lightParams", ".x"},
      {"position", Type::Float3, "lightPosition", ".xyz"},
      {"direction", Type::Float3, "lightDirection", ".xyz"},
      {"diffuse", Type::Float4, "lightDiffuse", ""},
      {"specular", Type::Float4, "lightSpecular", ""},
      {"attenuation", Type::Float3, "lightAttenuation", ".xyz"},
      {"cos_outer", Type::Float, "lightParams", ".y"},
      {"cos_inner", Type::Float, "lightParams", ".z"},
  };
  return fields;
}

std::optional<int> findLightField(const std::string& name) {
  const auto& fields = lightFields();
  for (size_t i = 0; i < fields.size(); ++i)
    if (name == fields[i].name) return int(i);
  return std::nullopt;
}

const OpDef* NodeLibrary::find(const std::string& name) const {
  if (auto it = ops_.find(name); it != ops_.end()) return it->second.get();
  if (auto it = definitions_.find(name); it != definitions_.end()) return it->second.get();
  return parent_ ? parent_->find(name) : nullptr;
}

std::shared_ptr<NodeLibrary> NodeLibrary::scopeOver(const NodeLibrary& parent) {
  auto scope = std::shared_ptr<NodeLibrary>(new NodeLibrary);
  scope->parent_ = &parent;
  return scope;
}

void NodeLibrary::addDefinition(std::shared_ptr<const OpDef> op) {
  const std::string name = op->name;
  definitions_.emplace(name, std::move(op));
}

int outputIndex(const OpDef* def, const std::string& name) {
  if (!def || def->outputs.empty()) return name == "out" ? 0 : -1;
  for (size_t i = 0; i < def->outputs.size(); ++i)
    if (def->outputs[i].name == name) return int(i);
  return -1;
}

std::vector<std::string> outputNames(const OpDef* def) {
  if (!def || def->outputs.empty()) return {"out"};
  std::vector<std::string> names;
  for (const OutputDef& o : def->outputs) names.push_back(o.name);
  return names;
}

std::vector<std::string> NodeLibrary::publicOpNames() const {
  std::vector<std::string> names{"constant", "parameter"};
  for (const auto& [name, op] : ops_)
    if (!op->internal) names.push_back(name);
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::string> NodeLibrary::primitiveNames() const {
  std::vector<std::string> names;
  for (const auto& [name, op] : ops_)
    if (op->primitive && !op->expanded) names.push_back(name);
  return names;
}

std::unique_ptr<NodeLibrary> NodeLibrary::fromJson(const std::string& text, std::string& error) {
  auto lib = std::unique_ptr<NodeLibrary>(new NodeLibrary);
  JsonParseResult parsed = parseJson(text);
  if (!parsed.value) {
    error = parsed.error;
    return nullptr;
  }
  const JsonValue* ops = parsed.value->find("ops");
  if (!ops || !ops->isObject()) {
    error = "the library has no 'ops' object";
    return nullptr;
  }
  // Pass 1: signatures, so that bodies may name ops defined after them.
  for (const auto& [name, def] : ops->members) {
    auto op = std::make_unique<OpDef>();
    op->name = name;
    const JsonValue* primitive = def.find("primitive");
    op->primitive = primitive && primitive->boolean;
    const JsonValue* expanded = def.find("expanded");
    op->expanded = expanded && expanded->boolean;
    const JsonValue* internal = def.find("internal");
    op->internal = internal && internal->boolean;
    // Named outputs of a stdlib op ("n.y" reads the second): their types come from the output rule.
    if (const JsonValue* outputs = def.find("outputs")) {
      for (const JsonValue& o : outputs->isArray() ? outputs->items : std::vector<JsonValue>{}) {
        if (!o.isString() || o.string.empty()) {
          error = "op '" + name + "': 'outputs' lists output names";
          return nullptr;
        }
        OutputDef out;
        out.name = o.string;
        op->outputs.push_back(std::move(out));
      }
      if (op->outputs.empty()) {
        error = "op '" + name + "': 'outputs' must be a non-empty array";
        return nullptr;
      }
    }
    const JsonValue* perLight = def.find("per_light");
    op->perLight = perLight && perLight->boolean;
    const JsonValue* fragmentOnly = def.find("fragment_only");
    op->fragmentOnly = fragmentOnly && fragmentOnly->boolean;
    if (const JsonValue* meshData = def.find("mesh_data")) {
      if (meshData->isString() && meshData->string == "triangles")
        op->meshData = MeshData::Triangles;
      else if (meshData->isString() && meshData->string == "attributes")
        op->meshData = MeshData::Attributes;
      else {
        error = "op '" + name + "' has an unknown mesh_data (triangles, attributes)";
        return nullptr;
      }
    }
    if (const JsonValue* domain = def.find("domain")) {
      if (domain->isString() && domain->string == "surface")
        op->domain = OpDomain::Surface;
      else if (domain->isString() && domain->string == "post_process")
        op->domain = OpDomain::PostProcess;
      else {
        error = "op '" + name + "' has an unknown domain (domains: surface, post_process)";
        return nullptr;
      }
    }
    if (const JsonValue* types = def.find("types")) {
      op->genericScalars.clear();
      for (const JsonValue& t : types->isArray() ? types->items : std::vector<JsonValue>{}) {
        const std::optional<Type> scalar = t.isString() ? parseTypeName(t.string) : std::nullopt;
        if (!scalar || widthOf(*scalar) != 1) {
          error = "op '" + name + "': 'types' lists scalar type names (float, int, uint, bool)";
          return nullptr;
        }
        op->genericScalars.push_back(scalarOf(*scalar));
      }
      if (op->genericScalars.empty()) {
        error = "op '" + name + "': 'types' must be a non-empty array";
        return nullptr;
      }
    }
    const JsonValue* inputs = def.find("inputs");
    const JsonValue* output = def.find("output");
    if (!inputs || !inputs->isObject() || !output || !output->isString() ||
        !parseOutputSpec(output->string, *op)) {
      error = "op '" + name + "' needs 'inputs' and a valid 'output'";
      return nullptr;
    }
    for (const auto& [portName, spec] : inputs->members) {
      PortDef port;
      port.name = portName;
      bool ok = false;
      if (spec.isString()) {
        ok = parsePortSpec(spec.string, port);
      } else if (spec.isObject() && spec.find("type") && spec.find("type")->isString()) {
        ok = parsePortSpec(spec.find("type")->string, port);
        if (const JsonValue* d = spec.find("default")) {
          port.optional = true;
          DiagnosticList diags;
          if (d->isObject() && d->find("op") && d->find("op")->isString()) {
            port.defaultOp = d->find("op")->string;
          } else {
            InputValue iv;
            ok &= readValue(*d, "", kLibraryFile, true, iv, diags) && iv.kind == InputValue::Kind::Constant;
            port.defaultConstant = iv.constant;
          }
        }
      }
      if (!ok) {
        error = "op '" + name + "': bad input '" + portName + "'";
        return nullptr;
      }
      op->inputs.push_back(std::move(port));
    }
    lib->ops_.emplace(name, std::move(op));
  }
  // Pass 2: compound bodies.
  for (const auto& [name, def] : ops->members) {
    OpDef& op = *lib->ops_.at(name);
    if (op.primitive) continue;
    const JsonValue* nodes = def.find("nodes");
    const JsonValue* result = def.find("result");
    if (!nodes || !result || !result->isString()) {
      error = "compound '" + name + "' needs 'nodes' and 'result'";
      return nullptr;
    }
    auto body = std::make_shared<GraphDoc>();
    body->file = kLibraryFile;
    body->name = name;
    DiagnosticList diags;
    readNodes(*nodes, "/ops/" + name + "/nodes", kLibraryFile, NodeTable::Stdlib, lib.get(), *body, diags);
    for (NodeDoc& node : body->nodes)
      for (auto& [port, value] : node.inputs) {
        if (value.kind == InputValue::Kind::Port && !op.port(value.port))
          diags.error(kLibraryFile, value.pointer, "unknown interface input '" + value.port + "'");
        resolveReference(*body, value, diags);
      }
    op.result = result->string;
    if (op.result.empty() ||
        (op.result[0] == '$' ? !op.port(op.result.substr(1)) : !body->index.count(op.result)))
      diags.error(kLibraryFile, "/ops/" + name + "/result", "unknown result '" + op.result + "'");
    if (diags.hasErrors()) {
      error = diags.format();
      return nullptr;
    }
    op.body = std::move(body);
  }
  // A port's default op is instantiated with no arguments: it must exist and take no inputs.
  for (const auto& [name, op] : lib->ops_)
    for (const PortDef& port : op->inputs)
      if (!port.defaultOp.empty()) {
        const auto it = lib->ops_.find(port.defaultOp);
        if (it == lib->ops_.end() || !it->second->inputs.empty()) {
          error = "op '" + name + "': the default of input '" + port.name +
                  "' must be an op without inputs, not '" + port.defaultOp + "'";
          return nullptr;
        }
      }
  // Pass 3: an op is per-light when its body reads a per-light op outside any light_sum.
  std::set<std::string> visiting;
  std::function<bool(OpDef&)> resolvePerLight = [&](OpDef& op) -> bool {
    if (op.primitive || op.perLight) return op.perLight;
    if (!visiting.insert(op.name).second) return false;  // compound cycles are reported by the tests
    std::vector<char> perLight(op.body->nodes.size(), 0);
    // Body nodes are few; iterate to a fixed point instead of sorting.
    for (bool changed = true; changed;) {
      changed = false;
      for (size_t i = 0; i < op.body->nodes.size(); ++i) {
        const NodeDoc& n = op.body->nodes[i];
        if (perLight[i] || n.op == "light_sum") continue;
        bool p = n.def && resolvePerLight(const_cast<OpDef&>(*n.def));
        for (const auto& [port, value] : n.inputs)
          p |= value.kind == InputValue::Kind::Node && perLight[value.node];
        if (p) perLight[i] = changed = true;
      }
    }
    op.perLight = op.result[0] != '$' && perLight[op.body->index.at(op.result)];
    return op.perLight;
  };
  for (auto& [name, op] : lib->ops_) resolvePerLight(*op);
  // Pass 4: a compound has the domain of the ops of its body (phong reads the surface).
  std::function<OpDomain(const OpDef&)> domainOf = [&](const OpDef& op) -> OpDomain {
    if (op.primitive || !op.body) return op.domain;
    for (const NodeDoc& n : op.body->nodes)
      if (n.def && n.def != &op)
        if (const OpDomain d = domainOf(*n.def); d != OpDomain::Any) return d;
    return OpDomain::Any;
  };
  for (auto& [name, op] : lib->ops_) op->domain = domainOf(*op);
  std::function<MeshData(const OpDef&)> meshDataOf = [&](const OpDef& op) -> MeshData {
    if (op.primitive || !op.body) return op.meshData;
    for (const NodeDoc& n : op.body->nodes)
      if (n.def && n.def != &op)
        if (const MeshData d = meshDataOf(*n.def); d != MeshData::None) return d;
    return MeshData::None;
  };
  for (auto& [name, op] : lib->ops_) op->meshData = meshDataOf(*op);
  std::function<bool(const OpDef&)> fragmentOnlyOf = [&](const OpDef& op) -> bool {
    if (op.primitive || !op.body) return op.fragmentOnly;
    for (const NodeDoc& n : op.body->nodes)
      if (n.def && n.def != &op && fragmentOnlyOf(*n.def)) return true;
    return false;
  };
  for (auto& [name, op] : lib->ops_) op->fragmentOnly = fragmentOnlyOf(*op);
  return lib;
}

const NodeLibrary& NodeLibrary::builtin() {
  static const std::unique_ptr<NodeLibrary> library = [] {
    std::string error;
    auto lib = fromJson(kStdlibNodesJson, error);
    if (!lib) {
      std::fprintf(stderr, "fenyx: internal error: the built-in node library is invalid: %s\n",
                   error.c_str());
      std::abort();
    }
    // A primitive without an IR op could not be compiled: fail at the first graph, not at the
    // first graph that happens to use it.
    for (const std::string& name : lib->primitiveNames())
      if (!ir::findPrimitive(name)) {
        std::fprintf(stderr, "fenyx: internal error: primitive '%s' of the node library has no IR op\n",
                     name.c_str());
        std::abort();
      }
    return lib;
  }();
  return *library;
}

}  // namespace fenyx
