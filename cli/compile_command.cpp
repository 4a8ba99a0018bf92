#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "cache.h"
#include "commands.h"
#include "compile.h"
#include "diagnostics.h"
#include "output_files.h"
#include "scene/scene.h"
#include "spirv.h"

namespace fenyx::cli {

namespace {

std::string spirvBytes(const std::vector<uint32_t>& words) {
  return std::string(reinterpret_cast<const char*>(words.data()), words.size() * sizeof(uint32_t));
}

std::vector<OutputFile> outputsOf(const CompiledMaterial& m, const std::string& dir) {
  const std::string base = (std::filesystem::path(dir) / m.name).string();
  std::vector<OutputFile> files;
  const std::vector<StageCode> code = stageCode(m);
  for (const StageCode& c : code) {
    const StageInfo& info = stageInfo(c.stage);
    files.push_back({base + (c.language == Language::Glsl ? info.glslSource : info.hlslSource), *c.source});
  }
  for (const StageCode& c : code) {
    const StageInfo& info = stageInfo(c.stage);
    files.push_back(
        {base + (c.language == Language::Glsl ? info.glslSpirv : info.hlslSpirv), spirvBytes(*c.spirv)});
  }
  files.push_back({base + ".layout.json", m.layoutJson});
  return files;
}

// The SPIR-V of one graph's stages (stageCode order), filled in by whichever threads compile them.
struct Stages {
  std::vector<SpirvResult> results;
  std::atomic<int> remaining{0};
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
        direct.diags.error(graph, "",
                           "internal compiler error: a generated stage does not compile: " +
                               stage.log.substr(0, stage.log.find('\n')));
      }
      r = std::move(direct);
      return;
    }
  const std::vector<StageCode> code = stageCode(*r.output);
  for (size_t k = 0; k < code.size(); ++k) *code[k].spirv = std::move(s.results[k].words);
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

// True when path holds exactly these bytes (a regular file of the same size and contents).
bool alreadyOnDisk(const std::string& path, const std::string& contents) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);  // a FIFO must not block
  if (fd < 0) return false;
  struct stat st {};
  bool same = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && size_t(st.st_size) == contents.size();
  std::string bytes(same ? contents.size() : 0, '\0');
  for (size_t done = 0; same && done < bytes.size();) {
    const ssize_t n = ::read(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    same = n > 0;
    if (same) done += size_t(n);
  }
  ::close(fd);
  return same && bytes == contents;
}

// With --cache, a rebuild leaves an output that already has its bytes on disk as it is (its
// modification time too), so a rebuild that changes nothing writes nothing.
std::vector<OutputFile> changedOnly(std::vector<OutputFile> files) {
  std::erase_if(files, [](const OutputFile& f) { return alreadyOnDisk(f.path, f.contents); });
  return files;
}

int exitCodeOf(CompileStatus s) {
  return s == CompileStatus::Ok ? kExitOk : s == CompileStatus::InputError ? kExitInput : kExitInternal;
}

}  // namespace

int runCompile(const CompileArgs& args) {
  CompileOptions options;
  options.optimize = !args.noOptimize;
  options.lights.maxLights = args.maxLights;
  options.paths.allowedDirs = args.allowPaths;
  if (!args.scene.empty()) {
    DiagnosticList diags;
    SceneLimits limits;
    limits.paths = options.paths;
    std::optional<Scene> scene = loadScene(args.scene, diags, limits);
    std::fputs(diags.format().c_str(), stderr);
    if (!scene) return kExitInput;
    options.lights.dynamic = false;
    for (const Light& l : scene->lights) options.lights.staticTypes.push_back(int(l.type));
  }
  std::error_code ec;
  if (!std::filesystem::is_directory(args.outputDir, ec)) {
    std::fprintf(stderr, "fenyx: output directory '%s' %s\n", escapeDiagnosticText(args.outputDir).c_str(),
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
  // Each graph's front end (load, passes, layout, sources) is a pool task; its stages go to a
  // StageCompiler, which compiles each distinct stage of the run once (the vertex stages are the
  // same for every material), in a helper process for HLSL when one helps (spirv.h). The
  // outputs of graph i are written as soon as it and the graphs before it are done.
  const unsigned jobs = args.jobs ? args.jobs : std::max(1u, std::thread::hardware_concurrency());
  const unsigned threads = std::max(1u, std::min<unsigned>(jobs, unsigned(4 * args.graphs.size())));
  std::vector<CompileResult> results(args.graphs.size());
  std::vector<Stages> stages(args.graphs.size());
  int worst = kExitOk;
  size_t stagesRequested = 0, stagesCompiled = 0;
  bool helper = false;
  {
    StagePool pool(threads, wantHelperProcess(threads));
    helper = pool.usesHelperProcess();
    StageCompiler compiler(pool, cache.get());
    // Once a graph has passed its front end, glslang's tables are surely needed: build them while the
    // other front ends run (not with a cache, which may hold every stage; not on one thread).
    std::once_flag warm;
    CompileOptions frontEnd = options;
    frontEnd.spirv = false;
    for (size_t i = 0; i < args.graphs.size(); ++i)
      pool.run([&, i] {
        results[i] = compileFile(args.graphs[i], frontEnd);
        if (!results[i].output) return stages[i].ready.set_value();
        if (!cache && threads >= 2) std::call_once(warm, [&] { pool.warmUp(); });
        const std::vector<StageCode> code = stageCode(*results[i].output);
        stages[i].results.resize(code.size());
        stages[i].remaining = int(code.size());
        for (size_t k = 0; k < code.size(); ++k) {
          StageJob job{*code[k].source, code[k].stage, code[k].language, options.optimize};
          compiler.get(std::move(job), [&, i, k](const SpirvResult& r) {
            stages[i].results[k] = r;
            if (--stages[i].remaining == 0) stages[i].ready.set_value();
          });
        }
      });
    std::map<std::string, std::string> producedBy;  // output name -> graph
    for (size_t i = 0; i < results.size(); ++i) {
      stages[i].ready.get_future().wait();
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
        std::vector<OutputFile> files = outputsOf(*r.output, args.outputDir);
        if (cache) files = changedOnly(std::move(files));
        if (!files.empty() && !writeFilesAtomically(files, error)) {
          std::fprintf(stderr, "%s: error: %s\n", escapeDiagnosticText(args.graphs[i]).c_str(),
                       escapeDiagnosticText(error).c_str());
          r.status = CompileStatus::InternalError;
        }
      }
      worst = std::max(worst, exitCodeOf(r.status));
      r = CompileResult{};  // written: free it
    }
    stagesRequested = compiler.requested();
    stagesCompiled = compiler.compiled();
  }
  if (std::getenv("FENYX_STATS")) {  // for benchmarks and checks: how much work the run did
    std::fprintf(stderr, "fenyx: stages: %zu requested, %zu compiled%s\n", stagesRequested, stagesCompiled,
                 helper ? " (HLSL in a helper process)" : "");
    if (cache) {
      const SpirvCache::Stats st = cache->stats();
      std::fprintf(stderr, "fenyx: cache: %zu hits, %zu misses, %zu corrupt, %zu stored, %zu not stored\n",
                   st.hits, st.misses, st.corrupt, st.stored, st.storeFailures);
    }
  }
  return worst;
}

int runCheck(const std::vector<std::string>& graphs, const std::vector<std::string>& allowPaths) {
  int worst = kExitOk;
  for (const std::string& g : graphs) {
    DiagnosticList diags;
    std::optional<Material> m = loadMaterial(g, diags, PathPolicy{allowPaths});
    std::fputs(diags.format().c_str(), stderr);
    worst = std::max(worst, m ? kExitOk : kExitInput);
  }
  return worst;
}

}  // namespace fenyx::cli
