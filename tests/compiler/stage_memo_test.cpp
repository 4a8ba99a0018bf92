// The in-process memo of compiled stages (compiler/spirv/stage_memo.h): a stage compiled again
// returns the words of the first compile, which are the words the steps give on their own; any
// other stage, language or optimize setting misses; failures are not kept; the memo stays within
// its budget, dropping the least recently used entries; threads compiling one stage agree. And the
// validator's message for a module it rejects.
#include "spirv/stage_memo.h"

#include <gtest/gtest.h>

#include <thread>

#include "spirv/spirv.h"

namespace fenyx {
namespace {

const std::string kFragment =
    "#version 440\nlayout(location = 0) in vec3 n;\nlayout(location = 0) out vec4 c;\n"
    "void main() { vec3 m = normalize(n); c = vec4(m * 0.5 + 0.5, 1.0); }\n";

class StageMemoTest : public ::testing::Test {
 protected:
  void SetUp() override { StageMemo::process().clear(); }
  void TearDown() override { StageMemo::process().clear(); }
};

TEST_F(StageMemoTest, AHitReturnsTheWordsOfTheStepsOnTheirOwn) {
  // The steps of compileToSpirv, none of which consults the memo.
  SpirvResult steps = glslangToSpirv(kFragment, Stage::Fragment, Language::Glsl);
  ASSERT_TRUE(steps.ok) << steps.log;
  std::string log;
  ASSERT_TRUE(optimizeSpirv(steps.words, Language::Glsl, Stage::Fragment, log)) << log;

  const SpirvResult first = compileToSpirv(kFragment, Stage::Fragment, Language::Glsl, true);
  ASSERT_TRUE(first.ok) << first.log;
  EXPECT_EQ(StageMemo::process().entries(), 1u);
  const SpirvResult again = compileToSpirv(kFragment, Stage::Fragment, Language::Glsl, true);
  ASSERT_TRUE(again.ok);
  EXPECT_EQ(again.words, steps.words);
  EXPECT_EQ(first.words, steps.words);
  EXPECT_EQ(StageMemo::process().entries(), 1u);  // a hit adds nothing
}

TEST_F(StageMemoTest, AnotherSettingMisses) {
  const SpirvResult optimized = compileToSpirv(kFragment, Stage::Fragment, Language::Glsl, true);
  const SpirvResult plain = compileToSpirv(kFragment, Stage::Fragment, Language::Glsl, false);
  ASSERT_TRUE(optimized.ok && plain.ok);
  EXPECT_EQ(StageMemo::process().entries(), 2u);
  // glslang's own module still has the local variables spirv-opt removes.
  EXPECT_GT(plain.words.size(), optimized.words.size());

  StageMemo memo(1 << 20);
  memo.store(kFragment, Stage::Fragment, Language::Glsl, true, optimized.words);
  EXPECT_TRUE(memo.find(kFragment, Stage::Fragment, Language::Glsl, true));
  EXPECT_FALSE(memo.find(kFragment, Stage::Fragment, Language::Glsl, false));
  EXPECT_FALSE(memo.find(kFragment, Stage::Vertex, Language::Glsl, true));
  EXPECT_FALSE(memo.find(kFragment, Stage::Fragment, Language::Hlsl, true));
  EXPECT_FALSE(memo.find(kFragment + " ", Stage::Fragment, Language::Glsl, true));
}

TEST_F(StageMemoTest, AFailureIsNotKept) {
  const std::string broken = "#version 440\nvoid main() { undeclared = 1.0; }\n";
  for (int i = 0; i < 2; ++i) {
    const SpirvResult r = compileToSpirv(broken, Stage::Fragment, Language::Glsl, true);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.log.find("undeclared"), std::string::npos) << r.log;  // glslang ran again
  }
  EXPECT_EQ(StageMemo::process().entries(), 0u);
}

TEST_F(StageMemoTest, StaysWithinItsBudgetDroppingTheLeastRecentlyUsed) {
  // Each entry: a 12-byte source, 4 bytes of settings and 100 words, 416 bytes; 8 x 416 hold eight
  // (and an entry may take an eighth of the budget).
  constexpr size_t kEntry = 416;
  StageMemo memo(8 * kEntry);
  const std::vector<uint32_t> words(100, 7);
  auto source = [](int i) { return "source " + std::to_string(i) + "...."; };
  for (int i = 0; i < 8; ++i) memo.store(source(i), Stage::Fragment, Language::Glsl, true, words);
  EXPECT_EQ(memo.entries(), 8u);
  EXPECT_EQ(memo.bytes(), 8 * kEntry);
  ASSERT_TRUE(memo.find(source(0), Stage::Fragment, Language::Glsl, true));  // 1 is now the oldest
  memo.store(source(8), Stage::Fragment, Language::Glsl, true, words);
  EXPECT_EQ(memo.entries(), 8u);
  EXPECT_EQ(memo.bytes(), 8 * kEntry);
  EXPECT_FALSE(memo.find(source(1), Stage::Fragment, Language::Glsl, true));
  for (int i : {0, 2, 3, 4, 5, 6, 7, 8})
    EXPECT_TRUE(memo.find(source(i), Stage::Fragment, Language::Glsl, true));
  // Over an eighth of the budget: never kept.
  StageMemo small(8 * kEntry - 1);
  small.store(source(0), Stage::Fragment, Language::Glsl, true, words);
  EXPECT_EQ(small.entries(), 0u);
}

TEST_F(StageMemoTest, ForgetDropsTheEntriesOfOneStage) {
  StageMemo memo(1 << 20);
  const std::vector<uint32_t> words(10, 1);
  memo.store("a", Stage::Vertex, Language::Glsl, true, words);
  memo.store("a", Stage::Fragment, Language::Glsl, true, words);
  memo.store("b", Stage::Fragment, Language::Hlsl, true, words);
  memo.forget(Stage::Fragment);
  EXPECT_EQ(memo.entries(), 1u);
  EXPECT_EQ(memo.bytes(), 1 + 4 + 10 * sizeof(uint32_t));
  EXPECT_TRUE(memo.find("a", Stage::Vertex, Language::Glsl, true));
  EXPECT_FALSE(memo.find("a", Stage::Fragment, Language::Glsl, true));
}

TEST_F(StageMemoTest, ThreadsCompilingOneStageAgree) {
  std::vector<SpirvResult> results(4);
  std::vector<std::thread> threads;
  for (SpirvResult& r : results)
    threads.emplace_back([&r] { r = compileToSpirv(kFragment, Stage::Fragment, Language::Glsl, true); });
  for (std::thread& t : threads) t.join();
  for (const SpirvResult& r : results) {
    ASSERT_TRUE(r.ok) << r.log;
    EXPECT_EQ(r.words, results[0].words);
  }
  EXPECT_EQ(StageMemo::process().entries(), 1u);
}

// validateSpirv runs spirv-val without friendly names first (stage_memo.h's neighbour in
// spirv.cpp says why); a module it rejects still gets the message with the names.
TEST(ValidateSpirv, ARejectedModuleIsNamedInTheMessage) {
  const SpirvResult r = glslangToSpirv(kFragment, Stage::Fragment, Language::Glsl);
  ASSERT_TRUE(r.ok) << r.log;
  std::vector<uint32_t> words = r.words;
  std::string log;
  ASSERT_TRUE(validateSpirv(words, log)) << log;
  // Point the entry point at the void type: no longer a function.
  uint32_t voidId = 0;
  size_t entry = 0;
  for (size_t i = 5; i < words.size(); i += words[i] >> 16) {
    if ((words[i] & 0xffff) == 19) voidId = words[i + 1];  // OpTypeVoid
    if ((words[i] & 0xffff) == 15) entry = i;              // OpEntryPoint
  }
  ASSERT_NE(voidId, 0u);
  ASSERT_NE(entry, 0u);
  words[entry + 2] = voidId;
  EXPECT_FALSE(validateSpirv(words, log));
  EXPECT_NE(log.find("spirv-val: "), std::string::npos) << log;
  EXPECT_NE(log.find("[%void]"), std::string::npos) << log;  // the friendly name of the id
}

}  // namespace
}  // namespace fenyx
