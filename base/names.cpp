#include "base/names.h"

namespace fenyx {
namespace {

bool isHead(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_';
}

bool isDigit(char c) {
  return c >= '0' && c <= '9';
}

}  // namespace

bool isIdentifier(std::string_view s) {
  if (s.empty() || !isHead(s[0])) return false;
  for (char c : s)
    if (!isHead(c) && !isDigit(c)) return false;
  return true;
}

std::string identifierFromStem(std::string stem) {
  for (char& c : stem)
    if (!isHead(c) && !isDigit(c)) c = '_';
  if (stem.empty() || isDigit(stem[0])) stem = "_" + stem;
  return stem;
}

}  // namespace fenyx
