// Replays the fuzzers' inputs through the same entry points as the libFuzzer executables
// (fuzz/targets), without libFuzzer: every regression input (fuzz/regressions/TARGET: a crash,
// hang or check failure the fuzzers found, fixed since) and every seed (fuzz/corpus/TARGET).
// Under the ASan/UBSan build of scripts/test-all.sh this also replays them with the sanitizers.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>

#include "fuzz_targets.h"
#include "support.h"

namespace fenyx::reliability {
namespace {

using Target = std::string (*)(const uint8_t*, size_t);

std::vector<fs::path> inputsIn(const fs::path& dir) {
  std::vector<fs::path> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename().string()[0] != '.' && e.path().filename() != "README.md")
      out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

void replay(const std::string& target, Target fn, const std::string& folder, size_t minimum) {
  const std::vector<fs::path> inputs = inputsIn(kSourceDir / "fuzz" / folder / target);
  EXPECT_GE(inputs.size(), minimum) << "fuzz/" << folder << "/" << target;
  for (const fs::path& p : inputs) {
    const std::string data = readFile(p);
    const auto begin = std::chrono::steady_clock::now();
    const std::string bug = fn(reinterpret_cast<const uint8_t*>(data.data()), data.size());
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    EXPECT_EQ(bug, "") << p;
    // A hang the fuzzer found must stay fixed: no single input takes long.
    EXPECT_LT(seconds, 10.0) << p;
  }
}

// A graph regression replays in every compile mode, not only the one its size picks.
std::string graphAllModes(const uint8_t* data, size_t size) {
  for (int mode = 0; mode < 3; ++mode)
    if (std::string bug = fuzz::runGraphMode(data, size, mode); !bug.empty())
      return "mode " + std::to_string(mode) + ": " + bug;
  return {};
}

TEST(FuzzRegression, GraphRegressions) {
  replay("graph", graphAllModes, "regressions", 1);
}
TEST(FuzzRegression, SceneRegressions) {
  replay("scene", fuzz::runScene, "regressions", 0);
}
TEST(FuzzRegression, MeshImageRegressions) {
  replay("mesh_image", fuzz::runMeshImage, "regressions", 0);
}
TEST(FuzzRegression, GraphSeeds) {
  replay("graph", fuzz::runGraph, "corpus", 10);
}
TEST(FuzzRegression, SceneSeeds) {
  replay("scene", fuzz::runScene, "corpus", 5);
}
TEST(FuzzRegression, MeshImageSeeds) {
  replay("mesh_image", fuzz::runMeshImage, "corpus", 5);
}

}  // namespace
}  // namespace fenyx::reliability
