// Every emitted source of every example (dynamic lights, and static for every scene) compiles
// standalone with glslangValidator exactly as formats-v1 section 3 says, every .spv that
// `fenyx compile` writes passes spirv-val, and the CLI writes the sources the goldens hold. The
// vertex stage, shared by every material that reads the same varyings, compiles once per variant.
#include <gtest/gtest.h>

#include <set>

#include "test_support.h"

namespace fenyx::test {
namespace {

const char* const kSourceSuffixes[] = {"vert.glsl", "frag.glsl", "vs.hlsl", "ps.hlsl"};
const char* const kSpirvSuffixes[] = {"glsl.vert.spv", "glsl.frag.spv", "hlsl.vert.spv", "hlsl.frag.spv"};

// The -S name glslangValidator takes for a source of ours, and the .spv it then writes.
std::string stageOfSource(const std::string& name) {
  for (const auto& [suffix, stage] :
       {std::pair{".vert.glsl", "vert"}, std::pair{".vs.hlsl", "vert"}, std::pair{".geom.glsl", "geom"},
        std::pair{".gs.hlsl", "geom"}, std::pair{".comp.glsl", "comp"}, std::pair{".cs.hlsl", "comp"}})
    if (name.ends_with(suffix)) return stage;
  return "frag";
}

// The per-material stages other than vertex and fragment that `fenyx compile` wrote into dir.
std::vector<fs::path> otherStageFiles(const fs::path& dir, const std::string& stem) {
  std::vector<fs::path> files;
  for (const char* suffix : {".geom.glsl", ".gs.hlsl", ".comp.glsl", ".cs.hlsl", ".glsl.geom.spv",
                             ".hlsl.geom.spv", ".glsl.comp.spv", ".hlsl.comp.spv"})
    if (fs::exists(dir / (stem + suffix))) files.push_back(dir / (stem + suffix));
  return files;
}

// glslangValidator, run in a scratch directory (it writes vert.spv / frag.spv into its cwd).
void expectStandaloneCompile(const fs::path& source, const fs::path& scratch) {
  const std::string name = source.filename().string();
  std::vector<std::string> argv{kGlslangValidator, "-V"};
  const std::string stage = stageOfSource(name);
  if (name.ends_with(".hlsl")) argv.insert(argv.end(), {"-D", "-e", "main", "-S", stage});
  argv.push_back(source.string());
  const ProcessResult r = run(argv, scratch);
  EXPECT_EQ(r.exitCode, 0) << "glslangValidator rejects " << name << ":\n" << r.out << r.err;
  // It compiled to what the stage says.
  const fs::path spv = scratch / (stage + ".spv");
  EXPECT_TRUE(fs::exists(spv)) << name;
  fs::remove(spv);
}

void expectValid(const fs::path& spv) {
  ASSERT_TRUE(fs::exists(spv)) << spv;
  EXPECT_GT(fs::file_size(spv), 20u) << spv;
  const ProcessResult r = run({kSpirvVal, "--target-env", "vulkan1.1", spv.string()});
  EXPECT_EQ(r.exitCode, 0) << "spirv-val rejects " << spv.filename() << ":\n" << r.out << r.err;
}

// Geometry and compute stages: each source standalone, each .spv valid, and the layout lists exactly
// the stages whose files were written.
void expectOtherStages(const fs::path& dir, const std::string& stem, const fs::path& scratch) {
  const std::string layout = readFile(dir / (stem + ".layout.json"));
  for (const char* stage : {"geometry", "compute"}) {
    const bool listed = layout.find(std::string("\"stage\": \"") + stage + "\"") != std::string::npos;
    const bool written =
        fs::exists(dir / (stem + (std::string(stage) == "geometry" ? ".geom.glsl" : ".comp.glsl")));
    EXPECT_EQ(listed, written) << stem << ": " << stage;
  }
  for (const fs::path& f : otherStageFiles(dir, stem)) {
    if (f.extension() == ".spv")
      expectValid(f);
    else
      expectStandaloneCompile(f, scratch);
  }
}

std::string nameOf(const ::testing::TestParamInfo<fs::path>& info) {
  return exampleName(info.param);
}

// The sources the library gives for one configuration.
CompiledMaterial sourcesFor(const fs::path& graph, const LightConfig& lights) {
  CompileOptions options;
  options.spirv = false;
  options.lights = lights;
  const CompileResult r = compileFile(graph.string(), options);
  if (!r.output) throw std::runtime_error(graph.string() + ":\n" + r.diags.format());
  return *r.output;
}

// The vertex stage depends only on the varyings a material reads (docs/formats.md: at most eight
// variants), so many examples share one: each distinct vertex source of every example and scene
// compiles standalone once, here; the per-example tests compile the fragment sources.
TEST(Standalone, VertexStages) {
  std::set<std::string> glsl, hlsl;
  for (const fs::path& g : exampleMaterials()) {
    const CompiledMaterial m = sourcesFor(g, dynamicLights());
    glsl.insert(m.source(Stage::Vertex, Language::Glsl));
    hlsl.insert(m.source(Stage::Vertex, Language::Hlsl));
  }
  for (const fs::path& s : exampleScenes()) {
    const SceneLights lights = readSceneLights(s);
    const CompiledMaterial m = sourcesFor(lights.material, staticLights(lights.types));
    glsl.insert(m.source(Stage::Vertex, Language::Glsl));
    hlsl.insert(m.source(Stage::Vertex, Language::Hlsl));
  }
  EXPECT_LE(glsl.size(), 8u);
  EXPECT_EQ(glsl.size(), hlsl.size());
  TempDir dir, scratch;
  int n = 0;
  for (const std::string& text : glsl) {
    const fs::path f = dir / ("v" + std::to_string(n++) + ".vert.glsl");
    writeFile(f, text);
    expectStandaloneCompile(f, scratch.path());
  }
  for (const std::string& text : hlsl) {
    const fs::path f = dir / ("v" + std::to_string(n++) + ".vs.hlsl");
    writeFile(f, text);
    expectStandaloneCompile(f, scratch.path());
  }
}

// The vertex sources the CLI wrote are the ones VertexStages compiled.
void expectVertexSources(const fs::path& dir, const std::string& material, const CompiledMaterial& library) {
  EXPECT_TRUE(readFile(dir / (material + ".vert.glsl")) == library.source(Stage::Vertex, Language::Glsl))
      << material;
  EXPECT_TRUE(readFile(dir / (material + ".vs.hlsl")) == library.source(Stage::Vertex, Language::Hlsl))
      << material;
}

class StandaloneMaterial : public ::testing::TestWithParam<fs::path> {};
class StandaloneScene : public ::testing::TestWithParam<fs::path> {};

TEST_P(StandaloneMaterial, DynamicSourcesAndSpirv) {
  TempDir out, scratch;
  const ProcessResult c = fenyx({"compile", GetParam().string(), "-o", out.path().string()});
  ASSERT_EQ(c.exitCode, 0) << c.err;
  EXPECT_EQ(c.err, "");
  const std::string stem = exampleName(GetParam());
  for (const char* suffix : kSourceSuffixes) {
    const fs::path source = out / (stem + "." + suffix);
    ASSERT_TRUE(fs::exists(source)) << source;
    // The CLI writes what the library (and so the golden file) holds.
    const fs::path golden = kGoldenDir / (stem + "." + suffix);
    if (fs::exists(golden)) {
      EXPECT_TRUE(readFile(source) == readFile(golden)) << source.filename() << " != golden";
    }
  }
  expectVertexSources(out.path(), stem, sourcesFor(GetParam(), dynamicLights()));
  expectStandaloneCompile(out / (stem + ".frag.glsl"), scratch.path());
  expectStandaloneCompile(out / (stem + ".ps.hlsl"), scratch.path());
  for (const char* suffix : kSpirvSuffixes) expectValid(out / (stem + "." + suffix));
  expectOtherStages(out.path(), stem, scratch.path());
}

TEST_P(StandaloneScene, StaticSourcesAndSpirv) {
  TempDir out, scratch;
  const SceneLights lights = readSceneLights(GetParam());
  const ProcessResult c =
      fenyx({"compile", lights.material.string(), "--scene", GetParam().string(), "-o", out.path().string()});
  ASSERT_EQ(c.exitCode, 0) << c.err;
  EXPECT_EQ(c.err, "");
  const std::string material = exampleName(lights.material), scene = exampleName(GetParam());
  for (const char* suffix : kSourceSuffixes)
    ASSERT_TRUE(fs::exists(out / (material + "." + suffix))) << suffix;
  expectVertexSources(out.path(), material, sourcesFor(lights.material, staticLights(lights.types)));
  expectStandaloneCompile(out / (material + ".frag.glsl"), scratch.path());
  expectStandaloneCompile(out / (material + ".ps.hlsl"), scratch.path());
  // The CLI's scene loader and the test's reading of the scene agree: the goldens' static sources.
  for (const auto& [written, golden] :
       {std::pair{".frag.glsl", ".static.frag.glsl"}, std::pair{".ps.hlsl", ".static.ps.hlsl"}}) {
    const fs::path g = kGoldenDir / (scene + golden);
    if (fs::exists(g)) {
      EXPECT_TRUE(readFile(out / (material + written)) == readFile(g)) << scene << golden << " != CLI output";
    }
  }
  for (const char* suffix : kSpirvSuffixes) expectValid(out / (material + "." + suffix));
  expectOtherStages(out.path(), material, scratch.path());
  // The layout says which lights it was specialized to.
  const std::string layout = readFile(out / (material + ".layout.json"));
  EXPECT_NE(layout.find("\"mode\": \"static\""), std::string::npos) << layout;
}

// A post-process graph: its compute sources standalone and its SPIR-V valid (expectOtherStages),
// and no vertex or fragment stage.
class StandalonePost : public ::testing::TestWithParam<fs::path> {};

TEST_P(StandalonePost, ComputeSourcesAndSpirv) {
  TempDir out, scratch;
  const ProcessResult c = fenyx({"compile", GetParam().string(), "-o", out.path().string()});
  ASSERT_EQ(c.exitCode, 0) << c.err;
  EXPECT_EQ(c.err, "");
  const std::string stem = exampleName(GetParam());
  for (const char* suffix : kSourceSuffixes) EXPECT_FALSE(fs::exists(out / (stem + "." + suffix))) << suffix;
  ASSERT_EQ(otherStageFiles(out.path(), stem).size(), 4u);
  expectOtherStages(out.path(), stem, scratch.path());
}

INSTANTIATE_TEST_SUITE_P(Examples, StandalonePost, ::testing::ValuesIn(examplePostProcesses()), nameOf);
INSTANTIATE_TEST_SUITE_P(Examples, StandaloneMaterial, ::testing::ValuesIn(exampleMaterials()), nameOf);
INSTANTIATE_TEST_SUITE_P(Examples, StandaloneScene, ::testing::ValuesIn(exampleScenes()), nameOf);

}  // namespace
}  // namespace fenyx::test
