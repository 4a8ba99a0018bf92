#include "scene/file_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "input_file.h"

namespace fenyx {
namespace {

// strerror's text, lower-cased so that it reads as part of a diagnostic message.
std::string errnoText(int err) {
  std::string s = std::strerror(err);
  if (!s.empty() && s[0] >= 'A' && s[0] <= 'Z') s[0] = char(s[0] - 'A' + 'a');
  return s;
}

bool writeAll(int fd, const void* data, size_t size, int& err) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    ssize_t n = ::write(fd, p, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      err = errno;
      return false;
    }
    p += n;
    size -= size_t(n);
  }
  return true;
}

}  // namespace

std::string describeSize(uint64_t bytes) {
  return describeByteCount(bytes);
}

bool readFileCapped(const std::string& path, uint64_t maxBytes, std::string& out, std::string& error) {
  const InputFileResult read = readInputFile(path, maxBytes, out);
  if (!read) error = read.message;
  return bool(read);
}

bool writeFileAtomic(const std::string& path, const void* data, size_t size, std::string& error) {
  const std::filesystem::path target(path);
  if (target.filename().empty()) {
    error = "the output path names a directory";
    return false;
  }
  // The temporary lives next to the target: rename is only atomic within one file system.
  std::filesystem::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  std::string tmp = (dir / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
  int fd = ::mkstemp(tmp.data());
  if (fd < 0) {
    error = "cannot create a temporary file in '" + dir.string() + "': " + errnoText(errno);
    return false;
  }
  int err = 0;
  // mkstemp creates the file 0600; an output image is meant to be shared like any other file.
  bool ok = ::fchmod(fd, 0644) == 0;
  if (!ok) err = errno;
  if (ok) ok = writeAll(fd, data, size, err);
  // fsync before rename: otherwise a crash can leave the new name pointing at an empty file.
  if (ok && ::fsync(fd) != 0) {
    ok = false;
    err = errno;
  }
  if (::close(fd) != 0 && ok) {
    ok = false;
    err = errno;
  }
  if (ok && ::rename(tmp.c_str(), path.c_str()) != 0) {
    ok = false;
    err = errno;
  }
  if (!ok) {
    ::unlink(tmp.c_str());
    error = "cannot write file: " + errnoText(err);
    return false;
  }
  return true;
}

}  // namespace fenyx
