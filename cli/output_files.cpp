#include "output_files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace fenyx::cli {

namespace {

bool writeAll(int fd, const std::string& data) {
  size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    done += size_t(n);
  }
  return true;
}

// One output on its way: its contents in a file of its own, not yet under the target's name.
struct Pending {
  int fd = -1;
  std::string named;  // the temporary's name, once it has one
};

std::string temporaryName(const std::filesystem::path& target) {
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path dir =
      target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  return (dir / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                 std::to_string(counter++)))
      .string();
}

// Gives an anonymous (O_TMPFILE) file a temporary name next to the target, to be renamed over it.
bool nameAnonymous(Pending& p, const std::filesystem::path& target) {
  const std::string fdPath = "/proc/self/fd/" + std::to_string(p.fd);
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string name = temporaryName(target);
    if (::linkat(AT_FDCWD, fdPath.c_str(), AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW) == 0) {
      p.named = std::move(name);
      return true;
    }
    if (errno != EEXIST) return false;
  }
  return false;
}

}  // namespace

bool writeFilesAtomically(const std::vector<OutputFile>& files, std::string& error) {
  // Each file is written in full to an anonymous file (O_TMPFILE) in the target's directory; only
  // when all are complete does each get a name and is renamed over its target. A process killed
  // while writing leaves nothing behind; one killed while renaming leaves complete files only.
  // Where the file system has no O_TMPFILE, a named temporary (mkstemp) is written instead.
  std::vector<Pending> pending;
  auto cleanup = [&] {
    for (Pending& p : pending) {
      if (!p.named.empty()) ::unlink(p.named.c_str());
      if (p.fd >= 0) ::close(p.fd);
    }
  };
  for (const OutputFile& f : files) {
    const std::filesystem::path target(f.path);
    const std::filesystem::path dir =
        target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
    Pending p;
    p.fd = ::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0644);
    if (p.fd < 0 && (errno == EOPNOTSUPP || errno == EISDIR || errno == EINVAL)) {
      std::string tmpl = (dir / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
      p.fd = ::mkstemp(tmpl.data());
      if (p.fd >= 0) p.named = std::move(tmpl);
    }
    if (p.fd < 0) {
      error = "cannot create a file in '" + dir.string() + "': " + std::strerror(errno);
      cleanup();
      return false;
    }
    pending.push_back(p);
    if (!writeAll(p.fd, f.contents) || ::fchmod(p.fd, 0644) != 0) {
      error = "cannot write '" + f.path + "': " + std::strerror(errno);
      cleanup();
      return false;
    }
  }
  for (size_t i = 0; i < files.size(); ++i) {
    Pending& p = pending[i];
    if (p.named.empty() && !nameAnonymous(p, files[i].path)) {
      error = "cannot create '" + files[i].path + "': " + std::strerror(errno);
      cleanup();  // the files renamed so far are complete; the rest are removed
      return false;
    }
    if (std::rename(p.named.c_str(), files[i].path.c_str()) != 0) {
      error = "cannot rename into '" + files[i].path + "': " + std::strerror(errno);
      cleanup();
      return false;
    }
    p.named.clear();
  }
  bool closed = true;
  for (Pending& p : pending)
    if (::close(p.fd) != 0 && closed) {
      error = std::string("cannot close an output file: ") + std::strerror(errno);
      closed = false;
    }
  return closed;
}

}  // namespace fenyx::cli
