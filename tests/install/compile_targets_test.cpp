// Targets chosen by the user (issue 16 item 4): `fenyx compile --target glsl|hlsl|glsl,hlsl`, the
// API's CompileOptions::targets and fenyx_add_materials(SHADER_TARGETS ...) write each chosen
// language's sources and SPIR-V, nothing of the other, and the layout lists exactly those files;
// a bad list is a usage error (exit 2) that writes nothing.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "fenyx/compiler.h"
#include "layout/read_json.h"
#include "seed_phong.h"  // fenyx_add_materials(EMBED SHADER_TARGETS glsl) in CMakeLists.txt
#include "test_common.h"

namespace fs = std::filesystem;
namespace api = fenyx::api;
using fenyx::testcommon::ProcessResult;
using fenyx::testcommon::readFile;
using fenyx::testcommon::TempDir;
using nlohmann::json;

namespace {

std::string graphPath(const std::string& name) {
  return std::string(FENYX_SOURCE_DIR) + "/graphs/" + name;
}

ProcessResult fenyx(const std::vector<std::string>& args) {
  std::vector<std::string> argv{FENYX_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  return fenyx::testcommon::run(argv);
}

// File name -> bytes of everything in dir.
std::map<std::string, std::string> filesIn(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const fs::directory_entry& e : fs::directory_iterator(dir))
    files[e.path().filename().string()] = readFile(e.path());
  return files;
}

// The file names the layout's stages list, and the language each belongs to (by its key).
std::set<std::string> listedFiles(const json& layout, bool glsl, bool hlsl) {
  std::set<std::string> out;
  for (const json& s : layout.at("stages")) {
    for (const char* key : {"glsl", "spirv_glsl"}) {
      EXPECT_EQ(s.contains(key), glsl) << key << " in " << s.dump();
      if (s.contains(key)) out.insert(s.at(key).get<std::string>());
    }
    for (const char* key : {"hlsl", "spirv_hlsl"}) {
      EXPECT_EQ(s.contains(key), hlsl) << key << " in " << s.dump();
      if (s.contains(key)) out.insert(s.at(key).get<std::string>());
    }
  }
  return out;
}

struct TargetCase {
  std::string list;
  bool glsl, hlsl;
};

// A material with a geometry stage (three stages) and the post-process (one compute stage).
TEST(CompileTargets, EachTargetWritesItsFilesOnlyAndTheLayoutListsThem) {
  for (const char* graph : {"flat_shaded.json", "tonemap.json"}) {
    SCOPED_TRACE(graph);
    TempDir all;
    ASSERT_EQ(fenyx({"compile", graphPath(graph), "-o", all.path().string()}).exitCode, 0);
    const std::map<std::string, std::string> everything = filesIn(all.path());
    const std::string stem = fs::path(graph).stem().string();
    for (const TargetCase& c : {TargetCase{"glsl", true, false}, TargetCase{"hlsl", false, true},
                                TargetCase{"hlsl,glsl", true, true}}) {
      SCOPED_TRACE(c.list);
      TempDir out;
      const ProcessResult r =
          fenyx({"compile", graphPath(graph), "--target", c.list, "-o", out.path().string()});
      ASSERT_EQ(r.exitCode, 0) << r.err;
      const std::map<std::string, std::string> files = filesIn(out.path());
      const json layout = json::parse(files.at(stem + ".layout.json"));
      std::set<std::string> expected = listedFiles(layout, c.glsl, c.hlsl);
      ASSERT_FALSE(expected.empty());
      expected.insert(stem + ".layout.json");
      std::set<std::string> written;
      for (const auto& [name, bytes] : files) written.insert(name);
      EXPECT_EQ(written, expected);
      // Each file is the one the default run writes (the other language changes none of its bytes),
      // and the files are those of the chosen language by their names.
      for (const auto& [name, bytes] : files) {
        if (name.ends_with(".layout.json")) continue;
        const bool isGlsl = name.find(".glsl") != std::string::npos;
        EXPECT_TRUE(isGlsl ? c.glsl : c.hlsl) << name;
        ASSERT_TRUE(everything.count(name)) << name;
        EXPECT_EQ(bytes, everything.at(name)) << name;
      }
      if (c.glsl && c.hlsl) {
        EXPECT_EQ(files, everything);  // both: the default, byte for byte
      }
    }
  }
}

TEST(CompileTargets, ABadListIsAUsageErrorAndWritesNothing) {
  for (const auto& [list, message] : std::vector<std::pair<std::string, std::string>>{
           {"",
            "fenyx: --target: an empty target in '' (targets: glsl, hlsl, glsl410, glsl330, essl300, msl)"},
           {"metal",
            "fenyx: --target: unknown target 'metal' (targets: glsl, hlsl, glsl410, glsl330, essl300, msl)"},
           {"GLSL",
            "fenyx: --target: unknown target 'GLSL' (targets: glsl, hlsl, glsl410, glsl330, essl300, msl)"},
           {"glsl,",
            "fenyx: --target: an empty target in 'glsl,' (targets: glsl, hlsl, glsl410, glsl330, essl300, "
            "msl)"},
           {"glsl,,hlsl",
            "fenyx: --target: an empty target in 'glsl,,hlsl' (targets: glsl, hlsl, glsl410, glsl330, "
            "essl300, msl)"},
           {"hlsl,hlsl", "fenyx: --target: 'hlsl' is named twice"}}) {
    SCOPED_TRACE(list);
    TempDir out;
    const fs::path dir = out.path() / "made";
    const ProcessResult r =
        fenyx({"compile", graphPath("seed_phong.json"), "--target", list, "-o", dir.string()});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.err, message + "\n");
    EXPECT_FALSE(fs::exists(dir));
  }
}

// The API with one target gives what the CLI writes with it: the same files, the same layout bytes.
TEST(CompileTargets, TheApiGivesWhatTheCliWrites) {
  for (const auto& [list, glsl, hlsl] : {TargetCase{"glsl", true, false}, TargetCase{"hlsl", false, true}}) {
    SCOPED_TRACE(list);
    TempDir out;
    ASSERT_EQ(fenyx({"compile", graphPath("brick_wall.json"), "--target", list, "-o", out.path().string()})
                  .exitCode,
              0);
    api::CompileOptions options;
    options.targets = {glsl, hlsl};
    const api::CompileResult r = api::compileFile(graphPath("brick_wall.json"), options);
    ASSERT_TRUE(r.ok()) << r.formattedDiagnostics();
    std::map<std::string, std::string> files;
    for (const api::OutputFile& f : r.material->files()) files[f.name] = f.contents;
    EXPECT_EQ(files, filesIn(out.path()));
    const json layout = json::parse(r.material->layoutJson);
    EXPECT_EQ(listedFiles(layout, glsl, hlsl).size(), 4u);  // two stages, a source and a .spv each
    std::string error;
    EXPECT_TRUE(api::parseLayout(r.material->layoutJson, &error)) << error;
  }
}

// A layout of one target reads back (NAME from the first file it lists) and writes the same bytes.
TEST(CompileTargets, AOneTargetLayoutReadsBackAndWritesTheSameBytes) {
  for (const auto& [glsl, hlsl] : {std::pair{true, false}, std::pair{false, true}}) {
    api::CompileOptions options;
    options.targets = {glsl, hlsl};
    options.spirv = false;
    const api::CompileResult r = api::compileFile(graphPath("displaced.json"), options);
    ASSERT_TRUE(r.ok()) << r.formattedDiagnostics();
    const fenyx::LayoutReadResult back = fenyx::readLayoutJson(r.material->layoutJson);
    ASSERT_TRUE(back.layout) << back.error;
    EXPECT_EQ(back.fileBase, "displaced");
    EXPECT_EQ(back.layout->targets.glsl, glsl);
    EXPECT_EQ(back.layout->targets.hlsl, hlsl);
    EXPECT_EQ(fenyx::layoutJson(*back.layout, back.fileBase), r.material->layoutJson);
  }
  // A file named after another NAME than the first stage's is refused, whichever key names it.
  api::CompileOptions hlslOnly;
  hlslOnly.targets = {false, true};
  hlslOnly.spirv = false;
  const api::CompileResult r = api::compileFile(graphPath("seed_phong.json"), hlslOnly);
  ASSERT_TRUE(r.ok());
  json j = json::parse(r.material->layoutJson);
  j["stages"][1]["hlsl"] = "other.ps.hlsl";
  const fenyx::LayoutReadResult bad = fenyx::readLayoutJson(j.dump());
  EXPECT_FALSE(bad.layout);
  EXPECT_NE(bad.error.find("/stages/1/hlsl: expected \"seed_phong.ps.hlsl\""), std::string::npos)
      << bad.error;
}

// fenyx_add_materials(SHADER_TARGETS hlsl ...) in tests/install/CMakeLists.txt: the build step
// wrote the HLSL files, the layout and its depfile, and no GLSL.
TEST(CompileTargets, FenyxAddMaterialsWritesTheChosenTargetOnly) {
  const fs::path dir = FENYX_HLSL_ONLY_DIR;
  const std::map<std::string, std::string> files = filesIn(dir);
  ASSERT_TRUE(files.count("seed_phong.layout.json"));
  std::set<std::string> expected = listedFiles(json::parse(files.at("seed_phong.layout.json")), false, true);
  expected.insert({"seed_phong.layout.json", "seed_phong.d"});
  std::set<std::string> written;
  for (const auto& [name, bytes] : files) written.insert(name);
  EXPECT_EQ(written, expected);
}

// fenyx_add_materials(SHADER_TARGETS msl ...): the Metal files the layouts list, the layouts and
// their depfiles, nothing else (the step declared exactly these outputs, or the build would fail).
TEST(CompileTargets, FenyxAddMaterialsWritesTheMetalFiles) {
  const std::map<std::string, std::string> files = filesIn(FENYX_MSL_ONLY_DIR);
  std::set<std::string> expected, written;
  for (const char* name : {"seed_phong", "tonemap"}) {
    const std::string layout = std::string(name) + ".layout.json";
    ASSERT_TRUE(files.count(layout)) << layout;
    const json doc = json::parse(files.at(layout));
    for (const json& s : doc.at("stages")) {
      EXPECT_FALSE(s.contains("glsl") || s.contains("hlsl")) << s.dump();
      expected.insert(s.at("msl").get<std::string>());
    }
    expected.insert(layout);
    expected.insert(std::string(name) + ".d");
  }
  EXPECT_EQ(expected.size(), 7u);  // seed_phong: vert, frag; tonemap: comp
  for (const auto& [name, bytes] : files) written.insert(name);
  EXPECT_EQ(written, expected);
}

// The API with the msl target gives what the CLI writes with it, and the Metal sources by stage.
TEST(CompileTargets, TheApiGivesTheMetalTheCliWrites) {
  for (const char* list : {"msl", "hlsl,msl"}) {
    SCOPED_TRACE(list);
    TempDir out;
    ASSERT_EQ(fenyx({"compile", graphPath("brick_wall.json"), "--target", list, "-o", out.path().string()})
                  .exitCode,
              0);
    api::CompileOptions options;
    options.targets = {false, std::string(list) == "hlsl,msl", true};
    const api::CompileResult r = api::compileFile(graphPath("brick_wall.json"), options);
    ASSERT_TRUE(r.ok()) << r.formattedDiagnostics();
    std::map<std::string, std::string> files;
    for (const api::OutputFile& f : r.material->files()) files[f.name] = f.contents;
    EXPECT_EQ(files, filesIn(out.path()));
    EXPECT_TRUE(r.material->glsl.vertex.source.empty());
    EXPECT_EQ(r.material->msl.vertex.sourceFile, "brick_wall.vert.metal");
    EXPECT_EQ(r.material->msl.fragment.sourceFile, "brick_wall.frag.metal");
    EXPECT_EQ(r.material->msl.fragment.entryPoint, "main0");
    EXPECT_NE(r.material->msl.fragment.source.find("fragment main0_out main0("), std::string::npos);
    const api::MaterialLayout& layout = r.material->layout;
    ASSERT_TRUE(layout.block("FenyxMaterial"));
    EXPECT_EQ(layout.block("FenyxMaterial")->mslBuffer, 2u);
    ASSERT_EQ(layout.textures.size(), 3u);
    for (uint32_t k = 0; k < 3; ++k) {
      EXPECT_EQ(layout.textures[k].mslTexture, k);
      EXPECT_EQ(layout.textures[k].mslSampler, k);
    }
    EXPECT_EQ(layout.mslVertexBuffer, 30u);
  }
  // Without SPIR-V there is nothing to convert: an input error.
  api::CompileOptions noSpirv;
  noSpirv.targets = {false, false, true};
  noSpirv.spirv = false;
  EXPECT_EQ(api::compileFile(graphPath("brick_wall.json"), noSpirv).status, api::Status::InputError);
  // A geometry stage: an input error, no material.
  api::CompileOptions options;
  options.targets = {true, true, true};
  const api::CompileResult r = api::compileFile(graphPath("flat_shaded.json"), options);
  EXPECT_EQ(r.status, api::Status::InputError);
  EXPECT_FALSE(r.material);
  EXPECT_NE(r.formattedDiagnostics().find("/nodes/faceNormal: error: the msl target"), std::string::npos)
      << r.formattedDiagnostics();
}

// fenyx_add_materials(SHADER_TARGETS glsl410 glsl330 essl300 ...): each stage's three OpenGL sources,
// as the layout lists them under the targets' keys, the layout and its depfile; no SPIR-V.
TEST(CompileTargets, FenyxAddMaterialsWritesTheOpenGlDialects) {
  const fs::path dir = FENYX_GL_ONLY_DIR;
  const std::map<std::string, std::string> files = filesIn(dir);
  ASSERT_TRUE(files.count("textured.layout.json"));
  const json layout = json::parse(files.at("textured.layout.json"));
  std::set<std::string> expected = listedFiles(layout, false, false);
  EXPECT_TRUE(expected.empty());
  for (const json& s : layout.at("stages"))
    for (const char* target : {"glsl410", "glsl330", "essl300"}) {
      const std::string file = s.at(target);
      EXPECT_NE(file.find(std::string(".") + target + "."), std::string::npos) << file;
      expected.insert(file);
    }
  EXPECT_EQ(expected.size(), 6u);  // vertex and fragment, three dialects
  expected.insert({"textured.layout.json", "textured.d"});
  std::set<std::string> written;
  for (const auto& [name, bytes] : files) written.insert(name);
  EXPECT_EQ(written, expected);
  EXPECT_TRUE(files.at("textured.essl300.frag.glsl").starts_with("#version 300 es\n"));
}

// The generated C++ of a GLSL-only material holds the GLSL SPIR-V the step wrote, and no HLSL.
TEST(CompileTargets, EmbeddingOneTargetHoldsThatLanguagesSpirvOnly) {
  namespace m = fenyx_glsl_only::seed_phong;
  const fs::path dir = FENYX_GLSL_EMBED_DIR;
  for (const auto& [spirv, file] : {std::pair{m::material.glslVertex, "seed_phong.glsl.vert.spv"},
                                    std::pair{m::material.glslFragment, "seed_phong.glsl.frag.spv"}}) {
    const std::string bytes = readFile(dir / file);
    ASSERT_EQ(spirv.wordCount * 4, bytes.size()) << file;
    EXPECT_EQ(std::memcmp(spirv.words, bytes.data(), bytes.size()), 0) << file;
    EXPECT_STREQ(spirv.entryPoint, "main");
  }
  EXPECT_EQ(std::size(m::glslVertexSpirv), m::material.glslVertex.wordCount);
  for (const fenyx::embed::Spirv& absent : {m::material.hlslVertex, m::material.hlslFragment}) {
    EXPECT_EQ(absent.words, nullptr);
    EXPECT_EQ(absent.wordCount, 0u);
  }
  EXPECT_FALSE(fs::exists(dir / "seed_phong.hlsl.vert.spv"));
  EXPECT_EQ(std::string(m::layoutJson), readFile(dir / "seed_phong.layout.json"));
}

}  // namespace
