// Helpers for reliability_tests: paths, temporary folders, files, and child processes with a
// controlled environment, resource limits and signal dispositions.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "test_common.h"

namespace fenyx::reliability {

namespace fs = std::filesystem;

inline const fs::path kSourceDir = FENYX_SOURCE_DIR;
inline const std::string kFenyx = FENYX_BINARY;
inline const std::string kFenyxEmbed = FENYX_EMBED_BINARY;

// Files, temporary folders and child processes: tests/common.
using testcommon::lines;
using testcommon::readDir;
using testcommon::readFile;
using testcommon::readTree;
using testcommon::run;
using testcommon::start;
using testcommon::TempDir;
using testcommon::waitFor;
using testcommon::writeFile;
using ChildOptions = testcommon::ProcessOptions;
using ChildResult = testcommon::ProcessResult;

// The example graphs (graphs/*.json, not scenes), sorted.
std::vector<fs::path> exampleGraphs();
// Writes `copies` renamed copies of every example graph into `dir` ("NAME_k.json" with name
// "NAME_k") and graphs/lib (the node definitions they import), and returns the copies' paths in a
// fixed order.
std::vector<std::string> writeGraphCopies(const fs::path& dir, int copies);

// True when this test binary (and so the fenyx next to it) is built with a sanitizer that cannot
// run under an address-space limit.
bool builtWithSanitizer();
// True when running as root, for whom permission bits do not stop writes or reads.
bool runningAsRoot();

// Whether d has an error at `pointer` whose message contains `text`.
inline bool hasError(const DiagnosticList& d, const std::string& pointer, const std::string& text) {
  for (const Diagnostic& x : d.all())
    if (x.pointer == pointer && x.message.find(text) != std::string::npos) return true;
  return false;
}

}  // namespace fenyx::reliability
