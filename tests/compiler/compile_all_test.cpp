// compileAllToSpirv (compiler/spirv/spirv.h): several stages phase by phase give, in order, the
// results compileToSpirv gives on each in turn: the same words for every success, memo hits among
// them, and for a stage that fails the same message while the stages beside it still succeed.
#include <gtest/gtest.h>

#include "spirv/spirv.h"
#include "spirv/stage_memo.h"

namespace fenyx {
namespace {

const std::string kGlslFragment =
    "#version 440\nlayout(location = 0) in vec3 n;\nlayout(location = 0) out vec4 c;\n"
    "void main() { vec3 m = normalize(n); c = vec4(m * 0.5 + 0.5, 1.0); }\n";
const std::string kHlslFragment =
    "float4 main(float3 n : TEXCOORD0) : SV_Target0 { float3 m = normalize(n); return float4(m, 1); }\n";
const std::string kGlslVertex =
    "#version 440\nlayout(location = 0) in vec3 p;\nvoid main() { gl_Position = vec4(p * 2.0, 1.0); }\n";
const std::string kBroken = "#version 440\nvoid main() { undeclared = 1.0; }\n";

class CompileAllTest : public ::testing::Test {
 protected:
  void SetUp() override { StageMemo::process().clear(); }
  void TearDown() override { StageMemo::process().clear(); }
};

TEST_F(CompileAllTest, GivesWhatEachStageInTurnGives) {
  const std::vector<StageRequest> stages = {{&kGlslVertex, Stage::Vertex, Language::Glsl},
                                            {&kGlslFragment, Stage::Fragment, Language::Glsl},
                                            {&kHlslFragment, Stage::Fragment, Language::Hlsl}};
  for (bool optimize : {true, false}) {
    std::vector<SpirvResult> inTurn;
    for (const StageRequest& s : stages)
      inTurn.push_back(compileToSpirv(*s.source, s.stage, s.language, optimize));
    StageMemo::process().clear();
    const std::vector<SpirvResult> all = compileAllToSpirv(stages, optimize);
    ASSERT_EQ(all.size(), stages.size());
    for (size_t i = 0; i < stages.size(); ++i) {
      ASSERT_TRUE(all[i].ok) << all[i].log;
      EXPECT_FALSE(all[i].words.empty());
      EXPECT_EQ(all[i].words, inTurn[i].words) << "stage " << i << (optimize ? ", optimized" : "");
    }
    EXPECT_EQ(StageMemo::process().entries(), stages.size());  // each kept for the next compile
    StageMemo::process().clear();
  }
}

TEST_F(CompileAllTest, AMemoHitBesideNewStagesKeepsItsPlace) {
  const SpirvResult vertex = compileToSpirv(kGlslVertex, Stage::Vertex, Language::Glsl, true);
  ASSERT_TRUE(vertex.ok) << vertex.log;
  ASSERT_EQ(StageMemo::process().entries(), 1u);
  const std::vector<SpirvResult> all = compileAllToSpirv(
      {{&kGlslFragment, Stage::Fragment, Language::Glsl}, {&kGlslVertex, Stage::Vertex, Language::Glsl}},
      true);
  ASSERT_EQ(all.size(), 2u);
  ASSERT_TRUE(all[0].ok && all[1].ok);
  EXPECT_EQ(all[1].words, vertex.words);
  EXPECT_NE(all[0].words, vertex.words);
  EXPECT_EQ(StageMemo::process().entries(), 2u);  // the new one kept, the hit not kept twice
}

TEST_F(CompileAllTest, AFailureIsReportedAndTheOthersStillCompile) {
  const SpirvResult alone = compileToSpirv(kBroken, Stage::Fragment, Language::Glsl, true);
  ASSERT_FALSE(alone.ok);
  const std::vector<SpirvResult> all = compileAllToSpirv({{&kGlslFragment, Stage::Fragment, Language::Glsl},
                                                          {&kBroken, Stage::Fragment, Language::Glsl},
                                                          {&kHlslFragment, Stage::Fragment, Language::Hlsl}},
                                                         true);
  ASSERT_EQ(all.size(), 3u);
  EXPECT_TRUE(all[0].ok) << all[0].log;
  EXPECT_FALSE(all[1].ok);
  EXPECT_EQ(all[1].log, alone.log);
  EXPECT_EQ(all[1].errorLine, alone.errorLine);
  EXPECT_NE(all[1].log.find("undeclared"), std::string::npos) << all[1].log;
  EXPECT_TRUE(all[2].ok) << all[2].log;
  EXPECT_EQ(StageMemo::process().entries(), 2u);  // not the failure
}

TEST_F(CompileAllTest, NoStagesIsNoResults) {
  EXPECT_TRUE(compileAllToSpirv({}, true).empty());
}

}  // namespace
}  // namespace fenyx
