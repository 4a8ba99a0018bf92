#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <new>

#include "base/atomic_file.h"
#include "base/diagnostics.h"
#include "commands.h"
#include "image/png.h"
#include "render/render.h"
#include "scene/file_io.h"

namespace fenyx::cli {

namespace {

// fprintf allocates nothing, so the line gets out even when the memory is still short.
void reportOutOfMemory(const std::string& scene) {
  std::fprintf(stderr,
               "%s: error: out of memory: rendering this scene needs more memory than the process may use\n",
               scene.c_str());
}

int renderAndWrite(const RenderArgs& args);

}  // namespace

void printPeakMemory() {
  std::FILE* f = std::fopen("/proc/self/status", "r");
  if (!f) return;
  char line[256];
  while (std::fgets(line, sizeof line, f))
    if (std::strncmp(line, "VmHWM:", 6) == 0) std::fprintf(stderr, "fenyx: peak memory:%s", line + 6);
  std::fclose(f);
}

// Running out of memory (a std::bad_alloc anywhere in loading, compiling, rendering or encoding)
// is a resource failure of this scene: one line naming it, exit 3, no image written.
int runRender(const RenderArgs& args) {
  try {
    const int status = renderAndWrite(args);
    if (std::getenv("FENYX_STATS")) printPeakMemory();
    return status;
  } catch (const std::bad_alloc&) {
    reportOutOfMemory(args.scene);
    return kExitInternal;
  }
}

namespace {

int renderAndWrite(const RenderArgs& args) {
  RenderOptions options;
  options.via = args.via == "hlsl"    ? RenderPath::Hlsl
                : args.via == "gl410" ? RenderPath::Gl410
                : args.via == "gl330" ? RenderPath::Gl330
                : args.via == "cpu"   ? RenderPath::Cpu
                                      : RenderPath::Glsl;
  options.staticLights = args.lights != "dynamic";
  options.validation = args.validation;
  options.paths.allowedDirs = args.allowPaths;
  options.paths.libraryDirs = args.libraryDirs;
  std::string output = args.output;
  if (output.empty()) {
    std::string stem = std::filesystem::path(args.scene).filename().string();
    for (const char* suffix : {".json", ".scene"})
      if (stem.size() > std::strlen(suffix) && stem.ends_with(suffix))
        stem.resize(stem.size() - std::strlen(suffix));
    output = stem + ".png";
  }
  // A PNG that cannot be written (its folder missing, say) fails now, before the render, with the
  // message and exit status the write would give at the end.
  std::string error;
  if (!canWriteFileAtomic(output, error)) {
    std::fprintf(stderr, "%s: error: %s\n", escapeDiagnosticText(output).c_str(),
                 escapeDiagnosticText(error).c_str());
    return kExitInput;
  }
  Renderer renderer;
  RenderResult r = renderer.render(args.scene, options);
  std::fputs(r.diags.format().c_str(), stderr);
  if (!r.deviceError.empty()) std::fprintf(stderr, "fenyx: error: %s\n", r.deviceError.c_str());
  for (const std::string& m : renderer.validationMessages())
    std::fprintf(stderr, "fenyx: validation: %s\n", m.c_str());
  if (r.status != Status::Ok) return exitCode(r.status);
  if (!writePng(output, *r.image, error)) {
    std::fprintf(stderr, "%s: error: %s\n", escapeDiagnosticText(output).c_str(),
                 escapeDiagnosticText(error).c_str());
    return kExitInput;
  }
  if (args.timings)
    std::fprintf(stderr, "timings: instance %.1f ms, pipeline %.1f ms, frame %.1f ms, readback %.1f ms\n",
                 r.timings.instanceMs, r.timings.pipelineMs, r.timings.frameMs, r.timings.readbackMs);
  return renderer.validationMessages().empty() ? kExitOk : kExitInternal;
}

}  // namespace

}  // namespace fenyx::cli
