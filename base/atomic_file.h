// The one atomic writer of output files. A file is written in full to an anonymous file
// (O_TMPFILE) in its target's directory (rename is only atomic within one file system), so a
// process killed while writing leaves nothing; only when it is complete does it get a short hidden
// name (`.fenyx-new-PID-N`), which is renamed over the target. Where the file system has no
// O_TMPFILE, a hidden named temporary (mkstemp) is written instead. The hidden names are short
// whatever the target's name, so a target name of up to 255 bytes (NAME_MAX) always has room.
//
// writeFileAtomic is the whole step for one file (scene images, fenyx-embed's output, cache
// entries); the CLI's all-or-nothing set of files (cli/output_files.h) is built on the parts.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace fenyx {

// A new file on its way: open, and under a hidden name once it has one.
struct TempFile {
  int fd = -1;
  std::string name;  // the hidden name, once it has one (at once where there is no O_TMPFILE)
};

// A hidden name in `dir` for a new file on its way (kind "new") or a target's previous file kept
// aside ("old"): `.fenyx-KIND-PID-N`, unique within the process.
std::string hiddenName(const std::filesystem::path& dir, const char* kind);

// Opens an anonymous file in `dir` (or a hidden named temporary). False with errno set.
bool openTempFile(const std::filesystem::path& dir, TempFile& out);

// Writes all `size` bytes, retrying after signals. False with errno set.
bool writeAllTo(int fd, const void* data, size_t size);

// Gives an anonymous file its hidden name in `dir` (a no-op when it has one). False with errno set.
bool nameTempFile(TempFile& file, const std::filesystem::path& dir);

struct AtomicWriteOptions {
  // fsync before the rename, so that a crash of the machine cannot leave the new name on an empty
  // file. Off for data that is checked when read back (the SPIR-V cache's checksummed entries).
  bool sync = true;
};

// Why `path` may not be replaced by a new file: it exists and is neither a file, a symbolic link
// nor a directory: a device such as /dev/full or /dev/null, a FIFO, a socket. Renaming a new file
// over such a target would replace the node itself, which as root silently breaks the device for
// every process. "" otherwise: a link is replaced (its target left alone), and a directory is left
// to the rename, which refuses it (EISDIR) after nothing else has changed. A lower-case phrase
// without the path.
std::string unreplaceableTarget(const std::string& path);

// Writes `size` bytes to `path` atomically: a reader sees the old file or the new one, never a
// part, and neither a failure nor a kill while writing leaves a file behind (formats-v1 section
// 4). The file gets mode 0644. False with a lower-case phrase without the path in `error`.
bool writeFileAtomic(const std::string& path, const void* data, size_t size, std::string& error,
                     const AtomicWriteOptions& options = {});

// Whether writeFileAtomic(path, ...) can start: checks what it checks first, the same way and with
// the same message (a path naming a folder; a temporary file in the target's folder, created and
// closed at once, so nothing is left), for callers that check before hours of work.
bool canWriteFileAtomic(const std::string& path, std::string& error);

}  // namespace fenyx
