#include "output_files.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "base/atomic_file.h"

namespace fenyx::cli {

namespace {

std::filesystem::path directoryOf(const std::filesystem::path& target) {
  return target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
}

// One output on its way: its contents in a file of its own, then under a hidden name, then over
// its target, whose previous file (if any) waits under a hidden name of its own.
struct Pending {
  TempFile file;             // the new file; its hidden name while it has one (base/atomic_file.h)
  std::string backup;        // the target's previous file, while the commit runs
  bool backupMoved = false;  // the previous file was renamed away (no hard links): the target is gone
  bool replaced = false;     // the new file is under the target's name
};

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
    if (!p.file.name.empty()) ::unlink(p.file.name.c_str());
    if (p.file.fd >= 0) ::close(p.file.fd);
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
    if (const std::string why = unreplaceableTarget(files[i].path); !why.empty()) {
      error = "cannot replace '" + files[i].path + "': " + why;
      return false;
    }
  }
  for (size_t i = 0; i < files.size(); ++i) {
    const std::filesystem::path dir = directoryOf(files[i].path);
    Pending& p = pending[i];
    if (!openTempFile(dir, p.file)) {
      error = "cannot create a file in '" + dir.string() + "': " + std::strerror(errno);
      return false;
    }
    if (!writeAllTo(p.file.fd, files[i].contents.data(), files[i].contents.size())) {
      error = "cannot write '" + files[i].path + "': " + std::strerror(errno);
      return false;
    }
  }
  for (size_t i = 0; i < files.size(); ++i) {
    Pending& p = pending[i];
    const std::string& target = files[i].path;
    const std::filesystem::path dir = directoryOf(target);
    if (!nameTempFile(p.file, dir)) {
      error = "cannot create '" + target + "': " + std::strerror(errno);
      return false;
    }
    if (!keepPrevious(p, target, dir)) {
      error = "cannot replace '" + target + "': " + std::strerror(errno);
      return false;
    }
    if (std::rename(p.file.name.c_str(), target.c_str()) != 0) {
      error = "cannot rename into '" + target + "': " + std::strerror(errno);
      return false;
    }
    p.replaced = true;
    p.file.name.clear();
  }
  guard.committed();
  bool closed = true;
  for (Pending& p : pending) {
    if (!p.backup.empty()) ::unlink(p.backup.c_str());
    if (::close(p.file.fd) != 0 && closed) {
      error = std::string("cannot close an output file: ") + std::strerror(errno);
      closed = false;
    }
  }
  return closed;
}

// Why `dir` can be neither used nor created as the output directory ("is not a directory"), or ""
// when it is a directory or its nearest existing ancestor is one.
std::string outputDirProblem(const std::string& dir) {
  std::error_code ec;
  std::filesystem::path p = std::filesystem::absolute(dir, ec);
  if (ec) return "cannot be resolved: " + ec.message();
  for (; !p.empty(); p = p.parent_path()) {
    const std::filesystem::file_status status = std::filesystem::status(p, ec);
    if (std::filesystem::exists(status))
      return std::filesystem::is_directory(status) ? "" : "is not a directory";
    if (p == p.parent_path()) break;
  }
  return "";
}

std::string overlongFileName(const std::vector<OutputFile>& files) {
  for (const OutputFile& f : files) {
    const std::string name = std::filesystem::path(f.path).filename().string();
    if (name.size() > kMaxFileNameBytes) return name;
  }
  return "";
}

std::string depfileProblem(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return "is a directory";
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  if (folder.empty()) return "";
  if (const std::string bad = outputDirProblem(folder.string()); !bad.empty())
    return "is in '" + folder.string() + "', which " + bad;
  return "";
}

// Creates the output directory with its parents when it is missing; false with *error when it
// cannot be made (a permission, a file put in the way since the run began).
bool createOutputDir(const std::string& dir, std::string& error) {
  std::error_code ec;
  if (std::filesystem::is_directory(dir, ec)) return true;
  std::filesystem::create_directories(dir, ec);
  if (std::filesystem::is_directory(dir, ec)) return true;
  error = "output directory '" + dir + "' cannot be created" + (ec ? ": " + ec.message() : std::string());
  return false;
}

}  // namespace fenyx::cli
