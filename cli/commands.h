// The fenyx subcommands. Each returns the process exit code of formats-v1 section 4.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "base/lights.h"
#include "base/path_policy.h"
#include "base/status.h"

namespace fenyx::cli {

struct CompileArgs {
  std::vector<std::string> graphs;
  std::string outputDir = ".";
  std::string scene;
  unsigned maxLights = kDefaultMaxLights;
  unsigned jobs = 0;  // 0: one per hardware thread
  bool noOptimize = false;
  std::string cacheDir;               // empty: no compile cache
  std::optional<std::string> passes;  // comma-separated IR pass names; none: the default pipeline
  bool dumpIr = false;
  std::vector<std::string> allowPaths;   // --allow-path: folders documents may name files in
  std::vector<std::string> libraryDirs;  // -L: folders imports are looked up in, in order
  std::optional<std::string> targets;    // --target: comma-separated glsl, hlsl; none: both
  std::string depfile;                   // --depfile: a Makefile depfile of the one graph's layout
  std::vector<std::string> variants;     // --variant NAME=VALUE: pins a static parameter (checked)
};
int runCompile(const CompileArgs& args);

// With FENYX_STATS, for checks of documented memory figures: this process's peak resident memory
// (VmHWM of /proc/self/status: counted from exec, unlike getrusage's, which includes the parent's
// at fork), as "fenyx: peak memory: N kB" on standard error. `render` and `compile` print it.
void printPeakMemory();

// `paths`: --allow-path and -L.
int runCheck(const std::vector<std::string>& graphs, const PathPolicy& paths);

struct RenderArgs {
  std::string scene;
  std::string output;  // default: the scene file's name with .png (x.scene.json -> x.png)
  std::string via = "glsl";
  std::string lights = "static";
  bool validation = false;
  bool timings = false;
  std::vector<std::string> allowPaths;   // --allow-path
  std::vector<std::string> libraryDirs;  // -L
};
int runRender(const RenderArgs& args);

struct ExportWebArgs {
  std::string scene;
  std::string output;                    // required
  std::vector<std::string> allowPaths;   // --allow-path
  std::vector<std::string> libraryDirs;  // -L
};
int runExportWeb(const ExportWebArgs& args);

struct ImportArgs {
  std::string file;  // a .gltf or .glb
  std::string outputDir = ".";
  std::vector<std::string> allowPaths;  // --allow-path: folders the glTF's files may lie in
};
int runImport(const ImportArgs& args);

struct GalleryArgs {
  std::vector<std::string> graphs;
  std::string outputDir;                // required
  std::vector<std::string> allowPaths;  // --allow-path
};
int runGallery(const GalleryArgs& args);

// Exit codes: a Status's (base/status.h), and 2 for a bad command line.
inline constexpr int kExitOk = exitCode(Status::Ok), kExitInput = exitCode(Status::InputError),
                     kExitUsage = 2, kExitInternal = exitCode(Status::InternalError);

}  // namespace fenyx::cli
