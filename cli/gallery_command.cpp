// `fenyx gallery GRAPHS... -o DIR`: tools/gallery builds every page in memory; this writes them all
// or nothing (output_files.h) and prints the graphs' diagnostics, which the pages show as well.
#include <cstdio>
#include <filesystem>

#include "base/diagnostics.h"
#include "commands.h"
#include "gallery.h"
#include "output_files.h"

namespace fenyx::cli {

int runGallery(const GalleryArgs& args) {
  if (const std::string bad = outputDirProblem(args.outputDir); !bad.empty()) {
    std::fprintf(stderr, "fenyx: output directory '%s' %s\n", escapeDiagnosticText(args.outputDir).c_str(),
                 bad.c_str());
    return kExitInput;
  }
  gallery::GalleryOptions options;
  options.paths.allowedDirs = args.allowPaths;
  const gallery::Gallery g = gallery::buildGallery(args.graphs, options);
  if (!g.error.empty()) {
    std::fprintf(stderr, "fenyx: gallery: %s\n", escapeDiagnosticText(g.error).c_str());
    return kExitInput;
  }
  // A graph's errors are what its page shows: they are printed, and the gallery is still written.
  std::fputs(g.diags.format().c_str(), stderr);
  std::vector<OutputFile> files;
  for (const gallery::GalleryFile& f : g.files)
    files.push_back({(std::filesystem::path(args.outputDir) / f.name).string(), f.contents});
  std::string error;
  if (!createOutputDir(args.outputDir, error)) {
    std::fprintf(stderr, "fenyx: %s\n", escapeDiagnosticText(error).c_str());
    return kExitInput;
  }
  if (!writeFilesAtomically(files, error)) {
    std::fprintf(stderr, "fenyx: cannot write the gallery: %s\n", escapeDiagnosticText(error).c_str());
    return kExitInternal;
  }
  for (const OutputFile& f : files) std::printf("%s\n", f.path.c_str());
  return kExitOk;
}

}  // namespace fenyx::cli
