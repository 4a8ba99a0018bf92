// fenyx: compile material graphs to HLSL, GLSL and SPIR-V; render scenes with them.
#include <malloc.h>
#include <sys/mman.h>
#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <new>
#include <string>
#include <system_error>

#include "base/diagnostics.h"
#include "base/names.h"
#include "commands.h"
#include "spirv/spirv.h"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define FENYX_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define FENYX_SANITIZED 1
#endif
#endif

namespace {

// glslang's built-in symbol tables, SPIRV-Tools' IR and the JSON trees make tens of megabytes of
// small allocations per process, and the first touch of each 4 KiB page is a page fault: on this
// kind of virtual machine those faults cost about as much as the compile itself (7,000 of them
// for one material). So the heap is reserved up front, in one piece that the kernel may back with
// 2 MiB transparent huge pages (MADV_HUGEPAGE, honoured where THP is "madvise" or "always"): the
// same work then takes a few hundred faults. Memory use does not change much (pages are still only
// backed when touched, in 2 MiB steps); the piece is not returned to the system before exit.
// With tcmalloc (cmake/FenyxAllocator.cmake) the piece goes back to its page heap, from which
// every thread's cache is refilled; with glibc's malloc the tunables keep it in the main arena and
// make every thread allocate there (one arena, one lock: where threads contend on it, the stage
// pool's helper process takes the HLSL stages, compile_command.cpp). Done for `compile` without
// --cache; FENYX_HEAP=0 turns it off.
#ifndef FENYX_SANITIZED  // the sanitizers bring their own allocator
bool addressSpaceToSpare() {
  constexpr rlim_t kEnough = rlim_t(4) << 30;
  for (int resource : {RLIMIT_AS, RLIMIT_DATA}) {
    rlimit r{};
    if (getrlimit(resource, &r) != 0 || (r.rlim_cur != RLIM_INFINITY && r.rlim_cur < kEnough)) return false;
  }
  return true;
}

void reserveHeap() {
  if (const char* v = std::getenv("FENYX_HEAP"); v && std::string(v) == "0") return;
  if (!addressSpaceToSpare()) return;  // under a memory limit, reserve nothing
  constexpr size_t kPiece = size_t(16) << 20, kPieces = 16, kHuge = size_t(2) << 20;  // 256 MiB
#ifndef FENYX_TCMALLOC
  mallopt(M_ARENA_MAX, 1);
  mallopt(M_MMAP_THRESHOLD, int(2 * kPiece));            // pieces come from the heap, not mmap
  mallopt(M_TRIM_THRESHOLD, int(2 * kPiece * kPieces));  // and it is not given back when freed
  mallopt(M_TOP_PAD, int(kHuge));
#endif
  void* pieces[kPieces] = {};
  for (void*& p : pieces) p = std::malloc(kPiece);
  const uintptr_t first = uintptr_t(pieces[0]), last = uintptr_t(pieces[kPieces - 1]);
  const bool contiguous =
      pieces[0] && pieces[kPieces - 1] && last > first && last - first < 2 * kPiece * kPieces;
  const uintptr_t begin = (first + kHuge - 1) & ~(kHuge - 1), end = (last + kPiece) & ~(kHuge - 1);
  for (void* p : pieces) std::free(p);
  if (contiguous && end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}
#else
void reserveHeap() {}
#endif

}  // namespace

int main(int argc, char** argv) {
  using namespace fenyx::cli;
  CLI::App app{"fenyx: a shader-graph lighting compiler (JSON material graphs to HLSL, GLSL and SPIR-V)"};
  app.set_version_flag("--version",
                       std::string("fenyx ") + FENYX_VERSION + " (glslang " + fenyx::glslangVersion() + ")");
  app.require_subcommand(1);

  CompileArgs compile;
  CLI::App* compileCmd =
      app.add_subcommand("compile", "compile graphs to shaders, SPIR-V and a binding layout");
  // No ExistingFile check: a missing graph is a diagnostic (exit 1) for that graph, and the rest of
  // the batch still compiles.
  compileCmd->add_option("graphs", compile.graphs, "material graph files (JSON)")->required();
  // An empty name is a usage error (exit 2), never "the default".
  const CLI::Validator notEmpty(
      [](std::string& s) { return s.empty() ? std::string("the name is empty") : std::string(); },
      "NONEMPTY");
  compileCmd
      ->add_option(
          "-o,--output", compile.outputDir,
          "output directory (default: .), created with its parents when missing and there are files to write")
      ->check(notEmpty);
  compileCmd->add_option("--scene", compile.scene, "specialize the shaders to this scene's lights")
      ->check(CLI::ExistingFile);
  compileCmd
      ->add_option(
          "--max-lights", compile.maxLights,
          "size of the dynamic light array (default " + std::to_string(fenyx::kDefaultMaxLights) + ")")
      ->check(CLI::Range(1u, fenyx::kMaxLights));
  compileCmd->add_option("-j,--jobs", compile.jobs, "threads compiling in parallel (default: one per CPU)")
      ->check(CLI::Range(1u, 256u));
  compileCmd->add_option(
      "--cache", compile.cacheDir,
      "reuse SPIR-V from this content-addressed cache directory (created when missing), or from an HTTP "
      "cache server (http://HOST:PORT/PREFIX: GET/PUT of PREFIX/ac/KEY, as Bazel's remote cache); "
      "outputs already on disk with the same bytes are left untouched");
  compileCmd->add_flag("--no-optimize", compile.noOptimize,
                       "skip the optimizing IR passes (fold-constants, cse) and spirv-opt");
  compileCmd->add_option("--passes", compile.passes,
                         "run these IR passes, comma-separated, instead of the default list "
                         "(fold-constants,cse,fold-constants,dce; with --scene, unroll-lights first)");
  compileCmd
      ->add_option("--target", compile.targets,
                   "the languages to write, comma-separated (default: glsl,hlsl): glsl (GLSL 440 for "
                   "Vulkan, NAME.*.glsl and NAME.glsl.*.spv), hlsl (NAME.*.hlsl and NAME.hlsl.*.spv), "
                   "glsl410, glsl330 (OpenGL 4.1 and 3.3 core) and essl300 (OpenGL ES 3.0, WebGL 2): "
                   "NAME.TARGET.*.glsl, no SPIR-V; msl (NAME.*.metal, Metal from the GLSL path's SPIR-V "
                   "through SPIRV-Cross; no geometry or tessellation); the layout lists the files of "
                   "these only")
      ->type_name("LIST");
  compileCmd
      ->add_option("--depfile", compile.depfile,
                   "write a Makefile depfile here: the graph's NAME.layout.json depends on the graph, the "
                   "node definition files it imports, its texture defaults and the --scene (one graph only)")
      ->type_name("FILE")
      ->check(notEmpty);
  // NAME=VALUE, both names: anything else is a usage error (exit 2); a name or value the graph does
  // not declare is that graph's input error (exit 1), as --scene's lights are.
  const CLI::Validator variantPin(
      [](std::string& s) -> std::string {
        const size_t eq = s.find('=');
        if (eq == std::string::npos || !fenyx::isIdentifier(s.substr(0, eq)) ||
            !fenyx::isIdentifier(s.substr(eq + 1)))
          return "expected NAME=VALUE (a static parameter and one of its values, both names), got '" +
                 fenyx::escapeDiagnosticText(s) + "'";
        return std::string();
      },
      "NAME=VALUE");
  compileCmd
      ->add_option("--variant", compile.variants,
                   "build only the variants with this static parameter at this value (repeatable, one per "
                   "parameter); without it every combination the graph declares is built")
      ->type_name("NAME=VALUE")
      ->check(variantPin);
  compileCmd->add_flag("--dump-ir", compile.dumpIr,
                       "print each graph's IR to standard output, as built and after each pass");
  // --allow-path names a folder tree that must exist: "" (which would allow the cwd by accident),
  // a missing path (a typo would allow nothing and say nothing) and a file are usage errors.
  const CLI::Validator existingFolder(
      [](std::string& s) -> std::string {
        if (s.empty()) return "the path is empty";
        std::error_code ec;
        const std::filesystem::file_status st = std::filesystem::status(s, ec);
        if (!std::filesystem::exists(st))
          return "'" + fenyx::escapeDiagnosticText(s) + "' does not exist (it must name a folder)";
        if (!std::filesystem::is_directory(st))
          return "'" + fenyx::escapeDiagnosticText(s) + "' is not a folder";
        return std::string();
      },
      "DIR");
  const char* allowPathHelp =
      "also allow files in this folder tree (repeatable): by default every path a document names (a "
      "graph's texture defaults; a scene's material, mesh (and a glTF mesh's buffers), textures and post) "
      "must stay inside that "
      "document's own folder tree, symlinks resolved; DIR must be an existing folder";
  compileCmd->add_option("--allow-path", compile.allowPaths, allowPathHelp)
      ->type_name("DIR")
      ->check(existingFolder)
      ->allow_extra_args(false);
  const char* libraryHelp =
      "a library folder (repeatable, searched in order): an import a graph or node definition lists "
      "(\"imports\") that is not found beside that document is looked up in each; its tree is allowed to "
      "imports; DIR must be an existing folder";
  compileCmd->add_option("-L,--library", compile.libraryDirs, libraryHelp)
      ->type_name("DIR")
      ->check(existingFolder)
      ->allow_extra_args(false);

  std::vector<std::string> checkGraphs;
  CLI::App* checkCmd = app.add_subcommand("check", "validate graphs: print every diagnostic, write nothing");
  checkCmd->add_option("graphs", checkGraphs, "material graph files (JSON)")->required();
  fenyx::PathPolicy checkPaths;
  checkCmd->add_option("--allow-path", checkPaths.allowedDirs, allowPathHelp)
      ->type_name("DIR")
      ->check(existingFolder)
      ->allow_extra_args(false);
  checkCmd->add_option("-L,--library", checkPaths.libraryDirs, libraryHelp)
      ->type_name("DIR")
      ->check(existingFolder)
      ->allow_extra_args(false);

  RenderArgs render;
  CLI::App* renderCmd = app.add_subcommand("render", "render a scene to a PNG");
  renderCmd
      ->add_option("scene", render.scene,
                   "scene file (JSON; its mesh is plane, sphere, cube, an .obj or a glTF 2.0 .gltf or .glb)")
      ->required();
  renderCmd
      ->add_option(
          "-o,--output", render.output,
          "output PNG (default: the scene's name, x.scene.json -> x.png); its folder must exist, checked "
          "before rendering")
      ->check(notEmpty);
  renderCmd
      ->add_option("--via", render.via,
                   "glsl (default) or hlsl (Vulkan), gl410 or gl330 (OpenGL through EGL), or cpu")
      ->check(CLI::IsMember({"glsl", "hlsl", "gl410", "gl330", "cpu"}));
  renderCmd->add_option("--lights", render.lights, "static (default) or dynamic")
      ->check(CLI::IsMember({"static", "dynamic"}));
  renderCmd->add_flag("--validation", render.validation, "enable the Vulkan validation layer when installed");
  renderCmd->add_flag("--timings", render.timings, "print instance, pipeline, frame and readback times");
  renderCmd->add_option("--allow-path", render.allowPaths, allowPathHelp)
      ->type_name("DIR")
      ->check(existingFolder)
      ->allow_extra_args(false);
  renderCmd->add_option("-L,--library", render.libraryDirs, libraryHelp)
      ->type_name("DIR")
      ->check(existingFolder)
      ->allow_extra_args(false);

  ExportWebArgs exportWeb;
  CLI::App* exportWebCmd = app.add_subcommand(
      "export-web",
      "write a scene as WebGL 2 draws it: one JSON document (GLSL ES 3.00 sources, uniform bytes, textures, "
      "mesh, render state) that runtime/web/fenyx_webgl.js draws (docs/formats.md, \"WebGL 2 scenes\")");
  exportWebCmd->add_option("scene", exportWeb.scene, "scene file (JSON)")->required();
  exportWebCmd->add_option("-o,--output", exportWeb.output, "the JSON file to write; its folder must exist")
      ->required()
      ->check(notEmpty);
  exportWebCmd->add_option("--allow-path", exportWeb.allowPaths, allowPathHelp)
      ->type_name("DIR")
      ->check(existingFolder)
      ->allow_extra_args(false);
  exportWebCmd->add_option("-L,--library", exportWeb.libraryDirs, libraryHelp)
      ->type_name("DIR")
      ->check(existingFolder)
      ->allow_extra_args(false);

  ImportArgs importArgs;
  CLI::App* importCmd = app.add_subcommand(
      "import", "import a glTF 2.0 file's materials as graphs and its scenes as scenes (docs/formats.md)");
  importCmd->add_option("file", importArgs.file, "a .gltf or .glb file")->required();
  importCmd
      ->add_option("-o,--output", importArgs.outputDir,
                   "output directory (default: .), created with its parents when there is something to write")
      ->check(notEmpty);
  importCmd->add_option("--allow-path", importArgs.allowPaths, allowPathHelp)
      ->type_name("DIR")
      ->check(existingFolder)
      ->allow_extra_args(false);

  GalleryArgs galleryArgs;
  CLI::App* galleryCmd = app.add_subcommand(
      "gallery",
      "write a static web gallery of graphs: per material its graph with a thumbnail per node, a live WebGL "
      "2 "
      "view with its parameters, and its GLSL and HLSL (docs/formats.md, \"Gallery\"); needs Graphviz's dot");
  galleryCmd->add_option("graphs", galleryArgs.graphs, "material graph files (JSON)")->required();
  galleryCmd->add_option("-o,--output", galleryArgs.outputDir, "the gallery's folder, created when missing")
      ->required()
      ->check(notEmpty);
  galleryCmd->add_option("--allow-path", galleryArgs.allowPaths, allowPathHelp)
      ->type_name("DIR")
      ->check(existingFolder)
      ->allow_extra_args(false);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitUsage;
  }
  // The commands catch running out of memory per graph and per scene; this is the last line for
  // what lies outside them (the batch's own bookkeeping): a message and exit 3, never an abort.
  try {
    if (*compileCmd) {
      // Only where glslang will build its tables: a run with a cache usually compiles nothing, and
      // there the huge pages' first touches cost more than they save (bench/README.md).
      if (compile.cacheDir.empty()) reserveHeap();
      return runCompile(compile);
    }
    if (*checkCmd) return runCheck(checkGraphs, checkPaths);
    if (*renderCmd) return runRender(render);
    if (*exportWebCmd) return runExportWeb(exportWeb);
    if (*importCmd) return runImport(importArgs);
    if (*galleryCmd) return runGallery(galleryArgs);
  } catch (const std::bad_alloc&) {
    std::fputs("fenyx: error: out of memory\n", stderr);
    return kExitInternal;
  } catch (const std::system_error& e) {  // a resource the system refused (a thread, say): exit 3
    std::fprintf(stderr, "fenyx: error: %s\n", e.what());
    return kExitInternal;
  }
  return kExitUsage;
}
