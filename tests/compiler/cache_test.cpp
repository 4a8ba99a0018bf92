// The SPIR-V cache (`fenyx compile --cache DIR`, compiler/spirv/cache.h) with real processes: a warm
// rebuild is served from the cache alone and leaves unchanged outputs untouched; corrupt entries
// are detected, ignored and replaced; concurrent runs sharing a cache agree; an unusable cache
// directory is a warning, not a failure. FENYX_STATS=1 makes the CLI count what it did.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <thread>

#include "test_support.h"

namespace fenyx::test {
namespace {

struct Stats {
  int hits = -1, misses = -1, corrupt = -1, stored = -1;
};

Stats statsOf(const std::string& err) {
  std::smatch m;
  Stats s;
  if (std::regex_search(err, m,
                        std::regex(R"(cache: (\d+) hits, (\d+) misses, (\d+) corrupt, (\d+) stored)"))) {
    s.hits = std::stoi(m[1]);
    s.misses = std::stoi(m[2]);
    s.corrupt = std::stoi(m[3]);
    s.stored = std::stoi(m[4]);
  }
  return s;
}

class CacheTest : public ::testing::Test {
 protected:
  void SetUp() override { setenv("FENYX_STATS", "1", 1); }
  void TearDown() override { unsetenv("FENYX_STATS"); }

  ProcessResult compile(const fs::path& out, const fs::path& cache, const std::vector<fs::path>& graphs) {
    fs::create_directories(out);  // -o names an existing folder
    std::vector<std::string> args{"compile"};
    for (const fs::path& g : graphs) args.push_back(g.string());
    args.insert(args.end(), {"-o", out.string(), "--cache", cache.string()});
    return fenyx(args);
  }
  std::vector<fs::path> graphs_ = exampleMaterials();
};

std::vector<fs::path> entriesOf(const fs::path& cache) {
  std::vector<fs::path> entries;
  for (const auto& e : fs::recursive_directory_iterator(cache))
    if (e.is_regular_file() && e.path().filename().string().size() == 64) entries.push_back(e.path());
  std::sort(entries.begin(), entries.end());
  return entries;
}

TEST_F(CacheTest, WarmRebuildIsAllHitsAndTouchesNothing) {
  TempDir dir;
  const ProcessResult cold = compile(dir / "out", dir / "cache", graphs_);
  ASSERT_EQ(cold.exitCode, 0) << cold.err;
  const Stats c = statsOf(cold.err);
  EXPECT_EQ(c.hits, 0) << cold.err;
  EXPECT_GT(c.misses, 0) << cold.err;
  EXPECT_EQ(c.stored, c.misses) << cold.err;
  const auto before = readTree(dir / "out");
  std::map<std::string, fs::file_time_type> mtimes;
  for (const auto& [name, bytes] : before) mtimes[name] = fs::last_write_time(dir / "out" / name);

  const ProcessResult warm = compile(dir / "out", dir / "cache", graphs_);
  ASSERT_EQ(warm.exitCode, 0) << warm.err;
  const Stats w = statsOf(warm.err);
  EXPECT_EQ(w.misses, 0) << warm.err;
  EXPECT_EQ(w.hits, c.misses) << warm.err;
  EXPECT_NE(warm.err.find("0 compiled"), std::string::npos) << "no stage reached glslang: " << warm.err;
  EXPECT_EQ(readTree(dir / "out"), before);
  for (const auto& [name, t] : mtimes)
    EXPECT_EQ(fs::last_write_time(dir / "out" / name), t) << name << " was rewritten";

  // The cache serves what a compile without it makes.
  unsetenv("FENYX_STATS");
  TempDir plain;
  std::vector<std::string> args{"compile"};
  for (const fs::path& g : graphs_) args.push_back(g.string());
  args.insert(args.end(), {"-o", plain.path().string()});
  ASSERT_EQ(fenyx(args).exitCode, 0);
  EXPECT_EQ(readTree(plain.path()), before);
}

TEST_F(CacheTest, CorruptEntriesAreDetectedIgnoredAndReplaced) {
  TempDir dir;
  const std::vector<fs::path> one{graphsDir() / "seed_phong.json"};
  ASSERT_EQ(compile(dir / "ref", dir / "cache", one).exitCode, 0);
  const auto reference = readTree(dir / "ref");
  std::vector<fs::path> entries = entriesOf(dir / "cache");
  ASSERT_GE(entries.size(), 4u);
  // Four kinds of damage, one entry each: truncated, a flipped payload bit, emptied, another
  // entry's bytes.
  std::string first, second;
  {
    std::ifstream a(entries[0], std::ios::binary), b(entries[1], std::ios::binary);
    first.assign(std::istreambuf_iterator<char>(a), {});
    second.assign(std::istreambuf_iterator<char>(b), {});
  }
  auto write = [](const fs::path& p, const std::string& bytes) {
    std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
  };
  write(entries[0], first.substr(0, first.size() / 2));
  std::string flipped = second;
  flipped[flipped.size() - 3] ^= 0x10;
  write(entries[1], flipped);
  write(entries[2], "");
  write(entries[3], first);

  const ProcessResult r = compile(dir / "out", dir / "cache", one);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Stats s = statsOf(r.err);
  EXPECT_EQ(s.corrupt, 4) << r.err;
  EXPECT_EQ(s.stored, 4) << r.err;
  EXPECT_EQ(readTree(dir / "out"), reference) << "a corrupt entry reached an output";
  // Replaced: the next run is all hits again.
  const ProcessResult again = compile(dir / "out2", dir / "cache", one);
  ASSERT_EQ(again.exitCode, 0) << again.err;
  EXPECT_EQ(statsOf(again.err).corrupt, 0) << again.err;
  EXPECT_EQ(statsOf(again.err).misses, 0) << again.err;
}

TEST_F(CacheTest, ConcurrentRunsShareOneCache) {
  TempDir dir;
  constexpr int kRuns = 3;
  std::vector<ProcessResult> results(kRuns);
  std::vector<std::thread> runs;
  for (int i = 0; i < kRuns; ++i)
    runs.emplace_back(
        [&, i] { results[i] = compile(dir / ("out" + std::to_string(i)), dir / "cache", graphs_); });
  for (std::thread& t : runs) t.join();
  for (int i = 0; i < kRuns; ++i) ASSERT_EQ(results[i].exitCode, 0) << results[i].err;
  const auto first = readTree(dir / "out0");
  for (int i = 1; i < kRuns; ++i) EXPECT_EQ(readTree(dir / ("out" + std::to_string(i))), first);
  // Only whole entries are left (no temporaries; CACHEDIR.TAG marks the folder for backup tools), and every
  // one of them is served.
  for (const auto& e : fs::recursive_directory_iterator(dir / "cache")) {
    if (!e.is_regular_file() || e.path().filename() == "CACHEDIR.TAG") continue;
    EXPECT_EQ(e.path().filename().string().size(), 64u) << e.path();
  }
  const ProcessResult warm = compile(dir / "warm", dir / "cache", graphs_);
  ASSERT_EQ(warm.exitCode, 0) << warm.err;
  EXPECT_EQ(statsOf(warm.err).misses, 0) << warm.err;
  EXPECT_EQ(statsOf(warm.err).corrupt, 0) << warm.err;
  EXPECT_EQ(readTree(dir / "warm"), first);
}

TEST_F(CacheTest, UnusableCacheDirectoryIsAWarning) {
  TempDir dir;
  std::ofstream(dir / "file") << "not a directory";
  const ProcessResult r = compile(dir / "out", dir / "file", {graphsDir() / "seed_phong.json"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("warning"), std::string::npos) << r.err;
  EXPECT_EQ(readTree(dir / "out").size(), 9u);
}

}  // namespace
}  // namespace fenyx::test
