#include "graph_sketch.h"

#include "base/json.h"

namespace fenyx::gallery {

namespace {

// "id" or "id.out" -> "id"; the named output is always `out` (docs/formats.md, "Outputs").
std::string referencedNode(const JsonValue& v) {
  if (!v.isString()) return "";
  const std::string& s = v.string;
  const size_t dot = s.find('.');
  return dot == std::string::npos ? s : s.substr(0, dot);
}

}  // namespace

int GraphSketch::find(const std::string& id) const {
  for (size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].id == id) return int(i);
  return -1;
}

GraphSketch sketchGraph(const std::string& text) {
  GraphSketch sketch;
  const JsonParseResult parsed = parseJson(text);
  if (!parsed.value || !parsed.value->isObject()) return sketch;
  sketch.readable = true;
  const JsonValue& doc = *parsed.value;
  if (const JsonValue* output = doc.find("output")) sketch.output = referencedNode(*output);
  if (const JsonValue* d = doc.find("displacement")) sketch.displacement = referencedNode(*d);
  const JsonValue* nodes = doc.find("nodes");
  if (!nodes || !nodes->isObject()) return sketch;
  for (const auto& [id, body] : nodes->members) {
    SketchNode node;
    node.id = id;
    if (const JsonValue* op = body.find("op"); op && op->isString()) node.op = op->string;
    if (const JsonValue* inputs = body.isObject() ? body.find("inputs") : nullptr;
        inputs && inputs->isObject())
      for (const auto& [port, value] : inputs->members)
        if (std::string from = referencedNode(value); !from.empty()) node.inputs.emplace_back(port, from);
    sketch.nodes.push_back(std::move(node));
  }
  return sketch;
}

std::string nodeOfPointer(const std::string& pointer) {
  static const std::string kNodes = "/nodes/";
  if (!pointer.starts_with(kNodes)) return "";
  const size_t end = pointer.find('/', kNodes.size());
  const std::string token =
      pointer.substr(kNodes.size(), end == std::string::npos ? end : end - kNodes.size());
  std::string id;  // RFC 6901: ~1 is '/', ~0 is '~'
  for (size_t i = 0; i < token.size(); ++i) {
    if (token[i] == '~' && i + 1 < token.size()) {
      id += token[i + 1] == '1' ? '/' : '~';
      ++i;
    } else {
      id += token[i];
    }
  }
  return id;
}

}  // namespace fenyx::gallery
