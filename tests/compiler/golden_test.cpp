// Golden sources: every example material's four sources with dynamic lights, and every example
// scene's fragment sources specialized to its lights, byte for byte against tests/compiler/golden/.
// FENYX_UPDATE_GOLDENS=1 rewrites the files instead (and removes stale ones); see README.md.
#include <gtest/gtest.h>

#include <cstdlib>
#include <set>

#include "test_support.h"

namespace fenyx::test {
namespace {

bool updating() {
  const char* v = std::getenv("FENYX_UPDATE_GOLDENS");
  return v && std::string(v) == "1";
}

// The golden files one example owns: file name -> contents as compiled now.
std::map<std::string, std::string> expectedForMaterial(const fs::path& graph) {
  CompileOptions options;
  options.lights = dynamicLights();
  options.spirv = false;
  CompileResult r = compileFile(graph.string(), options);
  if (!r.output) throw std::runtime_error(graph.string() + " does not compile:\n" + r.diags.format());
  std::map<std::string, std::string> files;
  for (const auto& [suffix, text] : sourcesOf(*r.output)) files[r.output->name + "." + suffix] = text;
  return files;
}

std::map<std::string, std::string> expectedForScene(const fs::path& scene) {
  const SceneLights lights = readSceneLights(scene);
  CompileOptions options;
  options.lights = staticLights(lights.types);
  options.spirv = false;
  CompileResult r = compileFile(lights.material.string(), options);
  if (!r.output)
    throw std::runtime_error(lights.material.string() + " does not compile:\n" + r.diags.format());
  const std::string stem = exampleName(scene);
  return {{stem + ".static.frag.glsl", r.output->source(Stage::Fragment, Language::Glsl)},
          {stem + ".static.ps.hlsl", r.output->source(Stage::Fragment, Language::Hlsl)}};
}

// The first differing line, for a readable failure.
std::string firstDifference(const std::string& expected, const std::string& actual) {
  size_t line = 1, a = 0, b = 0;
  while (a < expected.size() || b < actual.size()) {
    const size_t ea = expected.find('\n', a), eb = actual.find('\n', b);
    const std::string la = expected.substr(a, ea == std::string::npos ? std::string::npos : ea - a);
    const std::string lb = actual.substr(b, eb == std::string::npos ? std::string::npos : eb - b);
    if (la != lb || (ea == std::string::npos) != (eb == std::string::npos))
      return "line " + std::to_string(line) + ":\n  golden: " + la + "\n  now:    " + lb;
    if (ea == std::string::npos) break;
    a = ea + 1;
    b = eb + 1;
    ++line;
  }
  return "(identical lines; the files differ in their last newline)";
}

void compareOrUpdate(const std::map<std::string, std::string>& files) {
  for (const auto& [name, text] : files) {
    const fs::path golden = kGoldenDir / name;
    if (updating()) {
      writeFile(golden, text);
      continue;
    }
    ASSERT_TRUE(fs::exists(golden)) << golden
                                    << " is missing; run the tests with FENYX_UPDATE_GOLDENS=1 to create it";
    const std::string want = readFile(golden);
    EXPECT_TRUE(want == text)
        << name << " differs from its golden file, first at " << firstDifference(want, text)
        << "\n(if the change is intended, rerun with FENYX_UPDATE_GOLDENS=1 and review the diff)";
  }
}

class GoldenMaterial : public ::testing::TestWithParam<fs::path> {};
class GoldenScene : public ::testing::TestWithParam<fs::path> {};

TEST_P(GoldenMaterial, DynamicSourcesMatch) {
  const auto files = expectedForMaterial(GetParam());
  ASSERT_GE(files.size(), 2u);  // vertex and fragment (and geometry), or compute
  compareOrUpdate(files);
}

TEST_P(GoldenScene, StaticFragmentSourcesMatch) {
  const auto files = expectedForScene(GetParam());
  compareOrUpdate(files);
}

std::string nameOf(const ::testing::TestParamInfo<fs::path>& info) {
  std::string s = exampleName(info.param);
  for (char& c : s)
    if (!isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(Examples, GoldenMaterial, ::testing::ValuesIn(exampleMaterials()), nameOf);
INSTANTIATE_TEST_SUITE_P(PostProcess, GoldenMaterial, ::testing::ValuesIn(examplePostProcesses()), nameOf);
INSTANTIATE_TEST_SUITE_P(Examples, GoldenScene, ::testing::ValuesIn(exampleScenes()), nameOf);

// Static sources differ from dynamic ones (the light loop is gone), so the goldens test something.
TEST(Golden, StaticSourcesAreSpecialized) {
  const auto scenes = exampleScenes();
  ASSERT_FALSE(scenes.empty());
  for (const fs::path& scene : scenes) {
    const auto files = expectedForScene(scene);
    const std::string& glsl = files.at(exampleName(scene) + ".static.frag.glsl");
    EXPECT_EQ(glsl.find("for (uint li"), std::string::npos) << scene;
    EXPECT_EQ(glsl.find("[li]"), std::string::npos) << scene;
    // The light arrays have one entry per light of the scene (an unlit material has none).
    const size_t lights = readSceneLights(scene).types.size();
    if (lights == 0) continue;
    EXPECT_NE(glsl.find("vec4 lightDiffuse[" + std::to_string(lights) + "];"), std::string::npos) << scene;
  }
  for (const fs::path& graph : exampleMaterials()) {
    const auto files = expectedForMaterial(graph);
    for (const auto& [name, text] : files) {
      if (name.ends_with(".frag.glsl") && text.find("light") != std::string::npos) {
        EXPECT_NE(text.find("for (uint li = 0u; li < min(lightCount, 8u); ++li)"), std::string::npos) << name;
      }
    }
  }
}

// The golden directory holds exactly the files of the current examples: no stale ones.
TEST(Golden, NoStaleFiles) {
  std::set<std::string> wanted;
  for (const fs::path& g : exampleMaterials())
    for (const auto& [name, text] : expectedForMaterial(g)) wanted.insert(name);
  for (const fs::path& g : examplePostProcesses())
    for (const auto& [name, text] : expectedForMaterial(g)) wanted.insert(name);
  for (const fs::path& s : exampleScenes())
    for (const auto& [name, text] : expectedForScene(s)) wanted.insert(name);
  std::set<std::string> present;
  if (fs::exists(kGoldenDir))
    for (const auto& e : fs::directory_iterator(kGoldenDir)) present.insert(e.path().filename().string());
  for (const std::string& name : present) {
    if (wanted.count(name)) continue;
    if (updating()) {
      fs::remove(kGoldenDir / name);
      continue;
    }
    ADD_FAILURE() << "stale golden file " << name
                  << " (no example produces it; FENYX_UPDATE_GOLDENS=1 removes it)";
  }
  if (!updating()) {
    for (const std::string& name : wanted) EXPECT_TRUE(present.count(name)) << "missing golden file " << name;
  }
}

}  // namespace
}  // namespace fenyx::test
