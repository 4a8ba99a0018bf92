#include "base/depfile.h"

namespace fenyx {

namespace {

std::string escape(const std::string& path) {
  std::string out;
  for (char ch : path) {
    if (ch == ' ' || ch == '#' || ch == '\\') out += '\\';
    if (ch == '$') out += '$';
    out += ch;
  }
  return out;
}

}  // namespace

std::string depfileText(const std::string& target, const std::vector<std::string>& deps) {
  std::string text = escape(target) + ":";
  for (const std::string& d : deps) text += " \\\n  " + escape(d);
  return text + "\n";
}

}  // namespace fenyx
