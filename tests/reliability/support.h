// Helpers for reliability_tests: paths, temporary folders, files, and child processes with a
// controlled environment, resource limits and signal dispositions.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace fenyx::reliability {

namespace fs = std::filesystem;

inline const fs::path kSourceDir = FENYX_SOURCE_DIR;
inline const std::string kFenyx = FENYX_BINARY;

std::string readFile(const fs::path& p);
void writeFile(const fs::path& p, const std::string& contents);
// Every regular file directly in `dir`, by name.
std::map<std::string, std::string> readDir(const fs::path& dir);

class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

struct ChildOptions {
  std::vector<std::pair<std::string, std::optional<std::string>>> env;  // set (value) or unset (nullopt)
  std::optional<unsigned long long> fileSizeLimit;                      // RLIMIT_FSIZE, bytes
  std::optional<unsigned long long> addressSpaceLimit;                  // RLIMIT_AS, bytes
  bool ignoreSigxfsz = false;  // with fileSizeLimit: a write past it fails with EFBIG instead
  std::string cwd;
};

struct ChildResult {
  int exitCode = -1;    // -1 when killed by a signal
  int signal = 0;       // the signal that ended it, or 0
  std::string out, err;
};

// Runs argv (argv[0] a path, no shell) to completion.
ChildResult run(const std::vector<std::string>& argv, const ChildOptions& options = {});

// Starts argv with stdout and stderr going to /dev/null; returns its pid.
pid_t start(const std::vector<std::string>& argv, const ChildOptions& options = {});
// Waits for pid; returns the wait status.
int waitFor(pid_t pid);

// stderr split into lines (without the newlines).
std::vector<std::string> lines(const std::string& text);

// The example graphs (graphs/*.json, not scenes), sorted.
std::vector<fs::path> exampleGraphs();
// Writes `copies` renamed copies of every example graph into `dir` ("NAME_k.json" with name
// "NAME_k"), and returns their paths in a fixed order.
std::vector<std::string> writeGraphCopies(const fs::path& dir, int copies);

// True when this test binary (and so the fenyx next to it) is built with a sanitizer that cannot
// run under an address-space limit.
bool builtWithSanitizer();
// True when running as root, for whom permission bits do not stop writes or reads.
bool runningAsRoot();

}  // namespace fenyx::reliability
