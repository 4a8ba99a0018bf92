#include "scene/obj_text_check.h"

#include <algorithm>
#include <cfloat>
#include <charconv>
#include <climits>
#include <cmath>

namespace fenyx {
namespace {

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

// Messages name a token by its place on the line, never by its text: the file may be anything a
// scene names (docs/formats.md: diagnostics quote no bytes of a file other than the JSON document).
std::string ordinal(size_t k) {
  return "value " + std::to_string(k + 1) + " of the line";
}

// The decimal numbers tinyobjloader parses: [+-] digits [. digits] [(e|E) [+-] digits], with at
// least one digit before the exponent. std::from_chars would also take "inf" and "nan", hence the
// check of the first character.
std::string checkNumber(std::string_view token, size_t k) {
  std::string_view t = token;
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) t.remove_prefix(1);
  const bool startsLikeANumber = !t.empty() && ((t[0] >= '0' && t[0] <= '9') || t[0] == '.');
  double value = 0;
  const auto [end, ec] = startsLikeANumber ? std::from_chars(t.data(), t.data() + t.size(), value)
                                           : std::from_chars_result{t.data(), std::errc::invalid_argument};
  if (ec == std::errc::result_out_of_range || (ec == std::errc() && std::fabs(value) > FLT_MAX))
    return ordinal(k) + " is out of range (the largest is about 3.4e38)";
  if (ec != std::errc() || end != t.data() + t.size() || !std::isfinite(value))
    return ordinal(k) + " is not a finite decimal number (nan, inf or no number at all)";
  return {};
}

// One corner of a face ("7", "7/2", "7//3", "-1/-1/-1"): each index an integer within int range.
std::string checkCorner(std::string_view token, size_t k) {
  int part = 0;
  for (size_t start = 0; start <= token.size(); ++part) {
    const size_t slash = std::min(token.find('/', start), token.size());
    const std::string_view index = token.substr(start, slash - start);
    start = slash + 1;
    if (part == 3) return ordinal(k) + " has more than three indices";
    if (index.empty()) {
      if (part == 0) return ordinal(k) + " has no vertex index";
      continue;  // "7//3": no uv
    }
    std::string_view digits = index;
    if (digits[0] == '-' || digits[0] == '+') digits.remove_prefix(1);
    long long value = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec == std::errc::result_out_of_range || (ec == std::errc() && value > INT_MAX))
      return ordinal(k) + " has an index out of range (at most 2147483647 in magnitude)";
    if (ec != std::errc() || end != digits.data() + digits.size() || digits.empty())
      return ordinal(k) + " has an index that is not an integer";
  }
  return {};
}

}  // namespace

std::string checkObjText(std::string_view text, const std::string& path) {
  size_t lineNumber = 0;
  for (size_t pos = 0; pos < text.size();) {
    const size_t eol = std::min(text.find('\n', pos), text.size());
    std::string_view line = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++lineNumber;
    // Tokens, up to a comment.
    size_t i = 0;
    auto next = [&]() -> std::string_view {
      while (i < line.size() && isSpace(line[i])) ++i;
      const size_t begin = i;
      while (i < line.size() && !isSpace(line[i])) ++i;
      std::string_view token = line.substr(begin, i - begin);
      return !token.empty() && token[0] == '#' ? std::string_view() : token;
    };
    const std::string_view keyword = next();
    const bool numbers = keyword == "v" || keyword == "vn" || keyword == "vt";
    const bool indices = keyword == "f" || keyword == "l" || keyword == "p";
    if (!numbers && !indices) continue;
    size_t count = 0;
    for (std::string_view token = next(); !token.empty(); token = next(), ++count) {
      const std::string error = numbers ? checkNumber(token, count) : checkCorner(token, count);
      if (!error.empty()) return path + ":" + std::to_string(lineNumber) + ": " + error;
    }
    if (keyword == "f" && count > kMaxObjFaceCorners)
      return path + ":" + std::to_string(lineNumber) + ": a face has " + std::to_string(count) +
             " corners, more than the limit of " + std::to_string(kMaxObjFaceCorners);
  }
  return {};
}

}  // namespace fenyx
