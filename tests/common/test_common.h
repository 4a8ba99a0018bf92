// Helpers shared by the test suites: temporary folders, files, child processes, and the example
// graphs of the source tree. Nothing here knows about fenyx's code; each suite adds its own paths
// and wrappers.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace fenyx::testcommon {

namespace fs = std::filesystem;

std::string readFile(const fs::path& p);
// Throws std::runtime_error when the file cannot be written.
void writeFile(const fs::path& p, const std::string& contents);
// Every regular file directly in `dir`, by name.
std::map<std::string, std::string> readDir(const fs::path& dir);
// Every regular file under `dir`, by relative path.
std::map<std::string, std::string> readTree(const fs::path& dir);
// `text` split into lines (without the newlines).
std::vector<std::string> lines(const std::string& text);

// The example graphs in `sourceDir`/graphs (not its subfolders), sorted by file name: the scenes
// (*.scene.json), or every other graph, materials and post-processes (*.json).
enum class Examples { Scenes, Graphs };
std::vector<fs::path> exampleFiles(const fs::path& sourceDir, Examples which);
// An example's name for a test: its file name without ".scene.json" or ".json", each character but
// a letter or a digit as '_' ("seed_spot" for graphs/seed_spot.scene.json).
std::string exampleName(const fs::path& file);

// How many files `fenyx compile` writes for these (valid) graph files: four per stage (the GLSL and
// HLSL sources and their SPIR-V) and the layout. Every material has a vertex and a fragment stage,
// and a geometry stage when one of its nodes is a face_normal or barycentric; a post-process graph
// has one compute stage.
size_t compileOutputCount(const std::vector<std::string>& graphs);
// The suffixes of those files for one graph (".vert.glsl", ..., ".layout.json"): NAME + suffix.
std::vector<std::string> compileOutputSuffixes(const std::string& graph);

// A fresh directory under the system temp dir, removed with everything in it on destruction (its
// permissions are restored first: tests take them away).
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

struct ProcessOptions {
  std::vector<std::pair<std::string, std::optional<std::string>>> env;  // set (value) or unset (nullopt)
  std::optional<unsigned long long> fileSizeLimit;                      // RLIMIT_FSIZE, bytes
  std::optional<unsigned long long> addressSpaceLimit;                  // RLIMIT_AS, bytes
  bool ignoreSigxfsz = false;  // with fileSizeLimit: a write past it fails with EFBIG instead
  fs::path cwd;                // empty: this process's
};

struct ProcessResult {
  int exitCode = -1;  // -1 when it did not exit normally
  int signal = 0;     // the signal that ended it, or 0
  std::string out, err;
};

// Runs argv (argv[0] a path, no shell) to completion, stdout and stderr captured separately.
ProcessResult run(const std::vector<std::string>& argv, const ProcessOptions& options = {});
// Starts argv with stdout and stderr going to /dev/null; returns its pid.
pid_t start(const std::vector<std::string>& argv, const ProcessOptions& options = {});
// Waits for pid; returns the wait status.
int waitFor(pid_t pid);

}  // namespace fenyx::testcommon
