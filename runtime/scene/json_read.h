// Internal to fenyx_scene: the scene schema's readers, on the one JSON layer (base/json.h): typed
// values with one diagnostic per user error. Readers never throw and never stop at the first error; the
// Reporter puts the errors in document order whatever order the schema code reads the fields in.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "base/diagnostics.h"
#include "base/json.h"
#include "math/linalg.h"

namespace fenyx::json {

using Json = JsonValue;  // members in document order

// Parses `text` with the one parser (base/json.h). An empty document, invalid JSON (with line and
// column), every duplicate key and nesting deeper than 64 levels (at their pointers) are reported
// and give nullopt: a document with a duplicate key has no one meaning, so nothing more is checked.
std::optional<Json> parseDocument(const std::string& text, const std::string& file, DiagnosticList& diags);

// Collects errors for one document and hands them on sorted by where they point in it.
class Reporter {
 public:
  Reporter(const Json& root, std::string file) : root_(root), file_(std::move(file)) {}
  void error(std::string pointer, std::string message) { add(std::move(pointer), std::move(message), false); }
  // For what an object as a whole lacks (pointer: the object): sorts after the object's members.
  // A pointer to an absent member sorts there by itself.
  void errorAtEnd(std::string pointer, std::string message) {
    add(std::move(pointer), std::move(message), true);
  }
  size_t errorCount() const { return pending_.size(); }
  // Appends the errors to `out` in document order (stable for errors at the same place).
  void flush(DiagnosticList& out);

 private:
  struct Pending {
    std::string pointer, message;
    bool atEnd;  // sorts after everything inside the value at pointer
  };
  void add(std::string pointer, std::string message, bool atEnd);
  const Json& root_;
  std::string file_;
  std::vector<Pending> pending_;
};

// Limits that keep numbers meaningful: larger magnitudes are a typo or an attack, not a scene.
inline constexpr double kMaxMagnitude = 1e9;

// 'text' in single quotes, control characters escaped and long text cut, for messages.
inline std::string quote(std::string_view text) {
  return quoteJsonText(text);
}
// The shortest decimal form that reads back as the same double.
std::string formatNumber(double value);

// True if v is an object; otherwise reports "expected an object". Then reports each member not in
// `known` as an unknown key, except "comment" and "description", which are allowed everywhere.
// `what` names the object in the message ("a point light"); empty for none.
bool checkObject(const Json& v, const std::string& pointer, std::initializer_list<std::string_view> known,
                 Reporter& r, std::string_view what = {});
// The member, or nullptr when absent.
const Json* member(const Json& object, std::string_view key);
// Reports "missing required key" at the member's pointer and returns nullptr when absent.
const Json* required(const Json& object, const std::string& pointer, std::string_view key, Reporter& r);

// A member read with `read` (any of the readers below): the default when absent, nullopt when
// present but invalid (the reader has reported why).
template <typename T, typename Reader>
std::optional<T> optionalMember(const Json& object, const std::string& pointer, std::string_view key,
                                T defaultValue, Reader read, Reporter& r) {
  const Json* m = member(object, key);
  if (!m) return defaultValue;
  return read(*m, jsonPointerAppend(pointer, std::string(key)), r);
}
// As optionalMember, but an absent member is reported as missing.
template <typename Reader>
auto requiredMember(const Json& object, const std::string& pointer, std::string_view key, Reader read,
                    Reporter& r) -> decltype(read(object, pointer, r)) {
  const Json* m = required(object, pointer, key, r);
  if (!m) return std::nullopt;
  return read(*m, jsonPointerAppend(pointer, std::string(key)), r);
}

std::optional<double> readNumber(const Json& v, const std::string& pointer, Reporter& r);
std::optional<std::string> readString(const Json& v, const std::string& pointer, Reporter& r);
// A JSON integer in [1, max]; `name` is used in the messages ("width").
std::optional<uint32_t> readPositiveInt(const Json& v, const std::string& pointer, uint32_t max,
                                        std::string_view name, Reporter& r);
std::optional<math::Vec3> readVec3(const Json& v, const std::string& pointer, Reporter& r);
// An array of exactly n numbers, each checked like readNumber.
std::optional<std::vector<double>> readNumbers(const Json& v, const std::string& pointer, size_t n,
                                               Reporter& r);
// rgba, or rgb with alpha 1 (an extension: colours are often written without alpha).
std::optional<math::Vec4> readColor(const Json& v, const std::string& pointer, Reporter& r);

}  // namespace fenyx::json
