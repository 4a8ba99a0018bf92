// Round 3 (docs/reliability.md section 9), item 1: exhausted memory never hangs or aborts. A
// compile under an address-space cap ends with exit 0 (everything written) or 3 (out of memory,
// nothing of that graph written), never with a signal or a hang; glslang that ran out of memory
// while building its tables is never called again; threads that cannot be started are done
// without. The caps are RLIMIT_AS, which does not work under ASan: those tests skip there.
#include <gtest/gtest.h>

#include "support.h"

namespace fenyx::reliability {
namespace {

const fs::path kFindings = kSourceDir / "fuzz" / "regressions" / "exhaustion";

#define SKIP_UNDER_SANITIZER()                                                           \
  if (builtWithSanitizer()) GTEST_SKIP() << "RLIMIT_AS does not work under a sanitizer"; \
  static_assert(true)

bool mentions(const std::string& err, const std::string& text) {
  return err.find(text) != std::string::npos;
}

// `fenyx ARGS` after the shell command `limits` ("ulimit -v 102400", say) and under a timeout
// that kills it after 60 s: a hang is exit 137 (timeout's), never a test that never ends.
ChildResult cappedFenyx(const std::string& limits, const std::vector<std::string>& args,
                        const ChildOptions& options = {}) {
  std::vector<std::string> argv = {
      "/usr/bin/timeout", "-s", "KILL", "60", "/bin/sh", "-c", limits + " && exec \"$0\" \"$@\"", kFenyx};
  argv.insert(argv.end(), args.begin(), args.end());
  return run(argv, options);
}

// A seed graph's complete output set: its layout, and each stage's GLSL and HLSL source and SPIR-V.
std::vector<std::string> referenceOutputs(const fs::path& graph, const fs::path& dir) {
  EXPECT_EQ(run({kFenyx, "compile", graph.string(), "-o", dir.string()}).exitCode, 0);
  std::vector<std::string> names;
  for (const auto& [name, bytes] : readDir(dir)) names.push_back(name);
  return names;
}

// The three findings of campaign E2 (fuzz/regressions/exhaustion: an unchanged seed graph each;
// what triggers them is the cap and the thread count), each replayed under the caps and -j that
// found them: a deadlock on glslang's lock, an abort on std::bad_alloc, an abort on std::thread's
// std::system_error. Each is timing-dependent, hence more than one run each; any run may end in 0
// or 3, but never otherwise, and a graph that reported 3 wrote nothing.
TEST(Round3Exhaustion, ReplaysTheExhaustionFindings) {
  SKIP_UNDER_SANITIZER();
  struct Run {
    const char* finding;
    const char* cap;  // KiB
    const char* jobs;
  };
  const Run runs[] = {
      {"compile-oom-glslang-lock-deadlock.json", "102400", "8"},
      {"compile-oom-glslang-lock-deadlock.json", "153600", "8"},
      {"compile-oom-terminate-bad-alloc.json", "102400", "8"},
      {"compile-oom-terminate-bad-alloc.json", "102400", "64"},
      {"compile-oom-thread-start-system-error.json", "102400", "64"},
      // fenyx needs less memory than when these were found (GLSL 440's tables, no libcurl at
      // start): under the caps above every run may now finish, so smaller caps are replayed too.
      {"compile-oom-glslang-lock-deadlock.json", "81920", "8"},
      {"compile-oom-terminate-bad-alloc.json", "81920", "64"},
      {"compile-oom-thread-start-system-error.json", "61440", "64"},
  };
  TempDir dir;
  int n = 0, outOfMemory = 0;
  for (const Run& r : runs) {
    SCOPED_TRACE(std::string(r.finding) + " under " + r.cap + " KiB, -j " + r.jobs);
    const fs::path graph = kFindings / r.finding;
    // Each finding is a graph of its own name: its complete output, uncapped.
    const std::vector<std::string> complete = referenceOutputs(graph, dir / ("ref" + std::to_string(n)));
    ASSERT_EQ(complete.size(), 9u);
    const fs::path out = dir / ("out" + std::to_string(n++));
    fs::create_directory(out);
    const ChildResult c = cappedFenyx(std::string("ulimit -v ") + r.cap,
                                      {"compile", graph.string(), "-j", r.jobs, "-o", out.string()});
    ASSERT_EQ(c.signal, 0) << c.err;
    ASSERT_TRUE(c.exitCode == 0 || c.exitCode == 3) << "exit " << c.exitCode << " (137: a hang)\n" << c.err;
    EXPECT_FALSE(mentions(c.err, "terminate called")) << c.err;
    std::vector<std::string> written;
    for (const auto& [name, bytes] : readDir(out)) written.push_back(name);
    if (c.exitCode == 0) {
      EXPECT_EQ(written, complete);
    } else {
      ++outOfMemory;
      EXPECT_TRUE(written.empty()) << c.err;
      EXPECT_TRUE(mentions(c.err, graph.string() + ": error: out of memory")) << c.err;
    }
  }
  EXPECT_GT(outOfMemory, 0) << "no cap ran out of memory: the replay tests nothing of running out";
}

// glslang poisoned: its tables failed to build (here injected: FENYX_FAULT=glslang-prepare, as if
// memory had run out inside glslang while it held its lock). No thread waits on that lock: every
// graph of the batch reports out of memory, exit 3, nothing is written, and the process ends (the
// timeout is the hang check), with the helper process and without, on many threads or one.
TEST(Round3Exhaustion, PoisonedGlslangFailsEveryGraphWithoutWaiting) {
  TempDir dir;
  const fs::path a = kSourceDir / "graphs" / "seed_phong.json", b = kSourceDir / "graphs" / "toon.json";
  int n = 0;
  for (const char* helper : {"1", "0"})
    for (const char* jobs : {"8", "1"}) {
      SCOPED_TRACE(std::string("FENYX_HELPER=") + helper + ", -j " + jobs);
      const fs::path out = dir / ("out" + std::to_string(n++));
      ChildOptions o;
      o.env = {{"FENYX_FAULT", "glslang-prepare"}, {"FENYX_HELPER", helper}};
      const ChildResult c =
          cappedFenyx("true", {"compile", a.string(), b.string(), "-j", jobs, "-o", out.string()}, o);
      ASSERT_EQ(c.signal, 0) << c.err;
      EXPECT_EQ(c.exitCode, 3) << c.err;
      EXPECT_EQ(
          lines(c.err),
          (std::vector<std::string>{
              a.string() + ": error: out of memory: this graph needs more memory than the process may use",
              b.string() + ": error: out of memory: this graph needs more memory than the process may use"}));
      EXPECT_FALSE(fs::exists(out)) << "nothing to write, so no output directory";
    }
}

// No thread can be started at all: each would need a 1 GiB stack (glibc takes the stack limit as
// the threads' default), and the address space is capped at 800 MB. The pool runs everything on
// the calling thread (and sends its helper process away): the batch compiles, byte for byte as
// with threads.
TEST(Round3Exhaustion, NoThreadsAtAllStillCompilesTheBatch) {
  SKIP_UNDER_SANITIZER();
  TempDir dir;
  const fs::path a = kSourceDir / "graphs" / "seed_phong.json", b = kSourceDir / "graphs" / "toon.json";
  const fs::path ref = dir / "ref";
  ASSERT_EQ(run({kFenyx, "compile", a.string(), b.string(), "-o", ref.string()}).exitCode, 0);
  for (const char* helper : {"1", "0"}) {
    SCOPED_TRACE(std::string("FENYX_HELPER=") + helper);
    const fs::path out = dir / (std::string("out") + helper);
    ChildOptions o;
    o.env = {{"FENYX_HELPER", helper}};
    const ChildResult c = cappedFenyx("ulimit -s 1048576 && ulimit -v 819200",
                                      {"compile", a.string(), b.string(), "-j", "8", "-o", out.string()}, o);
    ASSERT_EQ(c.signal, 0) << c.err;
    EXPECT_EQ(c.exitCode, 0) << c.err;
    EXPECT_EQ(readDir(out), readDir(ref));
  }
}

}  // namespace
}  // namespace fenyx::reliability
