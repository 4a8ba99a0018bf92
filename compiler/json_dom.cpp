#include "json_dom.h"

#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <unordered_set>

#include "base/diagnostics.h"

namespace fenyx {

JsonValue::JsonValue() = default;
JsonValue::~JsonValue() = default;
JsonValue::JsonValue(const JsonValue&) = default;
JsonValue::JsonValue(JsonValue&&) noexcept = default;
JsonValue& JsonValue::operator=(const JsonValue&) = default;
JsonValue& JsonValue::operator=(JsonValue&&) noexcept = default;

const JsonValue* JsonValue::find(std::string_view key) const {
  for (const auto& [k, v] : members)
    if (k == key) return &v;
  return nullptr;
}

std::string_view jsonKindName(JsonValue::Kind kind) {
  switch (kind) {
    case JsonValue::Kind::Null:
      return "null";
    case JsonValue::Kind::Bool:
      return "boolean";
    case JsonValue::Kind::Number:
      return "number";
    case JsonValue::Kind::String:
      return "string";
    case JsonValue::Kind::Array:
      return "array";
    case JsonValue::Kind::Object:
      return "object";
  }
  return "?";
}

namespace {

// Line and column of a byte offset, for syntax errors.
std::string describePosition(std::string_view text, size_t offset) {
  size_t line = 1, column = 1;
  for (size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// A number's text as the document has it. nlohmann hands over its token buffer, in which it has
// replaced '.' by the C locale's decimal point (for strtod): under a decimal comma "1.5e39" comes as
// "1,5e39". A JSON number has only digits, signs, 'e' and '.', so anything else was the point.
std::string asWritten(std::string text) {
  for (char& c : text)
    if (!((c >= '0' && c <= '9') || c == '-' || c == '+' || c == 'e' || c == 'E' || c == '.')) c = '.';
  return text;
}

class DomBuilder : public nlohmann::json_sax<nlohmann::json> {
 public:
  DomBuilder(std::string_view text, const JsonParseLimits& limits) : text_(text), limits_(limits) {}

  bool null() override { return put(JsonValue{}); }
  bool boolean(bool v) override {
    JsonValue j;
    j.kind = JsonValue::Kind::Bool;
    j.boolean = v;
    return put(std::move(j));
  }
  bool number_integer(number_integer_t v) override { return putNumber(double(v), true, std::to_string(v)); }
  bool number_unsigned(number_unsigned_t v) override { return putNumber(double(v), true, std::to_string(v)); }
  bool number_float(number_float_t v, const string_t& text) override {
    return putNumber(v, false, asWritten(text));
  }
  bool string(string_t& v) override {
    JsonValue j;
    j.kind = JsonValue::Kind::String;
    j.string = std::move(v);
    return put(std::move(j));
  }
  bool binary(binary_t&) override { return fail("binary values are not JSON"); }
  bool start_object(std::size_t) override {
    JsonValue j;
    j.kind = JsonValue::Kind::Object;
    return open(std::move(j));
  }
  bool key(string_t& k) override {
    JsonValue& obj = *stack_.back();
    // Small objects are searched; a large one gets a hash set of its keys, so that an object of
    // 200,000 nodes is not checked in quadratic time.
    bool duplicate = false;
    std::unique_ptr<std::unordered_set<std::string>>& keys = keySets_.back();
    if (keys) {
      duplicate = !keys->insert(k).second;
    } else {
      for (const auto& m : obj.members) duplicate |= m.first == k;
      if (!duplicate && obj.members.size() >= kLinearKeySearch) {
        keys = std::make_unique<std::unordered_set<std::string>>();
        for (const auto& m : obj.members) keys->insert(m.first);
        keys->insert(k);
      }
    }
    if (duplicate) return fail("duplicate key '" + k + "'", jsonPointerAppend(pointer(), k));
    pendingKey_ = std::move(k);
    keyPending_ = true;
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override {
    JsonValue j;
    j.kind = JsonValue::Kind::Array;
    return open(std::move(j));
  }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& ex) override {
    // nlohmann's message reads "[json.exception.parse_error.101] parse error at line 1, column 2: ...";
    // keep only the part after the position, and give our own position.
    std::string what = ex.what();
    size_t colon = what.find(": ");
    std::string detail = colon == std::string::npos ? what : what.substr(colon + 2);
    error_ = "invalid JSON at " + describePosition(text_, position == 0 ? 0 : position - 1) + ": " + detail;
    // Where the parser was: the member whose value it was reading, else the innermost open
    // object or array (the whole document when none is open).
    errorPointer_ = keyPending_ && !stack_.empty() ? jsonPointerAppend(pointer(), pendingKey_) : pointer();
    return false;
  }

  std::optional<JsonValue> take() { return std::move(root_); }
  const std::string& error() const { return error_; }
  const std::string& errorPointer() const { return errorPointer_; }

 private:
  std::string pointer() const {
    std::string p;
    for (size_t i = 1; i < stack_.size(); ++i) {
      const JsonValue& parent = *stack_[i - 1];
      if (parent.isArray())
        p = jsonPointerAppend(p, parent.items.size() - 1);
      else
        p = jsonPointerAppend(p, parent.members.back().first);
    }
    return p;
  }

  bool putNumber(double v, bool integer, std::string text) {
    JsonValue j;
    j.kind = JsonValue::Kind::Number;
    j.number = v;
    j.string = std::move(text);
    j.isInteger = integer && std::abs(v) <= 9007199254740992.0;
    return put(std::move(j));
  }

  // Places a value in the current container (or as the root) and returns where it now lives.
  JsonValue* place(JsonValue&& v) {
    if (stack_.empty()) {
      root_ = std::move(v);
      return &*root_;
    }
    JsonValue& parent = *stack_.back();
    if (parent.isArray()) {
      parent.items.push_back(std::move(v));
      return &parent.items.back();
    }
    parent.members.emplace_back(std::move(pendingKey_), std::move(v));
    keyPending_ = false;
    return &parent.members.back().second;
  }

  bool put(JsonValue&& v) {
    place(std::move(v));
    return true;
  }

  bool open(JsonValue&& v) {
    if (stack_.size() >= limits_.maxDepth)
      return fail("nesting is deeper than " + std::to_string(limits_.maxDepth) + " levels", pointer());
    stack_.push_back(place(std::move(v)));
    keySets_.emplace_back();
    return true;
  }

  bool close() {
    stack_.pop_back();
    keySets_.pop_back();
    return true;
  }

  bool fail(std::string message, std::string where = {}) {
    error_ = std::move(message);
    errorPointer_ = std::move(where);
    return false;
  }

  std::string_view text_;
  JsonParseLimits limits_;
  std::optional<JsonValue> root_;
  // Pointers stay valid: a container only grows while it is the innermost open one, and the
  // pointer to it lives in its parent, which does not grow until the child is closed.
  std::vector<JsonValue*> stack_;
  static constexpr size_t kLinearKeySearch = 16;
  std::vector<std::unique_ptr<std::unordered_set<std::string>>> keySets_;  // per open container, or null
  std::string pendingKey_;
  bool keyPending_ = false;  // a key was read and its value not yet placed
  std::string error_;
  std::string errorPointer_;
};

}  // namespace

JsonParseResult parseJson(std::string_view text, const JsonParseLimits& limits) {
  JsonParseResult result;
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) {
    result.error = "the document is empty";
    return result;
  }
  // nlohmann's lexer takes a NUL byte for the end of the input, so whatever follows one would be
  // ignored; no JSON text contains one (in a string it must be written \u0000).
  if (const size_t nul = text.find('\0'); nul != std::string_view::npos) {
    result.error =
        "invalid JSON at " + describePosition(text, nul) + ": a NUL byte (JSON text cannot contain one)" +
        std::string(utf16ByteOrderMark(text) ? "; the file is UTF-16, and JSON documents must be UTF-8" : "");
    return result;
  }
  DomBuilder builder(text, limits);
  bool ok =
      nlohmann::json::sax_parse(text.begin(), text.end(), &builder, nlohmann::json::input_format_t::json,
                                /*strict=*/true);
  if (!ok) {
    result.error = builder.error().empty() ? "invalid JSON" : builder.error();
    result.pointer = builder.errorPointer();
    return result;
  }
  result.value = builder.take();
  return result;
}

}  // namespace fenyx
