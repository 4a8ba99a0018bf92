// Diagnostics: user errors are values, collected in document order and printed as
// `FILE: /json/pointer: error: message` (formats-v1 section 5). No exception carries a user error
// across a module boundary.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace fenyx {

enum class Severity { Error, Warning };

struct Diagnostic {
  Severity severity = Severity::Error;
  std::string file;     // the document the pointer refers to, as the user named it
  std::string pointer;  // RFC 6901 JSON pointer into that document ("" = the whole document)
  std::string message;  // lower-case, no trailing period
  // An error inside a node definition, reached through a use: `file` and `pointer` are the use's
  // (the outermost document's), and the trace names each step down to the error's own place:
  // "in node 'bricks' (op mylib.brick): lib/brick.json: /nodes/m/inputs/a". Printed between the
  // pointer and the severity; "" for every other diagnostic.
  std::string trace;
};

// Formats one diagnostic as the single line the spec prescribes.
std::string formatDiagnostic(const Diagnostic& d);
// User text as a diagnostic shows it: control characters and bytes that are not UTF-8 escaped
// (`\n`, `\x1b`, `\u009b`, `\xff`), for messages printed without a Diagnostic.
std::string escapeDiagnosticText(const std::string& text);

class DiagnosticList {
 public:
  void error(std::string file, std::string pointer, std::string message, std::string trace = {});
  void warning(std::string file, std::string pointer, std::string message);
  void append(const DiagnosticList& other);
  // Appends `inner` (diagnostics about a definition's document) as reached through `step` at
  // `file`'s `pointer` ("in node 'n' (op lib.x)", "in import"): each keeps its own place in its trace.
  void appendThrough(const DiagnosticList& inner, const std::string& file, const std::string& pointer,
                     const std::string& step);
  // Reorders the diagnostics from index `first` on by rank, keeping the order of equal ranks (so
  // that errors found by different passes over one document come out in document order).
  void stableSortFrom(size_t first, const std::function<size_t(const Diagnostic&)>& rank);

  bool hasErrors() const { return errorCount_ > 0; }
  size_t errorCount() const { return errorCount_; }
  const std::vector<Diagnostic>& all() const { return items_; }

  // One line per diagnostic, each ending in '\n'.
  std::string format() const;

 private:
  std::vector<Diagnostic> items_;
  size_t errorCount_ = 0;
};

// Appends one reference token to a JSON pointer, escaping '~' and '/' (RFC 6901).
std::string jsonPointerAppend(const std::string& base, const std::string& token);
std::string jsonPointerAppend(const std::string& base, size_t index);

}  // namespace fenyx
