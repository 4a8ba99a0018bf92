#include "json_text.h"

namespace fenyx::import {
namespace {

using Json = nlohmann::ordered_json;

constexpr size_t kLineWidth = 110;

bool scalar(const Json& v) {
  return !v.is_object() && !v.is_array();
}

// One line for v when it is short and holds only scalars, arrays of scalars and such objects.
bool inlineText(const Json& v, std::string& out) {
  if (scalar(v)) {
    out = v.dump();
    return true;
  }
  std::string text = v.is_array() ? "[" : "{ ";
  bool first = true;
  for (auto it = v.begin(); it != v.end(); ++it) {
    std::string item;
    if (!inlineText(*it, item) || (v.is_object() && it->is_object() && !it->empty() && it->size() > 2))
      return false;
    text += (first ? "" : ", ") + (v.is_object() ? Json(it.key()).dump() + ": " : "") + item;
    first = false;
  }
  text += v.is_array() ? "]" : (first ? "}" : " }");
  if (text.size() > kLineWidth) return false;
  out = std::move(text);
  return true;
}

void write(const Json& v, size_t indent, size_t used, std::string& out) {
  std::string line;
  if (inlineText(v, line) && used + line.size() <= kLineWidth) {
    out += line;
    return;
  }
  const std::string pad(indent + 2, ' ');
  out += v.is_array() ? "[\n" : "{\n";
  bool first = true;
  for (auto it = v.begin(); it != v.end(); ++it) {
    out += first ? "" : ",\n";
    first = false;
    out += pad;
    std::string key = v.is_object() ? Json(it.key()).dump() + ": " : "";
    out += key;
    write(*it, indent + 2, pad.size() + key.size(), out);
  }
  out += "\n" + std::string(indent, ' ') + (v.is_array() ? "]" : "}");
}

}  // namespace

std::string documentText(const Json& doc) {
  std::string out;
  write(doc, 0, 0, out);
  return out + "\n";
}

}  // namespace fenyx::import
