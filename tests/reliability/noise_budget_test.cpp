// The CPU render budget (docs/reliability.md sections 8 and 14) weighs the noise ops by what the
// interpreter spends on them: an fbm of 3D cellular noise is one IR instruction but a loop over
// octaves x 27 cells, so counting it as one would let a render run hundreds of times past the
// budget. A scene that the plain instruction count would admit is refused before it starts.
#include <gtest/gtest.h>

#include "driver/budgets.h"
#include "driver/compile.h"
#include "support.h"

namespace fenyx::reliability {
namespace {

constexpr const char* kFbmMaterial = R"({"fenyx": 1, "name": "noisy", "nodes": {
  "p": {"op": "world_position"},
  "n": {"op": "fbm", "octaves": 8, "noise": "cellular", "inputs": {"p": "p"}},
  "c": {"op": "combine", "inputs": {"x": "n", "y": "n", "z": "n", "w": 1}}}, "output": "c"})";

TEST(NoiseBudget, CpuWorkWeighsEachNoiseOpByItsCost) {
  TempDir dir;
  writeFile(dir / "noisy.json", kFbmMaterial);
  DiagnosticList diags;
  std::optional<Material> m = loadMaterial((dir / "noisy.json").string(), diags);
  ASSERT_TRUE(m) << diags.format();
  const uint64_t plain = budgets::unrolledInstructionCount(m->module, 0);
  const uint64_t weighed = budgets::unrolledCpuWork(m->module, 0);
  // The fbm weighs 8 octaves x (3D cellular's 80 + 1); every other instruction 1.
  ASSERT_EQ(weighed, plain - 1 + 8 * 81) << "(the render below would run for long without the weights)";

  // An image the plain count would admit, but not the weighed one.
  const uint64_t width = 16384, height = budgets::kMaxCpuRenderWork / (width * weighed) + 1;
  ASSERT_LE(height, 16384u);
  ASSERT_LT(width * height * plain, budgets::kMaxCpuRenderWork) << "the plain count would admit it";
  const std::string scene = (dir / "s.scene.json").string();
  writeFile(scene, R"({"fenyx": 1, "material": "noisy.json", "mesh": "plane", "width": )" +
                       std::to_string(width) + R"(, "height": )" + std::to_string(height) +
                       R"(, "camera": {"eye": [0, 0, 4], "perspective": {"fov_y_deg": 45}}})");
  ChildResult r = run({kFenyx, "render", scene, "--via", "cpu", "-o", (dir / "s.png").string()});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find(std::to_string(weighed) + " fragment instructions"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("over the budget of"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "s.png"));
}

}  // namespace
}  // namespace fenyx::reliability
