#include "diagnostics.h"

namespace fenyx {

std::string formatDiagnostic(const Diagnostic& d) {
  std::string line = d.file;
  line += ": ";
  line += d.pointer.empty() ? std::string("/") : d.pointer;
  line += d.severity == Severity::Error ? ": error: " : ": warning: ";
  line += d.message;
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
