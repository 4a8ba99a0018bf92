#include "base/diagnostics.h"

#include <algorithm>

namespace fenyx {

namespace {

// The length of the well-formed UTF-8 sequence at text[i] (RFC 3629: no overlong forms, no
// surrogates, nothing past U+10FFFF), or 0 when the bytes there are not one.
size_t utf8SequenceLength(const std::string& text, size_t i) {
  const unsigned char c = static_cast<unsigned char>(text[i]);
  auto byte = [&](size_t k) { return i + k < text.size() ? static_cast<unsigned char>(text[i + k]) : 0; };
  auto cont = [&](size_t k) { return (byte(k) & 0xc0) == 0x80; };
  if (c < 0x80) return 1;
  if (c >= 0xc2 && c <= 0xdf) return cont(1) ? 2 : 0;
  if (c >= 0xe0 && c <= 0xef) {
    const unsigned char lo = c == 0xe0 ? 0xa0 : 0x80, hi = c == 0xed ? 0x9f : 0xbf;
    return byte(1) >= lo && byte(1) <= hi && cont(2) ? 3 : 0;
  }
  if (c >= 0xf0 && c <= 0xf4) {
    const unsigned char lo = c == 0xf0 ? 0x90 : 0x80, hi = c == 0xf4 ? 0x8f : 0xbf;
    return byte(1) >= lo && byte(1) <= hi && cont(2) && cont(3) ? 4 : 0;
  }
  return 0;
}

// User text (node ids, keys, strings quoted in messages, file names) goes into a diagnostic as it
// was written, but the line must stay one line, must not drive the terminal and must be valid
// UTF-8: control characters (C0, DEL and, UTF-8 encoded, C1) and every byte that is not part of a
// well-formed UTF-8 sequence (a UTF-16 file, Latin-1 text, a binary file) are printed as escapes.
void appendEscaped(std::string& out, const std::string& text) {
  static const char* kHex = "0123456789abcdef";
  auto hexEscape = [&](unsigned char c) {
    out += "\\x";
    out += kHex[c >> 4];
    out += kHex[c & 15];
  };
  for (size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const size_t length = utf8SequenceLength(text, i);
    if (length == 0) {
      hexEscape(c);
    } else if (length > 1) {
      const unsigned char c1 = static_cast<unsigned char>(text[i + 1]);
      if (c == 0xc2 && c1 <= 0x9f) {  // a C1 control
        out += "\\u00";
        out += kHex[c1 >> 4];
        out += kHex[c1 & 15];
      } else {
        out.append(text, i, length);
      }
      i += length - 1;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c == 0x7f) {
      hexEscape(c);
    } else {
      out += char(c);
    }
  }
}

}  // namespace

std::string escapeDiagnosticText(const std::string& text) {
  std::string out;
  appendEscaped(out, text);
  return out;
}

std::string formatDiagnostic(const Diagnostic& d) {
  std::string line;
  appendEscaped(line, d.file);
  line += ": ";
  appendEscaped(line, d.pointer.empty() ? std::string("/") : d.pointer);
  if (!d.trace.empty()) {
    line += ": ";
    appendEscaped(line, d.trace);
  }
  line += d.severity == Severity::Error ? ": error: " : ": warning: ";
  appendEscaped(line, d.message);
  return line;
}

void DiagnosticList::error(std::string file, std::string pointer, std::string message, std::string trace) {
  items_.push_back(
      {Severity::Error, std::move(file), std::move(pointer), std::move(message), std::move(trace)});
  ++errorCount_;
}

void DiagnosticList::warning(std::string file, std::string pointer, std::string message) {
  items_.push_back({Severity::Warning, std::move(file), std::move(pointer), std::move(message), {}});
}

void DiagnosticList::append(const DiagnosticList& other) {
  items_.insert(items_.end(), other.items_.begin(), other.items_.end());
  errorCount_ += other.errorCount_;
}

void DiagnosticList::appendThrough(const DiagnosticList& inner, const std::string& file,
                                   const std::string& pointer, const std::string& step) {
  for (const Diagnostic& d : inner.items_) {
    std::string trace = step + ": " + d.file + ": " + (d.pointer.empty() ? std::string("/") : d.pointer);
    if (!d.trace.empty()) trace += ": " + d.trace;
    items_.push_back({d.severity, file, pointer, d.message, std::move(trace)});
  }
  errorCount_ += inner.errorCount_;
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
