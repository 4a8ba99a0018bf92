// fenyx_compile_bench: the compiler's in-process stages, one benchmark each, on the example graphs
// (graphs/*.json), plus the first-use cost of glslang's built-in symbol tables and the node-count
// curve. See bench/README.md for the figures and how to run it.
//
// The symbol-table benchmarks fork a child per iteration, so each one sees a process in which
// glslang has built nothing yet; they must run before anything in this process compiles a shader,
// and are registered first for that reason (a filtered run that compiled already reports an error).
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include "backend/decide_layout.h"
#include "backend/printer.h"
#include "bench_graphs.h"
#include "driver/compile.h"
#include "frontend/build_ir.h"
#include "passes/passes.h"
#include "spirv/spirv.h"
#include "spirv/stage_memo.h"

namespace fs = std::filesystem;
using namespace fenyx;

namespace {

bool gCompiledInProcess = false;  // glslang has built its tables in this process

// The languages a material's SPIR-V comes from (the OpenGL dialects are only checked by glslang).
constexpr Language kSpirvLanguages[] = {Language::Glsl, Language::Hlsl};

const char* kGlslFragment =
    "#version 440\nlayout(location = 0) out vec4 c;\nvoid main() { c = vec4(1.0); }\n";
const char* kHlslFragment = "float4 main() : SV_Target0 { return float4(1, 1, 1, 1); }\n";

fs::path graphsDir() {
  return fs::path(FENYX_SOURCE_DIR) / "graphs";
}

std::string langName(Language l) {
  return l == Language::Glsl ? "glsl" : "hlsl";
}

// ---- First use: glslang builds the built-in symbol tables of a (language, version) on its first
// parse in a process, under one global lock. Each iteration forks a child that compiles a trivial
// shader and exits; the time is the child's whole life.
enum class FirstUse { ForkOnly, Glsl, Hlsl, BothOneThread, BothTwoThreads, BothTwoProcesses };

void compileTrivial(Language l) {
  const SpirvResult r =
      glslangToSpirv(l == Language::Glsl ? kGlslFragment : kHlslFragment, Stage::Fragment, l);
  if (!r.ok) _exit(1);
}

pid_t spawn(void (*body)()) {
  const pid_t pid = fork();
  if (pid == 0) {
    body();
    _exit(0);
  }
  return pid;
}

bool waitAll(std::initializer_list<pid_t> pids) {
  bool ok = true;
  for (pid_t p : pids) {
    int status = 0;
    ok &= p > 0 && waitpid(p, &status, 0) == p && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  }
  return ok;
}

void BM_GlslangFirstUse(benchmark::State& state, FirstUse what) {
  if (gCompiledInProcess) {
    state.SkipWithError(
        "glslang already built its tables in this process: run the FirstUse benchmarks first");
    return;
  }
  double childCpu = 0;
  for (auto _ : state) {
    rusage before{}, after{};
    getrusage(RUSAGE_CHILDREN, &before);
    const auto start = std::chrono::steady_clock::now();
    bool ok = true;
    switch (what) {
      case FirstUse::ForkOnly:
        ok = waitAll({spawn([] {})});
        break;
      case FirstUse::Glsl:
        ok = waitAll({spawn([] { compileTrivial(Language::Glsl); })});
        break;
      case FirstUse::Hlsl:
        ok = waitAll({spawn([] { compileTrivial(Language::Hlsl); })});
        break;
      case FirstUse::BothOneThread:
        ok = waitAll({spawn([] {
          compileTrivial(Language::Glsl);
          compileTrivial(Language::Hlsl);
        })});
        break;
      case FirstUse::BothTwoThreads:
        ok = waitAll({spawn([] {
          std::thread hlsl([] { compileTrivial(Language::Hlsl); });
          compileTrivial(Language::Glsl);
          hlsl.join();
        })});
        break;
      case FirstUse::BothTwoProcesses:
        ok = waitAll(
            {spawn([] { compileTrivial(Language::Glsl); }), spawn([] { compileTrivial(Language::Hlsl); })});
        break;
    }
    if (!ok) state.SkipWithError("child failed");
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    getrusage(RUSAGE_CHILDREN, &after);
    auto seconds = [](const timeval& t) { return double(t.tv_sec) + double(t.tv_usec) / 1e6; };
    childCpu += seconds(after.ru_utime) + seconds(after.ru_stime) - seconds(before.ru_utime) -
                seconds(before.ru_stime);
  }
  // CPU time of the children (user + system): what the tables cost whatever else runs.
  state.counters["child_cpu_ms"] = benchmark::Counter(childCpu * 1000 / double(state.iterations()));
}

// ---- The stages of one material, on each example graph.
struct Prepared {
  std::string path;
  Material material;
  ir::Module optimized;
  Layout layout;
  PrintedSource vertex[2], fragment[2];
  std::vector<uint32_t> fragmentSpirv[2], vertexSpirv[2];  // glslang's output, unoptimized
  std::vector<uint32_t> fragmentOptimized[2];
};

passes::PipelineOptions pipelineOptions() {
  passes::PipelineOptions p;
  p.optimize = true;
  return p;
}

const Prepared& prepared(const std::string& graph) {
  static std::map<std::string, std::unique_ptr<Prepared>> cache;
  auto& slot = cache[graph];
  if (slot) return *slot;
  gCompiledInProcess = true;
  auto p = std::make_unique<Prepared>();
  p->path = (graphsDir() / (graph + ".json")).string();
  DiagnosticList diags;
  std::optional<Material> m = loadMaterial(p->path, diags);
  if (!m) throw std::runtime_error(diags.format());
  p->material = std::move(*m);
  p->optimized = passes::runPipeline(p->material.module, pipelineOptions());
  p->layout = decideLayout(p->optimized, LightConfig{});
  for (Language l : kSpirvLanguages) {
    const int i = int(l);
    p->vertex[i] = printVertexStage(p->layout, l);
    p->fragment[i] = printFragmentStage(p->optimized, p->layout, l);
    p->vertexSpirv[i] = glslangToSpirv(p->vertex[i].text, Stage::Vertex, l).words;
    p->fragmentSpirv[i] = glslangToSpirv(p->fragment[i].text, Stage::Fragment, l).words;
    p->fragmentOptimized[i] = p->fragmentSpirv[i];
    std::string log;
    optimizeSpirv(p->fragmentOptimized[i], l, Stage::Fragment, log);
  }
  slot = std::move(p);
  return *slot;
}

void BM_Load(benchmark::State& state, std::string graph) {
  const std::string path = prepared(graph).path;
  for (auto _ : state) {
    DiagnosticList diags;
    benchmark::DoNotOptimize(loadMaterial(path, diags));
  }
}

void BM_Passes(benchmark::State& state, std::string graph) {
  const Prepared& p = prepared(graph);
  for (auto _ : state) benchmark::DoNotOptimize(passes::runPipeline(p.material.module, pipelineOptions()));
}

void BM_Layout(benchmark::State& state, std::string graph) {
  const Prepared& p = prepared(graph);
  for (auto _ : state) {
    Layout layout = decideLayout(p.optimized, LightConfig{});
    benchmark::DoNotOptimize(layoutJson(layout, p.material.graph.name));
  }
}

void BM_PrintFragment(benchmark::State& state, std::string graph, Language l) {
  const Prepared& p = prepared(graph);
  for (auto _ : state) benchmark::DoNotOptimize(printFragmentStage(p.optimized, p.layout, l));
}

void BM_PrintVertex(benchmark::State& state, Language l) {
  const Prepared& p = prepared("seed_phong");
  for (auto _ : state) benchmark::DoNotOptimize(printVertexStage(p.layout, l));
}

void BM_Glslang(benchmark::State& state, std::string graph, Language l, Stage stage) {
  const Prepared& p = prepared(graph);
  const std::string& text = (stage == Stage::Vertex ? p.vertex : p.fragment)[int(l)].text;
  for (auto _ : state) {
    SpirvResult r = glslangToSpirv(text, stage, l);
    if (!r.ok) state.SkipWithError("glslang rejected the source");
    benchmark::DoNotOptimize(r.words.data());
  }
}

// glslang's fixed cost per compile: a trivial fragment stage (the built-in tables already built).
void BM_GlslangTrivial(benchmark::State& state, Language l) {
  const char* text = l == Language::Glsl ? kGlslFragment : kHlslFragment;
  for (auto _ : state) {
    SpirvResult r = glslangToSpirv(text, Stage::Fragment, l);
    if (!r.ok) state.SkipWithError("glslang rejected the source");
    benchmark::DoNotOptimize(r.words.data());
  }
}

// A material's two fragment stages through glslang, spirv-opt and spirv-val, neither in the memo:
// each stage in turn (compileToSpirv), or phase by phase (compileAllToSpirv, as compileMaterial).
void BM_FragmentStages(benchmark::State& state, std::string graph, bool phaseByPhase) {
  const Prepared& p = prepared(graph);
  std::vector<StageRequest> requests;
  for (Language l : kSpirvLanguages) requests.push_back({&p.fragment[int(l)].text, Stage::Fragment, l});
  for (auto _ : state) {
    state.PauseTiming();
    StageMemo::process().forget(Stage::Fragment);
    state.ResumeTiming();
    bool ok = true;
    if (phaseByPhase) {
      for (const SpirvResult& r : compileAllToSpirv(requests, true)) ok &= r.ok;
    } else {
      for (const StageRequest& r : requests) ok &= compileToSpirv(*r.source, r.stage, r.language, true).ok;
    }
    if (!ok) state.SkipWithError("a stage failed");
  }
}

// The least CPU that glslang and SPIRV-Tools themselves need for a set of fragment stages (issue
// 17, targets 1 and 2): the sources, printed before timing, through glslangToSpirv, then
// optimizeSpirv, then validateSpirv, each phase over the whole set (the order that keeps each
// library's code and tables warmest). No fenyx stage, no memo, no vertex stage, no file, no process
// start: compiling these stages with these libraries costs at least this.
using StageSources = std::vector<std::pair<std::string, Language>>;

// Counters: the whole per material, and each library's share of it (ms a material), to set beside
// the same calls timed alone with warm caches (BM_Glslang, BM_SpirvOptimize, BM_SpirvValidate).
void timeLibraryCalls(benchmark::State& state, const StageSources& sources, int materials) {
  using Clock = std::chrono::steady_clock;
  std::vector<SpirvResult> modules(sources.size());
  Clock::duration glslang{}, optimize{}, validate{};
  for (auto _ : state) {
    bool ok = true;
    std::string log;
    const Clock::time_point start = Clock::now();
    for (size_t i = 0; i < sources.size(); ++i)
      modules[i] = glslangToSpirv(sources[i].first, Stage::Fragment, sources[i].second);
    const Clock::time_point parsed = Clock::now();
    for (size_t i = 0; i < sources.size(); ++i)
      ok &= optimizeSpirv(modules[i].words, sources[i].second, Stage::Fragment, log);
    const Clock::time_point optimized = Clock::now();
    for (const SpirvResult& m : modules) ok &= validateSpirv(m.words, log);
    glslang += parsed - start;
    optimize += optimized - parsed;
    validate += Clock::now() - optimized;
    if (!ok) state.SkipWithError("a stage failed");
  }
  state.counters["per_material"] = benchmark::Counter(
      double(materials), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  const double runs = double(state.iterations()) * materials;
  auto ms = [runs](Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count() / runs; };
  state.counters["glslang_ms"] = ms(glslang);
  state.counters["spirv_opt_ms"] = ms(optimize);
  state.counters["spirv_val_ms"] = ms(validate);
}

// An example graph's two fragment stages (GLSL and HLSL).
void BM_LibraryFloor(benchmark::State& state, std::string graph) {
  const Prepared& p = prepared(graph);
  StageSources sources;
  for (Language l : kSpirvLanguages) sources.emplace_back(p.fragment[int(l)].text, l);
  timeLibraryCalls(state, sources, 1);
}

// cli_bench.py's batch: the fragment stages of its 200 distinct materials.
void BM_LibraryFloorBatch(benchmark::State& state) {
  gCompiledInProcess = true;
  constexpr int kBatch = 200;  // cli_bench.py's default --batch
  const fs::path dir = fs::temp_directory_path() / ("fenyx_bench_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path textures = graphsDir() / "textures";
  const PathPolicy allowTextures{{textures.string()}, {}};  // cli_bench.py passes --allow-path alike
  StageSources sources;
  for (int i = 0; i < kBatch; ++i) {
    const fs::path path = dir / ("batch_" + std::to_string(i) + ".json");
    std::ofstream(path, std::ios::binary) << bench::batchMaterial(i, textures.string());
    DiagnosticList diags;
    std::optional<Material> m = loadMaterial(path.string(), diags, allowTextures);
    if (!m) {
      state.SkipWithError(("batch material " + std::to_string(i) + ": " + diags.format()).c_str());
      return;
    }
    const ir::Module optimized = passes::runPipeline(m->module, pipelineOptions());
    const Layout layout = decideLayout(optimized, LightConfig{});
    for (Language l : kSpirvLanguages) sources.emplace_back(printFragmentStage(optimized, layout, l).text, l);
  }
  timeLibraryCalls(state, sources, kBatch);
}

void BM_SpirvOptimize(benchmark::State& state, std::string graph, Language l) {
  const Prepared& p = prepared(graph);
  for (auto _ : state) {
    std::vector<uint32_t> words = p.fragmentSpirv[int(l)];
    std::string log;
    if (!optimizeSpirv(words, l, Stage::Fragment, log)) state.SkipWithError("spirv-opt failed");
    benchmark::DoNotOptimize(words.data());
  }
}

void BM_SpirvValidate(benchmark::State& state, std::string graph, Language l) {
  const Prepared& p = prepared(graph);
  for (auto _ : state) {
    std::string log;
    if (!validateSpirv(p.fragmentOptimized[int(l)], log)) state.SkipWithError("invalid module");
  }
}

// compileMaterial as the CLI runs it per graph, a new material in a batch: the vertex stages hit
// the process's StageMemo (every material shares them), the others are compiled: each iteration
// drops them from the memo first.
void BM_CompileMaterial(benchmark::State& state, std::string graph) {
  const Prepared& p = prepared(graph);
  for (auto _ : state) {
    state.PauseTiming();
    for (Stage stage :
         {Stage::Fragment, Stage::Geometry, Stage::Compute, Stage::TessControl, Stage::TessEvaluation})
      StageMemo::process().forget(stage);
    state.ResumeTiming();
    CompileResult r = compileMaterial(p.material, CompileOptions{});
    if (!r.output) state.SkipWithError("compile failed");
  }
}

// The same material compiled again in the same process (an editor recompiling after a parameter
// edit, a variant whose stages another variant has): every stage is a StageMemo hit.
void BM_CompileMaterialAgain(benchmark::State& state, std::string graph) {
  const Prepared& p = prepared(graph);
  compileMaterial(p.material, CompileOptions{});
  for (auto _ : state) {
    CompileResult r = compileMaterial(p.material, CompileOptions{});
    if (!r.output) state.SkipWithError("compile failed");
  }
}

// ---- The node-count curve: load, passes, printers and all SPIR-V of a scaleGraph(N) file.
fs::path scaleFile(int nodes) {
  const fs::path dir = fs::temp_directory_path() / ("fenyx_bench_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path path = dir / ("scale_" + std::to_string(nodes) + ".json");
  if (!fs::exists(path)) std::ofstream(path, std::ios::binary) << bench::scaleGraph(nodes);
  return path;
}

void BM_Scale(benchmark::State& state) {
  gCompiledInProcess = true;
  const int nodes = int(state.range(0));
  const std::string path = scaleFile(nodes).string();
  compileFile(path, CompileOptions{});  // warm: tables and the vertex memo
  for (auto _ : state) {
    state.PauseTiming();
    StageMemo::process().forget(Stage::Fragment);  // compiled each time, as a new graph would be
    state.ResumeTiming();
    CompileResult r = compileFile(path, CompileOptions{});
    if (!r.output) state.SkipWithError("compile failed");
  }
  state.counters["nodes"] = nodes;
  state.counters["us_per_node"] = benchmark::Counter(
      double(nodes), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// One stage of a 10,000- to 40,000-node graph at a time, to show which part grows how.
enum class ScaleStage {
  Load,
  Passes,
  PrintGlsl,
  PrintHlsl,
  GlslangGlsl,
  GlslangHlsl,
  OptimizeGlsl,
  OptimizeHlsl,
  ValidateGlsl
};

void BM_ScaleStage(benchmark::State& state, ScaleStage what) {
  gCompiledInProcess = true;
  const int nodes = int(state.range(0));
  const std::string path = scaleFile(nodes).string();
  DiagnosticList diags;
  std::optional<Material> m = loadMaterial(path, diags);
  if (!m) {
    state.SkipWithError("load failed");
    return;
  }
  const ir::Module optimized = passes::runPipeline(m->module, pipelineOptions());
  const Layout layout = decideLayout(optimized, LightConfig{});
  const std::string glsl = printFragmentStage(optimized, layout, Language::Glsl).text;
  const std::string hlsl = printFragmentStage(optimized, layout, Language::Hlsl).text;
  const std::vector<uint32_t> glslWords = glslangToSpirv(glsl, Stage::Fragment, Language::Glsl).words;
  const std::vector<uint32_t> hlslWords = glslangToSpirv(hlsl, Stage::Fragment, Language::Hlsl).words;
  std::vector<uint32_t> optimizedGlsl = glslWords;
  std::string log;
  optimizeSpirv(optimizedGlsl, Language::Glsl, Stage::Fragment, log);
  for (auto _ : state) {
    switch (what) {
      case ScaleStage::Load:
        benchmark::DoNotOptimize(loadMaterial(path, diags));
        break;
      case ScaleStage::Passes:
        benchmark::DoNotOptimize(passes::runPipeline(m->module, pipelineOptions()));
        break;
      case ScaleStage::PrintGlsl:
        benchmark::DoNotOptimize(printFragmentStage(optimized, layout, Language::Glsl));
        break;
      case ScaleStage::PrintHlsl:
        benchmark::DoNotOptimize(printFragmentStage(optimized, layout, Language::Hlsl));
        break;
      case ScaleStage::GlslangGlsl:
        benchmark::DoNotOptimize(glslangToSpirv(glsl, Stage::Fragment, Language::Glsl));
        break;
      case ScaleStage::GlslangHlsl:
        benchmark::DoNotOptimize(glslangToSpirv(hlsl, Stage::Fragment, Language::Hlsl));
        break;
      case ScaleStage::OptimizeGlsl:
      case ScaleStage::OptimizeHlsl: {
        std::vector<uint32_t> words = what == ScaleStage::OptimizeGlsl ? glslWords : hlslWords;
        optimizeSpirv(words, what == ScaleStage::OptimizeGlsl ? Language::Glsl : Language::Hlsl,
                      Stage::Fragment, log);
        benchmark::DoNotOptimize(words.data());
        break;
      }
      case ScaleStage::ValidateGlsl:
        validateSpirv(optimizedGlsl, log);
        break;
    }
  }
}

void registerAll() {
  using benchmark::RegisterBenchmark;
  const std::pair<const char*, FirstUse> firstUse[] = {
      {"fork_only", FirstUse::ForkOnly},
      {"glsl", FirstUse::Glsl},
      {"hlsl", FirstUse::Hlsl},
      {"glsl_then_hlsl_one_thread", FirstUse::BothOneThread},
      {"glsl_hlsl_two_threads", FirstUse::BothTwoThreads},
      {"glsl_hlsl_two_processes", FirstUse::BothTwoProcesses}};
  for (const auto& [name, what] : firstUse)
    RegisterBenchmark((std::string("BM_GlslangFirstUse/") + name).c_str(), BM_GlslangFirstUse, what)
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond)
        ->Iterations(7);

  // The example materials: a post-process graph (tonemap) has one compute stage and no vertex or
  // fragment stage for these benchmarks to print (printing a vertex stage for it crashed the run).
  std::vector<std::string> graphs;
  for (const auto& e : fs::directory_iterator(graphsDir())) {
    if (e.path().extension() != ".json" || e.path().stem().extension() == ".scene") continue;
    DiagnosticList diags;
    const std::optional<Material> m = loadMaterial(e.path().string(), diags);
    if (m && m->graph.kind != GraphKind::PostProcess) graphs.push_back(e.path().stem().string());
  }
  std::sort(graphs.begin(), graphs.end());
  const auto us = benchmark::kMicrosecond;
  for (const std::string& g : graphs) {
    RegisterBenchmark(("BM_Load/" + g).c_str(), BM_Load, g)->Unit(us);
    RegisterBenchmark(("BM_Passes/" + g).c_str(), BM_Passes, g)->Unit(us);
    RegisterBenchmark(("BM_Layout/" + g).c_str(), BM_Layout, g)->Unit(us);
    for (Language l : kSpirvLanguages)
      RegisterBenchmark(("BM_PrintFragment/" + g + "/" + langName(l)).c_str(), BM_PrintFragment, g, l)
          ->Unit(us);
  }
  for (Language l : kSpirvLanguages)
    RegisterBenchmark(("BM_PrintVertex/" + langName(l)).c_str(), BM_PrintVertex, l)->Unit(us);
  for (Language l : kSpirvLanguages)
    RegisterBenchmark(("BM_Glslang/vertex/" + langName(l)).c_str(), BM_Glslang, std::string("seed_phong"), l,
                      Stage::Vertex)
        ->Unit(us);
  for (const std::string& g : graphs)
    for (Language l : kSpirvLanguages) {
      RegisterBenchmark(("BM_Glslang/" + g + "/" + langName(l)).c_str(), BM_Glslang, g, l, Stage::Fragment)
          ->Unit(us);
      RegisterBenchmark(("BM_SpirvOptimize/" + g + "/" + langName(l)).c_str(), BM_SpirvOptimize, g, l)
          ->Unit(us);
      RegisterBenchmark(("BM_SpirvValidate/" + g + "/" + langName(l)).c_str(), BM_SpirvValidate, g, l)
          ->Unit(us);
    }
  for (Language l : kSpirvLanguages)
    RegisterBenchmark(("BM_GlslangTrivial/" + langName(l)).c_str(), BM_GlslangTrivial, l)->Unit(us);
  RegisterBenchmark("BM_FragmentStages/seed_phong/in_turn", BM_FragmentStages, "seed_phong", false)->Unit(us);
  RegisterBenchmark("BM_FragmentStages/seed_phong/phase_by_phase", BM_FragmentStages, "seed_phong", true)
      ->Unit(us);
  RegisterBenchmark("BM_LibraryFloor/seed_phong", BM_LibraryFloor, "seed_phong")->Unit(us);
  RegisterBenchmark("BM_LibraryFloor/batch200", BM_LibraryFloorBatch)->Unit(benchmark::kMillisecond);
  for (const std::string& g : graphs)
    RegisterBenchmark(("BM_CompileMaterial/" + g).c_str(), BM_CompileMaterial, g)->Unit(us);
  for (const std::string& g : graphs)
    RegisterBenchmark(("BM_CompileMaterialAgain/" + g).c_str(), BM_CompileMaterialAgain, g)->Unit(us);

  // Issue 17 target 4 (each doubling at most 2.1x the time): a ladder of doublings from 1,000
  // nodes, and 100,000, the size the target names (its step from 64,000 is 1.56x).
  benchmark::RegisterBenchmark("BM_Scale", BM_Scale)
      ->Arg(1000)
      ->Arg(2000)
      ->Arg(4000)
      ->Arg(8000)
      ->Arg(16000)
      ->Arg(32000)
      ->Arg(64000)
      ->Arg(100000)
      ->Unit(benchmark::kMillisecond)
      ->MinTime(1.0);
  const std::pair<const char*, ScaleStage> stages[] = {{"load", ScaleStage::Load},
                                                       {"passes", ScaleStage::Passes},
                                                       {"print_glsl", ScaleStage::PrintGlsl},
                                                       {"print_hlsl", ScaleStage::PrintHlsl},
                                                       {"glslang_glsl", ScaleStage::GlslangGlsl},
                                                       {"glslang_hlsl", ScaleStage::GlslangHlsl},
                                                       {"optimize_glsl", ScaleStage::OptimizeGlsl},
                                                       {"optimize_hlsl", ScaleStage::OptimizeHlsl},
                                                       {"validate_glsl", ScaleStage::ValidateGlsl}};
  for (const auto& [name, what] : stages)
    RegisterBenchmark((std::string("BM_ScaleStage/") + name).c_str(), BM_ScaleStage, what)
        ->Arg(10000)
        ->Arg(20000)
        ->Arg(40000)
        ->Unit(benchmark::kMillisecond);
}

}  // namespace

int main(int argc, char** argv) {
  registerAll();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::error_code ec;
  fs::remove_all(fs::temp_directory_path() / ("fenyx_bench_" + std::to_string(getpid())), ec);
  return 0;
}
