// Batch compiles (docs/reliability.md): output byte-identical for every -j, no races (the
// ThreadSanitizer build of scripts/tsan.sh runs these tests), and a batch killed with SIGKILL at a
// random moment leaves only complete files.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <random>
#include <thread>

#include "driver/compile.h"
#include "support.h"

namespace fenyx::reliability {
namespace {

std::vector<std::string> compileArgs(const std::vector<std::string>& graphs, const fs::path& out, int jobs) {
  std::vector<std::string> argv = {kFenyx, "compile"};
  argv.insert(argv.end(), graphs.begin(), graphs.end());
  argv.insert(argv.end(), {"-o", out.string(), "-j", std::to_string(jobs)});
  return argv;
}

TEST(Batch, OutputIsTheSameForEveryJobCount) {
  TempDir dir;
  const std::vector<std::string> graphs = writeGraphCopies(dir.path(), 2);
  std::map<std::string, std::string> first;
  for (int jobs : {1, 3, 8}) {
    const fs::path out = dir / ("out" + std::to_string(jobs));
    fs::create_directory(out);
    ChildResult r = run(compileArgs(graphs, out, jobs));
    ASSERT_EQ(r.exitCode, 0) << "-j " << jobs << ": " << r.err;
    EXPECT_EQ(r.err, "");
    std::map<std::string, std::string> files = readDir(out);
    EXPECT_EQ(files.size(), testcommon::compileOutputCount(graphs));
    if (first.empty())
      first = files;
    else
      EXPECT_TRUE(files == first) << "-j " << jobs << " differs from -j 1";
  }
}

TEST(Batch, FailingGraphsDoNotDisturbTheOthers) {
  TempDir dir;
  std::vector<std::string> graphs = writeGraphCopies(dir.path(), 1);
  writeFile(dir / "bad.json", "{\"fenyx\":1,\"nodes\":{\"a\":{\"op\":\"nope\"}},\"output\":\"a\"}");
  const std::vector<std::string> goodGraphs = graphs;
  graphs.insert(graphs.begin() + 1, (dir / "bad.json").string());
  std::string reference;
  for (int jobs : {1, 4}) {
    const fs::path out = dir / ("out" + std::to_string(jobs));
    fs::create_directory(out);
    ChildResult r = run(compileArgs(graphs, out, jobs));
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_EQ(readDir(out).size(), testcommon::compileOutputCount(goodGraphs));
    if (reference.empty()) reference = r.err;
    EXPECT_EQ(r.err, reference) << "diagnostics in the same order for every -j";
  }
}

TEST(Batch, ConcurrentCompilesInOneProcess) {
  // What -j does, in process, so that ThreadSanitizer sees the compiler's shared state (the node
  // library, the stdlib typing cache, the vertex SPIR-V cache, glslang's initialization).
  const std::vector<fs::path> graphs = exampleGraphs();
  CompileOptions options;
  std::vector<std::string> expected;
  std::vector<CompileResult> results(graphs.size() * 3);
  std::vector<std::thread> threads;
  for (size_t i = 0; i < results.size(); ++i)
    threads.emplace_back([&, i] { results[i] = compileFile(graphs[i % graphs.size()].string(), options); });
  for (std::thread& t : threads) t.join();
  for (size_t i = 0; i < results.size(); ++i) {
    ASSERT_TRUE(results[i].output) << results[i].diags.format();
    const CompiledMaterial& a = *results[i].output;
    const CompiledMaterial& b = *results[i % graphs.size()].output;
    EXPECT_EQ(a.source(Stage::Fragment, Language::Glsl), b.source(Stage::Fragment, Language::Glsl));
    EXPECT_EQ(a.spirv(Stage::Fragment, Language::Glsl), b.spirv(Stage::Fragment, Language::Glsl));
    EXPECT_EQ(a.spirv(Stage::Fragment, Language::Hlsl), b.spirv(Stage::Fragment, Language::Hlsl));
    EXPECT_EQ(a.spirv(Stage::Vertex, Language::Glsl), b.spirv(Stage::Vertex, Language::Glsl));
    EXPECT_EQ(a.layoutJson, b.layoutJson);
  }
}

// The hidden names of cli/output_files.cpp: a complete new file waiting for its rename
// (".fenyx-new-PID-N"), or a target's previous file kept until every rename succeeded
// (".fenyx-old-PID-N").
bool isHiddenNew(const std::string& file) {
  return file.starts_with(".fenyx-new-");
}
bool isHiddenOld(const std::string& file) {
  return file.starts_with(".fenyx-old-");
}

template <typename Map>
bool isOneOf(const std::string& contents, const Map& files) {
  for (const auto& [name, c] : files)
    if (c == contents) return true;
  return false;
}

TEST(Batch, SigkillLeavesOnlyCompleteFiles) {
  TempDir dir;
  const std::vector<std::string> graphs = writeGraphCopies(dir.path(), 2);
  const fs::path refDir = dir / "ref";
  fs::create_directory(refDir);
  const auto begin = std::chrono::steady_clock::now();
  ChildResult ref = run(compileArgs(graphs, refDir, 2));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  ASSERT_EQ(ref.exitCode, 0) << ref.err;
  const std::map<std::string, std::string> expected = readDir(refDir);
  ASSERT_EQ(expected.size(), testcommon::compileOutputCount(graphs));
  std::map<std::string, std::string> stale;
  for (const auto& [name, contents] : expected) stale[name] = "stale " + name + "\n";

  const unsigned seed = std::random_device{}();
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> when(0.0, seconds);
  int killedMidway = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const fs::path out = dir / ("out" + std::to_string(trial));
    fs::create_directory(out);
    const bool withStale = trial % 2 == 1;  // replacing older outputs must be atomic too
    if (withStale)
      for (const auto& [name, contents] : stale) writeFile(out / name, contents);
    const double delay = when(random);
    const pid_t pid = start(compileArgs(graphs, out, 2));
    std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    ::kill(pid, SIGKILL);
    const int status = waitFor(pid);
    const bool killed = WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
    killedMidway += killed;
    SCOPED_TRACE("seed " + std::to_string(seed) + ", trial " + std::to_string(trial) + ", killed after " +
                 std::to_string(delay) + " s" + (killed ? "" : " (had finished)"));
    size_t fresh = 0;
    for (const auto& [name, contents] : readDir(out)) {
      if (isHiddenNew(name)) {
        // Only between naming a complete temporary and renaming it: complete, never partial.
        EXPECT_TRUE(isOneOf(contents, expected)) << "a partial temporary " << name;
        continue;
      }
      if (isHiddenOld(name)) {
        // Only while a material's renames run: a previous file, kept whole.
        EXPECT_TRUE(withStale && isOneOf(contents, stale)) << "a backup that is no previous file " << name;
        continue;
      }
      ASSERT_TRUE(expected.count(name)) << "unexpected file " << name;
      if (contents == expected.at(name)) {
        ++fresh;
      } else {
        EXPECT_TRUE(withStale && contents == stale.at(name)) << "a partial or corrupt " << name;
      }
    }
    if (!killed) {
      EXPECT_EQ(fresh, expected.size());
    }
  }
  EXPECT_GT(killedMidway, 0) << "no trial was killed before the batch finished";
}

}  // namespace
}  // namespace fenyx::reliability
