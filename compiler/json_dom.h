// A small JSON document model that keeps object members in document order, detects duplicate
// keys and bounds nesting depth. Built with nlohmann's SAX parser, which is iterative, so no input
// can recurse deeply here or when the tree is destroyed. (nlohmann's ordered_json finds keys by a
// linear search on insert, which makes a 20,000-node graph quadratic to parse.)
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "base/text.h"

namespace fenyx {

struct JsonValue {
  enum class Kind { Null, Bool, Number, String, Array, Object };
  // Declared here and defaulted in json_dom.cpp: the members hold JsonValue itself, which is
  // incomplete in this definition, and clang with libstdc++ rejects the implicit versions.
  JsonValue();
  ~JsonValue();
  JsonValue(const JsonValue&);
  JsonValue(JsonValue&&) noexcept;
  JsonValue& operator=(const JsonValue&);
  JsonValue& operator=(JsonValue&&) noexcept;

  Kind kind = Kind::Null;
  bool boolean = false;
  double number = 0.0;
  bool isInteger = false;        // written without fraction or exponent, and representable exactly
  std::string string;            // String; for a Number, its text as written (for messages)
  std::vector<JsonValue> items;  // Array
  std::vector<std::pair<std::string, JsonValue>> members;  // Object, in document order

  bool isObject() const { return kind == Kind::Object; }
  bool isArray() const { return kind == Kind::Array; }
  bool isString() const { return kind == Kind::String; }
  bool isNumber() const { return kind == Kind::Number; }
  const JsonValue* find(std::string_view key) const;
};

// The JSON type name used in diagnostics ("object", "array", "string", "number", ...).
std::string_view jsonKindName(JsonValue::Kind kind);

struct JsonParseLimits {
  size_t maxDepth = 64;
};

struct JsonParseResult {
  std::optional<JsonValue> value;
  std::string error;    // set when value is empty: "invalid JSON: ..." with line and column
  std::string pointer;  // where a structural error was found ("" for syntax errors)
};

JsonParseResult parseJson(std::string_view text, const JsonParseLimits& limits = {});

}  // namespace fenyx
