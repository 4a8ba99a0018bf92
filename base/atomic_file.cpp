#include "base/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>

#include "base/input_file.h"

namespace fenyx {

std::string hiddenName(const std::filesystem::path& dir, const char* kind) {
  static std::atomic<unsigned> counter{0};
  return (dir / (std::string(".fenyx-") + kind + "-" + std::to_string(::getpid()) + "-" +
                 std::to_string(counter++)))
      .string();
}

bool openTempFile(const std::filesystem::path& dir, TempFile& out) {
  out = TempFile{};
  out.fd = ::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0644);
  if (out.fd < 0 && (errno == EOPNOTSUPP || errno == EISDIR || errno == EINVAL)) {
    std::string tmpl = hiddenName(dir, "new") + "-XXXXXX";
    out.fd = ::mkstemp(tmpl.data());
    if (out.fd >= 0) out.name = std::move(tmpl);
  }
  if (out.fd < 0) return false;
  // mkstemp creates the file 0600; an output is meant to be shared like any other file.
  if (::fchmod(out.fd, 0644) != 0) {
    const int err = errno;
    if (!out.name.empty()) ::unlink(out.name.c_str());
    ::close(out.fd);
    out = TempFile{};
    errno = err;
    return false;
  }
  return true;
}

bool writeAllTo(int fd, const void* data, size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += n;
    size -= size_t(n);
  }
  return true;
}

bool nameTempFile(TempFile& file, const std::filesystem::path& dir) {
  if (!file.name.empty()) return true;
  const std::string fdPath = "/proc/self/fd/" + std::to_string(file.fd);
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string name = hiddenName(dir, "new");
    if (::linkat(AT_FDCWD, fdPath.c_str(), AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW) == 0) {
      file.name = std::move(name);
      return true;
    }
    if (errno != EEXIST) return false;
  }
  errno = EEXIST;
  return false;
}

std::string unreplaceableTarget(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0 || S_ISREG(st.st_mode) || S_ISLNK(st.st_mode) || S_ISDIR(st.st_mode))
    return "";
  const char* what = S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode) ? "a device"
                     : S_ISFIFO(st.st_mode)                     ? "a FIFO"
                     : S_ISSOCK(st.st_mode)                     ? "a socket"
                                                                : "not a regular file";
  return std::string("it is ") + what + ", which an output never replaces (name a file instead)";
}

namespace {

// The first steps of writeFileAtomic: the target's folder and a new file on its way in it.
bool openTempFor(const std::string& path, std::filesystem::path& dir, TempFile& file, std::string& error) {
  const std::filesystem::path target(path);
  if (target.filename().empty()) {
    error = "the output path names a directory";
    return false;
  }
  if (std::string why = unreplaceableTarget(path); !why.empty()) {
    error = "cannot write file: " + why;
    return false;
  }
  dir = target.has_parent_path() ? target.parent_path() : ".";
  if (!openTempFile(dir, file)) {
    error = "cannot create a temporary file in '" + dir.string() + "': " + errnoText(errno);
    return false;
  }
  return true;
}

}  // namespace

bool canWriteFileAtomic(const std::string& path, std::string& error) {
  std::filesystem::path dir;
  TempFile file;
  if (!openTempFor(path, dir, file, error)) return false;
  ::close(file.fd);
  if (!file.name.empty()) ::unlink(file.name.c_str());
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {  // what the final rename would say
    error = "cannot write file: " + errnoText(EISDIR);
    return false;
  }
  return true;
}

bool writeFileAtomic(const std::string& path, const void* data, size_t size, std::string& error,
                     const AtomicWriteOptions& options) {
  std::filesystem::path dir;
  TempFile file;
  if (!openTempFor(path, dir, file, error)) return false;
  bool ok =
      writeAllTo(file.fd, data, size) && (!options.sync || ::fsync(file.fd) == 0) && nameTempFile(file, dir);
  int err = ok ? 0 : errno;
  if (::close(file.fd) != 0 && ok) {
    ok = false;
    err = errno;
  }
  if (ok && ::rename(file.name.c_str(), path.c_str()) != 0) {
    ok = false;
    err = errno;
  }
  if (!ok) {
    if (!file.name.empty()) ::unlink(file.name.c_str());
    error = "cannot write file: " + errnoText(err);
    return false;
  }
  return true;
}

}  // namespace fenyx
