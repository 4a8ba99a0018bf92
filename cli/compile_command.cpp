#include <array>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <future>
#include <map>
#include <memory>
#include <thread>

#include "cache.h"
#include "commands.h"
#include "compile.h"
#include "spirv.h"
#include "fx_trace_tmp.h"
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

// The SPIR-V of one graph's four stages (GLSL vertex, fragment, HLSL vertex, fragment), filled in
// by whichever threads compile them.
struct Stages {
  std::array<SpirvResult, 4> results;
  std::atomic<int> remaining{4};
  std::promise<void> ready;
};

// Joins a graph's front end and its stages. A stage that failed is a compiler bug: compiling the
// graph again the direct way gives the diagnostic that names the graph node at fault.
void finish(const std::string& graph, const CompileOptions& options, CompileResult& r, Stages& s) {
  if (!r.output) return;
  for (const SpirvResult& stage : s.results)
    if (!stage.ok) {
      CompileResult direct = compileFile(graph, options);
      if (direct.status == CompileStatus::Ok) {  // not reproducible: report the first log line
        direct.status = CompileStatus::InternalError;
        direct.output.reset();
        direct.diags.error(graph, "", "internal compiler error: a generated stage does not compile: " +
                                          stage.log.substr(0, stage.log.find('\n')));
      }
      r = std::move(direct);
      return;
    }
  CompiledMaterial& m = *r.output;
  m.glslVertexSpirv = std::move(s.results[0].words);
  m.glslFragmentSpirv = std::move(s.results[1].words);
  m.hlslVertexSpirv = std::move(s.results[2].words);
  m.hlslFragmentSpirv = std::move(s.results[3].words);
}

// The helper process of StagePool (spirv.h) pays off only where a core is idle: its start and its
// first touches of memory cost about as much CPU time as the HLSL tables it builds in parallel, so
// on a machine that other work keeps busy, threads in this process finish sooner (the kernel's
// autogroup scheduling gives a session one share whatever its thread count). make -l and ninja -l
// reason the same way. FENYX_HELPER=1 or 0 decides instead (for benchmarks).
bool wantHelperProcess(unsigned threads) {
  if (threads < 2) return false;
  if (const char* v = std::getenv("FENYX_HELPER")) return std::string(v) != "0";
  double load = 0;
  return ::getloadavg(&load, 1) == 1 && load < double(std::thread::hardware_concurrency()) - 0.5;
}

int exitCodeOf(CompileStatus s) { return s == CompileStatus::Ok ? kExitOk : s == CompileStatus::InputError ? kExitInput : kExitInternal; }

}  // namespace

int runCompile(const CompileArgs& args) {
  fxTrace("runCompile");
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
    std::fprintf(stderr, "fenyx: output directory '%s' %s\n", args.outputDir.c_str(),
                 std::filesystem::exists(args.outputDir, ec) ? "is not a directory" : "does not exist");
    return kExitInput;
  }
  std::unique_ptr<SpirvCache> cache;
  if (!args.cacheDir.empty()) {
    cache = std::make_unique<SpirvCache>(args.cacheDir);
    if (!cache->ok()) {
      std::fprintf(stderr, "fenyx: warning: %s; compiling without a cache\n", cache->error().c_str());
      cache.reset();
    }
  }
  // Compile in parallel; report and write in command-line order, so output is the same for any -j.
  // Each graph's front end (load, passes, layout, sources) is a pool task; its four stages go to a
  // StageCompiler, which compiles each distinct stage of the run once (the vertex stages are the
  // same for every material), in a helper process for HLSL when one helps (spirv.h). The
  // outputs of graph i are written as soon as it and the graphs before it are done.
  const unsigned jobs = args.jobs ? args.jobs : std::max(1u, std::thread::hardware_concurrency());
  const unsigned threads = std::max(1u, std::min<unsigned>(jobs, unsigned(4 * args.graphs.size())));
  std::vector<CompileResult> results(args.graphs.size());
  std::vector<Stages> stages(args.graphs.size());
  int worst = kExitOk;
  {
    StagePool pool(threads, wantHelperProcess(threads));
    StageCompiler compiler(pool, cache.get());
    CompileOptions frontEnd = options;
    frontEnd.spirv = false;
    for (size_t i = 0; i < args.graphs.size(); ++i)
      pool.run([&, i] {
        results[i] = compileFile(args.graphs[i], frontEnd);
        if (!results[i].output) return stages[i].ready.set_value();
        const CompiledMaterial& m = *results[i].output;
        const std::string* sources[4] = {&m.vertexGlsl, &m.fragmentGlsl, &m.vertexHlsl, &m.fragmentHlsl};
        for (int k = 0; k < 4; ++k) {
          StageJob job{*sources[k], k % 2 ? Stage::Fragment : Stage::Vertex, k < 2 ? Language::Glsl : Language::Hlsl,
                       options.optimize};
          compiler.get(std::move(job), [&, i, k](const SpirvResult& r) {
            stages[i].results[size_t(k)] = r;
            if (--stages[i].remaining == 0) stages[i].ready.set_value();
          });
        }
      });
    std::map<std::string, std::string> producedBy;  // output name -> graph
    for (size_t i = 0; i < results.size(); ++i) {
      stages[i].ready.get_future().wait();
      fxTrace("main: graph ready");
      CompileResult& r = results[i];
      finish(args.graphs[i], options, r, stages[i]);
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
      r = CompileResult{};  // written: free it
    }
  }
  fxTrace("pool destroyed");
  if (cache && std::getenv("FENYX_CACHE_STATS")) {
    const SpirvCache::Stats st = cache->stats();
    std::fprintf(stderr, "fenyx: cache: %zu hits, %zu misses, %zu corrupt, %zu stored, %zu not stored\n", st.hits,
                 st.misses, st.corrupt, st.stored, st.storeFailures);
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
