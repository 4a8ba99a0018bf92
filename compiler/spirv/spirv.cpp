#include "spirv/spirv.h"

#include <dirent.h>
#include <fcntl.h>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <glslang/build_info.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <regex>
#include <shared_mutex>
#include <spirv-tools/libspirv.hpp>
#include <spirv-tools/optimizer.hpp>

#include "spirv/stage_memo.h"

namespace fenyx {

namespace {

constexpr spv_target_env kTargetEnv = SPV_ENV_VULKAN_1_1;

int firstErrorLine(const std::string& log) {
  // glslang: "ERROR: 0:12: 'foo' : undeclared identifier"
  static const std::regex pattern(R"(ERROR: [^:]*:(\d+):)");
  std::smatch m;
  if (std::regex_search(log, m, pattern)) return std::atoi(m[1].str().c_str());
  return -1;
}

}  // namespace

// ---- glslang's process-wide state ----------------------------------------------------------
//
// glslang keeps its built-in symbol tables in process-wide arrays, indexed by (version, SPIR-V and
// Vulkan version, profile, source language) and holding every stage at once, and builds each
// the first time a parse needs it, in SetupBuiltinSymbolTable, under its global lock gMutex,
// which it takes and releases by hand (GetGlobalLock / ReleaseGlobalLock, no RAII; InitProcess,
// ShInitialize and ShFinalize take it the same way). A std::bad_alloc thrown while a table is
// being built leaves gMutex locked for good (every later parse on another thread then blocks on
// it forever) and may leave a table half copied, which a later parse would take for complete.
//
// So fenyx never lets glslang build anything while another thread may be inside it, and never
// calls it again once a build has failed:
//  - prepareGlslang(language) initializes glslang and builds the table of one language fenyx uses
//    (GLSL `#version 440` or HLSL 500, with the fixed environment of runGlslang) by parsing a
//    minimal shader of it, once per process and language, when it is first needed (a process whose
//    HLSL stages go to a helper process never builds the HLSL table): it holds gGlslangUse
//    exclusively meanwhile, so it waits for every parse in progress to end and no parse starts
//    until it is done (a std::shared_mutex, released on every path);
//  - every parse goes through prepareGlslang(language) first and runs holding gGlslangUse shared,
//    so from then on gMutex is only taken on SetupBuiltinSymbolTable's "already built" path, which
//    allocates nothing while it holds the lock: a bad_alloc in a later compile cannot leave the
//    lock held;
//  - a GLSL source with another #version line (which would make glslang build a table under the
//    lock during that compile) is refused before glslang sees it; fenyx prints only 440;
//  - if the preparation throws (out of memory, or anything else), glslang is poisoned for the
//    rest of the process: glslangToSpirv throws std::bad_alloc without calling it (the callers
//    report every stage still to come as out of memory, exit 3), and FinalizeProcess is not
//    called at exit (it would take gMutex, which a dead thread may hold).
// A forked helper process inherits the state with the memory it describes (StagePool forks only
// while single-threaded, so never in the middle of a preparation).

namespace {

// Held shared by every parse, exclusively while a table is built.
std::shared_mutex gGlslangUse;
std::atomic<bool> gTableReady[kLanguageCount] = {};  // by language
std::atomic<bool> gGlslangPoisoned{false};
bool gGlslangInitialized = false;  // under gGlslangUse, exclusively

constexpr const char* kPrepareHlsl = "float4 main() : SV_Target0 { return float4(0, 0, 0, 0); }\n";

// A fragment stage that makes glslang build the language's tables (those of every stage of its
// version and profile).
std::string prepareSource(Language language) {
  if (language == Language::Hlsl) return kPrepareHlsl;
  return std::string(languageInfo(language).version) + "\n" +
         (language == Language::Essl300 ? "precision highp float;\n" : "") +
         "layout(location = 0) out vec4 c;\nvoid main() { c = vec4(0.0); }\n";
}

SpirvResult runGlslang(const std::string& source, Stage stage, Language language);

// Returns whether the language's table was built. Any exception is caught: the thread that
// prepares must always come back and tell the others. Called holding gGlslangUse exclusively.
bool buildGlslangTable(Language language) noexcept {
  try {
    if (!gGlslangInitialized) {
      glslang::InitializeProcess();
      gGlslangInitialized = true;
    }
    // FENYX_FAULT=glslang-prepare (for tests, like the Vulkan fault layer's FENYX_FAULT): the
    // tables fail to build as if memory had run out inside glslang.
    if (const char* fault = std::getenv("FENYX_FAULT"); fault && std::strcmp(fault, "glslang-prepare") == 0)
      throw std::bad_alloc();
    static std::once_flag atExit;
    std::call_once(atExit, [] {
      std::atexit([] {
        if (!gGlslangPoisoned.load()) glslang::FinalizeProcess();
      });
    });
    return runGlslang(prepareSource(language), Stage::Fragment, language).ok;
  } catch (...) {
    return false;
  }
}

}  // namespace

bool prepareGlslang(Language language) {
  std::atomic<bool>& ready = gTableReady[int(language)];
  if (gGlslangPoisoned.load(std::memory_order_acquire)) return false;
  if (ready.load(std::memory_order_acquire)) return true;
  const std::unique_lock<std::shared_mutex> lock(gGlslangUse);  // no parse runs meanwhile
  if (gGlslangPoisoned.load()) return false;
  if (ready.load()) return true;
  const bool built = buildGlslangTable(language);
  (built ? ready : gGlslangPoisoned).store(true, std::memory_order_release);
  return built;
}

bool prepareGlslang() {
  return prepareGlslang(Language::Glsl) && prepareGlslang(Language::Hlsl);  // the OpenGL ones on demand
}

bool glslangPoisoned() {
  return gGlslangPoisoned.load();
}

void initializeGlslang() {
  prepareGlslang();
}

std::string glslangVersion() {
  return std::to_string(GLSLANG_VERSION_MAJOR) + "." + std::to_string(GLSLANG_VERSION_MINOR) + "." +
         std::to_string(GLSLANG_VERSION_PATCH);
}

std::string spirvToolsVersion() {
  return spvSoftwareVersionDetailsString();
}

bool validateSpirv(const std::vector<uint32_t>& words, std::string& log) {
  // spirv-val names ids after their OpName in its messages ("friendly names"), from a map of every
  // id it builds before validating: about a third of the validator's time on fenyx's modules, for
  // messages a valid module never has. So a first run goes without the names, and only a module it
  // rejects is validated again, with them, for the message (the verdict is the same either way).
  auto validate = [&words](bool friendlyNames, std::string* messages) {
    spvtools::SpirvTools tools(kTargetEnv);
    tools.SetMessageConsumer(
        [messages](spv_message_level_t, const char*, const spv_position_t& p, const char* message) {
          if (messages)
            *messages += "spirv-val: " + std::string(message) + " (word " + std::to_string(p.index) + ")\n";
        });
    spvtools::ValidatorOptions options;
    options.SetFriendlyNames(friendlyNames);
    return tools.Validate(words.data(), words.size(), options);
  };
  if (validate(false, nullptr)) return true;
  validate(true, &log);
  return false;
}

SpirvResult glslangToSpirv(const std::string& source, Stage stage, Language language) {
  if (!prepareGlslang(language)) throw std::bad_alloc();  // poisoned: glslang must not be called again
  const std::string version = std::string(languageInfo(language).version) + "\n";
  if (language != Language::Hlsl && source.compare(0, version.size(), version) != 0) {
    SpirvResult refused;
    refused.log = std::string("fenyx compiles ") + languageInfo(language).title + " '" +
                  languageInfo(language).version + "' only (the version glslang's tables were built for)";
    return refused;
  }
  const std::shared_lock<std::shared_mutex> use(gGlslangUse);
  if (gGlslangPoisoned.load()) throw std::bad_alloc();  // poisoned while this waited
  return runGlslang(source, stage, language);
}

namespace {

// An OpenGL or OpenGL ES source (its #version line says which): parsed and linked with OpenGL's
// rules, no SPIR-V. `ok` with no words when glslang takes it.
SpirvResult checkOpenGl(glslang::TShader& shader, EShLanguage lang) {
  SpirvResult result;
  shader.setEnvInput(glslang::EShSourceGlsl, lang, glslang::EShClientNone, 0);
  if (!shader.parse(GetDefaultResources(), 100, false, EShMsgDefault)) {
    result.log = shader.getInfoLog();
    result.errorLine = firstErrorLine(result.log);
    return result;
  }
  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(EShMsgDefault)) {
    result.log = program.getInfoLog();
    return result;
  }
  result.ok = true;
  return result;
}

SpirvResult runGlslang(const std::string& source, Stage stage, Language language) {
  SpirvResult result;
  const EShLanguage lang = stage == Stage::Vertex           ? EShLangVertex
                           : stage == Stage::Geometry       ? EShLangGeometry
                           : stage == Stage::Compute        ? EShLangCompute
                           : stage == Stage::TessControl    ? EShLangTessControl
                           : stage == Stage::TessEvaluation ? EShLangTessEvaluation
                                                            : EShLangFragment;
  glslang::TShader shader(lang);
  const char* text = source.c_str();
  shader.setStrings(&text, 1);
  shader.setEntryPoint("main");
  shader.setSourceEntryPoint("main");
  const bool hlsl = language == Language::Hlsl;
  if (!languageInfo(language).spirv) return checkOpenGl(shader, lang);
  // fenyx's HLSL guards what only SPIR-V needs (locations after a gap, the storage image's format)
  // with __spirv__, as DXC defines it when it targets SPIR-V. Bindings come from the registers by
  // glslang's default mapping (no auto-mapping, no shifts: binding = register number, set = space).
  if (hlsl) shader.setPreamble("#define __spirv__ 1\n");
  shader.setEnvInput(hlsl ? glslang::EShSourceHlsl : glslang::EShSourceGlsl, lang, glslang::EShClientVulkan,
                     100);
  shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_1);
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_3);
  EShMessages messages =
      EShMessages(int(EShMsgSpvRules) | int(EShMsgVulkanRules) | (hlsl ? int(EShMsgReadHlsl) : 0));
  // The version for a source without a #version line: HLSL has none (glslang's 500, shader model
  // 5); fenyx's GLSL always starts with languageInfo's line (glslangToSpirv checks), so its number.
  const int defaultVersion =
      hlsl ? 500 : std::atoi(languageInfo(language).version + std::strlen("#version "));
  if (!shader.parse(GetDefaultResources(), defaultVersion, false, messages)) {
    result.log = shader.getInfoLog();
    result.errorLine = firstErrorLine(result.log);
    return result;
  }
  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(messages)) {
    result.log = program.getInfoLog();
    return result;
  }
  glslang::SpvOptions options;
  options.disableOptimizer = true;  // SPIRV-Tools runs after, with our own pass list
  options.validate = false;
  spv::SpvBuildLogger logger;
  glslang::GlslangToSpv(*program.getIntermediate(lang), result.words, &logger, &options);
  result.ok = true;
  return result;
}

}  // namespace

// The passes, in order, per language. fenyx's generated code is straight-line SSA-like statements
// (plus the one light loop of dynamic lights) that the IR passes have already folded and
// deduplicated, so most of `spirv-opt -O`'s 44 passes find nothing to do and only cost time. The
// list came from removing passes from -O one at a time while every fragment stage of the example
// graphs, the example scenes' static lights, the bench batch shapes and a scale graph kept exactly
// -O's instruction count (38 modules): it is about a fifth faster. Local load/store elimination
// comes first because the SSA rewrite is slow on thousands of variables that are stored once; for
// HLSL it runs before inlining too, where it shrinks glslang's @main before it is inlined into the
// entry point wrapper. bench/code_quality.py checks that -O finds nothing more to remove in the
// result.
//
// Then passes that changed no byte of any module were dropped (issue 17 target 1): the dead-code
// elimination between the SSA rewrite and the simplification (the one after the simplification
// removes what both leave), and, for HLSL, the second local load/store eliminations after inlining
// (the first already removed what they would). Checked on the raw glslang modules of every example
// graph with and without its scene, the 200-material bench batch and a 2,000-node scale graph (256
// modules per language): each pass list gives the same bytes as the one before, which also ran them.
constexpr const char* kGlslPasses[] = {"--eliminate-local-single-block",
                                       "--eliminate-local-single-store",
                                       "--inline-entry-points-exhaustive",
                                       "--redundancy-elimination",
                                       "--convert-local-access-chains",
                                       "--eliminate-dead-code-aggressive",
                                       "--ssa-rewrite",
                                       "--simplify-instructions",
                                       "--eliminate-dead-code-aggressive",
                                       "--redundancy-elimination",
                                       "--merge-blocks"};
constexpr const char* kHlslPasses[] = {"--eliminate-local-single-block",   "--eliminate-local-single-store",
                                       "--eliminate-dead-code-aggressive", "--inline-entry-points-exhaustive",
                                       "--redundancy-elimination",         "--convert-local-access-chains",
                                       "--eliminate-dead-code-aggressive", "--ssa-rewrite",
                                       "--simplify-instructions",          "--eliminate-dead-code-aggressive",
                                       "--redundancy-elimination",         "--merge-blocks"};

// spirv-opt 2022.4's --simplify-instructions folds glslang's copy of an HLSL geometry stage's input
// array into an OpCompositeInsert of the wrong struct type (spirv-val rejects it): geometry stages,
// a dozen statements that copy varyings, skip it.
bool optimizeSpirv(std::vector<uint32_t>& words, Language language, Stage stage, std::string& log) {
  spvtools::Optimizer optimizer(kTargetEnv);
  optimizer.SetMessageConsumer(
      [&](spv_message_level_t level, const char*, const spv_position_t&, const char* m) {
        if (level <= SPV_MSG_ERROR) log += std::string(m) + "\n";
      });
  std::vector<std::string> flags;
  if (language == Language::Hlsl)
    flags.assign(std::begin(kHlslPasses), std::end(kHlslPasses));
  else
    flags.assign(std::begin(kGlslPasses), std::end(kGlslPasses));
  if (stage == Stage::Geometry) std::erase(flags, std::string("--simplify-instructions"));
  if (!optimizer.RegisterPassesFromFlags(flags)) {
    log += "spirv-opt rejected fenyx's pass list\n";
    return false;
  }
  std::vector<uint32_t> optimized;
  spvtools::OptimizerOptions optimizerOptions;
  optimizerOptions.set_run_validator(false);  // the caller validates the result
  if (!optimizer.Run(words.data(), words.size(), &optimized, optimizerOptions)) return false;
  words = std::move(optimized);
  return true;
}

namespace {

// One stage on its way through compileToSpirv's three steps. `done` once it failed, or once
// glslang was all it needed (an OpenGL dialect: checked, no SPIR-V).
struct StageCompilation {
  SpirvResult result;  // glslang's module until validateStep, then what compileToSpirv returns
  std::vector<uint32_t> optimized;
  bool done = false;
};

StageCompilation frontEndStep(const std::string& source, Stage stage, Language language) {
  StageCompilation c;
  c.result = glslangToSpirv(source, stage, language);
  c.done = !c.result.ok || !languageInfo(language).spirv;
  if (!c.done) c.result.ok = false;  // until validated
  return c;
}

// spirv-opt is robust to any module glslang emits, so glslang's own output is validated only to
// assign the blame when a later step fails (it is kept until then: the module a stage's
// diagnostic is about).
void optimizeStep(StageCompilation& c, Stage stage, Language language, bool optimize) {
  if (c.done || !optimize) return;
  c.optimized = c.result.words;
  std::string optLog, validation;
  if (optimizeSpirv(c.optimized, language, stage, optLog)) return;
  c.result.log = validateSpirv(c.result.words, validation) ? "spirv-opt failed: " + optLog
                                                           : "glslang produced invalid SPIR-V: " + validation;
  c.done = true;
}

// One validation on the success path: of the module returned.
void validateStep(StageCompilation& c, bool optimize) {
  if (c.done) return;
  c.done = true;
  std::string validation;
  if (!optimize) {
    if (!validateSpirv(c.result.words, validation))
      c.result.log = "glslang produced invalid SPIR-V: " + validation;
    c.result.ok = c.result.log.empty();
    return;
  }
  if (!validateSpirv(c.optimized, validation)) {
    std::string original;
    c.result.log = validateSpirv(c.result.words, original)
                       ? "spirv-opt produced invalid SPIR-V: " + validation
                       : "glslang produced invalid SPIR-V: " + original;
    return;
  }
  c.result.words = std::move(c.optimized);
  c.result.ok = true;
}

}  // namespace

SpirvResult compileToSpirv(const std::string& source, Stage stage, Language language, bool optimize) {
  return std::move(compileAllToSpirv({{&source, stage, language}}, optimize).front());
}

std::vector<SpirvResult> compileAllToSpirv(const std::vector<StageRequest>& stages, bool optimize) {
  StageMemo& memo = StageMemo::process();
  std::vector<StageCompilation> work(stages.size());
  std::vector<bool> hit(stages.size());
  for (size_t i = 0; i < stages.size(); ++i) {
    const StageRequest& s = stages[i];
    std::optional<std::vector<uint32_t>> words = memo.find(*s.source, s.stage, s.language, optimize);
    hit[i] = words.has_value();
    if (hit[i]) {
      work[i].result.ok = true;
      work[i].result.words = std::move(*words);
      work[i].done = true;
    }
  }
  for (size_t i = 0; i < stages.size(); ++i)
    if (!hit[i]) work[i] = frontEndStep(*stages[i].source, stages[i].stage, stages[i].language);
  for (size_t i = 0; i < stages.size(); ++i)
    optimizeStep(work[i], stages[i].stage, stages[i].language, optimize);
  for (StageCompilation& c : work) validateStep(c, optimize);
  std::vector<SpirvResult> results;
  results.reserve(stages.size());
  for (size_t i = 0; i < stages.size(); ++i) {
    const StageRequest& s = stages[i];
    if (!hit[i] && work[i].result.ok)
      memo.store(*s.source, s.stage, s.language, optimize, work[i].result.words);
    results.push_back(std::move(work[i].result));
  }
  return results;
}

SpirvResult compileToSpirvNoThrow(const std::string& source, Stage stage, Language language, bool optimize) {
  try {
    return compileToSpirv(source, stage, language, optimize);
  } catch (const std::bad_alloc&) {
    SpirvResult r;  // allocates nothing: the memory glslang held is already released
    r.outOfMemory = true;
    return r;
  }
}

// ---- StagePool -----------------------------------------------------------------------------

namespace {

bool sendAll(int fd, const void* data, size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::send(fd, p, size, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= size_t(n);
  }
  return true;
}

bool recvAll(int fd, void* data, size_t size) {
  char* p = static_cast<char*>(data);
  while (size > 0) {
    const ssize_t n = ::recv(fd, p, size, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= size_t(n);
  }
  return true;
}

// The wire format between the pool and its helper: fixed headers, then the variable parts.
struct RequestHeader {
  uint64_t id;
  uint8_t stage, language, optimize, pad[5];
  uint64_t sourceBytes;
};
struct ResponseHeader {
  uint64_t id;
  uint8_t ok, outOfMemory, pad[2];
  int32_t errorLine;
  uint64_t logBytes;
  uint64_t wordCount;
};

bool sendRequest(int fd, uint64_t id, const StageJob& job) {
  RequestHeader h{};
  h.id = id;
  h.stage = uint8_t(job.stage);
  h.language = uint8_t(job.language);
  h.optimize = job.optimize;
  h.sourceBytes = job.source.size();
  return sendAll(fd, &h, sizeof h) && sendAll(fd, job.source.data(), job.source.size());
}

// False at the end of the stream, and when the source does not fit in memory: then the helper
// exits and the pool compiles what it had sent in its own process (a failure it reports there).
bool recvRequest(int fd, uint64_t& id, StageJob& job) {
  RequestHeader h{};
  if (!recvAll(fd, &h, sizeof h)) return false;
  id = h.id;
  job.stage = Stage(h.stage);
  job.language = Language(h.language);
  job.optimize = h.optimize != 0;
  try {
    job.source.resize(h.sourceBytes);
  } catch (const std::bad_alloc&) {
    return false;
  }
  return recvAll(fd, job.source.data(), job.source.size());
}

bool sendResponse(int fd, uint64_t id, const SpirvResult& r) {
  ResponseHeader h{};
  h.id = id;
  h.ok = r.ok;
  h.outOfMemory = r.outOfMemory;
  h.errorLine = r.errorLine;
  h.logBytes = r.log.size();
  h.wordCount = r.words.size();
  return sendAll(fd, &h, sizeof h) && sendAll(fd, r.log.data(), r.log.size()) &&
         sendAll(fd, r.words.data(), r.words.size() * sizeof(uint32_t));
}

// False at the end of the stream, and when an answer does not fit in memory: then the pool takes
// the helper for dead and compiles the stages still pending in its own process.
bool recvResponse(int fd, uint64_t& id, SpirvResult& r) {
  ResponseHeader h{};
  if (!recvAll(fd, &h, sizeof h)) return false;
  id = h.id;
  r.ok = h.ok != 0;
  r.outOfMemory = h.outOfMemory != 0;
  r.errorLine = h.errorLine;
  try {
    r.log.resize(h.logBytes);
    r.words.resize(h.wordCount);
  } catch (const std::bad_alloc&) {
    return false;
  }
  return recvAll(fd, r.log.data(), r.log.size()) &&
         recvAll(fd, r.words.data(), r.words.size() * sizeof(uint32_t));
}

// The helper process. With one thread it reads a request, compiles it and answers, in turn; with
// more, this thread reads requests into a queue and the workers answer in any order. It ends as
// soon as the pool closes its side and nothing is left to answer. It keeps no descriptor of the
// parent's but its socket: whoever reads the parent's output must not wait for the helper too.
// A stage the helper could not compile because its glslang is poisoned (prepareGlslang) is not
// answered: the helper exits, and the pool compiles what it had sent in its own process.
SpirvResult compileInHelper(const StageJob& job) {
  SpirvResult r = compileToSpirvNoThrow(job.source, job.stage, job.language, job.optimize);
  if (r.outOfMemory && glslangPoisoned()) _exit(1);
  return r;
}

[[noreturn]] void helperMain(int fd, unsigned threads) {
  const int null = ::open("/dev/null", O_RDWR | O_CLOEXEC);
  for (int std = 0; std < 3; ++std) ::dup2(null, std);
  auto inTurn = [fd] {
    for (;;) {
      uint64_t id = 0;
      StageJob job;
      if (!recvRequest(fd, id, job)) _exit(0);
      if (!sendResponse(fd, id, compileInHelper(job))) _exit(1);
    }
  };
  if (threads <= 1) inTurn();
  std::mutex mutex, sendMutex;
  std::condition_variable wake;
  std::deque<std::pair<uint64_t, StageJob>> queue;
  bool end = false;
  std::vector<std::thread> workers;
  auto worker = [&] {
    for (;;) {
      std::unique_lock<std::mutex> lock(mutex);
      wake.wait(lock, [&] { return end || !queue.empty(); });
      if (queue.empty()) return;
      auto [id, job] = std::move(queue.front());
      queue.pop_front();
      lock.unlock();
      const SpirvResult r = compileInHelper(job);
      std::lock_guard<std::mutex> send(sendMutex);
      if (!sendResponse(fd, id, r)) _exit(1);
    }
  };
  // As many workers as can be started (see StagePool); with none, this thread answers in turn.
  try {
    workers.reserve(threads);
    for (unsigned t = 0; t < threads; ++t) workers.emplace_back(worker);
  } catch (const std::exception&) {  // std::system_error (EAGAIN) or std::bad_alloc
  }
  if (workers.empty()) inTurn();
  for (;;) {
    uint64_t id = 0;
    StageJob job;
    if (!recvRequest(fd, id, job)) break;
    std::lock_guard<std::mutex> lock(mutex);
    try {
      queue.emplace_back(id, std::move(job));
    } catch (const std::bad_alloc&) {
      _exit(1);  // the pool compiles what is unanswered (see recvRequest)
    }
    wake.notify_one();
  }
  {
    std::lock_guard<std::mutex> lock(mutex);
    end = true;
  }
  wake.notify_all();
  for (std::thread& w : workers) w.join();
  _exit(0);
}

bool singleThreaded() {
  DIR* dir = ::opendir("/proc/self/task");
  if (!dir) return false;
  int entries = 0;
  while (const dirent* e = ::readdir(dir))
    if (e->d_name[0] != '.') ++entries;
  ::closedir(dir);
  return entries == 1;
}

}  // namespace

StagePool::StagePool(unsigned threads, bool helperProcess) {
  threads = std::max(1u, threads);
  unsigned local = threads;
  if (helperProcess && threads >= 2 && singleThreaded()) {
    int fds[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) == 0) {
      const pid_t pid = ::fork();
      if (pid == 0) {
        ::close(fds[0]);
        helperMain(fds[1], threads / 2);
      }
      ::close(fds[1]);
      if (pid > 0) {
        // Set before the reader starts: it reads them at once.
        helperPid_ = pid;
        socket_ = fds[0];
        helperAlive_ = true;
        try {
          receiver_ = std::thread([this] { receive(); });
          local = threads - threads / 2;
        } catch (const std::exception&) {
          // No thread to read its answers: send the helper away (it exits at the end of its
          // socket, having been sent nothing) and work in this process.
          helperPid_ = -1;
          socket_ = -1;
          helperAlive_ = false;
          ::close(fds[0]);
          while (::waitpid(pid, nullptr, 0) < 0 && errno == EINTR) {
          }
        }
      } else {
        ::close(fds[0]);
      }
    }
  }
  // As many threads as can be started: std::thread throws std::system_error (EAGAIN) when the
  // address space has no room for another stack. With none, run() and compile() do the work on
  // the caller's thread.
  try {
    threads_.reserve(local);
    for (unsigned t = 0; t < local; ++t) threads_.emplace_back([this] { work(); });
  } catch (const std::exception&) {  // std::system_error, or std::bad_alloc for the thread's state
  }
}

StagePool::~StagePool() {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    idle_.wait(lock, [&] { return outstanding_ == 0; });
    stopping_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : threads_) t.join();
  if (warmer_.joinable()) warmer_.join();
  if (helperPid_ > 0) {
    // Every answer is in: end the receiver at once, and let the helper exit on its own (it sees
    // the end of the socket) without waiting for it; a thread reaps it, or the process's exit.
    ::shutdown(socket_, SHUT_RDWR);
    receiver_.join();
    ::close(socket_);
    const pid_t pid = helperPid_;
    if (::waitpid(pid, nullptr, WNOHANG) != pid) {
      try {
        std::thread([pid] {
          while (::waitpid(pid, nullptr, 0) < 0 && errno == EINTR) {
          }
        }).detach();
      } catch (const std::exception&) {  // no thread: the helper stays a zombie until this process exits
      }
    }
  }
}

void StagePool::warmUp() noexcept {
  if (warmer_.joinable()) return;
  bool remote = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    remote = helperAlive_;
  }
  // Both are only a head start: without them the first stage prepares glslang (prepareGlslang).
  try {
    if (remote) compile({kPrepareHlsl, Stage::Fragment, Language::Hlsl, false}, [](SpirvResult) {});
  } catch (const std::bad_alloc&) {  // nothing was counted or sent
  }
  try {
    // The HLSL table only where this process compiles HLSL itself (no helper).
    warmer_ = std::thread([remote] {
      if (prepareGlslang(Language::Glsl) && !remote) prepareGlslang(Language::Hlsl);
    });
  } catch (const std::exception&) {  // no thread to spare
  }
}

void StagePool::finished() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (--outstanding_ == 0) idle_.notify_all();
}

namespace {

// A task or callback that throws breaks the pool's contract (spirv.h): whoever waits for it would
// wait forever, so the process ends, with one line and exit 3, the code of a resource failure.
// fputs and _exit allocate nothing.
template <class F>
void runGuarded(F&& task) {
  try {
    task();
  } catch (const std::bad_alloc&) {
    std::fputs("fenyx: error: out of memory (in a worker thread)\n", stderr);
    _exit(3);
  } catch (const std::exception& e) {
    std::fputs("fenyx: error: internal error in a worker thread: ", stderr);
    std::fputs(e.what(), stderr);
    std::fputs("\n", stderr);
    _exit(3);
  } catch (...) {
    std::fputs("fenyx: error: internal error in a worker thread\n", stderr);
    _exit(3);
  }
}

}  // namespace

void StagePool::run(std::function<void()> task) {
  if (threads_.empty()) return runGuarded(task);  // no worker threads: here and now
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++outstanding_;
    queue_.push_back(std::move(task));
  }
  wake_.notify_one();
}

void StagePool::compileHere(std::shared_ptr<const StageJob> job, std::function<void(SpirvResult)> done) {
  // Counted as outstanding by the caller.
  std::function<void()> task = [this, job = std::move(job), done = std::move(done)] {
    std::unique_lock<std::mutex> oneLargeAtATime(largeStage_, std::defer_lock);
    if (job->source.size() > kLargeStageSourceBytes) oneLargeAtATime.lock();
    SpirvResult result = compileToSpirvNoThrow(job->source, job->stage, job->language, job->optimize);
    if (oneLargeAtATime.owns_lock()) oneLargeAtATime.unlock();
    done(std::move(result));
  };
  if (threads_.empty()) {  // no worker threads: here and now
    runGuarded(task);
    finished();
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  queue_.push_back(std::move(task));
  wake_.notify_one();
}

void StagePool::compile(StageJob stage, std::function<void(SpirvResult)> done) {
  auto job = std::make_shared<const StageJob>(std::move(stage));
  std::unique_lock<std::mutex> lock(mutex_);
  ++outstanding_;
  // A std::bad_alloc before the stage is queued or sent leaves nothing outstanding: it is the
  // caller's to handle.
  auto uncount = [&] {
    if (!lock.owns_lock()) lock.lock();
    if (--outstanding_ == 0) idle_.notify_all();
  };
  // A large stage stays here, where it waits for the one before it (no helper beside it).
  if (job->language != Language::Hlsl || !helperAlive_ || job->source.size() > kLargeStageSourceBytes) {
    lock.unlock();
    try {
      compileHere(std::move(job), std::move(done));
    } catch (const std::bad_alloc&) {
      uncount();
      throw;
    }
    return;
  }
  const uint64_t id = nextId_++;
  try {
    inFlight_.emplace(id, Pending{job, std::move(done)});
  } catch (const std::bad_alloc&) {
    uncount();
    throw;
  }
  lock.unlock();
  bool sent;
  {
    std::lock_guard<std::mutex> send(sendMutex_);
    sent = sendRequest(socket_, id, *job);
  }
  if (!sent) helperDied();
}

void StagePool::work() {
  for (;;) {
    std::unique_lock<std::mutex> lock(mutex_);
    wake_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
    if (queue_.empty()) return;
    std::function<void()> task = std::move(queue_.front());
    queue_.pop_front();
    lock.unlock();
    runGuarded(task);
    finished();
  }
}

void StagePool::receive() {
  for (;;) {
    uint64_t id = 0;
    SpirvResult r;
    if (!recvResponse(socket_, id, r)) break;
    Pending p;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      auto it = inFlight_.find(id);
      if (it == inFlight_.end()) continue;  // already handed to a local thread
      p = std::move(it->second);
      inFlight_.erase(it);
    }
    runGuarded([&] { p.done(std::move(r)); });
    finished();
  }
  helperDied();
}

void StagePool::helperDied() {
  std::map<uint64_t, Pending> orphans;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    helperAlive_ = false;
    orphans.swap(inFlight_);
  }
  for (auto& [id, p] : orphans) {
    try {
      compileHere(p.job, p.done);
    } catch (const std::bad_alloc&) {  // not even queued: answer it here (it is still counted)
      SpirvResult r;
      r.outOfMemory = true;
      runGuarded([&] { p.done(std::move(r)); });
      finished();
    }
  }
}

}  // namespace fenyx
