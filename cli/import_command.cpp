// `fenyx import FILE.gltf|.glb -o DIR`: tools/import builds every file in memory; this writes them
// all or nothing (output_files.h), creating DIR and its folders only when there is something to
// write, and prints the importer's warnings.
#include <cstdio>
#include <filesystem>
#include <set>

#include "base/diagnostics.h"
#include "commands.h"
#include "gltf_import.h"
#include "output_files.h"

namespace fenyx::cli {

int runImport(const ImportArgs& args) {
  if (const std::string bad = outputDirProblem(args.outputDir); !bad.empty()) {
    std::fprintf(stderr, "fenyx: output directory '%s' %s\n", escapeDiagnosticText(args.outputDir).c_str(),
                 bad.c_str());
    return kExitInput;
  }
  import::ImportResult result;
  PathPolicy policy;
  policy.allowedDirs = args.allowPaths;
  if (const std::string error = import::importGltf(args.file, policy, result); !error.empty()) {
    std::fprintf(stderr, "%s: error: %s\n", escapeDiagnosticText(args.file).c_str(),
                 escapeDiagnosticText(error).c_str());
    return kExitInput;
  }
  std::fputs(result.warnings.format().c_str(), stderr);
  std::vector<OutputFile> files;
  std::set<std::filesystem::path> folders;
  for (import::ImportedFile& f : result.files) {
    const std::filesystem::path target = std::filesystem::path(args.outputDir) / f.name;
    folders.insert(target.parent_path());
    files.push_back({target.string(), std::move(f.contents)});
  }
  std::string error;
  for (const std::filesystem::path& folder : folders)
    if (!createOutputDir(folder.string(), error)) {
      std::fprintf(stderr, "fenyx: %s\n", escapeDiagnosticText(error).c_str());
      return kExitInternal;
    }
  if (!writeFilesAtomically(files, error)) {
    std::fprintf(stderr, "fenyx: cannot write the imported files: %s\n", escapeDiagnosticText(error).c_str());
    return kExitInternal;
  }
  for (const OutputFile& f : files)
    if (f.path.ends_with(".scene.json") || (f.path.ends_with(".json") && !f.path.ends_with(".gltf")))
      std::printf("%s\n", f.path.c_str());
  return kExitOk;
}

}  // namespace fenyx::cli
