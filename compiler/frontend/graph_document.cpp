#include "frontend/graph_document.h"

#include <algorithm>
#include <cctype>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <locale>
#include <set>
#include <sstream>
#include <string_view>
#include <unordered_map>

#include "base/input_file.h"
#include "base/json.h"
#include "base/names.h"
#include "base/path_policy.h"
#include "frontend/fbm_fields.h"
#include "frontend/matrix_fields.h"
#include "frontend/node_definitions.h"
#include "frontend/render_state_doc.h"
#include "frontend/sampler_fields.h"
#include "frontend/static_fields.h"
#include "frontend/transform_fields.h"
#include "frontend/type_check.h"

namespace fenyx {

namespace {

bool isReservedField(const std::string& key) {
  return key == "comment" || key == "description";
}

// "2", "-0.5", "1e3": a number written as a string (a reference can never look like this).
bool looksLikeNumber(const std::string& s) {
  if (s.empty() || std::isspace(static_cast<unsigned char>(s[0]))) return false;
  // from_chars, not strtod: the same answer in every locale ("2.5" under a decimal comma).
  const char* begin = s.c_str() + (s[0] == '+' ? 1 : 0);
  double value = 0;
  const auto [end, ec] = std::from_chars(begin, s.c_str() + s.size(), value);
  return (ec == std::errc() || ec == std::errc::result_out_of_range) && end == s.c_str() + s.size();
}

std::string describeNumber(double v) {
  std::ostringstream s;
  s.imbue(std::locale::classic());  // "1.5e+39" whatever the global locale
  s << v;
  return s.str();
}

// Reads a number that must fit a 32-bit float (the shaders compute in float).
bool readFloat(const JsonValue& v, const std::string& pointer, const std::string& file, double& out,
               DiagnosticList& diags) {
  if (!v.isNumber()) {
    diags.error(file, pointer, "expected a number, got " + std::string(jsonKindName(v.kind)));
    return false;
  }
  if (!std::isfinite(v.number) || std::abs(v.number) > double(FLT_MAX)) {
    // As written: 3.402824e38 printed in six digits would read 3.40282e+38, which is in range.
    diags.error(
        file, pointer,
        "number " + (v.string.empty() ? describeNumber(v.number) : v.string) + " is out of range for float");
    return false;
  }
  out = v.number;
  return true;
}

// A number or an array of 2..4 numbers.
bool readConstant(const JsonValue& v, const std::string& pointer, const std::string& file, ConstValue& out,
                  DiagnosticList& diags) {
  // true, false, or an array of 2 to 4 of them: a bool constant.
  const bool boolean = v.kind == JsonValue::Kind::Bool ||
                       (v.isArray() && !v.items.empty() && v.items[0].kind == JsonValue::Kind::Bool);
  if (boolean) {
    out.scalar = Scalar::Bool;
    if (!v.isArray()) {
      out.width = 1;
      out.v[0] = v.boolean ? 1.0 : 0.0;
      return true;
    }
    if (v.items.size() < 2 || v.items.size() > 4) {
      diags.error(file, pointer,
                  "expected an array of 2 to 4 booleans, got " + std::to_string(v.items.size()));
      return false;
    }
    out.width = int(v.items.size());
    for (size_t i = 0; i < v.items.size(); ++i) {
      if (v.items[i].kind != JsonValue::Kind::Bool) {
        diags.error(file, jsonPointerAppend(pointer, i),
                    "expected true or false (the array's first element is a boolean), got " +
                        std::string(jsonKindName(v.items[i].kind)));
        return false;
      }
      out.v[i] = v.items[i].boolean ? 1.0 : 0.0;
    }
    return true;
  }
  if (v.isNumber()) {
    out.width = 1;
    return readFloat(v, pointer, file, out.v[0], diags);
  }
  if (v.isArray()) {
    if (v.items.size() < 2 || v.items.size() > 4) {
      diags.error(file, pointer,
                  "expected an array of 2 to 4 numbers, got " + std::to_string(v.items.size()) +
                      (v.items.size() == 1 ? " element" : " elements"));
      return false;
    }
    out.width = int(v.items.size());
    bool ok = true;
    for (size_t i = 0; i < v.items.size(); ++i)
      ok &= readFloat(v.items[i], jsonPointerAppend(pointer, i), file, out.v[i], diags);
    return ok;
  }
  diags.error(file, pointer,
              "expected a number or an array of 2 to 4 numbers, got " + std::string(jsonKindName(v.kind)));
  return false;
}

// The scalar and vector types a parameter or constant may have, for diagnostics.
constexpr const char* kValueTypes =
    "float, float2-4, int, int2-4, uint, uint2-4, bool, bool2-4, float3x3, float4x4";

// Gives constant c (as read by readConstant) the type t, broadcasting a scalar: an int or uint
// takes whole numbers within its range, a bool takes true and false, a float takes numbers.
bool giveType(ConstValue& c, Type t, const std::string& pointer, const std::string& file,
              DiagnosticList& diags) {
  const std::string name(typeName(t));
  const int want = widthOf(t);
  if (c.width != 1 && c.width != want) {
    diags.error(file, pointer,
                "expected " + std::to_string(want) +
                    (scalarOf(t) == Scalar::Bool ? " booleans" : " numbers") + " for " + name + ", got " +
                    std::to_string(c.width));
    return false;
  }
  const Scalar s = scalarOf(t);
  if ((s == Scalar::Bool) != (c.scalar == Scalar::Bool)) {
    diags.error(file, pointer,
                s == Scalar::Bool ? "expected true or false for " + name + ", got a number"
                                  : "expected a number for " + name + ", got a boolean");
    return false;
  }
  if (s == Scalar::Int || s == Scalar::Uint) {
    const double low = s == Scalar::Int ? -2147483648.0 : 0.0;
    const double high = s == Scalar::Int ? 2147483647.0 : 4294967295.0;
    for (int i = 0; i < c.width; ++i)
      if (!(c.v[i] == std::floor(c.v[i]) && c.v[i] >= low && c.v[i] <= high)) {
        diags.error(file, c.width == 1 ? pointer : jsonPointerAppend(pointer, size_t(i)),
                    "expected a whole number from " + std::to_string(int64_t(low)) + " to " +
                        std::to_string(int64_t(high)) + " for " + name + ", got " + describeNumber(c.v[i]));
        return false;
      }
  }
  for (int i = c.width; i < want; ++i) c.v[i] = c.v[0];
  c.width = want;
  c.scalar = s;
  return true;
}

bool readString(const JsonValue& v, const std::string& pointer, const std::string& file, std::string& out,
                DiagnosticList& diags) {
  if (!v.isString()) {
    diags.error(file, pointer, "expected a string, got " + std::string(jsonKindName(v.kind)));
    return false;
  }
  out = v.string;
  return true;
}

// The fields an op allows besides op, inputs, comment and description.
std::vector<std::string> allowedFields(const std::string& op) {
  if (op == "parameter") return {"type", "default", "sampler", "color_space", "static", "values"};
  if (op == "constant") return {"value", "type"};
  if (op == "swizzle") return {"components"};
  if (op == "light_field") return {"field"};
  if (op == "fbm") return {"octaves", "noise"};
  if (op == "matrix_column") return {"column"};
  if (op == "transform") return {"from", "to", "kind"};
  return {};
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out.empty() ? "none" : out;
}

bool validSwizzle(const std::string& c) {
  if (c.empty() || c.size() > 4) return false;
  const std::string xyzw = "xyzw", rgba = "rgba";
  bool allXyzw = true, allRgba = true;
  for (char ch : c) {
    allXyzw &= xyzw.find(ch) != std::string::npos;
    allRgba &= rgba.find(ch) != std::string::npos;
  }
  return allXyzw || allRgba;
}

bool readParameter(const JsonValue& node, NodeDoc& doc, const std::string& file, const std::string& directory,
                   DiagnosticList& diags) {
  bool ok = true;
  const JsonValue* type = node.find("type");
  if (!type) {
    diags.error(file, doc.pointer + "/type",
                "parameter needs a 'type' (" + std::string(kValueTypes) + " or texture2d)");
    return false;
  }
  const std::string typePointer = doc.pointer + "/type";
  std::string typeText;
  if (!readString(*type, typePointer, file, typeText, diags)) return false;
  std::optional<Type> t = parseTypeName(typeText);
  if (!t || *t == Type::Surface) {
    diags.error(file, typePointer,
                "unknown parameter type '" + typeText + "' (expected " + kValueTypes + " or texture2d)");
    return false;
  }
  doc.parameterType = t;
  ok &= readSamplerFields(node, doc.pointer, *t == Type::Texture2D, file, doc.sampling, diags);
  const JsonValue* def = node.find("default");
  if (isMatrix(*t)) {
    ConstValue m = identityMatrix(*t);
    if (def && !readParameterValue(*def, *t, doc.pointer + "/default", file, m, diags)) return false;
    doc.numberDefault = m;
    return ok;
  }
  if (!def) return ok;
  const std::string defPointer = doc.pointer + "/default";
  if (*t == Type::Texture2D) {
    std::string path;
    if (!readString(*def, defPointer, file, path, diags)) return false;
    if (path.empty()) {
      diags.error(file, defPointer, "the texture path is empty");
      return false;
    }
    std::filesystem::path p(path);
    doc.textureDefaultAsWritten = path;
    doc.textureDefault =
        p.is_absolute() ? path : (std::filesystem::path(directory) / p).lexically_normal().string();
    return ok;
  }
  ConstValue c;
  if (!readParameterValue(*def, *t, defPointer, file, c, diags)) return false;
  doc.numberDefault = c;
  return ok;
}

}  // namespace

bool readParameterValue(const JsonValue& v, Type t, const std::string& pointer, const std::string& file,
                        ConstValue& out, DiagnosticList& diags) {
  if (isMatrix(t)) {
    out = identityMatrix(t);
    return readMatrixValue(v, t, pointer, file, out, diags);
  }
  return readConstant(v, pointer, file, out, diags) && giveType(out, t, pointer, file, diags);
}

const InputValue* NodeDoc::input(const std::string& port) const {
  for (const auto& [name, value] : inputs)
    if (name == port) return &value;
  return nullptr;
}

bool readValue(const JsonValue& v, const std::string& pointer, const std::string& file, bool libraryMode,
               InputValue& out, DiagnosticList& diags) {
  out.pointer = pointer;
  if (v.isString()) {
    const std::string& s = v.string;
    if (libraryMode && !s.empty() && s[0] == '$') {
      out.kind = InputValue::Kind::Port;
      out.port = s.substr(1);
      return true;
    }
    out.kind = InputValue::Kind::Node;
    out.nodeId = s;
    return true;
  }
  if (v.isNumber() || v.isArray() || v.kind == JsonValue::Kind::Bool) {
    out.kind = InputValue::Kind::Constant;
    return readConstant(v, pointer, file, out.constant, diags);
  }
  diags.error(file, pointer,
              "expected a number, an array of 2 to 4 numbers or a node reference, got " +
                  std::string(jsonKindName(v.kind)));
  return false;
}

bool resolveReference(GraphDoc& graph, InputValue& value, DiagnosticList& diags) {
  if (value.kind != InputValue::Kind::Node) return true;
  std::string id = value.nodeId, output = "out";
  size_t dot = id.find('.');
  if (dot != std::string::npos) {
    output = id.substr(dot + 1);
    id = id.substr(0, dot);
  }
  auto it = graph.index.find(id);
  if (it == graph.index.end()) {
    if (looksLikeNumber(value.nodeId))
      diags.error(graph.file, value.pointer,
                  "expected a number or a node reference, got the string '" + value.nodeId +
                      "' (write numbers without quotes)");
    else
      diags.error(graph.file, value.pointer, "unknown node '" + id + "'");
    return false;
  }
  const OpDef* def = graph.nodes[size_t(it->second)].def;
  const int index = dot == std::string::npos ? 0 : outputIndex(def, output);  // plain: the first output
  if (index < 0) {
    std::string names;
    for (const std::string& n : outputNames(def)) names += (names.empty() ? "" : ", ") + n;
    diags.error(graph.file, value.pointer,
                "node '" + id + "' has no output '" + output + "' (outputs: " + names + ")");
    return false;
  }
  value.output = index;
  value.node = it->second;
  value.nodeId = id;
  return true;
}

namespace {

// The first reference token of a JSON pointer, unescaped, and the rest of the pointer.
std::pair<std::string, std::string> firstToken(const std::string& pointer) {
  if (pointer.empty() || pointer[0] != '/') return {};
  const size_t end = pointer.find('/', 1);
  const std::string raw = pointer.substr(1, end == std::string::npos ? std::string::npos : end - 1);
  std::string token;
  for (size_t i = 0; i < raw.size(); ++i) {
    if (raw[i] == '~' && i + 1 < raw.size())
      token += raw[++i] == '1' ? '/' : '~';
    else
      token += raw[i];
  }
  return {token, end == std::string::npos ? std::string() : pointer.substr(end)};
}

// An object's member names to their positions (the first, for a name written twice), so that
// ranking one diagnostic per member of a large document stays linear in the document.
class MemberPositions {
 public:
  explicit MemberPositions(const JsonValue* object) {
    if (!object || !object->isObject()) return;
    size_ = object->members.size();
    positions_.reserve(size_);
    for (size_t i = 0; i < size_; ++i) positions_.emplace(object->members[i].first, i);
  }
  size_t size() const { return size_; }
  // The member's position, or size() when there is none of that name.
  size_t of(const std::string& key) const {
    const auto it = positions_.find(key);
    return it == positions_.end() ? size_ : it->second;
  }

 private:
  std::unordered_map<std::string_view, size_t> positions_;
  size_t size_ = 0;
};

// Where a diagnostic's pointer falls in the document: the top-level member, then (under "nodes")
// the node, in the order they are written. The whole document and members that are missing rank
// first; what is inside one node keeps the order it was reported in.
size_t documentRank(const MemberPositions& root, const MemberPositions& nodes, const std::string& pointer) {
  const auto [key, rest] = firstToken(pointer);
  if (key.empty()) return 0;
  const size_t top = root.of(key);
  if (top == root.size()) return 0;
  size_t node = 0;
  if (key == "nodes" && !rest.empty()) node = 1 + nodes.of(firstToken(rest).first);
  const size_t stride = nodes.size() + 2;  // node ranks fit between
  return (top + 1) * stride + node;
}

}  // namespace

bool readNodes(const JsonValue& nodes, const std::string& pointer, const std::string& file, NodeTable table,
               const NodeLibrary* library, GraphDoc& graph, DiagnosticList& diags) {
  const bool libraryMode = table != NodeTable::Graph;
  const size_t errorsBefore = diags.errorCount();
  if (!nodes.isObject()) {
    diags.error(file, pointer, "expected an object of nodes, got " + std::string(jsonKindName(nodes.kind)));
    return false;
  }
  graph.nodes.reserve(nodes.members.size());
  for (const auto& [id, node] : nodes.members) {
    NodeDoc doc;
    doc.id = id;
    doc.pointer = jsonPointerAppend(pointer, id);
    if (!isIdentifier(id)) {
      diags.error(file, doc.pointer, "node id '" + id + "' is not an identifier ([A-Za-z_][A-Za-z0-9_]*)");
      continue;
    }
    if (!node.isObject()) {
      diags.error(file, doc.pointer, "expected a node object, got " + std::string(jsonKindName(node.kind)));
      continue;
    }
    const JsonValue* op = node.find("op");
    if (!op) {
      diags.error(file, doc.pointer + "/op", "node needs an 'op'");
      continue;
    }
    if (!readString(*op, doc.pointer + "/op", file, doc.op, diags)) continue;
    // static_switch's inputs are the values of its switch (frontend/static_variants.h): no OpDef.
    const bool switches = doc.op == "static_switch" && table == NodeTable::Graph;
    const bool special = doc.op == "parameter" || doc.op == "constant" || switches;
    if (doc.op == "static_switch" && table == NodeTable::Definition) {
      diags.error(file, doc.pointer + "/op",
                  "a static_switch selects by a static parameter, and a node definition has none (its "
                  "parameters belong to the material that uses it): switch in the material, between uses "
                  "of definitions");
      continue;
    }
    if (doc.op == "parameter" && table == NodeTable::Definition) {
      diags.error(file, doc.pointer + "/op",
                  "a node definition takes its values through its 'inputs': parameters belong to the "
                  "material that uses it");
      continue;
    }
    if (!special) {
      doc.def = library ? library->find(doc.op) : nullptr;
      if (!doc.def || (doc.def->internal && table != NodeTable::Stdlib)) {
        const bool qualified = doc.op.find('.') != std::string::npos;
        // An import that failed has been reported; the names it would have defined are not again.
        if (qualified && library && library->incomplete()) continue;
        diags.error(
            file, doc.pointer + "/op",
            "unknown op '" + doc.op + "'" +
                (qualified ? " (no import of this document defines it: add its file to \"imports\")" : ""));
        continue;
      }
    }
    bool ok = true;
    const std::vector<std::string> fields = allowedFields(doc.op);
    for (const auto& [key, value] : node.members) {
      if (key == "op" || key == "inputs" || isReservedField(key)) continue;
      if (std::find(fields.begin(), fields.end(), key) != fields.end()) continue;
      diags.error(file, jsonPointerAppend(doc.pointer, key),
                  "unknown field '" + key + "' for op '" + doc.op + "'" +
                      (fields.empty() ? std::string() : " (fields: " + joinNames(fields) + ")"));
      ok = false;
    }
    if (const JsonValue* inputs = node.find("inputs")) {
      const std::string inputsPointer = doc.pointer + "/inputs";
      if (!inputs->isObject()) {
        diags.error(file, inputsPointer,
                    "expected an object of inputs, got " + std::string(jsonKindName(inputs->kind)));
        ok = false;
      } else {
        for (const auto& [port, value] : inputs->members) {
          const std::string portPointer = jsonPointerAppend(inputsPointer, port);
          if (!switches && (!doc.def || !doc.def->port(port))) {
            std::vector<std::string> names;
            if (doc.def)
              for (const PortDef& p : doc.def->inputs) names.push_back(p.name);
            diags.error(
                file, portPointer,
                "unknown input '" + port + "' for op '" + doc.op + "' (inputs: " + joinNames(names) + ")");
            ok = false;
            continue;
          }
          InputValue iv;
          if (readValue(value, portPointer, file, libraryMode, iv, diags))
            doc.inputs.emplace_back(port, std::move(iv));
          else
            ok = false;
        }
      }
    }
    if (doc.op == "parameter" && declaresStatic(node)) {
      ok &= readStaticParameter(node, doc, file, diags);
    } else if (doc.op == "parameter") {
      ok &= checkNotStaticFields(node, doc, file, diags) &&
            readParameter(node, doc, file, graph.directory, diags);
    } else if (doc.op == "constant") {
      const JsonValue* value = node.find("value");
      if (!value) {
        diags.error(file, doc.pointer + "/value", "constant needs a 'value'");
        ok = false;
      } else {
        ConstValue c;
        const JsonValue* type = node.find("type");
        const std::optional<Type> matrix =
            type && type->isString() ? parseTypeName(type->string) : std::optional<Type>();
        if (matrix && isMatrix(*matrix)) {
          ok &= readMatrixValue(*value, *matrix, doc.pointer + "/value", file, c, diags);
          doc.constant = c;
        } else if (readConstant(*value, doc.pointer + "/value", file, c, diags)) {
          if (type) {
            std::string typeText;
            std::optional<Type> t;
            if (readString(*type, doc.pointer + "/type", file, typeText, diags)) t = parseTypeName(typeText);
            if (!t || !isValue(*t)) {
              diags.error(file, doc.pointer + "/type",
                          "constant type must be one of " + std::string(kValueTypes));
              ok = false;
            } else if (!giveType(c, *t, doc.pointer + "/value", file, diags)) {
              ok = false;
            }
          }
          doc.constant = c;
        } else {
          ok = false;
        }
      }
    } else if (doc.op == "swizzle") {
      const JsonValue* comps = node.find("components");
      if (!comps) {
        diags.error(file, doc.pointer + "/components",
                    "swizzle needs 'components' (1 to 4 letters of xyzw or of rgba)");
        ok = false;
      } else if (readString(*comps, doc.pointer + "/components", file, doc.components, diags)) {
        if (!validSwizzle(doc.components)) {
          diags.error(
              file, doc.pointer + "/components",
              "invalid components '" + doc.components + "' (1 to 4 letters, all of xyzw or all of rgba)");
          ok = false;
        }
      } else {
        ok = false;
      }
    } else if (doc.op == "light_field") {
      const JsonValue* field = node.find("field");
      std::string name;
      if (!field || !readString(*field, doc.pointer + "/field", file, name, diags) || !findLightField(name)) {
        diags.error(file, doc.pointer + "/field", "light_field needs a known 'field'");
        ok = false;
      } else {
        doc.lightField = *findLightField(name);
      }
    } else if (doc.op == "fbm") {
      ok &= readFbmFields(node, doc, file, diags);
    } else if (doc.op == "matrix_column") {
      ok &= readMatrixColumnField(node, doc, file, diags);
    } else if (doc.op == "transform") {
      ok &= readTransformFields(node, doc, file, diags);
    }
    if (!ok) continue;
    graph.index.emplace(doc.id, int(graph.nodes.size()));
    graph.nodes.push_back(std::move(doc));
  }
  return diags.errorCount() == errorsBefore;
}

TessellationDoc readTessellation(const JsonValue& t, const std::string& path, DiagnosticList& diags);

std::optional<GraphDoc> parseGraph(const std::string& text, const std::string& path, DiagnosticList& diags,
                                   const NodeLibrary& library, const GraphLimits& limits) {
  const size_t errorsBefore = diags.errorCount();
  const size_t firstDiagnostic = diags.all().size();
  GraphDoc graph;
  graph.file = path;
  graph.directory = std::filesystem::path(path).parent_path().string();
  if (text.size() > limits.maxFileBytes) {
    diags.error(path, "",
                "the document is larger than " + std::to_string(limits.maxFileBytes >> 20) + " MiB");
    return std::nullopt;
  }
  JsonParseResult parsed = parseJson(text);
  if (!parsed.value) {
    std::string message = parsed.error;
    // nlohmann's "...; last read: '<the bytes it read>'; expected ..." quotes the file.
    if (const size_t quoted = message.find("; last read: ");
        !limits.quoteInvalidText && quoted != std::string::npos)
      message = message.substr(0, quoted) + " (the file is not a JSON document; its contents are not shown)";
    diags.error(path, parsed.pointer, message);
    return std::nullopt;
  }
  const JsonValue& root = *parsed.value;
  if (!root.isObject()) {
    diags.error(path, "", "expected a graph object, got " + std::string(jsonKindName(root.kind)));
    return std::nullopt;
  }
  // A node definition named where a material belongs (a compile argument, an instance's base, a
  // scene's material) is one error: its fields are a definition's, not a graph's to list as unknown.
  if (const JsonValue* kind = root.find("kind"); kind && kind->isString() && kind->string == "node") {
    diags.error(path, "/kind",
                "this is a node definition (\"kind\": \"node\"), not a material: a graph uses it by "
                "listing it in its \"imports\" (`fenyx check` checks it alone)");
    return std::nullopt;
  }
  for (const auto& [key, value] : root.members) {
    (void)value;
    if (key != "fenyx" && key != "name" && key != "kind" && key != "nodes" && key != "output" &&
        key != "displacement" && key != "tessellation" && key != "sprites" && key != "render_state" &&
        key != "imports" && !isReservedField(key))
      diags.error(path, jsonPointerAppend("", key),
                  "unknown field '" + key +
                      "' (fields: fenyx, name, kind, imports, nodes, output, displacement, tessellation, "
                      "sprites, render_state, comment, description)");
  }
  const JsonValue* version = root.find("fenyx");
  if (!version) {
    diags.error(path, "/fenyx", "missing 'fenyx': 1 (the format version)");
  } else if (!version->isNumber() || !version->isInteger || version->number != 1) {
    diags.error(path, "/fenyx", "unsupported format version (expected the integer 1)");
  }
  if (const JsonValue* kind = root.find("kind")) {
    std::string k;
    if (readString(*kind, "/kind", path, k, diags)) {
      if (k == "post_process")
        graph.kind = GraphKind::PostProcess;
      else if (k != "material")
        diags.error(path, "/kind", "unknown kind '" + k + "' (kinds: material, post_process)");
    }
  }
  if (const JsonValue* name = root.find("name")) {
    const size_t maxName = std::min(limits.maxIdentifierLength, limits.maxMaterialNameLength);
    if (readString(*name, "/name", path, graph.name, diags) && !isIdentifier(graph.name))
      diags.error(path, "/name", "name '" + graph.name + "' is not an identifier ([A-Za-z_][A-Za-z0-9_]*)");
    else if (graph.name.size() > maxName)
      diags.error(path, "/name",
                  "name is longer than " + std::to_string(maxName) +
                      " characters (the limit of a material name: its output files' names, such as "
                      "NAME.glsl.tese.spv, must fit in 255 bytes)");
  } else {
    const std::string stem = identifierFromStem(std::filesystem::path(path).stem().string());
    // A name cut short could collide with another graph's; the user gives a shorter one instead.
    const size_t maxName = std::min(limits.maxIdentifierLength, limits.maxMaterialNameLength);
    if (stem.size() > maxName)
      diags.error(path, "",
                  "the material name taken from the file name is longer than " + std::to_string(maxName) +
                      " characters (the limit of a material name: its output files' names, such as "
                      "NAME.glsl.tese.spv, must fit in 255 bytes); give the graph a shorter \"name\"");
    graph.name = stem;
  }
  // Imports first: the node table may name the definitions they bring (node_definitions.h).
  if (const JsonValue* imports = root.find("imports")) {
    auto scope = NodeLibrary::scopeOver(library);
    ImportSession session(path, limits);
    session.readImports(imports, path, *scope, diags);
    graph.scope = scope;
    graph.importedFiles = session.files();
  }
  const JsonValue* nodes = root.find("nodes");
  // Ids the document declares, loaded or not: a reference to a node that has errors of its own is
  // not reported again as "unknown node"; nor is any reference when there is no node table at all.
  std::set<std::string> declared;
  bool nodeTable = false;
  if (!nodes) {
    diags.error(path, "/nodes", "missing 'nodes'");
  } else if (nodes->isObject() && nodes->members.size() > limits.maxNodes) {
    diags.error(path, "/nodes",
                "the graph has " + std::to_string(nodes->members.size()) + " nodes, more than the limit of " +
                    std::to_string(limits.maxNodes));
  } else {
    // (No copy of the member list: iterate it only when the node table is an object.)
    for (const auto& [id, node] : nodes->members) {
      (void)node;
      if (id.size() > limits.maxIdentifierLength)
        diags.error(path, jsonPointerAppend("/nodes", id),
                    "node id is longer than " + std::to_string(limits.maxIdentifierLength) + " characters");
    }
    readNodes(*nodes, "/nodes", path, NodeTable::Graph, graph.scope ? graph.scope.get() : &library, graph,
              diags);
    // A texture default names a file: it must stay inside the graph's folder tree (path_policy.h).
    for (const NodeDoc& node : graph.nodes)
      if (!node.textureDefault.empty())
        if (std::string outside =
                checkNamedPath(node.textureDefault, path, limits.paths, node.textureDefaultAsWritten);
            !outside.empty())
          diags.error(path, node.pointer + "/default", outside);
    // A use of a definition becomes its body's nodes: what definitions using definitions multiply
    // is bounded before anything is inlined.
    uint64_t inlined = 0;
    for (const NodeDoc& node : graph.nodes) {
      const uint64_t size = node.def ? node.def->inlinedNodes : 1;
      inlined = size > UINT64_MAX - inlined ? UINT64_MAX : inlined + size;
    }
    if (inlined > limits.maxInlinedNodes)
      diags.error(path, "/nodes",
                  "with its node definitions inlined, the graph has more than " +
                      std::to_string(limits.maxInlinedNodes) + " nodes (the limit of a graph's nodes)");
    if (nodes->isObject()) {
      nodeTable = true;
      for (const auto& [id, node] : nodes->members) declared.insert(id);
    }
  }
  auto resolve = [&](InputValue& value) {
    if (!nodeTable) return;
    if (value.kind == InputValue::Kind::Node) {
      const std::string id = value.nodeId.substr(0, value.nodeId.find('.'));
      if (!graph.index.count(id) && declared.count(id)) return;
    }
    resolveReference(graph, value, diags);
  };
  // References, in document order.
  for (NodeDoc& node : graph.nodes)
    for (auto& [port, value] : node.inputs) resolve(value);
  const JsonValue* output = root.find("output");
  if (!output) {
    diags.error(path, "/output", "missing 'output' (a reference to a surface or a float4 node)");
  } else if (!output->isString()) {
    diags.error(path, "/output", "expected a node reference, got " + std::string(jsonKindName(output->kind)));
  } else {
    graph.output.kind = InputValue::Kind::Node;
    graph.output.nodeId = output->string;
    graph.output.pointer = "/output";
    resolve(graph.output);
  }
  if (const JsonValue* d = root.find("displacement")) {
    if (!d->isString()) {
      diags.error(path, "/displacement",
                  "expected a reference to a float node, got " + std::string(jsonKindName(d->kind)));
    } else {
      InputValue v;
      v.kind = InputValue::Kind::Node;
      v.nodeId = d->string;
      v.pointer = "/displacement";
      resolve(v);
      graph.displacement = v;
    }
  }
  if (const JsonValue* t = root.find("tessellation")) graph.tessellation = readTessellation(*t, path, diags);
  if (const JsonValue* sprites = root.find("sprites")) {
    const JsonValue* size = sprites->isObject() ? sprites->find("size") : nullptr;
    if (!sprites->isObject() || sprites->members.size() != 1 || !size)
      diags.error(path, "/sprites", "expected {\"size\": S}, S the sprites' width in world units");
    else if (!size->isNumber() || !(size->number > 0 && size->number <= 1e6))
      diags.error(path, "/sprites/size", "expected a number above 0 and at most 1e6");
    else
      graph.spriteSize = size->number;
    if (graph.kind == GraphKind::PostProcess)
      diags.error(path, "/sprites", "a post-process graph has no points to draw as sprites");
    else if (root.find("tessellation"))
      diags.error(path, "/sprites",
                  "sprites cannot be tessellated or displaced (drop 'tessellation' or 'sprites')");
  }
  if (const JsonValue* state = root.find("render_state")) {
    if (graph.kind == GraphKind::PostProcess)
      diags.error(path, "/render_state",
                  "a post-process graph writes every pixel once: it has no render state");
    else
      graph.renderState = readRenderState(*state, path, diags);
  }
  if (graph.displacement && !root.find("tessellation"))
    diags.error(path, "/displacement",
                "displacement needs a 'tessellation' setting ({\"factor\": N} or {\"lod\": {...}})");
  if (diags.errorCount() == errorsBefore) return graph;
  // Structural errors: the graph is not returned, but what loaded is type-checked anyway, so that
  // the document's independent type errors (missing inputs, mismatches, cycles) come in this run
  // too. Nodes with errors are not in `graph`, and references to them are left unresolved: the
  // checker gives those no type, so nothing that reads them is reported a second time.
  if (nodeTable) typeCheck(graph, diags);
  const MemberPositions topLevel(&root), nodeIds(nodes);
  diags.stableSortFrom(firstDiagnostic,
                       [&](const Diagnostic& d) { return documentRank(topLevel, nodeIds, d.pointer); });
  return std::nullopt;
}

// {"factor": F} or {"lod": {"near": n, "far": f, "max": M, "min": m}}: factors 1 to 64, near < far.
TessellationDoc readTessellation(const JsonValue& t, const std::string& path, DiagnosticList& diags) {
  TessellationDoc out;
  auto number = [&](const JsonValue& parent, const char* key, const std::string& pointer, double lo,
                    double hi, const char* range, double& value) {
    const JsonValue* v = parent.find(key);
    if (!v) return true;  // the default stands
    if (!v->isNumber() || !(v->number >= lo && v->number <= hi)) {
      diags.error(path, jsonPointerAppend(pointer, key), std::string("expected a number ") + range);
      return false;
    }
    value = v->number;
    return true;
  };
  if (!t.isObject()) {
    diags.error(path, "/tessellation", "expected an object ({\"factor\": N} or {\"lod\": {...}})");
    return out;
  }
  for (const auto& [key, value] : t.members) {
    (void)value;
    if (key != "factor" && key != "lod")
      diags.error(path, jsonPointerAppend("/tessellation", key),
                  "unknown field '" + key + "' (fields: factor, lod)");
  }
  const JsonValue* lod = t.find("lod");
  if (t.find("factor") && lod) diags.error(path, "/tessellation", "give either 'factor' or 'lod', not both");
  if (!t.find("factor") && !lod) diags.error(path, "/tessellation", "missing 'factor' or 'lod'");
  number(t, "factor", "/tessellation", 1, 64, "from 1 to 64", out.factor);
  if (lod) {
    out.lod = true;
    if (!lod->isObject()) {
      diags.error(path, "/tessellation/lod", "expected an object with near, far, max, min");
      return out;
    }
    for (const auto& [key, value] : lod->members) {
      (void)value;
      if (key != "near" && key != "far" && key != "max" && key != "min")
        diags.error(path, jsonPointerAppend("/tessellation/lod", key),
                    "unknown field '" + key + "' (fields: near, far, max, min)");
    }
    // The relations are checked only between values that were read: a value out of its range has
    // its own error, and comparing the default in its place would report a second, false one.
    const bool distances = number(*lod, "near", "/tessellation/lod", 0, 1e30, "from 0 to 1e30", out.near) &
                           number(*lod, "far", "/tessellation/lod", 0, 1e30, "from 0 to 1e30", out.far);
    const bool factors = number(*lod, "max", "/tessellation/lod", 1, 64, "from 1 to 64", out.maxFactor) &
                         number(*lod, "min", "/tessellation/lod", 1, 64, "from 1 to 64", out.minFactor);
    if (distances && !(out.near < out.far))
      diags.error(path, "/tessellation/lod", "near must be less than far");
    if (factors && out.minFactor > out.maxFactor)
      diags.error(path, "/tessellation/lod", "min must not exceed max");
  }
  return out;
}

std::optional<GraphDoc> loadGraphFile(const std::string& path, DiagnosticList& diags,
                                      const NodeLibrary& library, const GraphLimits& limits) {
  std::string text;
  const InputFileResult read = readInputFile(path, limits.maxFileBytes, text);
  if (!read) {
    // The graph loader's own words for the common cases (the CLI's tests and users know them).
    switch (read.error) {
      case InputFileError::NotFound:
        diags.error(path, "", "no such file");
        break;
      case InputFileError::Directory:
        diags.error(path, "", "not a regular file");
        break;
      case InputFileError::TooLarge:
        diags.error(path, "",
                    "the document is larger than " + std::to_string(limits.maxFileBytes >> 20) + " MiB");
        break;
      case InputFileError::Unreadable:
        diags.error(path, "", "cannot read the file: " + read.message.substr(read.message.find(": ") + 2));
        break;
      default:
        diags.error(path, "", read.message);
    }
    return std::nullopt;
  }
  return parseGraph(text, path, diags, library, limits);
}

}  // namespace fenyx
