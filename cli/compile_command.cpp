#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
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
#include <set>
#include <thread>

#include "base/atomic_file.h"
#include "base/depfile.h"
#include "base/diagnostics.h"
#include "commands.h"
#include "compile_instances.h"
#include "driver/budgets.h"
#include "driver/compile.h"
#include "driver/variants.h"
#include "frontend/node_definitions.h"
#include "frontend/static_variants.h"
#include "http_cache_store.h"
#include "output_files.h"
#include "passes/passes.h"
#include "scene/scene.h"
#include "spirv/cache.h"
#include "spirv/spirv.h"

namespace fenyx::cli {

namespace {

// A graph's files: each variant's (a file identical to an earlier variant's written once), and with
// static parameters NAME.variants.json last, so that its presence says every variant is complete.
std::vector<OutputFile> outputsOf(VariantsResult& r, const std::string& dir) {
  const std::string folder = (std::filesystem::path(dir) / "").string();
  std::vector<OutputFile> files;
  std::set<std::string> named;
  const std::vector<std::vector<VariantFile>> variants = variantFiles(r.outputs);
  for (const std::vector<VariantFile>& variant : variants)
    for (const VariantFile& f : variant)
      if (named.insert(f.name).second) files.push_back({folder + f.name, f.contents});
  if (!r.axes.empty()) {
    const std::string& name = r.outputs.front().name;
    files.push_back({folder + name + ".variants.json", variantsIndexJson(name, r.axes, r.outputs, variants)});
  }
  return files;
}

// The SPIR-V of one graph's stages (each variant's CompiledMaterial::stages, in variant order),
// filled in by whichever threads compile them.
struct Stages {
  std::vector<SpirvResult> results;
  std::atomic<int> remaining{0};
  std::promise<void> ready;
  std::atomic<bool> outOfMemory{false};  // the front end or a stage ran out of memory
};

// One graph's file, the target of an out-of-memory line; fprintf allocates nothing, so the line
// gets out even when the memory is still short.
void reportOutOfMemory(const std::string& graph) {
  std::fprintf(stderr, "%s: error: out of memory: this graph needs more memory than the process may use\n",
               graph.c_str());
}

// Joins a graph's front end and its stages. A stage that failed is a compiler bug, reported at the
// graph node whose statement glslang rejected.
void finish(const std::string& graph, VariantsResult& r, Stages& s) {
  if (r.outputs.empty()) return;
  for (const SpirvResult& stage : s.results)
    if (stage.outOfMemory) throw std::bad_alloc();  // reported (or retried) by the caller
  size_t k = 0;
  for (CompiledMaterial& m : r.outputs)
    for (StageOutput& stage : m.stages) {
      if (s.results[k].ok) {
        stage.spirv = std::move(s.results[k++].words);
        continue;
      }
      reportRejection(m, stage, s.results[k++], graph, r.diags);
      r.status = Status::InternalError;
    }
  for (CompiledMaterial& m : r.outputs)
    if (r.status == Status::Ok && !convertToMsl(m, graph, r.diags)) r.status = Status::InternalError;
  if (r.status != Status::Ok) r.outputs.clear();
}

// The helper process of StagePool (spirv.h) takes the HLSL stages so that each process builds one
// language's tables, and, with glibc's malloc, so that two threads do not wait on its one arena
// (cli/main.cpp reserves it). With tcmalloc (cmake/FenyxAllocator.cmake) threads do not contend:
// this process's threads finish a batch of 200 materials in 0.74 s against 0.98 s with the helper,
// and 64 variants in 0.29 s against 0.33 s (bench/README.md), so only FENYX_HELPER=1 asks for it.
// Without tcmalloc the helper pays off only where a core is idle: its start and its first touches
// of memory cost about as much CPU time as the HLSL tables it builds in parallel, so on a machine
// that other work keeps busy, threads in this process finish sooner (the kernel's autogroup
// scheduling gives a session one share whatever its thread count). make -l and ninja -l reason the
// same way. FENYX_HELPER=1 or 0 decides instead (for benchmarks).
bool wantHelperProcess(unsigned threads) {
  if (threads < 2) return false;
  if (const char* v = std::getenv("FENYX_HELPER")) return std::string(v) != "0";
#ifdef FENYX_TCMALLOC
  return false;
#else
  double load = 0;
  return ::getloadavg(&load, 1) == 1 && load < double(std::thread::hardware_concurrency()) - 0.5;
#endif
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

// Sets options.passes from a comma-separated list; returns why the list cannot run, or "".
std::string choosePasses(const std::string& list, CompileOptions& options) {
  std::vector<std::string> names;
  for (size_t start = 0; start <= list.size();) {
    const size_t comma = std::min(list.find(',', start), list.size());
    names.push_back(list.substr(start, comma - start));
    start = comma + 1;
  }
  passes::PipelineOptions pipeline;
  pipeline.staticLights = !options.lights.dynamic;
  if (std::string why = passes::checkPassList(names, pipeline); !why.empty()) return why;
  options.passes = std::move(names);
  return "";
}

// Sets options.targets from --target's comma-separated list; returns why the list is wrong, or "".
std::string chooseTargets(const std::string& list, LanguageTargets& targets) {
  targets = {.glsl = false, .hlsl = false};
  const std::string all = " (targets: " + languageTargetList() + ")";
  for (size_t start = 0; start <= list.size();) {
    const size_t comma = std::min(list.find(',', start), list.size());
    const std::string name = list.substr(start, comma - start);
    start = comma + 1;
    if (name.empty()) return "an empty target in '" + escapeDiagnosticText(list) + "'" + all;
    const std::optional<Language> language = languageNamed(name);
    bool* chosen = name == kMslTarget ? &targets.msl : language ? &targets[*language] : nullptr;
    if (!chosen) return "unknown target '" + escapeDiagnosticText(name) + "'" + all;
    if (*chosen) return "'" + name + "' is named twice";
    *chosen = true;
  }
  return "";
}

// What a failed write of `files` is: an output path naming a device or a FIFO is the user's to fix
// (exit 1); a write the system refused is a resource failure (exit 3).
Status writeFailure(const std::vector<OutputFile>& files) {
  return std::any_of(files.begin(), files.end(),
                     [](const OutputFile& f) { return !unreplaceableTarget(f.path).empty(); })
             ? Status::InputError
             : Status::InternalError;
}

// --depfile: the layout (written last of a material's files; with static parameters the variants
// index) depends on the graph, the scene, the node definitions the graph imports and its texture
// defaults (every variant's); absolute paths.
OutputFile depfileOf(const VariantsResult& r, const CompileArgs& args) {
  const CompiledMaterial& m = r.outputs.front();
  auto absolute = [](const std::string& p) {
    return std::filesystem::absolute(p).lexically_normal().string();
  };
  std::vector<std::string> deps = {args.graphs[0]};
  if (!args.scene.empty()) deps.push_back(args.scene);
  for (const CompiledMaterial& variant : r.outputs)
    for (const std::string& f : variant.inputFiles)
      if (std::find(deps.begin(), deps.end(), f) == deps.end()) deps.push_back(f);
  for (std::string& d : deps) d = absolute(d);
  const std::string last = m.name + (r.axes.empty() ? ".layout.json" : ".variants.json");
  return {args.depfile, depfileText(absolute((std::filesystem::path(args.outputDir) / last).string()), deps)};
}

// The output directory and --depfile's folder, each created with its parents when missing, once
// there is something to write.
bool createOutputFolders(const CompileArgs& args, std::string& error) {
  if (!createOutputDir(args.outputDir, error)) return false;
  const std::string depfileFolder = std::filesystem::path(args.depfile).parent_path().string();
  return depfileFolder.empty() || createOutputDir(depfileFolder, error);
}

// What the writing loop keeps of a compiled graph for the instances of it.
struct BuiltMaterial {
  std::string name;
  Layout layout;
  std::vector<std::string> inputFiles;
};

// Writes NAME.instance.json of one instance argument once its base is written (with --depfile, its
// depfile: the instance file, the base and what the base depends on). Returns the exit code.
int writeInstance(InstanceJob& job, const std::vector<std::optional<BuiltMaterial>>& built,
                  std::map<std::string, std::string>& producedBy, const CompileArgs& args, bool cached,
                  bool& outputDirReady) {
  const BuiltMaterial* base = job.instance ? (built[job.unit] ? &*built[job.unit] : nullptr) : nullptr;
  if (job.instance && !base)
    job.diags.error(job.file, "/base", "the base material was not compiled (its errors are above)");
  if (base) {
    auto [it, fresh] = producedBy.emplace(job.instance->name, job.file);
    if (!fresh)
      job.diags.error(job.file, "/name",
                      "material name '" + job.instance->name + "' is also produced by '" + it->second +
                          "' in the same output directory");
  }
  std::fputs(job.diags.format().c_str(), stderr);
  if (!base || job.diags.errorCount() != 0) return kExitInput;
  const std::string path =
      (std::filesystem::path(args.outputDir) / (job.instance->name + ".instance.json")).string();
  std::vector<OutputFile> files = {
      {path, instanceValuesJson(*job.instance, base->layout, base->name, args.outputDir)}};
  if (cached) files = changedOnly(std::move(files));
  if (!args.depfile.empty()) {
    std::vector<std::string> deps = {job.file, job.instance->basePath};
    deps.insert(deps.end(), base->inputFiles.begin(), base->inputFiles.end());
    for (const ir::Parameter& p : job.instance->material.module.parameters)
      if (!p.textureDefault.empty()) deps.push_back(p.textureDefault);
    auto absolute = [](const std::string& p) {
      return std::filesystem::absolute(p).lexically_normal().string();
    };
    for (std::string& d : deps) d = absolute(d);
    files.push_back({args.depfile, depfileText(absolute(path), deps)});
  }
  std::string error;
  if (!files.empty() && !outputDirReady) outputDirReady = createOutputFolders(args, error);
  if (!files.empty() && (!outputDirReady || !writeFilesAtomically(files, error))) {
    std::fprintf(stderr, "%s: error: %s\n", escapeDiagnosticText(job.file).c_str(),
                 escapeDiagnosticText(error).c_str());
    return exitCode(writeFailure(files));
  }
  return kExitOk;
}

}  // namespace

int runCompile(const CompileArgs& args) {
  CompileOptions options;
  options.optimize = !args.noOptimize;
  options.lights.maxLights = args.maxLights;
  options.paths.allowedDirs = args.allowPaths;
  options.paths.libraryDirs = args.libraryDirs;
  if (!args.scene.empty()) {
    DiagnosticList diags;
    SceneLimits limits;
    limits.paths = options.paths;
    std::optional<Scene> scene = loadScene(args.scene, diags, limits);
    std::fputs(diags.format().c_str(), stderr);
    if (!scene) return kExitInput;
    options.lights.dynamic = false;
    for (const Light& l : scene->lights) options.lights.staticTypes.push_back(l.type);
  }
  if (args.passes) {  // given, even as "": an empty list names no pass and is refused
    if (const std::string why = choosePasses(*args.passes, options); !why.empty()) {
      std::fprintf(stderr, "fenyx: --passes: %s\n", why.c_str());
      return kExitUsage;
    }
  }
  if (args.targets) {  // given, even as "": an empty list names no target and is refused
    if (const std::string why = chooseTargets(*args.targets, options.targets); !why.empty()) {
      std::fprintf(stderr, "fenyx: --target: %s\n", why.c_str());
      return kExitUsage;
    }
  }
  options.dumpIr = args.dumpIr;
  std::vector<StaticPin> pins;  // main checked that each is NAME=VALUE
  for (const std::string& v : args.variants)
    pins.push_back({v.substr(0, v.find('=')), v.substr(v.find('=') + 1)});
  if (!args.depfile.empty() && args.graphs.size() != 1) {
    std::fprintf(stderr, "fenyx: --depfile: names the dependencies of one graph, and %zu are given\n",
                 args.graphs.size());
    return kExitUsage;
  }
  if (!args.depfile.empty())
    if (const std::string bad = depfileProblem(args.depfile); !bad.empty()) {
      std::fprintf(stderr, "fenyx: --depfile '%s' %s\n", escapeDiagnosticText(args.depfile).c_str(),
                   bad.c_str());
      return kExitInput;
    }
  // A missing output directory is created with its parents (mkdir -p), as glslc, matc and cmake
  // create what they are told to write into, but only when there is something to write: a run
  // whose every graph has errors leaves nothing behind. A component that is a file is bad input
  // (exit 1), found before anything is compiled.
  if (const std::string bad = outputDirProblem(args.outputDir); !bad.empty()) {
    std::fprintf(stderr, "fenyx: output directory '%s' %s\n", escapeDiagnosticText(args.outputDir).c_str(),
                 bad.c_str());
    return kExitInput;
  }
  bool outputDirReady = false;
  // Material instances compile their bases (each once) and write their values after them.
  CompileUnits units = planCompileUnits(args.graphs, options.paths);
  const std::vector<std::string>& graphs = units.graphs;
  std::vector<std::optional<BuiltMaterial>> built(graphs.size());
  std::unique_ptr<SpirvCache> cache;
  if (isCacheUrl(args.cacheDir)) {
    long timeoutMs = 5000;
    if (const char* t = std::getenv("FENYX_REMOTE_CACHE_TIMEOUT_MS")) timeoutMs = std::max(1L, std::atol(t));
    cache = std::make_unique<SpirvCache>(std::make_unique<HttpCacheStore>(args.cacheDir, timeoutMs));
  } else if (!args.cacheDir.empty()) {
    cache = std::make_unique<SpirvCache>(args.cacheDir);
    if (!cache->ok()) {
      std::fprintf(stderr, "fenyx: warning: %s; compiling without a cache\n", cache->error().c_str());
      cache.reset();
    }
  }
  // Compile in parallel; report and write in command-line order, so output is the same for any -j.
  // Each graph's front end (load, passes, layout, sources) is a pool task; its stages go to a
  // StageCompiler, which compiles each distinct stage of the run once (the vertex stages are the
  // same for every material), HLSL in a helper process where wantHelperProcess says so. The
  // outputs of graph i are written as soon as it and the graphs before it are done.
  const unsigned jobs = args.jobs ? args.jobs : std::max(1u, std::thread::hardware_concurrency());
  const unsigned threads = std::max(1u, std::min<unsigned>(jobs, unsigned(4 * graphs.size())));
  std::vector<VariantsResult> results(graphs.size());
  std::vector<Stages> stages(graphs.size());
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
    std::vector<std::future<void>> ready;
    for (Stages& s : stages) ready.push_back(s.ready.get_future());
    // Memory running out is a failure of one graph (exit 3 for it), never of the batch: every
    // std::bad_alloc of a graph's work is caught at the boundary of that work (here, in the
    // stages' threads: compileToSpirvNoThrow, and in the writing loop below).
    for (size_t i = 0; i < graphs.size(); ++i)
      pool.run([&, i] {
        std::vector<StageJob> jobs;
        try {
          results[i] = compileVariants(graphs[i], frontEnd, pins);
          for (const CompiledMaterial& m : results[i].outputs)
            for (const StageOutput& c : m.stages)
              jobs.push_back({c.source, c.stage, c.language, options.optimize});
          stages[i].results.resize(jobs.size());
        } catch (const std::bad_alloc&) {
          results[i] = VariantsResult{};
          stages[i].outOfMemory = true;
          jobs.clear();
        }
        if (jobs.empty()) return stages[i].ready.set_value();
        if (!cache && threads >= 2) std::call_once(warm, [&] { pool.warmUp(); });
        stages[i].remaining = int(jobs.size());
        auto stageDone = [&, i] {
          if (--stages[i].remaining == 0) stages[i].ready.set_value();
        };
        for (size_t k = 0; k < jobs.size(); ++k) {
          try {
            compiler.get(std::move(jobs[k]), [&, i, k, stageDone](const SpirvResult& r) {
              try {
                stages[i].results[k] = r;
              } catch (const std::bad_alloc&) {
                stages[i].results[k].outOfMemory = true;
              }
              stageDone();
            });
          } catch (const std::bad_alloc&) {
            stages[i].results[k].outOfMemory = true;
            stageDone();
          }
        }
      });
    std::map<std::string, std::string> producedBy;  // output name -> graph
    for (size_t i = 0; i < results.size(); ++i) {
      ready[i].wait();
      VariantsResult& r = results[i];
      try {
        if (stages[i].outOfMemory) throw std::bad_alloc();
        finish(graphs[i], r, stages[i]);
      } catch (const std::bad_alloc&) {
        // Perhaps only because the graphs compiled beside it took the memory: once they are done,
        // compile it again alone, on this thread (with one thread there is nothing to wait for).
        r = VariantsResult{};
        stages[i].results.clear();
        bool retried = false;
        if (threads >= 2 && results.size() >= 2) {
          for (size_t j = i + 1; j < results.size(); ++j) ready[j].wait();
          try {
            r = compileVariants(graphs[i], options, pins);
            retried = true;
          } catch (const std::bad_alloc&) {
            r = VariantsResult{};
          }
        }
        if (!retried) {
          reportOutOfMemory(graphs[i]);
          r.status = Status::InternalError;
          worst = std::max(worst, kExitInternal);
          continue;
        }
      }
      if (!r.outputs.empty()) {
        const std::string& name = r.outputs.front().name;
        auto [it, fresh] = producedBy.emplace(name, graphs[i]);
        if (!fresh) {
          r.diags.error(graphs[i], "/name",
                        "material name '" + name + "' is also produced by '" + it->second +
                            "' in the same output directory");
          r.status = Status::InputError;
          r.outputs.clear();
        }
      }
      try {
        std::vector<OutputFile> files;
        if (!r.outputs.empty()) {
          files = outputsOf(r, args.outputDir);
          // The name limit (241) leaves room for the default targets' longest suffix; the OpenGL
          // targets' (".glsl410.tese.glsl") are longer, so a long name is checked once more here,
          // against the files this run would write.
          if (const std::string tooLong = overlongFileName(files); !tooLong.empty()) {
            r.diags.error(graphs[i], "/name",
                          "the output file '" + tooLong + "' would be " + std::to_string(tooLong.size()) +
                              " bytes long, more than a file name may be (" +
                              std::to_string(kMaxFileNameBytes) + "): give a shorter \"name\"");
            r.status = Status::InputError;
            r.outputs.clear();
            files.clear();
          }
        }
        std::fputs(r.irDump.c_str(), stdout);
        std::fputs(r.diags.format().c_str(), stderr);
        if (!r.outputs.empty()) {
          std::string error;
          if (cache) files = changedOnly(std::move(files));
          if (!args.depfile.empty() && units.instances.empty()) files.push_back(depfileOf(r, args));
          if (!files.empty() && !outputDirReady) outputDirReady = createOutputFolders(args, error);
          if (!files.empty() && (!outputDirReady || !writeFilesAtomically(files, error))) {
            std::fprintf(stderr, "%s: error: %s\n", escapeDiagnosticText(graphs[i]).c_str(),
                         escapeDiagnosticText(error).c_str());
            r.status = writeFailure(files);
          }
        }
      } catch (const std::bad_alloc&) {  // writeFilesAtomically leaves nothing behind when it throws
        reportOutOfMemory(graphs[i]);
        r.status = Status::InternalError;
      }
      if (!r.outputs.empty() && r.status == Status::Ok)
        built[i] =
            BuiltMaterial{r.outputs.front().name, r.outputs.front().layout, r.outputs.front().inputFiles};
      worst = std::max(worst, exitCode(r.status));
      r = VariantsResult{};  // written: free it
    }
    for (InstanceJob& job : units.instances)
      worst = std::max(worst, writeInstance(job, built, producedBy, args, cache != nullptr, outputDirReady));
    stagesRequested = compiler.requested();
    stagesCompiled = compiler.compiled();
  }
  if (std::getenv("FENYX_STATS")) {  // for benchmarks and checks: how much work the run did
    std::fprintf(stderr, "fenyx: stages: %zu requested, %zu compiled%s\n", stagesRequested, stagesCompiled,
                 helper ? " (HLSL in a helper process)" : "");
    printPeakMemory();
    if (cache) {
      const SpirvCache::Stats st = cache->stats();
      std::fprintf(stderr, "fenyx: cache: %zu hits, %zu misses, %zu corrupt, %zu stored, %zu not stored\n",
                   st.hits, st.misses, st.corrupt, st.stored, st.storeFailures);
    }
  }
  return worst;
}

namespace {

// A material, and the number of variants its static parameters make held to the limit that
// `fenyx compile` applies (budgets::kMaxVariants), so that check passes what compile takes.
bool checkMaterial(const std::string& path, DiagnosticList& diags, const PathPolicy& paths) {
  const std::optional<Material> m = loadMaterial(path, diags, paths);
  return m && enumerateVariants(m->graph, {}, budgets::kMaxVariants, diags).has_value();
}

}  // namespace

int runCheck(const std::vector<std::string>& graphs, const PathPolicy& paths) {
  int worst = kExitOk;
  for (const std::string& g : graphs) {
    try {
      DiagnosticList diags;
      GraphLimits limits;
      limits.paths = paths;
      // A node definition is checked alone (its body typed at float where an input is "T").
      const bool ok = isNodeDefinitionFile(g, limits) ? checkNodeDefinitionFile(g, diags, limits)
                      : isMaterialInstanceFile(g)     ? loadMaterialInstance(g, diags, paths).has_value()
                                                      : checkMaterial(g, diags, paths);
      std::fputs(diags.format().c_str(), stderr);
      worst = std::max(worst, ok ? kExitOk : kExitInput);
    } catch (const std::bad_alloc&) {
      reportOutOfMemory(g);
      worst = kExitInternal;
    }
  }
  return worst;
}

}  // namespace fenyx::cli
