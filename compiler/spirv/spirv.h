// SPIR-V from the generated sources: glslang's C++ API in-process for both front ends, then
// SPIRV-Tools validation and optimization, for a Vulkan 1.1 target (lavapipe and every current
// driver accept it; HLSL cbuffer offsets are explicit and 16-byte aligned, valid under any rules).
#pragma once

#include <sys/types.h>

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "backend/decide_layout.h"
#include "backend/printer.h"

namespace fenyx {

struct SpirvResult {
  bool ok = false;
  std::vector<uint32_t> words;
  std::string log;     // glslang's or SPIRV-Tools' messages when !ok
  int errorLine = -1;  // 1-based line of the source that glslang rejected, when it says
  // The process ran out of memory compiling the stage (std::bad_alloc): not a property of the
  // source, so never cached; the caller reports it as a resource failure (exit 3).
  bool outOfMemory = false;
};

// Initializes glslang and builds its built-in symbol table for the language, once per process and
// language, while no other thread is inside glslang (spirv.cpp says why: glslang builds them under
// a lock it never releases when an allocation fails). Thread-safe; every glslangToSpirv calls it
// first for its language. False when a preparation failed (out of memory): glslang is then never
// called again in this process ("poisoned"), and every glslangToSpirv throws std::bad_alloc.
bool prepareGlslang(Language language);
// Both languages' tables.
bool prepareGlslang();
bool glslangPoisoned();
// prepareGlslang(), for callers that only want it done.
void initializeGlslang();

// The whole path for one stage: glslangToSpirv, then (optimize) optimizeSpirv, then validateSpirv
// of the module it returns. The module glslang produced is validated on its own only when the
// optimized one fails, to say which tool is at fault. A stage this process compiled successfully
// before is not compiled again: its words come from the process's StageMemo (stage_memo.h), the
// same words as a new compile would give.
SpirvResult compileToSpirv(const std::string& source, Stage stage, Language language, bool optimize);
// compileToSpirv for threads that have no caller to throw to (StagePool's workers and helper): an
// exhausted memory is a result with outOfMemory set instead of a std::bad_alloc.
SpirvResult compileToSpirvNoThrow(const std::string& source, Stage stage, Language language, bool optimize);

// One stage for compileAllToSpirv: its source (which outlives the call) and what it is.
struct StageRequest {
  const std::string* source;
  Stage stage;
  Language language;
};
// compileToSpirv on several stages (a material's), the same results in the same order, done phase
// by phase instead of stage by stage: every stage's glslang, then every spirv-opt, then every
// spirv-val. Each phase then runs its own code several times in a row while the processor's caches
// still hold it: about 4% less CPU for a new material than stage by stage (bench/README.md, "Phase
// by phase"). Throws as compileToSpirv does.
std::vector<SpirvResult> compileAllToSpirv(const std::vector<StageRequest>& stages, bool optimize);

// The steps of compileToSpirv, for benchmarks and for callers that schedule them.
// glslang alone: parse, link and SPIR-V generation (neither validated nor optimized). Throws
// std::bad_alloc when memory runs out, or when glslang is poisoned (prepareGlslang).
SpirvResult glslangToSpirv(const std::string& source, Stage stage, Language language);
// SPIRV-Tools' optimizer with fenyx's pass list: `spirv-opt -O` cut down to the passes that change
// fenyx's code (the same instruction counts, about a fifth less time; spirv.cpp says how the list
// was chosen). False with *log on failure.
bool optimizeSpirv(std::vector<uint32_t>& words, Language language, Stage stage, std::string& log);
// spirv-val on a module (Vulkan 1.1 rules).
bool validateSpirv(const std::vector<uint32_t>& words, std::string& log);

std::string glslangVersion();
// SPIRV-Tools' build string (part of the compile cache key).
std::string spirvToolsVersion();
// Changes whenever compileToSpirv's settings (target environment, pass list) change, so that a
// compile cache never serves a module built differently.
inline constexpr const char* kSpirvPipelineRevision = "vulkan1.1/spv1.3/fenyx-passes/4/hlsl-spirv-define";

// One stage to compile: what compileToSpirv takes.
struct StageJob {
  std::string source;
  Stage stage = Stage::Fragment;
  Language language = Language::Glsl;
  bool optimize = true;
};

// Worker threads for a batch: tasks (any function) and stage compiles, first in, first out.
//
// glslang builds the built-in symbol tables of a language on its first use in a process, under one
// process-wide lock (tens of milliseconds for each of GLSL 440 and HLSL), so two threads cannot
// build the GLSL and the HLSL tables at the same time, and no thread can start a parse while either
// is being built. With `helperProcess` and two or more threads, the pool therefore forks a helper
// process that compiles every HLSL stage with threads/2 of the threads, while the GLSL stages and
// the tasks run here: each process builds one language's tables, in parallel. Only a process with a
// single thread can fork safely; in any other the pool works in-process. If the helper dies, its
// pending stages are compiled here. Results do not depend on where a stage was compiled.
//
// Threads that cannot be started (std::thread's EAGAIN: no room for another stack) are done
// without: the pool runs with the threads it got, and with none at all it runs every task and
// stage on the thread that submits it, before run() or compile() returns. A helper whose reader
// thread cannot be started is sent away; one whose glslang is poisoned exits, and the pool
// compiles what it had sent. Tasks and `done` callbacks must not throw: they run on threads that
// have no caller, and whoever waits for them would wait forever; one that throws anyway ends the
// process with one line and exit 3 rather than a hang or an abort.
//
// A large stage (source over kLargeStageSourceBytes: a graph of some 3,000 nodes or more) compiles
// in this process, one at a time: glslang's tree and SPIRV-Tools' IR of a long module take tens of
// megabytes per thousand nodes, so two at once (a large graph's GLSL and HLSL fragment stages)
// nearly double the peak memory (issue 17 target 5, bench/README.md "Peak memory"), while the
// small stages of a batch keep every thread.
inline constexpr size_t kLargeStageSourceBytes = size_t(256) << 10;

class StagePool {
 public:
  StagePool(unsigned threads, bool helperProcess);
  ~StagePool();  // waits for everything submitted
  StagePool(const StagePool&) = delete;
  StagePool& operator=(const StagePool&) = delete;

  void run(std::function<void()> task);
  // Builds both languages' built-in symbol tables now, on a thread of its own (and in the helper),
  // so that they are ready when the first stages arrive: the batch's front ends overlap them.
  // Worth it only when stages will be compiled (not when a cache may already hold them all).
  // Call it once, from any thread.
  void warmUp() noexcept;
  // `done` is called once, on one of the pool's threads, with the result.
  void compile(StageJob job, std::function<void(SpirvResult)> done);
  bool usesHelperProcess() const { return helperPid_ > 0; }

 private:
  struct Pending {
    std::shared_ptr<const StageJob> job;
    std::function<void(SpirvResult)> done;
  };
  void work();
  void receive();
  void helperDied();
  void finished();
  void compileHere(std::shared_ptr<const StageJob> job, std::function<void(SpirvResult)> done);

  std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::deque<std::function<void()>> queue_;
  size_t outstanding_ = 0;  // tasks and stages submitted and not finished
  bool stopping_ = false;
  std::vector<std::thread> threads_;  // none: everything runs on the submitting thread
  // The helper process: a socket, the stages sent and not answered yet, and the thread that reads.
  pid_t helperPid_ = -1;
  int socket_ = -1;
  std::mutex sendMutex_;
  uint64_t nextId_ = 0;
  std::map<uint64_t, Pending> inFlight_;  // guarded by mutex_
  bool helperAlive_ = false;              // guarded by mutex_
  std::thread receiver_;
  std::thread warmer_;
  std::mutex largeStage_;  // held while a large stage compiles
};

}  // namespace fenyx
