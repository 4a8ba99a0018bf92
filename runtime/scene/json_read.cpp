#include "scene/json_read.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace fenyx::json {
namespace {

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
// in one large object (say, thousands of unknown keys) still sort in linear time
// (JsonValue::find searches linearly).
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
    if (node->isObject()) {
      auto [entry, inserted] = cache.try_emplace(node);
      if (inserted)
        for (size_t i = 0; i < node->members.size(); ++i)
          entry->second.try_emplace(node->members[i].first, i, &node->members[i].second);
      if (auto found = entry->second.find(token); found != entry->second.end())
        std::tie(index, next) = found->second;
    } else if (node->isArray()) {
      size_t i = 0;
      auto [p, ec] = std::from_chars(token.data(), token.data() + token.size(), i);
      if (ec == std::errc() && p == token.data() + token.size() && i < node->items.size()) {
        next = &node->items[i];
        index = i;
      }
    }
    position.push_back(index);
    node = next;
  }
  return position;
}

std::string typeName(const Json& v) {
  return std::string(jsonKindName(v.kind));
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
  JsonParseLimits limits;
  limits.depthErrorAtDeeperValue = true;  // the scene's diagnostics have always pointed there
  limits.quoteKeysEscaped = true;         // as every scene message quotes user text
  JsonParseResult parsed = parseJson(text, limits);
  for (const JsonParseError& e : parsed.errors) diags.error(file, e.pointer, e.message);
  return std::move(parsed.value);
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

std::string formatNumber(double value) {
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value);
  return ec == std::errc() ? std::string(buf, end) : std::string("?");
}

bool checkObject(const Json& v, const std::string& pointer, std::initializer_list<std::string_view> known,
                 Reporter& r, std::string_view what) {
  if (!v.isObject()) {
    r.error(pointer, "expected an object, got " + std::string(jsonKindName(v.kind)));
    return false;
  }
  for (const auto& [key, value] : v.members) {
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
  return object.find(key);
}

const Json* required(const Json& object, const std::string& pointer, std::string_view key, Reporter& r) {
  const Json* m = member(object, key);
  // At the pointer where the member belongs, like the graph loader; a pointer to nothing sorts
  // after the object's members.
  if (!m) r.error(jsonPointerAppend(pointer, std::string(key)), "missing required key " + quote(key));
  return m;
}

std::optional<double> readNumber(const Json& v, const std::string& pointer, Reporter& r) {
  if (!v.isNumber()) {
    r.error(pointer, "expected a number, got " + typeName(v));
    return std::nullopt;
  }
  const double x = v.number;
  if (!std::isfinite(x) || std::abs(x) > kMaxMagnitude) {
    r.error(pointer, "number out of range: " + formatNumber(x) + " (the magnitude limit is 1e9)");
    return std::nullopt;
  }
  return x;
}

std::optional<std::string> readString(const Json& v, const std::string& pointer, Reporter& r) {
  if (!v.isString()) {
    r.error(pointer, "expected a string, got " + typeName(v));
    return std::nullopt;
  }
  return v.string;
}

std::optional<uint32_t> readPositiveInt(const Json& v, const std::string& pointer, uint32_t max,
                                        std::string_view name, Reporter& r) {
  if (!v.isNumber() || !v.integerToken) {
    r.error(pointer, "expected a positive integer, got " + (v.isNumber() ? jsonNumberText(v) : typeName(v)));
    return std::nullopt;
  }
  if (v.number <= 0) {
    r.error(pointer, "expected a positive integer, got " + jsonNumberText(v));
    return std::nullopt;
  }
  if (v.number > double(max)) {
    r.error(pointer, std::string(name) + " " + jsonNumberText(v) + " is larger than the maximum " +
                         std::to_string(max));
    return std::nullopt;
  }
  return uint32_t(v.number);
}

std::optional<std::vector<double>> readNumbers(const Json& v, const std::string& pointer, size_t n,
                                               Reporter& r) {
  const std::string expected = "expected an array of " + std::to_string(n) + " numbers, got ";
  if (!v.isArray()) {
    r.error(pointer, expected + typeName(v));
    return std::nullopt;
  }
  if (v.items.size() != n) {
    r.error(pointer, expected + elements(v.items.size()));
    return std::nullopt;
  }
  std::vector<double> out;
  bool ok = true;
  for (size_t i = 0; i < n; ++i) {
    auto x = readNumber(v.items[i], jsonPointerAppend(pointer, i), r);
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
  if (!v.isArray()) {
    r.error(pointer, expected + typeName(v));
    return std::nullopt;
  }
  if (v.items.size() != 3 && v.items.size() != 4) {
    r.error(pointer, expected + elements(v.items.size()));
    return std::nullopt;
  }
  auto xs = readNumbers(v, pointer, v.items.size(), r);
  if (!xs) return std::nullopt;
  return math::Vec4{(*xs)[0], (*xs)[1], (*xs)[2], xs->size() == 4 ? (*xs)[3] : 1.0};
}

}  // namespace fenyx::json
