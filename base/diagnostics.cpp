#include "base/diagnostics.h"

#include <algorithm>

namespace fenyx {

namespace {

// User text (node ids, keys, strings quoted in messages, file names) goes into a diagnostic as it
// was written, but the line must stay one line and must not drive the terminal: control characters
// (C0, DEL and, UTF-8 encoded, C1) are printed as escapes.
void appendEscaped(std::string& out, const std::string& text) {
  static const char* kHex = "0123456789abcdef";
  for (size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == 0xc2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) >= 0x80 &&
        static_cast<unsigned char>(text[i + 1]) <= 0x9f) {
      const unsigned char c1 = static_cast<unsigned char>(text[++i]);
      out += "\\u00";
      out += kHex[c1 >> 4];
      out += kHex[c1 & 15];
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c == 0x7f) {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    } else {
      out += char(c);
    }
  }
}

}  // namespace

std::string formatDiagnostic(const Diagnostic& d) {
  std::string line;
  appendEscaped(line, d.file);
  line += ": ";
  appendEscaped(line, d.pointer.empty() ? std::string("/") : d.pointer);
  line += d.severity == Severity::Error ? ": error: " : ": warning: ";
  appendEscaped(line, d.message);
  return line;
}

void DiagnosticList::error(std::string file, std::string pointer, std::string message) {
  items_.push_back({Severity::Error, std::move(file), std::move(pointer), std::move(message)});
  ++errorCount_;
}

void DiagnosticList::warning(std::string file, std::string pointer, std::string message) {
  items_.push_back({Severity::Warning, std::move(file), std::move(pointer), std::move(message)});
}

void DiagnosticList::append(const DiagnosticList& other) {
  items_.insert(items_.end(), other.items_.begin(), other.items_.end());
  errorCount_ += other.errorCount_;
}

void DiagnosticList::stableSortFrom(size_t first, const std::function<size_t(const Diagnostic&)>& rank) {
  if (first >= items_.size()) return;
  std::vector<std::pair<size_t, Diagnostic>> ranked;
  ranked.reserve(items_.size() - first);
  for (size_t i = first; i < items_.size(); ++i) ranked.emplace_back(rank(items_[i]), std::move(items_[i]));
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (size_t i = 0; i < ranked.size(); ++i) items_[first + i] = std::move(ranked[i].second);
}

std::string DiagnosticList::format() const {
  std::string out;
  for (const Diagnostic& d : items_) {
    out += formatDiagnostic(d);
    out += '\n';
  }
  return out;
}

std::string jsonPointerAppend(const std::string& base, const std::string& token) {
  std::string out = base;
  out += '/';
  for (char c : token) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

std::string jsonPointerAppend(const std::string& base, size_t index) {
  return base + "/" + std::to_string(index);
}

}  // namespace fenyx
