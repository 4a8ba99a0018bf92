#include "frontend/node_definitions.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "base/input_file.h"
#include "base/json.h"
#include "base/names.h"
#include "base/path_policy.h"
#include "frontend/type_check.h"

namespace fs = std::filesystem;

namespace fenyx {

namespace {

constexpr const char* kFields =
    "fenyx, kind, library, name, description, comment, imports, inputs, outputs, nodes, results";

uint64_t saturatingAdd(uint64_t a, uint64_t b) {
  return a > UINT64_MAX - b ? UINT64_MAX : a + b;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// An input's type: "T" (the definition's generic type, float elements) or a type name.
bool readPortType(const JsonValue& v, const std::string& pointer, const std::string& file, PortDef& port,
                  DiagnosticList& diags) {
  if (!v.isString()) {
    diags.error(file, pointer, "expected a type name (\"T\", float, float2, ... texture2d)");
    return false;
  }
  if (v.string == "T") {
    port.kind = PortKind::Generic;
    return true;
  }
  const std::optional<Type> t = parseTypeName(v.string);
  if (!t) {
    diags.error(
        file, pointer,
        "unknown type '" + v.string + "' (\"T\", or a type name: float, float2-4, int, ... texture2d)");
    return false;
  }
  port.kind = PortKind::Concrete;
  port.type = *t;
  return true;
}

// A constant default must be what the input reads: its type, a number for a numeric type (a
// broadcast), or a number for "T".
bool checkDefault(const ConstValue& c, const PortDef& port, const std::string& pointer,
                  const std::string& file, DiagnosticList& diags) {
  const Type t = constantType(c);
  if (port.kind == PortKind::Generic) {
    if (c.width == 1 && c.scalar == Scalar::Float) return true;
    diags.error(file, pointer,
                "the default of a \"T\" input is a number (broadcast to T), got " + std::string(typeName(t)));
    return false;
  }
  if (t == port.type || (t == Type::Float && isNumeric(port.type))) return true;
  diags.error(
      file, pointer,
      "the default is " + std::string(typeName(t)) + ", the input is " + std::string(typeName(port.type)));
  return false;
}

bool readInputs(const JsonValue& inputs, const std::string& file, OpDef& op, DiagnosticList& diags) {
  if (!inputs.isObject()) {
    diags.error(file, "/inputs", "expected an object of inputs (name: type or {\"type\", \"default\"})");
    return false;
  }
  bool ok = true;
  for (const auto& [name, spec] : inputs.members) {
    const std::string pointer = jsonPointerAppend("/inputs", name);
    PortDef port;
    port.name = name;
    if (!isIdentifier(name)) {
      diags.error(file, pointer, "input name '" + name + "' is not an identifier ([A-Za-z_][A-Za-z0-9_]*)");
      ok = false;
      continue;
    }
    if (spec.isString()) {
      ok &= readPortType(spec, pointer, file, port, diags);
      op.inputs.push_back(port);
      continue;
    }
    if (!spec.isObject() || !spec.find("type")) {
      diags.error(file, pointer, "expected a type name or {\"type\": T, \"default\": value}");
      ok = false;
      continue;
    }
    for (const auto& [key, value] : spec.members) {
      (void)value;
      if (key != "type" && key != "default" && key != "description" && key != "comment") {
        diags.error(file, jsonPointerAppend(pointer, key),
                    "unknown field '" + key + "' (fields: type, default, description, comment)");
        ok = false;
      }
    }
    if (!readPortType(*spec.find("type"), pointer + "/type", file, port, diags)) {
      ok = false;
      continue;
    }
    if (const JsonValue* d = spec.find("default")) {
      port.optional = true;
      const std::string defaultPointer = pointer + "/default";
      if (d->isObject()) {
        // {"op": "texcoord"}: a stdlib op without inputs, instantiated where the input is left out.
        const JsonValue* defOp = d->find("op");
        const OpDef* def = defOp && defOp->isString() ? NodeLibrary::builtin().find(defOp->string) : nullptr;
        if (!def || def->internal || !def->inputs.empty() || d->members.size() != 1) {
          diags.error(file, defaultPointer,
                      "expected a constant or {\"op\": NAME}, NAME a stdlib op without inputs (texcoord, "
                      "world_position...)");
          ok = false;
          continue;
        }
        if (port.kind != PortKind::Generic && def->outputRule == OutputRule::Concrete &&
            def->outputType != port.type) {
          diags.error(file, defaultPointer,
                      "'" + def->name + "' gives " + std::string(typeName(def->outputType)) +
                          ", the input is " + std::string(typeName(port.type)));
          ok = false;
          continue;
        }
        port.defaultOp = def->name;
      } else {
        InputValue iv;
        if (!readValue(*d, defaultPointer, file, false, iv, diags)) {
          ok = false;
          continue;
        }
        if (iv.kind != InputValue::Kind::Constant) {
          diags.error(file, defaultPointer, "expected a constant or {\"op\": NAME}");
          ok = false;
          continue;
        }
        if (!checkDefault(iv.constant, port, defaultPointer, file, diags)) {
          ok = false;
          continue;
        }
        port.defaultConstant = iv.constant;
      }
    }
    op.inputs.push_back(port);
  }
  return ok;
}

bool readOutputs(const JsonValue& outputs, const std::string& file, OpDef& op, DiagnosticList& diags) {
  if (!outputs.isObject() || outputs.members.empty()) {
    diags.error(file, "/outputs", "expected an object of one or more outputs (name: type)");
    return false;
  }
  bool ok = true;
  for (const auto& [name, spec] : outputs.members) {
    OutputDef out;
    out.name = name;
    out.pointer = jsonPointerAppend("/outputs", name);
    if (!isIdentifier(name)) {
      diags.error(file, out.pointer,
                  "output name '" + name + "' is not an identifier ([A-Za-z_][A-Za-z0-9_]*)");
      ok = false;
      continue;
    }
    PortDef asPort;
    if (!readPortType(spec, out.pointer, file, asPort, diags)) {
      ok = false;
      continue;
    }
    out.generic = asPort.kind == PortKind::Generic;
    out.type = asPort.type;
    op.outputs.push_back(out);
  }
  if (!op.outputs.empty()) {
    op.outputRule = op.outputs[0].generic ? OutputRule::Generic : OutputRule::Concrete;
    op.outputType = op.outputs[0].type;
  }
  return ok;
}

// "results": one reference per output, to a body node ("n", "n.output") or an input ("$x").
bool readResults(const JsonValue* results, const std::string& file, OpDef& op, GraphDoc& body,
                 DiagnosticList& diags) {
  if (!results || !results->isObject()) {
    diags.error(file, "/results", "expected an object giving each output its node ({\"color\": \"n1\"})");
    return false;
  }
  bool ok = true;
  for (const auto& [name, value] : results->members) {
    const std::string pointer = jsonPointerAppend("/results", name);
    auto out = std::find_if(op.outputs.begin(), op.outputs.end(),
                            [&](const OutputDef& o) { return o.name == name; });
    if (out == op.outputs.end()) {
      diags.error(file, pointer,
                  "'" + name + "' is not an output (outputs: " + joined(outputNames(&op)) + ")");
      ok = false;
      continue;
    }
    InputValue iv;
    if (!value.isString() || !readValue(value, pointer, file, true, iv, diags)) {
      if (!value.isString()) diags.error(file, pointer, "expected a reference to a body node or \"$input\"");
      ok = false;
      continue;
    }
    if (iv.kind == InputValue::Kind::Port && !op.port(iv.port)) {
      diags.error(file, pointer, "unknown input '$" + iv.port + "'");
      ok = false;
      continue;
    }
    if (iv.kind == InputValue::Kind::Node && !resolveReference(body, iv, diags)) {
      ok = false;
      continue;
    }
    out->result = value.string;
    out->node = iv.kind == InputValue::Kind::Node ? iv.node : -1;
    out->output = iv.output;
  }
  for (const OutputDef& o : op.outputs)
    if (o.result.empty() && !results->find(o.name)) {
      diags.error(file, jsonPointerAppend("/results", o.name),
                  "missing the result of output '" + o.name + "'");
      ok = false;
    }
  return ok;
}

// What the ops of a body make the definition: per-light, of a domain, reading mesh data, fragment-only
// (as node_library.cpp's passes 3 and 4 do for the stdlib's compounds), and its inlined size.
void deriveProperties(OpDef& op, const GraphDoc& body) {
  std::vector<char> perLight(body.nodes.size(), 0);
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t i = 0; i < body.nodes.size(); ++i) {
      const NodeDoc& n = body.nodes[i];
      if (perLight[i] || n.op == "light_sum") continue;
      bool p = n.def && n.def->perLight;
      for (const auto& [port, value] : n.inputs)
        p |= value.kind == InputValue::Kind::Node && value.node >= 0 && perLight[size_t(value.node)];
      if (p) perLight[i] = changed = true;
    }
  }
  uint64_t inlined = 0;
  for (size_t i = 0; i < body.nodes.size(); ++i) {
    const NodeDoc& n = body.nodes[i];
    inlined = saturatingAdd(inlined, n.def ? n.def->inlinedNodes : 1);
    if (!n.def) continue;
    if (op.domain == OpDomain::Any) op.domain = n.def->domain;
    if (op.meshData == MeshData::None) op.meshData = n.def->meshData;
    op.fragmentOnly |= n.def->fragmentOnly;
  }
  op.inlinedNodes = std::max<uint64_t>(inlined, 1);
  for (const OutputDef& o : op.outputs)
    if (o.node >= 0) op.perLight |= perLight[size_t(o.node)] != 0;
}

}  // namespace

ImportSession::ImportSession(const std::string& graphFile, const GraphLimits& limits)
    : graphFile_(graphFile), limits_(limits) {}

void ImportSession::readImports(const JsonValue* imports, const std::string& file, NodeLibrary& scope,
                                DiagnosticList& diags) {
  if (!imports) return;
  if (!imports->isArray()) {
    diags.error(file, "/imports", "expected an array of file paths");
    scope.markIncomplete();
    return;
  }
  // Every import may lie in the importer's folder tree, the graph's, an --allow-path folder or a
  // library folder.
  PathPolicy policy = limits_.paths;
  policy.allowedDirs.insert(policy.allowedDirs.end(), limits_.paths.libraryDirs.begin(),
                            limits_.paths.libraryDirs.end());
  const std::string graphDir = fs::path(graphFile_).parent_path().string();
  policy.allowedDirs.push_back(graphDir.empty() ? "." : graphDir);
  for (size_t i = 0; i < imports->items.size(); ++i) {
    const JsonValue& item = imports->items[i];
    const std::string pointer = jsonPointerAppend("/imports", i);
    auto fail = [&](const std::string& message) {
      diags.error(file, pointer, message);
      scope.markIncomplete();
    };
    if (!item.isString() || item.string.empty()) {
      fail("expected the path of a node definition file");
      continue;
    }
    const std::string& written = item.string;
    // Beside the importer first, then each library folder in order: the first that exists wins.
    std::vector<std::string> candidates;
    const fs::path asPath(written);
    if (asPath.is_absolute()) {
      candidates.push_back(written);
    } else {
      candidates.push_back((fs::path(file).parent_path() / asPath).lexically_normal().string());
      for (const std::string& dir : limits_.paths.libraryDirs)
        candidates.push_back((fs::path(dir) / asPath).lexically_normal().string());
    }
    std::string found;
    for (const std::string& c : candidates) {
      std::error_code ec;
      if (fs::exists(c, ec)) {
        found = c;
        break;
      }
    }
    if (found.empty()) {
      fail("no such import '" + written + "' (looked in: " + joined(candidates) + ")");
      continue;
    }
    if (const std::string outside = checkNamedPath(found, file, policy, written); !outside.empty()) {
      fail(outside);
      continue;
    }
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(found, ec);
    const std::string key = ec ? found : canonical.string();
    const auto onChain =
        std::find_if(chain_.begin(), chain_.end(), [&](const auto& c) { return c.first == key; });
    if (onChain != chain_.end()) {
      std::string cycle;
      for (auto c = onChain; c != chain_.end(); ++c) cycle += c->second + " -> ";
      fail("import cycle: " + cycle + found);
      continue;
    }
    auto known = files_.find(key);
    if (known == files_.end()) {
      if (files_.size() >= limits_.maxImportedFiles) {
        fail("the graph imports more than " + std::to_string(limits_.maxImportedFiles) +
             " files (the limit of one graph's imports, its definitions' own included)");
        continue;
      }
      if (chain_.size() >= limits_.maxImportDepth) {
        fail("imports nest deeper than " + std::to_string(limits_.maxImportDepth) + " files");
        continue;
      }
      DiagnosticList inner;
      std::string notDefinition;
      chain_.emplace_back(key, found);
      std::shared_ptr<const OpDef> def = load(found, key, inner, notDefinition);
      chain_.pop_back();
      known = files_.emplace(key, Loaded{def, found}).first;
      loadOrder_.push_back(found);
      if (!notDefinition.empty()) {
        fail(notDefinition);
        continue;
      }
      if (inner.hasErrors()) {
        diags.appendThrough(inner, file, pointer, "in import");
        scope.markIncomplete();
      }
      if (def) {
        const auto [name, inserted] = definedBy_.emplace(def->name, key);
        if (!inserted && name->second != key) {
          fail("'" + def->name + "' is defined by both " + files_.at(name->second).shownAs + " and " + found +
               " (a qualified name has one definition; rename one library)");
          continue;
        }
      }
    }
    if (!known->second.def) {
      scope.markIncomplete();  // reported where it was first imported
      continue;
    }
    scope.addDefinition(known->second.def);
  }
}

std::shared_ptr<const OpDef> ImportSession::loadAlone(const std::string& path, DiagnosticList& diags) {
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(path, ec);
  const std::string key = ec ? path : canonical.string();
  std::string notDefinition;
  chain_.emplace_back(key, path);
  std::shared_ptr<const OpDef> def = load(path, key, diags, notDefinition);
  chain_.pop_back();
  if (!notDefinition.empty()) diags.error(path, "/kind", notDefinition);
  return def;
}

std::vector<std::string> ImportSession::files() const {
  return loadOrder_;
}

bool isNodeDefinitionFile(const std::string& path, const GraphLimits& limits) {
  std::string text;
  if (!readInputFile(path, limits.maxFileBytes, text)) return false;
  const JsonParseResult parsed = parseJson(text);
  if (!parsed.value || !parsed.value->isObject()) return false;
  const JsonValue* kind = parsed.value->find("kind");
  return kind && kind->isString() && kind->string == "node";
}

bool checkNodeDefinitionFile(const std::string& path, DiagnosticList& diags, const GraphLimits& limits) {
  const size_t errorsBefore = diags.errorCount();
  ImportSession session(path, limits);
  if (std::shared_ptr<const OpDef> def = session.loadAlone(path, diags)) {
    const DiagnosticList* errors = nullptr;
    if (!definitionTyping(*def, Type::Float, &errors)) diags.append(*errors);
  }
  return diags.errorCount() == errorsBefore;
}

std::shared_ptr<const OpDef> ImportSession::load(const std::string& found, const std::string& key,
                                                 DiagnosticList& diags, std::string& notDefinition) {
  (void)key;
  std::string text;
  if (const InputFileResult read = readInputFile(found, limits_.maxFileBytes, text); !read) {
    diags.error(found, "", read.message);
    return nullptr;
  }
  JsonParseResult parsed = parseJson(text);
  if (!parsed.value) {
    diags.error(found, parsed.pointer, parsed.error);
    return nullptr;
  }
  const JsonValue& root = *parsed.value;
  const JsonValue* kind = root.isObject() ? root.find("kind") : nullptr;
  if (!kind || !kind->isString() || kind->string != "node") {
    notDefinition = "'" + found + "' is not a node definition (a document with \"kind\": \"node\")";
    return nullptr;
  }
  auto op = std::make_shared<OpDef>();
  op->file = found;
  for (const auto& [key, value] : root.members) {
    (void)value;
    static const std::vector<std::string> known = {"fenyx",       "kind",    "library", "name",
                                                   "description", "comment", "imports", "inputs",
                                                   "outputs",     "nodes",   "results"};
    if (std::find(known.begin(), known.end(), key) == known.end())
      diags.error(found, jsonPointerAppend("", key), "unknown field '" + key + "' (fields: " + kFields + ")");
  }
  const JsonValue* version = root.find("fenyx");
  if (!version || !version->isNumber() || !version->isInteger || version->number != 1)
    diags.error(found, "/fenyx", "expected \"fenyx\": 1 (the format version)");
  std::string library, name;
  for (const auto& [field, out] :
       {std::pair<const char*, std::string*>{"library", &library}, {"name", &name}}) {
    const JsonValue* v = root.find(field);
    if (!v || !v->isString() || !isIdentifier(v->string) || v->string.size() > limits_.maxIdentifierLength)
      diags.error(found, std::string("/") + field,
                  std::string("expected the definition's ") + field +
                      ", an identifier ([A-Za-z_][A-Za-z0-9_]*); it is used as \"op\": \"LIBRARY.NAME\"");
    else
      *out = v->string;
  }
  op->name = library + "." + name;
  auto scope = NodeLibrary::scopeOver(NodeLibrary::builtin());
  readImports(root.find("imports"), found, *scope, diags);
  if (const JsonValue* inputs = root.find("inputs")) readInputs(*inputs, found, *op, diags);
  const JsonValue* outputs = root.find("outputs");
  if (!outputs)
    diags.error(found, "/outputs", "missing 'outputs' (name: type, one or more)");
  else
    readOutputs(*outputs, found, *op, diags);
  auto body = std::make_shared<GraphDoc>();
  body->file = found;
  body->name = op->name;
  body->directory = fs::path(found).parent_path().string();
  body->scope = scope;
  const JsonValue* nodes = root.find("nodes");
  if (!nodes) {
    diags.error(found, "/nodes", "missing 'nodes' (the definition's body)");
    return nullptr;
  }
  if (nodes->isObject() && nodes->members.size() > limits_.maxNodes) {
    diags.error(found, "/nodes",
                "the definition has more than " + std::to_string(limits_.maxNodes) + " nodes");
    return nullptr;
  }
  if (diags.hasErrors()) return nullptr;  // the body's ops and ports depend on the imports and inputs
  readNodes(*nodes, "/nodes", found, NodeTable::Definition, scope.get(), *body, diags);
  for (NodeDoc& node : body->nodes)
    for (auto& [port, value] : node.inputs) {
      if (value.kind == InputValue::Kind::Port && !op->port(value.port))
        diags.error(found, value.pointer,
                    "unknown input '$" + value.port + "' (inputs: " + joined([&] {
                      std::vector<std::string> names;
                      for (const PortDef& p : op->inputs) names.push_back("$" + p.name);
                      return names.empty() ? std::vector<std::string>{"none"} : names;
                    }()) +
                        ")");
      // A body node with an error of its own was reported and left out: what reads it is not.
      if (value.kind == InputValue::Kind::Node) {
        const std::string id = value.nodeId.substr(0, value.nodeId.find('.'));
        if (!body->index.count(id) && nodes->find(id)) continue;
      }
      resolveReference(*body, value, diags);
    }
  if (diags.hasErrors()) return nullptr;
  if (!readResults(root.find("results"), found, *op, *body, diags)) return nullptr;
  deriveProperties(*op, *body);
  if (op->inlinedNodes > limits_.maxInlinedNodes) {
    diags.error(found, "/nodes",
                "inlined, the definition makes more than " + std::to_string(limits_.maxInlinedNodes) +
                    " nodes (the limit of a graph's nodes; definitions that use definitions multiply)");
    return nullptr;
  }
  op->body = body;
  op->typings = makeDefinitionTypings();
  return op;
}

}  // namespace fenyx
