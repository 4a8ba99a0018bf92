// Generated code holds no dead statement: every temporary that a stage of an example material
// declares is read after its declaration (the printer checks what it prints, not only the IR).
#include <gtest/gtest.h>

#include <regex>

#include "test_support.h"

namespace fenyx::test {
namespace {

void expectEveryTemporaryRead(const std::string& what, const std::string& source) {
  static const std::regex declaration(R"((?:float|vec|float\d|vec\d|bool|uint)\w* (t\d+_\w+) = )");
  for (auto it = std::sregex_iterator(source.begin(), source.end(), declaration);
       it != std::sregex_iterator(); ++it) {
    const std::string name = (*it)[1];
    const std::regex use("\\b" + name + "\\b");
    const std::string after = source.substr(size_t(it->position() + it->length()));
    EXPECT_TRUE(std::regex_search(after, use)) << what << " declares " << name << " and never reads it";
  }
}

class NoDeadStatement : public ::testing::TestWithParam<fs::path> {};

TEST_P(NoDeadStatement, EveryTemporaryIsRead) {
  CompileOptions options;
  options.spirv = false;
  for (const LightConfig& lights : {dynamicLights(), staticLights({0, 1, 2})}) {
    options.lights = lights;
    CompileResult r = compileFile(GetParam().string(), options);
    ASSERT_TRUE(r.output) << r.diags.format();
    for (const StageOutput& s : r.output->stages)
      expectEveryTemporaryRead(GetParam().filename().string() + " " + stageInfo(s.stage).name, s.source);
  }
}

std::string nameOf(const ::testing::TestParamInfo<fs::path>& info) {
  return exampleName(info.param);
}

INSTANTIATE_TEST_SUITE_P(Examples, NoDeadStatement, ::testing::ValuesIn(exampleMaterials()), nameOf);

}  // namespace
}  // namespace fenyx::test
