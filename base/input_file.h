// The one way fenyx reads a file that a user or a document names: graphs, scenes (also `compile
// --scene`), OBJ meshes, PNG textures and post-process graphs all come through readInputFile.
// Anything but a regular file is refused before a byte is read: a FIFO or a socket would block or
// never end, /dev/stdin would read the terminal, /dev/zero would be read up to the size limit.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace fenyx {

enum class InputFileError {
  None,
  NotFound,     // ENOENT, ENOTDIR
  SymlinkLoop,  // ELOOP
  Directory,    // a folder
  NotRegular,   // a FIFO, a socket, a device
  TooLarge,     // larger than the caller's limit
  Unreadable,   // open or read failed otherwise (permissions, I/O error)
  Changed,      // the file grew while it was read
};

struct InputFileResult {
  InputFileError error = InputFileError::None;
  std::string message;  // a lower-case phrase without the path ("file not found"), for a diagnostic
  explicit operator bool() const { return error == InputFileError::None; }
};

// Reads the whole file into `out` (untouched on failure). The file is opened with O_NONBLOCK (so a
// FIFO cannot block the open), O_CLOEXEC and O_NOCTTY; the opened descriptor is checked with fstat
// (a regular file, no larger than maxBytes) and then read up to its size, never more.
InputFileResult readInputFile(const std::string& path, uint64_t maxBytes, std::string& out);

// The same checks as readInputFile (a regular file, at most maxBytes), then only its first
// headBytes bytes (fewer when the file is shorter): for headers read before deciding to read more.
InputFileResult readInputFileHead(const std::string& path, uint64_t maxBytes, size_t headBytes,
                                  std::string& out);

// "16 MiB", "300 bytes": a size for messages.
std::string describeByteCount(uint64_t bytes);

// strerror's text, lower-cased so that it reads as part of a diagnostic message.
std::string errnoText(int err);

}  // namespace fenyx
