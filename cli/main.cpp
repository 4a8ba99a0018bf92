// fenyx: compile material graphs to HLSL, GLSL and SPIR-V; render scenes with them.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "commands.h"
#include "spirv.h"

int main(int argc, char** argv) {
  using namespace fenyx::cli;
  CLI::App app{"fenyx: a shader-graph lighting compiler (JSON material graphs to HLSL, GLSL and SPIR-V)"};
  app.set_version_flag("--version", std::string("fenyx ") + FENYX_VERSION + " (glslang " + fenyx::glslangVersion() + ")");
  app.require_subcommand(1);

  CompileArgs compile;
  CLI::App* compileCmd = app.add_subcommand("compile", "compile graphs to shaders, SPIR-V and a binding layout");
  // No ExistingFile check: a missing graph is a diagnostic (exit 1) for that graph, and the rest of
  // the batch still compiles.
  compileCmd->add_option("graphs", compile.graphs, "material graph files (JSON)")->required();
  compileCmd->add_option("-o,--output", compile.outputDir, "output directory (default: .)");
  compileCmd->add_option("--scene", compile.scene, "specialize the shaders to this scene's lights")->check(CLI::ExistingFile);
  compileCmd->add_option("--max-lights", compile.maxLights, "size of the dynamic light array (default 8)")
      ->check(CLI::Range(1u, 64u));
  compileCmd->add_option("-j,--jobs", compile.jobs, "threads compiling in parallel (default: one per CPU)")
      ->check(CLI::Range(1u, 256u));
  compileCmd->add_option("--cache", compile.cacheDir,
                         "reuse SPIR-V from this content-addressed cache directory (created when missing; "
                         "FENYX_CACHE_STATS=1 prints hits and misses)");
  compileCmd->add_flag("--no-optimize", compile.noOptimize, "skip the IR passes and spirv-opt");

  std::vector<std::string> checkGraphs;
  CLI::App* checkCmd = app.add_subcommand("check", "validate graphs: print every diagnostic, write nothing");
  checkCmd->add_option("graphs", checkGraphs, "material graph files (JSON)")->required();

  RenderArgs render;
  CLI::App* renderCmd = app.add_subcommand("render", "render a scene to a PNG");
  renderCmd->add_option("scene", render.scene, "scene file (JSON)")->required();
  renderCmd->add_option("-o,--output", render.output, "output PNG (default: the scene's name, x.scene.json -> x.png)");
  renderCmd->add_option("--via", render.via, "glsl (default), hlsl or cpu")->check(CLI::IsMember({"glsl", "hlsl", "cpu"}));
  renderCmd->add_option("--lights", render.lights, "static (default) or dynamic")
      ->check(CLI::IsMember({"static", "dynamic"}));
  renderCmd->add_flag("--validation", render.validation, "enable the Vulkan validation layer when installed");
  renderCmd->add_flag("--timings", render.timings, "print instance, pipeline, frame and readback times");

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
  if (*compileCmd) return runCompile(compile);
  if (*checkCmd) return runCheck(checkGraphs);
  if (*renderCmd) return runRender(render);
  return kExitUsage;
}
