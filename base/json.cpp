#include "base/json.h"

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

// nlohmann's message without what users need none of: its exception id ("[json.exception.
// parse_error.101] ", "[json.exception.out_of_range.406] ") and its own position ("parse error at
// line 1, column 2: "); the caller gives the position, counted the same way for every error.
std::string withoutNlohmannPrefix(std::string message) {
  if (message.rfind("[json.exception.", 0) == 0)
    if (const size_t end = message.find("] "); end != std::string::npos) message.erase(0, end + 2);
  if (message.rfind("parse error", 0) == 0)
    if (const size_t colon = message.find(": "); colon != std::string::npos) message.erase(0, colon + 2);
  return message;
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
    // A duplicate is recorded and parsing goes on, to find the others; the document is refused.
    if (duplicate)
      record(duplicates_, "duplicate key " + (limits_.quoteKeysEscaped ? quoteJsonText(k) : "'" + k + "'"),
             jsonPointerAppend(pointer(), k));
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
    // Where the parser was: the member whose value it was reading, else the innermost open
    // object or array (the whole document when none is open).
    record(syntax_,
           "invalid JSON at " + describePosition(text_, position == 0 ? 0 : position - 1) + ": " +
               withoutNlohmannPrefix(ex.what()),
           keyPending_ && !stack_.empty() ? jsonPointerAppend(pointer(), pendingKey_) : pointer());
    return false;
  }

  // The document, or why there is none.
  JsonParseResult result() {
    JsonParseResult r;
    if (!first_) {
      r.value = std::move(root_);
      return r;
    }
    r.error = first_->message;
    r.pointer = first_->pointer;
    if (!syntax_.empty()) {
      r.errors = std::move(syntax_);
    } else {
      r.errors = std::move(duplicates_);
      r.errors.insert(r.errors.end(), depth_.begin(), depth_.end());
    }
    return r;
  }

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
    j.integerToken = integer;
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
    if (stack_.size() >= limits_.maxDepth) {
      std::string where = pointer();
      if (limits_.depthErrorAtDeeperValue && !stack_.empty()) {
        const JsonValue& parent = *stack_.back();
        where = parent.isArray() ? jsonPointerAppend(where, parent.items.size())
                                 : jsonPointerAppend(where, pendingKey_);
      }
      record(depth_, "nesting is deeper than " + std::to_string(limits_.maxDepth) + " levels", where);
      return false;
    }
    stack_.push_back(place(std::move(v)));
    keySets_.emplace_back();
    return true;
  }

  bool close() {
    stack_.pop_back();
    keySets_.pop_back();
    return true;
  }

  bool fail(std::string message) {
    record(syntax_, std::move(message), pointer());
    return false;
  }

  void record(std::vector<JsonParseError>& list, std::string message, std::string where) {
    list.push_back({std::move(where), std::move(message)});
    if (!first_) first_ = list.back();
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
  std::vector<JsonParseError> syntax_, duplicates_, depth_;
  std::optional<JsonParseError> first_;  // the first problem found, of any kind
};

}  // namespace

JsonParseResult parseJson(std::string_view text, const JsonParseLimits& limits) {
  auto refused = [](std::string message) {
    JsonParseResult result;
    result.error = message;
    result.errors.push_back({"", std::move(message)});
    return result;
  };
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) return refused("the document is empty");
  // nlohmann's lexer takes a NUL byte for the end of the input, so whatever follows one would be
  // ignored; no JSON text contains one (in a string it must be written \u0000).
  if (const size_t nul = text.find('\0'); nul != std::string_view::npos)
    return refused(
        "invalid JSON at " + describePosition(text, nul) + ": a NUL byte (JSON text cannot contain one)" +
        std::string(utf16ByteOrderMark(text) ? "; the file is UTF-16, and JSON documents must be UTF-8"
                                             : ""));
  DomBuilder builder(text, limits);
  const bool ok =
      nlohmann::json::sax_parse(text.begin(), text.end(), &builder, nlohmann::json::input_format_t::json,
                                /*strict=*/true);
  JsonParseResult result = builder.result();
  if (!ok && result.error.empty()) {  // stopped without saying why (not expected)
    result.value.reset();
    result.error = "invalid JSON";
    result.errors.push_back({"", "invalid JSON"});
  }
  return result;
}

std::string jsonNumberText(const JsonValue& number) {
  if (number.integerToken) return number.string;
  return nlohmann::json(number.number).dump();
}

std::string quoteJsonText(std::string_view text) {
  constexpr size_t kMaxShown = 64;
  const std::string shown(text.substr(0, kMaxShown));
  // dump() escapes quotes, backslashes and control characters, so a message stays one line.
  std::string escaped = nlohmann::json(shown).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  escaped = escaped.substr(1, escaped.size() - 2);
  return "'" + escaped + (text.size() > kMaxShown ? "..." : "") + "'";
}

}  // namespace fenyx
