#include <cstdio>
#include <cstring>
#include <filesystem>

#include "commands.h"
#include "diagnostics.h"
#include "image/png.h"
#include "render/render.h"

namespace fenyx::cli {

int runRender(const RenderArgs& args) {
  RenderOptions options;
  options.via = args.via == "hlsl"  ? RenderPath::Hlsl
                : args.via == "cpu" ? RenderPath::Cpu
                                    : RenderPath::Glsl;
  options.staticLights = args.lights != "dynamic";
  options.validation = args.validation;
  options.paths.allowedDirs = args.allowPaths;
  Renderer renderer;
  RenderResult r = renderer.render(args.scene, options);
  std::fputs(r.diags.format().c_str(), stderr);
  if (!r.deviceError.empty()) std::fprintf(stderr, "fenyx: error: %s\n", r.deviceError.c_str());
  for (const std::string& m : renderer.validationMessages())
    std::fprintf(stderr, "fenyx: validation: %s\n", m.c_str());
  if (r.status != RenderStatus::Ok) return int(r.status);
  std::string output = args.output;
  if (output.empty()) {
    std::string stem = std::filesystem::path(args.scene).filename().string();
    for (const char* suffix : {".json", ".scene"})
      if (stem.size() > std::strlen(suffix) && stem.ends_with(suffix))
        stem.resize(stem.size() - std::strlen(suffix));
    output = stem + ".png";
  }
  std::string error;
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

}  // namespace fenyx::cli
