#include <atomic>
#include <cstdio>
#include <filesystem>
#include <map>
#include <thread>

#include "commands.h"
#include "compile.h"
#include "output_files.h"
#include "scene/scene.h"

namespace fenyx::cli {

namespace {

std::string spirvBytes(const std::vector<uint32_t>& words) {
  return std::string(reinterpret_cast<const char*>(words.data()), words.size() * sizeof(uint32_t));
}

std::vector<OutputFile> outputsOf(const CompiledMaterial& m, const std::string& dir) {
  const std::string base = (std::filesystem::path(dir) / m.name).string();
  return {{base + ".vert.glsl", m.vertexGlsl},
          {base + ".frag.glsl", m.fragmentGlsl},
          {base + ".vs.hlsl", m.vertexHlsl},
          {base + ".ps.hlsl", m.fragmentHlsl},
          {base + ".glsl.vert.spv", spirvBytes(m.glslVertexSpirv)},
          {base + ".glsl.frag.spv", spirvBytes(m.glslFragmentSpirv)},
          {base + ".hlsl.vert.spv", spirvBytes(m.hlslVertexSpirv)},
          {base + ".hlsl.frag.spv", spirvBytes(m.hlslFragmentSpirv)},
          {base + ".layout.json", m.layoutJson}};
}

int exitCodeOf(CompileStatus s) { return s == CompileStatus::Ok ? kExitOk : s == CompileStatus::InputError ? kExitInput : kExitInternal; }

}  // namespace

int runCompile(const CompileArgs& args) {
  CompileOptions options;
  options.optimize = !args.noOptimize;
  options.lights.maxLights = args.maxLights;
  if (!args.scene.empty()) {
    DiagnosticList diags;
    std::optional<Scene> scene = loadScene(args.scene, diags);
    std::fputs(diags.format().c_str(), stderr);
    if (!scene) return kExitInput;
    options.lights.dynamic = false;
    for (const Light& l : scene->lights) options.lights.staticTypes.push_back(int(l.type));
  }
  std::error_code ec;
  if (!std::filesystem::is_directory(args.outputDir, ec)) {
    std::fprintf(stderr, "fenyx: output directory '%s' does not exist\n", args.outputDir.c_str());
    return kExitInput;
  }
  // Compile in parallel; report and write in command-line order, so output is the same for any -j.
  std::vector<CompileResult> results(args.graphs.size());
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t i; (i = next++) < args.graphs.size();) results[i] = compileFile(args.graphs[i], options);
  };
  const unsigned threads = std::max(1u, std::min<unsigned>(args.jobs, unsigned(args.graphs.size())));
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();

  int worst = kExitOk;
  std::map<std::string, std::string> producedBy;  // output name -> graph
  for (size_t i = 0; i < results.size(); ++i) {
    CompileResult& r = results[i];
    if (r.output) {
      auto [it, fresh] = producedBy.emplace(r.output->name, args.graphs[i]);
      if (!fresh) {
        r.diags.error(args.graphs[i], "/name",
                      "material name '" + r.output->name + "' is also produced by '" + it->second +
                          "' in the same output directory");
        r.status = CompileStatus::InputError;
        r.output.reset();
      }
    }
    std::fputs(r.diags.format().c_str(), stderr);
    if (r.output) {
      std::string error;
      if (!writeFilesAtomically(outputsOf(*r.output, args.outputDir), error)) {
        std::fprintf(stderr, "%s: error: %s\n", args.graphs[i].c_str(), error.c_str());
        r.status = CompileStatus::InternalError;
      }
    }
    worst = std::max(worst, exitCodeOf(r.status));
  }
  return worst;
}

int runCheck(const std::vector<std::string>& graphs) {
  int worst = kExitOk;
  for (const std::string& g : graphs) {
    DiagnosticList diags;
    std::optional<Material> m = loadMaterial(g, diags);
    std::fputs(diags.format().c_str(), stderr);
    worst = std::max(worst, m ? kExitOk : kExitInput);
  }
  return worst;
}

}  // namespace fenyx::cli
