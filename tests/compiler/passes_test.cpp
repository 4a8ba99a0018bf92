// Each IR pass on a module written as text, compared with the module it must give (as Tint tests
// its transforms), the pass pipeline's names and rules, and `fenyx compile --passes / --dump-ir`.
#include "passes/passes.h"

#include <gtest/gtest.h>

#include "ir/ir_text.h"
#include "test_support.h"

namespace fenyx::test {
namespace {

ir::Module parse(const std::string& text) {
  std::string error;
  std::optional<ir::Module> m = ir::parseIr(text, error);
  EXPECT_TRUE(m) << error;
  return m ? std::move(*m) : ir::Module{};
}

std::string run(const std::string& in, const std::vector<std::string>& names,
                const passes::PipelineOptions& options = {}) {
  EXPECT_EQ(passes::checkPassList(names, options), "");
  return ir::dump(passes::runPasses(parse(in), names, options));
}

TEST(IrText, DumpOfAParsedModuleIsItsText) {
  const std::string text = R"(%0: float4 = parameter diffuseColor
%1: float3 = swizzle %0 xyz
%4: float3 = light_sum %3
  %2: float3 = light_field direction
  %3: float3 = multiply %1, %2
%5: bool = constant [1]
%6: float3 = light_uniform light3.position
%7: float3 = select %5, %4, %6
output %7
)";
  EXPECT_EQ(ir::dump(parse(text)), text);
}

TEST(IrText, ErrorsNameTheLine) {
  std::string error;
  EXPECT_FALSE(ir::parseIr("%0: float = constant [1]\n%0: float = constant [2]\noutput %0\n", error));
  EXPECT_EQ(error, "line 2: %0 is defined twice");
  EXPECT_FALSE(ir::parseIr("%0: float = frobnicate\noutput %0\n", error));
  EXPECT_EQ(error, "line 1: unknown op 'frobnicate'");
  EXPECT_FALSE(ir::parseIr("%0: float = sin %1\noutput %0\n", error));
  EXPECT_EQ(error, "an argument names %1, which is not defined");
  EXPECT_FALSE(ir::parseIr("%1: float = constant [1]\noutput %1\n", error));
  EXPECT_EQ(error, "%0 is never defined (values are numbered 0..N-1)");
}

TEST(FoldConstants, EvaluatesPureOpsAndDropsIdentities) {
  EXPECT_EQ(run(R"(%0: float3 = world_position
%1: float = constant [1]
%2: float3 = splat %1
%3: float3 = multiply %0, %2
%4: float = constant [2]
%5: float = constant [3]
%6: float = add %4, %5
%7: float3 = splat %6
%8: float3 = add %3, %7
output %8
)",
                {"fold-constants"}),
            R"(%0: float3 = world_position
%1: float = constant [1]
%2: float3 = constant [1, 1, 1]
%3: float = constant [2]
%4: float = constant [3]
%5: float = constant [5]
%6: float3 = constant [5, 5, 5]
%7: float3 = add %0, %6
output %7
)");
}

TEST(FoldConstants, PicksTheSideOfAConstantSelectAndLeavesNonFiniteValuesToTheGpu) {
  EXPECT_EQ(run(R"(%0: bool = constant [0]
%1: float = constant [0]
%2: float = log %1
%3: float3 = world_position
%4: float = length %3
%5: float = select %0, %2, %4
%6: float = add %2, %5
output %6
)",
                {"fold-constants", "dce"}),
            R"(%0: float = constant [0]
%1: float = log %0
%2: float3 = world_position
%3: float = length %2
%4: float = add %1, %3
output %4
)");
}

TEST(Cse, OneValuePerDistinctOperation) {
  EXPECT_EQ(run(R"(%0: float3 = world_position
%1: float3 = normalize %0
%2: float3 = normalize %0
%3: float3 = add %1, %2
output %3
)",
                {"cse"}),
            R"(%0: float3 = world_position
%1: float3 = normalize %0
%2: float3 = add %1, %1
output %2
)");
}

TEST(Cse, ConstantsAreTheSameOnlyWhenTheirBitsAre) {
  // 1 / 0 is +inf and 1 / -0 is -inf: merging the zeros would change the result.
  const std::string text = R"(%0: float = constant [0]
%1: float = constant [-0]
%2: float = constant [1]
%3: float = divide %2, %0
%4: float = divide %2, %1
%5: float = subtract %3, %4
output %5
)";
  EXPECT_EQ(run(text, {"cse"}), text);
}

TEST(Dce, KeepsOnlyWhatTheOutputNeeds) {
  EXPECT_EQ(run(R"(%0: float3 = world_position
%1: float3 = normalize %0
%2: float = length %0
%3: float3 = sin %1
output %1
)",
                {"dce"}),
            R"(%0: float3 = world_position
%1: float3 = normalize %0
output %1
)");
}

TEST(UnrollLights, OneCopyOfTheBlockPerLightWithItsTypeAsAConstant) {
  passes::PipelineOptions options;
  options.staticLights = true;
  options.lightTypes = {LightType::Spot, LightType::Directional};
  EXPECT_EQ(run(R"(%0: float = constant [1]
%4: float = light_sum %3
  %1: float = light_field type
  %2: float = light_field cos_outer
  %3: float = add %1, %2
output %4
)",
                {"unroll-lights"}, options),
            R"(%0: float = constant [1]
%1: float = constant [2]
%2: float = light_uniform light0.cos_outer
%3: float = add %1, %2
%4: float = constant [0]
%5: float = light_uniform light1.cos_outer
%6: float = add %4, %5
%7: float = add %3, %6
output %7
)");
}

TEST(Pipeline, DefaultListsAndTheRulesOfAChosenOne) {
  passes::PipelineOptions dynamic, fixed, unoptimized;
  fixed.staticLights = true;
  unoptimized.optimize = false;
  using Names = std::vector<std::string>;
  EXPECT_EQ(passes::defaultPassNames(dynamic), (Names{"fold-constants", "cse", "fold-constants", "dce"}));
  EXPECT_EQ(passes::defaultPassNames(fixed),
            (Names{"unroll-lights", "fold-constants", "cse", "fold-constants", "dce"}));
  EXPECT_EQ(passes::defaultPassNames(unoptimized), (Names{"dce"}));
  EXPECT_EQ(passes::checkPassList({"dce", "inline"}, dynamic),
            "unknown pass 'inline' (passes: unroll-lights, fold-constants, cse, dce)");
  EXPECT_EQ(passes::checkPassList({"unroll-lights"}, dynamic),
            "unroll-lights needs static lights (--scene, or render --lights static)");
  EXPECT_EQ(passes::checkPassList({"dce"}, fixed),
            "with static lights the pass list must start with unroll-lights, once");
  EXPECT_EQ(passes::checkPassList({}, dynamic), "");
}

TEST(PassesCli, DumpIrPrintsTheModuleAfterEachPass) {
  TempDir out;
  const ProcessResult r =
      fenyx({"compile", (graphsDir() / "seed_phong.json").string(), "-o", out.path().string(), "--dump-ir"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  size_t at = 0;
  for (const char* heading :
       {"; 'seed_phong': as built\n", "; 'seed_phong': after fold-constants\n", "; 'seed_phong': after cse\n",
        "; 'seed_phong': after fold-constants\n", "; 'seed_phong': after dce\n"}) {
    at = r.out.find(heading, at);
    ASSERT_NE(at, std::string::npos) << heading << " missing or out of order in:\n" << r.out;
  }
  EXPECT_NE(r.out.find("= light_sum %", at), std::string::npos) << "the last dump lists the light loop";
}

TEST(PassesCli, AChosenListCompilesAndABadOneIsAUsageError) {
  TempDir out;
  const std::string graph = (graphsDir() / "seed_phong.json").string();
  ProcessResult r = fenyx({"compile", graph, "-o", out.path().string(), "--passes", "dce"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string unfolded = readFile(out.path() / "seed_phong.frag.glsl");
  r = fenyx({"compile", graph, "-o", out.path().string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_GT(unfolded.size(), readFile(out.path() / "seed_phong.frag.glsl").size())
      << "without folding and CSE the fragment stage has more statements";

  TempDir empty;
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{"--passes", "fold-constants,bogus"},
        {"--passes", ""},
        {"--passes", "unroll-lights"},
        {"--passes", "dce", "--scene", (graphsDir() / "seed_spot.scene.json").string()}}) {
    std::vector<std::string> args{"compile", graph, "-o", empty.path().string()};
    args.insert(args.end(), extra.begin(), extra.end());
    r = fenyx(args);
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_EQ(r.err.rfind("fenyx: --passes: ", 0), 0u) << r.err;
    EXPECT_TRUE(readTree(empty.path()).empty()) << "nothing written";
  }
}

}  // namespace
}  // namespace fenyx::test
