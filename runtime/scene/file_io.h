// Whole-file reads with a size cap and atomic whole-file writes, shared by the scene, OBJ and PNG
// code. Errors are lower-case phrases without the path, so callers can prefix their own context.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace fenyx {

// Reads the whole file into `out` through readInputFile (base/input_file.h, the one reader of
// every input file). Fails (leaving `out` untouched) when the file is missing, not a regular file,
// unreadable, or larger than maxBytes; a cap keeps a stray huge file from exhausting memory before
// any validation can run.
bool readFileCapped(const std::string& path, uint64_t maxBytes, std::string& out, std::string& error);

// Writes `size` bytes to `path` through an anonymous (O_TMPFILE) file in the same directory, named
// only when complete and renamed over the target, so a reader never sees a partial file, and
// neither a failure nor a kill while writing leaves a file behind (formats-v1 section 4).
bool writeFileAtomic(const std::string& path, const void* data, size_t size, std::string& error);

// Whether writeFileAtomic(path, ...) can start: checks what it checks first, the same way and with
// the same message (a path naming a folder; a temporary file in the target's folder, created and
// closed at once, so nothing is left), for callers that check before hours of work.
bool canWriteFileAtomic(const std::string& path, std::string& error);

// "16 MiB", "300 bytes": a size for messages.
std::string describeSize(uint64_t bytes);

}  // namespace fenyx
