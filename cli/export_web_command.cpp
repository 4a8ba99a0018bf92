// `fenyx export-web SCENE -o OUT.json`: the scene as WebGL 2 draws it (runtime/web/webgl_scene.h),
// one JSON document that runtime/web/fenyx_webgl.js draws with nothing else: how a page shows a
// fenyx scene, and how the node reference's pixels are drawn in a browser by the tests.
#include <cstdio>

#include "base/atomic_file.h"
#include "base/diagnostics.h"
#include "commands.h"
#include "web/webgl_scene.h"

namespace fenyx::cli {

int runExportWeb(const ExportWebArgs& args) {
  std::string error;
  if (!canWriteFileAtomic(args.output, error)) {  // before the work, with the write's own message
    std::fprintf(stderr, "%s: error: %s\n", escapeDiagnosticText(args.output).c_str(),
                 escapeDiagnosticText(error).c_str());
    return kExitInput;
  }
  PathPolicy paths;
  paths.allowedDirs = args.allowPaths;
  paths.libraryDirs = args.libraryDirs;
  const WebGlScene scene = webglScene(args.scene, paths);
  std::fputs(scene.diags.format().c_str(), stderr);
  if (scene.status != Status::Ok) return exitCode(scene.status);
  if (!writeFileAtomic(args.output, scene.json.data(), scene.json.size(), error)) {
    std::fprintf(stderr, "%s: error: %s\n", escapeDiagnosticText(args.output).c_str(),
                 escapeDiagnosticText(error).c_str());
    return kExitInput;
  }
  return kExitOk;
}

}  // namespace fenyx::cli
