#include "scene/file_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "base/input_file.h"

namespace fenyx {
namespace {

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

namespace {

// The first steps of writeFileAtomic: the target's folder and a temporary file in it, anonymous
// (O_TMPFILE; `tmp` stays empty) or, where the file system has none, hidden and named (`tmp`).
// Returns the descriptor, or -1 with `error`.
int openTemporaryFor(const std::string& path, std::filesystem::path& dir, std::string& hidden,
                     std::string& tmp, std::string& error) {
  const std::filesystem::path target(path);
  if (target.filename().empty()) {
    error = "the output path names a directory";
    return -1;
  }
  dir = target.parent_path();
  if (dir.empty()) dir = ".";
  hidden = (dir / (".fenyx-new-" + std::to_string(::getpid()) + "-")).string();
  int fd = ::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0644);
  if (fd < 0 && (errno == EOPNOTSUPP || errno == EISDIR || errno == EINVAL)) {
    tmp = hidden + "XXXXXX";
    fd = ::mkstemp(tmp.data());
    if (fd < 0) tmp.clear();
  }
  if (fd < 0) error = "cannot create a temporary file in '" + dir.string() + "': " + errnoText(errno);
  return fd;
}

}  // namespace

bool canWriteFileAtomic(const std::string& path, std::string& error) {
  std::filesystem::path dir;
  std::string hidden, tmp;
  const int fd = openTemporaryFor(path, dir, hidden, tmp, error);
  if (fd < 0) return false;
  ::close(fd);
  if (!tmp.empty()) ::unlink(tmp.c_str());
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {  // what the final rename would say
    error = "cannot write file: " + errnoText(EISDIR);
    return false;
  }
  return true;
}

bool writeFileAtomic(const std::string& path, const void* data, size_t size, std::string& error) {
  // The file is written in full to an anonymous file (O_TMPFILE) in the target's directory (rename
  // is only atomic within one file system), so a process killed while writing leaves nothing;
  // only when it is complete does it get a short hidden name, renamed over the target at once.
  // Where the file system has no O_TMPFILE, a hidden named temporary (mkstemp) is written instead.
  static std::atomic<unsigned> counter{0};
  std::filesystem::path dir;
  std::string hidden;
  std::string tmp;  // the temporary's name, once it has one
  int fd = openTemporaryFor(path, dir, hidden, tmp, error);
  if (fd < 0) return false;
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
  const std::string fdPath = "/proc/self/fd/" + std::to_string(fd);
  for (int attempt = 0; ok && tmp.empty() && attempt < 100; ++attempt) {
    std::string name = hidden + std::to_string(counter++);
    if (::linkat(AT_FDCWD, fdPath.c_str(), AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW) == 0) {
      tmp = std::move(name);
    } else if (errno != EEXIST) {
      ok = false;
      err = errno;
    }
  }
  if (ok && tmp.empty()) {
    ok = false;
    err = EEXIST;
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
    if (!tmp.empty()) ::unlink(tmp.c_str());
    error = "cannot write file: " + errnoText(err);
    return false;
  }
  return true;
}

}  // namespace fenyx
