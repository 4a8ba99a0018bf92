// Writes a set of output files all or nothing: each goes to a temporary file in the target
// directory first, and only when every one is complete are they renamed into place, so a failure
// or a kill never leaves a partial file (rename is atomic within a file system).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace fenyx::cli {

struct OutputFile {
  std::string path;
  std::string contents;
};

// Returns false with a one-line reason; then nothing of this set is left behind.
bool writeFilesAtomically(const std::vector<OutputFile>& files, std::string& error);

}  // namespace fenyx::cli
