// The one JSON layer of fenyx: a small document model that keeps object members in document order,
// and its parser, which detects duplicate keys, bounds nesting depth, refuses NUL bytes and words
// every parse error the same way for every document (graphs, the node library; messages carry no
// "[json.exception...]" id). Built with nlohmann's SAX parser, which is iterative, so no input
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
  // Declared here and defaulted in json.cpp: the members hold JsonValue itself, which is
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
  bool integerToken = false;     // written without fraction or exponent, and within 64 bits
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

// A number as nlohmann's dump() prints it ("2", "-5", "2.5", "1000.0", "1e+100"): the form scene
// messages have always shown.
std::string jsonNumberText(const JsonValue& number);

// `text` in single quotes for a message: quotes, backslashes and control characters escaped as
// JSON escapes them (invalid UTF-8 replaced), and text past 64 bytes cut with "...".
std::string quoteJsonText(std::string_view text);

struct JsonParseLimits {
  size_t maxDepth = 64;
  // Where "nesting is deeper than" points: the innermost open object or array (graphs), or the
  // value that went past the limit (scenes).
  bool depthErrorAtDeeperValue = false;
  // How a duplicate key is shown: as written (graphs), or through quoteJsonText (scenes).
  bool quoteKeysEscaped = false;
};

struct JsonParseError {
  std::string pointer;  // where it was found ("" = the whole document)
  std::string message;
};

struct JsonParseResult {
  std::optional<JsonValue> value;
  // Set when value is empty: the first problem found, "invalid JSON at line L, column C: ..." (at
  // the member or container the parser was reading) or another one-line sentence (an empty
  // document, a NUL byte, a duplicate key, nesting too deep). Graphs and the node library report it.
  std::string error;
  std::string pointer;
  // Every problem, for documents that report them all (scenes): a syntax error alone (after it
  // nothing is known), else every duplicate key in document order, then the nesting error.
  std::vector<JsonParseError> errors;
};

JsonParseResult parseJson(std::string_view text, const JsonParseLimits& limits = {});

}  // namespace fenyx
