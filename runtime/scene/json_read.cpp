#include "scene/json_read.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <new>
#include <unordered_map>
#include <unordered_set>

#include "base/text.h"

namespace fenyx::json {
namespace {

// Deeper than any scene needs; keeps pointers, and the work of building them, small.
constexpr size_t kMaxJsonDepth = 64;

// Builds the document from nlohmann's SAX events. Doing it here rather than with Json::parse gives
// what the DOM parser hides: the byte position of every error (an overflowing number has no line
// in its message), duplicate keys (the DOM parser silently keeps the last), a nesting limit, and
// linear time (ordered_json's operator[] searches an object's members linearly on every insert).
class Builder final : public nlohmann::json_sax<Json> {
 public:
  Json root;
  std::vector<std::string> duplicates;  // pointers of repeated keys, in document order
  bool syntaxError = false;             // nlohmann rejected the text at errorPosition
  size_t errorPosition = 0;
  std::string errorMessage;
  std::string errorPointer;            // where the parser was when it stopped ("" = the whole document)
  std::optional<std::string> tooDeep;  // the pointer where nesting went past kMaxJsonDepth

  bool null() override { return put(Json(nullptr)); }
  bool boolean(bool v) override { return put(Json(v)); }
  bool number_integer(number_integer_t v) override { return put(Json(v)); }
  bool number_unsigned(number_unsigned_t v) override { return put(Json(v)); }
  bool number_float(number_float_t v, const string_t&) override { return put(Json(v)); }
  bool string(string_t& v) override { return put(Json(std::move(v))); }
  bool binary(binary_t& v) override { return put(Json::binary(std::move(v))); }
  bool start_object(std::size_t) override { return open(Json::object()); }
  bool start_array(std::size_t) override { return open(Json::array()); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool key(string_t& k) override {
    Frame& top = stack_.back();
    if (!top.keys.insert(k).second) duplicates.push_back(jsonPointerAppend(top.pointer, k));
    key_ = std::move(k);
    keyPending_ = true;
    return true;
  }
  bool parse_error(std::size_t position, const std::string&, const Json::exception& ex) override {
    syntaxError = true;
    errorPosition = position;
    errorMessage = ex.what();
    // Where the parser was: the member whose value it was reading, else the innermost open
    // object or array (the whole document when none is open).
    if (!stack_.empty())
      errorPointer = keyPending_ && stack_.back().node->is_object()
                         ? jsonPointerAppend(stack_.back().pointer, key_)
                         : stack_.back().pointer;
    return false;
  }

 private:
  struct Frame {
    Json* node;  // stays valid: a container only grows while it is the innermost open one
    std::string pointer;
    std::unordered_set<std::string> keys;  // an object's keys so far, to find duplicates
  };

  // Stores a value where the parser is now; returns the stored value and its pointer.
  std::pair<Json*, std::string> store(Json value) {
    if (stack_.empty()) {
      root = std::move(value);
      return {&root, ""};
    }
    Frame& top = stack_.back();
    if (top.node->is_array()) {
      std::string pointer = jsonPointerAppend(top.pointer, top.node->size());
      top.node->push_back(std::move(value));
      return {&top.node->back(), std::move(pointer)};
    }
    // Append without ordered_map's linear search. A duplicate key appends a second member, but a
    // document with duplicates is rejected as a whole, so that copy is never read.
    auto& members = static_cast<Json::object_t::Container&>(top.node->get_ref<Json::object_t&>());
    members.emplace_back(key_, std::move(value));
    keyPending_ = false;
    return {&members.back().second, jsonPointerAppend(top.pointer, key_)};
  }
  bool put(Json value) {
    store(std::move(value));
    return true;
  }
  bool open(Json container) {
    auto [node, pointer] = store(std::move(container));
    if (stack_.size() >= kMaxJsonDepth) {
      tooDeep = std::move(pointer);
      return false;
    }
    stack_.push_back({node, std::move(pointer), {}});
    return true;
  }
  bool close() {
    stack_.pop_back();
    return true;
  }

  std::vector<Frame> stack_;
  std::string key_;
  bool keyPending_ = false;  // a key was read and its value not yet stored
};

// nlohmann's message without its "[json.exception...] parse error at line 1, column 2: " prefix;
// the caller puts its own location first, computed the same way for every kind of error.
std::string plainMessage(const std::string& what) {
  std::string s = what;
  if (s.rfind("[json.exception.", 0) == 0 && s.find("] ") != std::string::npos)
    s = s.substr(s.find("] ") + 2);
  if (s.rfind("parse error", 0) == 0 && s.find(": ") != std::string::npos) s = s.substr(s.find(": ") + 2);
  return s;
}

// Line and column as nlohmann counts them: position is the number of characters read so far.
std::string location(const std::string& text, size_t position) {
  const size_t end = std::min(position, text.size());
  const size_t lines = size_t(std::count(text.begin(), text.begin() + ptrdiff_t(end), '\n'));
  const size_t lastNewline = text.rfind('\n', end == 0 ? 0 : end - 1);
  const size_t lineStart = (lastNewline == std::string::npos || lastNewline >= end) ? 0 : lastNewline + 1;
  return "line " + std::to_string(lines + 1) + ", column " + std::to_string(position - lineStart);
}

std::string unescapeToken(std::string_view token) {
  std::string out;
  for (size_t i = 0; i < token.size(); ++i) {
    if (token[i] == '~' && i + 1 < token.size()) {
      out += token[i + 1] == '1' ? '/' : '~';
      ++i;
    } else {
      out += token[i];
    }
  }
  return out;
}

// Member indexes of the objects that errors point into, built once per object so that many errors
// in one large object (say, thousands of unknown keys) still sort in linear time.
// (Json::find and at() search linearly.)
using MemberIndex =
    std::unordered_map<const Json*, std::unordered_map<std::string_view, std::pair<size_t, const Json*>>>;

// Where a pointer lands in document order: the index of each member or element on the way down.
std::vector<size_t> documentPosition(const Json& root, const std::string& pointer, MemberIndex& cache) {
  std::vector<size_t> position;
  const Json* node = &root;
  size_t start = 0;
  while (node && start < pointer.size()) {
    const size_t end = std::min(pointer.find('/', start + 1), pointer.size());
    const std::string token = unescapeToken(std::string_view(pointer).substr(start + 1, end - start - 1));
    start = end;
    const Json* next = nullptr;
    size_t index = std::numeric_limits<size_t>::max();
    if (node->is_object()) {
      auto [entry, inserted] = cache.try_emplace(node);
      if (inserted) {
        size_t i = 0;
        for (auto it = node->begin(); it != node->end(); ++it, ++i)
          entry->second.try_emplace(it.key(), i, &it.value());
      }
      if (auto found = entry->second.find(token); found != entry->second.end())
        std::tie(index, next) = found->second;
    } else if (node->is_array()) {
      size_t i = 0;
      auto [p, ec] = std::from_chars(token.data(), token.data() + token.size(), i);
      if (ec == std::errc() && p == token.data() + token.size() && i < node->size()) {
        next = &(*node)[i];
        index = i;
      }
    }
    position.push_back(index);
    node = next;
  }
  return position;
}

std::string elements(size_t n) {
  return std::to_string(n) + (n == 1 ? " element" : " elements");
}

std::string joined(std::initializer_list<std::string_view> words) {
  std::string out;
  for (std::string_view w : words) {
    if (!out.empty()) out += ", ";
    out += w;
  }
  return out;
}

}  // namespace

std::optional<Json> parseDocument(const std::string& text, const std::string& file, DiagnosticList& diags) {
  // nlohmann's lexer takes a NUL byte for the end of the input, so whatever follows one would be
  // ignored; no JSON text contains one (in a string it must be written \u0000).
  if (const size_t nul = text.find('\0'); nul != std::string::npos) {
    diags.error(
        file, "",
        "invalid JSON at " + location(text, nul + 1) + ": a NUL byte (JSON text cannot contain one)" +
            std::string(utf16ByteOrderMark(text) ? "; the file is UTF-16, and JSON documents must be UTF-8"
                                                 : ""));
    return std::nullopt;
  }
  Builder builder;
  try {
    Json::sax_parse(text, &builder);
  } catch (const std::bad_alloc&) {
    throw;                             // not the document's fault: the caller's boundary reports it (exit 3)
  } catch (const std::exception& e) {  // not expected with a SAX handler; never let one escape
    builder.syntaxError = true;
    builder.errorPosition = 0;
    builder.errorMessage = e.what();
  }
  if (builder.syntaxError) {
    diags.error(file, builder.errorPointer,
                "invalid JSON at " + location(text, builder.errorPosition) + ": " +
                    plainMessage(builder.errorMessage));
    return std::nullopt;
  }
  for (const std::string& pointer : builder.duplicates) {
    const std::string key = unescapeToken(pointer.substr(pointer.rfind('/') + 1));
    diags.error(file, pointer, "duplicate key " + quote(key));
  }
  if (builder.tooDeep)
    diags.error(file, *builder.tooDeep,
                "nesting is deeper than " + std::to_string(kMaxJsonDepth) + " levels");
  if (!builder.duplicates.empty() || builder.tooDeep) return std::nullopt;
  return std::move(builder.root);
}

void Reporter::add(std::string pointer, std::string message, bool atEnd) {
  pending_.push_back({std::move(pointer), std::move(message), atEnd});
}

void Reporter::flush(DiagnosticList& out) {
  MemberIndex cache;
  std::vector<std::pair<std::vector<size_t>, const Pending*>> sorted;
  for (const Pending& p : pending_) {
    sorted.emplace_back(documentPosition(root_, p.pointer, cache), &p);
    if (p.atEnd) sorted.back().first.push_back(std::numeric_limits<size_t>::max());
  }
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [position, p] : sorted) out.error(file_, p->pointer, p->message);
  pending_.clear();
}

std::string quote(std::string_view text) {
  constexpr size_t kMaxShown = 64;
  std::string shown(text.substr(0, kMaxShown));
  // dump() escapes quotes, backslashes and control characters, so a message stays one line.
  std::string escaped = Json(shown).dump(-1, ' ', false, Json::error_handler_t::replace);
  escaped = escaped.substr(1, escaped.size() - 2);
  return "'" + escaped + (text.size() > kMaxShown ? "..." : "") + "'";
}

std::string formatNumber(double value) {
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value);
  return ec == std::errc() ? std::string(buf, end) : std::string("?");
}

bool checkObject(const Json& v, const std::string& pointer, std::initializer_list<std::string_view> known,
                 Reporter& r, std::string_view what) {
  if (!v.is_object()) {
    r.error(pointer, std::string("expected an object, got ") + v.type_name());
    return false;
  }
  for (auto it = v.begin(); it != v.end(); ++it) {
    const std::string& key = it.key();
    if (key == "comment" || key == "description") continue;
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    std::string message = "unknown key " + quote(key);
    if (!what.empty()) message += " for " + std::string(what);
    message += " (expected one of: " + joined(known) + ")";
    r.error(jsonPointerAppend(pointer, key), std::move(message));
  }
  return true;
}

const Json* member(const Json& object, std::string_view key) {
  auto it = object.find(std::string(key));
  return it == object.end() ? nullptr : &*it;
}

const Json* required(const Json& object, const std::string& pointer, std::string_view key, Reporter& r) {
  const Json* m = member(object, key);
  // At the pointer where the member belongs, like the graph loader; a pointer to nothing sorts
  // after the object's members.
  if (!m) r.error(jsonPointerAppend(pointer, std::string(key)), "missing required key " + quote(key));
  return m;
}

std::optional<double> readNumber(const Json& v, const std::string& pointer, Reporter& r) {
  if (!v.is_number()) {
    r.error(pointer, std::string("expected a number, got ") + v.type_name());
    return std::nullopt;
  }
  const double x = v.get<double>();
  if (!std::isfinite(x) || std::abs(x) > kMaxMagnitude) {
    r.error(pointer, "number out of range: " + formatNumber(x) + " (the magnitude limit is 1e9)");
    return std::nullopt;
  }
  return x;
}

std::optional<std::string> readString(const Json& v, const std::string& pointer, Reporter& r) {
  if (!v.is_string()) {
    r.error(pointer, std::string("expected a string, got ") + v.type_name());
    return std::nullopt;
  }
  return v.get<std::string>();
}

std::optional<uint32_t> readPositiveInt(const Json& v, const std::string& pointer, uint32_t max,
                                        std::string_view name, Reporter& r) {
  if (!v.is_number_integer()) {
    r.error(pointer,
            "expected a positive integer, got " + (v.is_number() ? v.dump() : std::string(v.type_name())));
    return std::nullopt;
  }
  if (v.is_number_unsigned() ? v.get<uint64_t>() == 0 : v.get<int64_t>() <= 0) {
    r.error(pointer, "expected a positive integer, got " + v.dump());
    return std::nullopt;
  }
  if (!v.is_number_unsigned() || v.get<uint64_t>() > max) {
    r.error(pointer,
            std::string(name) + " " + v.dump() + " is larger than the maximum " + std::to_string(max));
    return std::nullopt;
  }
  return uint32_t(v.get<uint64_t>());
}

std::optional<std::vector<double>> readNumbers(const Json& v, const std::string& pointer, size_t n,
                                               Reporter& r) {
  const std::string expected = "expected an array of " + std::to_string(n) + " numbers, got ";
  if (!v.is_array()) {
    r.error(pointer, expected + v.type_name());
    return std::nullopt;
  }
  if (v.size() != n) {
    r.error(pointer, expected + elements(v.size()));
    return std::nullopt;
  }
  std::vector<double> out;
  bool ok = true;
  for (size_t i = 0; i < n; ++i) {
    auto x = readNumber(v[i], jsonPointerAppend(pointer, i), r);
    ok = ok && x.has_value();
    out.push_back(x.value_or(0.0));
  }
  if (!ok) return std::nullopt;
  return out;
}

std::optional<math::Vec3> readVec3(const Json& v, const std::string& pointer, Reporter& r) {
  auto xs = readNumbers(v, pointer, 3, r);
  if (!xs) return std::nullopt;
  return math::Vec3{(*xs)[0], (*xs)[1], (*xs)[2]};
}

std::optional<math::Vec4> readColor(const Json& v, const std::string& pointer, Reporter& r) {
  const std::string expected = "expected a color of 3 or 4 numbers (rgb or rgba), got ";
  if (!v.is_array()) {
    r.error(pointer, expected + v.type_name());
    return std::nullopt;
  }
  if (v.size() != 3 && v.size() != 4) {
    r.error(pointer, expected + elements(v.size()));
    return std::nullopt;
  }
  auto xs = readNumbers(v, pointer, v.size(), r);
  if (!xs) return std::nullopt;
  return math::Vec4{(*xs)[0], (*xs)[1], (*xs)[2], xs->size() == 4 ? (*xs)[3] : 1.0};
}

}  // namespace fenyx::json
