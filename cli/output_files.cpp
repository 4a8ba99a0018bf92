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

std::filesystem::path directoryOf(const std::filesystem::path& target) {
  return target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
}

// A hidden name in `dir` for a new file on its way (kind "new") or a target's previous file kept
// until every rename has succeeded ("old"). Short whatever the target's name, so that an output
// name of up to 255 bytes (NAME_MAX) always has room for it: `.fenyx-new-PID-N`.
std::string hiddenName(const std::filesystem::path& dir, const char* kind) {
  static std::atomic<unsigned> counter{0};
  return (dir / (std::string(".fenyx-") + kind + "-" + std::to_string(::getpid()) + "-" +
                 std::to_string(counter++)))
      .string();
}

// One output on its way: its contents in a file of its own, then under a hidden name, then over
// its target, whose previous file (if any) waits under a hidden name of its own.
struct Pending {
  int fd = -1;
  std::string named;         // the new file's hidden name, while it has one
  std::string backup;        // the target's previous file, while the commit runs
  bool backupMoved = false;  // the previous file was renamed away (no hard links): the target is gone
  bool replaced = false;     // the new file is under the target's name
};

// Gives an anonymous (O_TMPFILE) file a hidden name next to its target.
bool nameAnonymous(Pending& p, const std::filesystem::path& dir) {
  const std::string fdPath = "/proc/self/fd/" + std::to_string(p.fd);
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string name = hiddenName(dir, "new");
    if (::linkat(AT_FDCWD, fdPath.c_str(), AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW) == 0) {
      p.named = std::move(name);
      return true;
    }
    if (errno != EEXIST) return false;
  }
  return false;
}

// Keeps the target's current file, if there is one, under a hidden name: a second hard link (the
// target keeps its name, so a reader never finds it missing), or where the file system has no
// hard links, a rename.
bool keepPrevious(Pending& p, const std::string& target, const std::filesystem::path& dir) {
  struct stat st {};
  if (::lstat(target.c_str(), &st) != 0) return errno == ENOENT;  // nothing to keep
  if (S_ISDIR(st.st_mode)) {
    errno = EISDIR;  // rename would fail the same way; a directory is never moved aside
    return false;
  }
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string name = hiddenName(dir, "old");
    if (::link(target.c_str(), name.c_str()) == 0) {
      p.backup = std::move(name);
      return true;
    }
    if (errno == EEXIST) continue;
    if (errno != EPERM && errno != EOPNOTSUPP && errno != EMLINK) return false;
    if (::rename(target.c_str(), name.c_str()) != 0) return false;
    p.backup = std::move(name);
    p.backupMoved = true;
    return true;
  }
  return false;
}

// Undoes a commit that did not finish: every target as it was before, no hidden file left. Runs
// on failures and on exceptions (a std::bad_alloc midway), so it allocates nothing.
void rollBack(const std::vector<OutputFile>& files, std::vector<Pending>& pending) {
  const int saved = errno;
  for (size_t i = pending.size(); i-- > 0;) {
    Pending& p = pending[i];
    const char* target = files[i].path.c_str();
    if (!p.backup.empty()) {
      if (p.replaced || p.backupMoved)
        ::rename(p.backup.c_str(), target);  // atomically the old file again
      else
        ::unlink(p.backup.c_str());  // the target was never touched
    } else if (p.replaced) {
      ::unlink(target);  // there was nothing before
    }
    if (!p.named.empty()) ::unlink(p.named.c_str());
    if (p.fd >= 0) ::close(p.fd);
    p = Pending{};
  }
  errno = saved;
}

class RollBackUnlessCommitted {
 public:
  RollBackUnlessCommitted(const std::vector<OutputFile>& files, std::vector<Pending>& pending)
      : files_(files), pending_(pending) {}
  ~RollBackUnlessCommitted() {
    if (!committed_) rollBack(files_, pending_);
  }
  RollBackUnlessCommitted(const RollBackUnlessCommitted&) = delete;
  RollBackUnlessCommitted& operator=(const RollBackUnlessCommitted&) = delete;
  void committed() { committed_ = true; }

 private:
  const std::vector<OutputFile>& files_;
  std::vector<Pending>& pending_;
  bool committed_ = false;
};

}  // namespace

bool writeFilesAtomically(const std::vector<OutputFile>& files, std::string& error) {
  // 1. Each file is written in full to an anonymous file (O_TMPFILE) in its target's directory
  //    (where the file system has none, to a hidden named one); a process killed now leaves nothing.
  // 2. Each gets a hidden name; the target's previous file, if any, a second hidden name; then the
  //    new file is renamed over the target. When one step fails, every target gets its previous
  //    file back (or none, if it had none) and the hidden names are removed: all or nothing.
  // 3. Only when every rename has succeeded are the previous files' hidden names unlinked.
  // A process killed in step 2 leaves each target complete, new or old, and may leave complete
  // files under hidden `.fenyx-new-*` / `.fenyx-old-*` names.
  std::vector<Pending> pending(files.size());
  RollBackUnlessCommitted guard(files, pending);
  for (size_t i = 0; i < files.size(); ++i) {
    const std::filesystem::path dir = directoryOf(files[i].path);
    Pending& p = pending[i];
    p.fd = ::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0644);
    if (p.fd < 0 && (errno == EOPNOTSUPP || errno == EISDIR || errno == EINVAL)) {
      std::string tmpl = hiddenName(dir, "new") + "-XXXXXX";
      p.fd = ::mkstemp(tmpl.data());
      if (p.fd >= 0) p.named = std::move(tmpl);
    }
    if (p.fd < 0) {
      error = "cannot create a file in '" + dir.string() + "': " + std::strerror(errno);
      return false;
    }
    if (!writeAll(p.fd, files[i].contents) || ::fchmod(p.fd, 0644) != 0) {
      error = "cannot write '" + files[i].path + "': " + std::strerror(errno);
      return false;
    }
  }
  for (size_t i = 0; i < files.size(); ++i) {
    Pending& p = pending[i];
    const std::string& target = files[i].path;
    const std::filesystem::path dir = directoryOf(target);
    if (p.named.empty() && !nameAnonymous(p, dir)) {
      error = "cannot create '" + target + "': " + std::strerror(errno);
      return false;
    }
    if (!keepPrevious(p, target, dir)) {
      error = "cannot replace '" + target + "': " + std::strerror(errno);
      return false;
    }
    if (std::rename(p.named.c_str(), target.c_str()) != 0) {
      error = "cannot rename into '" + target + "': " + std::strerror(errno);
      return false;
    }
    p.replaced = true;
    p.named.clear();
  }
  guard.committed();
  bool closed = true;
  for (Pending& p : pending) {
    if (!p.backup.empty()) ::unlink(p.backup.c_str());
    if (::close(p.fd) != 0 && closed) {
      error = std::string("cannot close an output file: ") + std::strerror(errno);
      closed = false;
    }
  }
  return closed;
}

}  // namespace fenyx::cli
