// Whole-file reads with a size cap, and atomic whole-file writes (writeFileAtomic, the one atomic
// writer in base/atomic_file.h), shared by the scene, OBJ and PNG code. Errors are lower-case phrases without
// the path, so callers can prefix their own context.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "base/atomic_file.h"

namespace fenyx {

// Reads the whole file into `out` through readInputFile (base/input_file.h, the one reader of
// every input file). Fails (leaving `out` untouched) when the file is missing, not a regular file,
// unreadable, or larger than maxBytes; a cap keeps a stray huge file from exhausting memory before
// any validation can run.
bool readFileCapped(const std::string& path, uint64_t maxBytes, std::string& out, std::string& error);

// "16 MiB", "300 bytes": a size for messages.
std::string describeSize(uint64_t bytes);

}  // namespace fenyx
