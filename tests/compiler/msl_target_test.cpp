// The msl target (issue 16 item 2; docs/formats.md, "Metal (MSL)"). No Metal compiler runs here, so
// what can be checked is: SPIRV-Cross converts every example's GLSL-path SPIR-V (dynamic and static
// lights); the Metal text declares each block, texture, sampler and storage image at the index the
// layout records; SPIRV-Cross's own reflection of the module (its resources, their set and binding
// decorations, and the Metal index it gave each) agrees with the layout; the `spirv-cross` CLI
// takes every module too; the output is deterministic and independent of the other targets; the
// files written are the msl files and the layout; stages Metal has no equivalent for are refused.
#include <gtest/gtest.h>
#include <spirv_cross/spirv_cross_c.h>

#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "layout/read_json.h"
#include "spirv/msl.h"
#include "test_support.h"

namespace fenyx::test {
namespace {

using nlohmann::json;

// The example graphs Metal takes here: materials without a geometry or tessellation stage, and the
// post-processes.
std::vector<fs::path> mslExamples() {
  std::vector<fs::path> out;
  for (const fs::path& g : exampleMaterials()) {
    const json doc = json::parse(readFile(g));
    const std::string text = readFile(g);
    const bool geometry = doc.contains("sprites") || text.find("\"face_normal\"") != std::string::npos ||
                          text.find("\"barycentric\"") != std::string::npos;
    if (!geometry && !doc.contains("tessellation")) out.push_back(g);
  }
  for (const fs::path& g : examplePostProcesses()) out.push_back(g);
  return out;
}

// glsl and hlsl as given, and msl.
LanguageTargets withMsl(bool glsl, bool hlsl) {
  LanguageTargets t{.glsl = glsl, .hlsl = hlsl};
  t.msl = true;
  return t;
}

CompileOptions mslOptions(bool glsl, bool hlsl, const LightConfig& lights) {
  CompileOptions options;
  options.targets = withMsl(glsl, hlsl);
  options.lights = lights;
  return options;
}

// One Metal resource argument: what SPIRV-Cross declared and at which index.
struct Argument {
  char table;  // 'b' buffer, 't' texture, 's' sampler
  uint32_t index;
};

// The resource arguments of a Metal entry point, by name: a block by its struct's name (the block
// has no instance name in the GLSL), a texture, sampler or image by its symbol.
std::map<std::string, Argument> argumentsOf(const std::string& metal) {
  std::map<std::string, Argument> out;
  static const std::regex buffer(R"((?:constant|device) (\w+)& \w+ \[\[buffer\((\d+)\)\]\])");
  static const std::regex other(R"((\w+) \[\[(texture|sampler)\((\d+)\)\]\])");
  for (std::sregex_iterator it(metal.begin(), metal.end(), buffer), end; it != end; ++it)
    out[(*it)[1]] = {'b', uint32_t(std::stoul((*it)[2]))};
  for (std::sregex_iterator it(metal.begin(), metal.end(), other), end; it != end; ++it)
    out[(*it)[1]] = {(*it)[2] == "texture" ? 't' : 's', uint32_t(std::stoul((*it)[3]))};
  return out;
}

// What the layout says a stage declares, by the names argumentsOf gives.
std::map<std::string, Argument> expectedArguments(const Layout& layout, Stage stage) {
  std::map<std::string, Argument> out;
  for (const UniformBlock& b : layout.blocks) {
    const bool declared = stage == Stage::Vertex    ? b.vertex
                          : stage == Stage::Compute ? b.compute
                                                    : b.fragment;
    if (declared) out[b.name] = {'b', b.mslBuffer};
  }
  for (const TextureBinding& t : layout.textures)
    if (stage == Stage::Fragment && t.fragment) {
      out[t.symbol] = {'t', t.mslTexture};
      out[t.samplerSymbol] = {'s', t.mslSampler};
    }
  for (const StorageImage& s : layout.storageImages)
    if (stage == Stage::Compute && s.compute) out[s.symbol] = {'t', s.mslTexture};
  return out;
}

void expectSameArguments(const std::map<std::string, Argument>& got,
                         const std::map<std::string, Argument>& want) {
  std::set<std::string> gotNames, wantNames;
  for (const auto& [name, a] : got) gotNames.insert(name);
  for (const auto& [name, a] : want) wantNames.insert(name);
  EXPECT_EQ(gotNames, wantNames);
  for (const auto& [name, a] : want) {
    auto it = got.find(name);
    if (it == got.end()) continue;
    EXPECT_EQ(it->second.table, a.table) << name;
    EXPECT_EQ(it->second.index, a.index) << name;
  }
}

// SPIRV-Cross's reflection of the GLSL module, converted with the layout's indices by this test's own
// calls: the Metal text must be fenyx's (so fenyx passes exactly these bindings), every resource the
// module declares must be a layout entry by its set and binding decorations, SPIRV-Cross must have
// given it the layout's Metal index, and must have used every binding fenyx passed for it.
void expectReflectionAgrees(const std::vector<uint32_t>& spirv, Stage stage, const Layout& layout,
                            const std::string& fenyxMetal) {
  spvc_context context = nullptr;
  ASSERT_EQ(spvc_context_create(&context), SPVC_SUCCESS);
  spvc_parsed_ir ir = nullptr;
  spvc_compiler compiler = nullptr;
  spvc_compiler_options options = nullptr;
  ASSERT_EQ(spvc_context_parse_spirv(context, spirv.data(), spirv.size(), &ir), SPVC_SUCCESS);
  ASSERT_EQ(spvc_context_create_compiler(context, SPVC_BACKEND_MSL, ir, SPVC_CAPTURE_MODE_TAKE_OWNERSHIP,
                                         &compiler),
            SPVC_SUCCESS);
  ASSERT_EQ(spvc_compiler_create_compiler_options(compiler, &options), SPVC_SUCCESS);
  spvc_compiler_options_set_uint(options, SPVC_COMPILER_OPTION_MSL_VERSION, SPVC_MAKE_MSL_VERSION(2, 1, 0));
  spvc_compiler_install_compiler_options(compiler, options);
  const SpvExecutionModel model = stage == Stage::Vertex    ? SpvExecutionModelVertex
                                  : stage == Stage::Compute ? SpvExecutionModelGLCompute
                                                            : SpvExecutionModelFragment;
  // The layout's entries by (set, binding): the Metal table and index each should get.
  std::map<std::pair<uint32_t, uint32_t>, Argument> byBinding;
  for (const UniformBlock& b : layout.blocks) byBinding[{b.set, b.binding}] = {'b', b.mslBuffer};
  for (const TextureBinding& t : layout.textures) {
    byBinding[{t.set, t.textureBinding}] = {'t', t.mslTexture};
    byBinding[{t.set, t.samplerBinding}] = {'s', t.mslSampler};
  }
  for (const StorageImage& s : layout.storageImages) byBinding[{s.set, s.binding}] = {'t', s.mslTexture};
  for (const auto& [key, a] : byBinding) {
    spvc_msl_resource_binding b;
    spvc_msl_resource_binding_init(&b);
    b.stage = model;
    b.desc_set = key.first;
    b.binding = key.second;
    b.msl_buffer = b.msl_texture = b.msl_sampler = a.index;
    ASSERT_EQ(spvc_compiler_msl_add_resource_binding(compiler, &b), SPVC_SUCCESS);
  }
  const char* source = nullptr;
  ASSERT_EQ(spvc_compiler_compile(compiler, &source), SPVC_SUCCESS)
      << spvc_context_get_last_error_string(context);
  EXPECT_EQ(std::string(source), fenyxMetal);
  EXPECT_STREQ(spvc_compiler_get_cleansed_entry_point_name(compiler, "main", model), kMslEntryPoint);

  spvc_resources resources = nullptr;
  ASSERT_EQ(spvc_compiler_create_shader_resources(compiler, &resources), SPVC_SUCCESS);
  size_t seen = 0;
  for (const auto& [type, table] :
       {std::pair{SPVC_RESOURCE_TYPE_UNIFORM_BUFFER, 'b'}, std::pair{SPVC_RESOURCE_TYPE_SEPARATE_IMAGE, 't'},
        std::pair{SPVC_RESOURCE_TYPE_SEPARATE_SAMPLERS, 's'},
        std::pair{SPVC_RESOURCE_TYPE_STORAGE_IMAGE, 't'}}) {
    const spvc_reflected_resource* list = nullptr;
    size_t count = 0;
    ASSERT_EQ(spvc_resources_get_resource_list_for_type(resources, type, &list, &count), SPVC_SUCCESS);
    for (size_t i = 0; i < count; ++i, ++seen) {
      const uint32_t set = spvc_compiler_get_decoration(compiler, list[i].id, SpvDecorationDescriptorSet);
      const uint32_t binding = spvc_compiler_get_decoration(compiler, list[i].id, SpvDecorationBinding);
      SCOPED_TRACE(std::string(list[i].name) + " at set " + std::to_string(set) + " binding " +
                   std::to_string(binding));
      auto it = byBinding.find({set, binding});
      ASSERT_NE(it, byBinding.end()) << "a resource the layout does not list";
      EXPECT_EQ(it->second.table, table);
      EXPECT_EQ(spvc_compiler_msl_get_automatic_resource_binding(compiler, list[i].id), it->second.index);
      EXPECT_TRUE(spvc_compiler_msl_is_resource_used(compiler, model, set, binding));
    }
  }
  EXPECT_EQ(seen, expectedArguments(layout, stage).size());
  spvc_context_destroy(context);
}

class MslExample : public ::testing::TestWithParam<fs::path> {};

TEST_P(MslExample, EveryModuleConvertsAtTheLayoutsIndices) {
  for (const LightConfig& lights : {dynamicLights(), staticLights({0, 1, 2})}) {
    SCOPED_TRACE(lights.dynamic ? "dynamic lights" : "static lights");
    // msl alone, then with glsl (whose SPIR-V the test reflects): the Metal is the same.
    CompileResult alone = compileFile(GetParam().string(), mslOptions(false, false, lights));
    ASSERT_TRUE(alone.output) << alone.diags.format();
    CompileResult withGlsl = compileFile(GetParam().string(), mslOptions(true, false, lights));
    ASSERT_TRUE(withGlsl.output) << withGlsl.diags.format();
    const CompiledMaterial& m = *withGlsl.output;
    EXPECT_TRUE(alone.output->stages.empty()) << "no GLSL stage is kept without the glsl target";
    ASSERT_EQ(alone.output->metal.size(), m.layout.stages().size());
    ASSERT_EQ(m.metal.size(), m.layout.stages().size());
    for (size_t k = 0; k < m.metal.size(); ++k) {
      const MetalStage& metal = m.metal[k];
      SCOPED_TRACE(stageInfo(metal.stage).name);
      EXPECT_EQ(metal.stage, m.layout.stages()[k]);
      EXPECT_EQ(alone.output->metal[k].source, metal.source);
      EXPECT_NE(metal.source.find("using namespace metal;"), std::string::npos);
      EXPECT_NE(metal.source.find(std::string(" ") + kMslEntryPoint + "("), std::string::npos);
      expectSameArguments(argumentsOf(metal.source), expectedArguments(m.layout, metal.stage));
      if (metal.stage == Stage::Vertex) {
        // The attributes of [[stage_in]] are vertex inputs at their layout locations (one the stage
        // does not read, such as uv in a material without textures, is not declared); position is.
        std::set<uint32_t> declared, listed;
        static const std::regex attribute(R"(\[\[attribute\((\d+)\)\]\])");
        for (std::sregex_iterator it(metal.source.begin(), metal.source.end(), attribute), end; it != end;
             ++it)
          declared.insert(uint32_t(std::stoul((*it)[1])));
        for (const VertexInput& v : m.layout.vertexInputs) listed.insert(v.location);
        EXPECT_TRUE(declared.count(0));
        for (uint32_t location : declared) EXPECT_TRUE(listed.count(location)) << location;
      }
      const StageOutput* glsl = m.find(metal.stage, Language::Glsl);
      ASSERT_TRUE(glsl);
      expectReflectionAgrees(glsl->spirv, metal.stage, m.layout, metal.source);
    }
    // Compiled again: the same bytes.
    CompileResult again = compileFile(GetParam().string(), mslOptions(false, false, lights));
    ASSERT_TRUE(again.output);
    for (size_t k = 0; k < m.metal.size(); ++k) EXPECT_EQ(again.output->metal[k].source, m.metal[k].source);
    EXPECT_EQ(again.output->layoutJson, alone.output->layoutJson);
  }
}

// The spirv-cross CLI, a second opinion: it converts the .spv files `fenyx compile --target glsl,msl`
// writes (those the .metal files come from).
TEST_P(MslExample, TheSpirvCrossToolTakesEveryModule) {
  TempDir out;
  const ProcessResult r =
      fenyx({"compile", GetParam().string(), "--target", "glsl,msl", "-o", out.path().string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string name = exampleName(GetParam());
  const json layout = json::parse(readFile(out.path() / (name + ".layout.json")));
  for (const json& stage : layout.at("stages")) {
    const std::string spv = (out.path() / stage.at("spirv_glsl").get<std::string>()).string();
    const ProcessResult cross = run({kSpirvCross, spv, "--msl", "--msl-version", "20100"});
    EXPECT_EQ(cross.exitCode, 0) << spv << ": " << cross.err;
    EXPECT_NE(cross.out.find("main0("), std::string::npos);
    EXPECT_TRUE(fs::exists(out.path() / stage.at("msl").get<std::string>()));
  }
}

std::string nameOf(const ::testing::TestParamInfo<fs::path>& info) {
  return exampleName(info.param);
}

INSTANTIATE_TEST_SUITE_P(Examples, MslExample, ::testing::ValuesIn(mslExamples()), nameOf);

// The fixed part of the index rule, on a material with two textures and every block.
TEST(MslTarget, TheIndexRuleIsFenyxsNotSpirvCrosssDefaults) {
  CompileResult r =
      compileFile((graphsDir() / "textured.json").string(), mslOptions(false, false, dynamicLights()));
  ASSERT_TRUE(r.output) << r.diags.format();
  const Layout& l = r.output->layout;
  ASSERT_EQ(l.textures.size(), 2u);
  for (uint32_t k = 0; k < 2; ++k) {
    EXPECT_EQ(l.textures[k].mslTexture, k);
    EXPECT_EQ(l.textures[k].mslSampler, k);
  }
  for (const char* name : {kFrameBlock, kLightsBlock, kMaterialBlock}) {
    ASSERT_TRUE(l.block(name)) << name;
    EXPECT_EQ(l.block(name)->mslBuffer, l.block(name)->binding) << name;
  }
  EXPECT_EQ(l.mslVertexBuffer, 30u);
  const std::string& frag = r.output->metal.at(1).source;
  EXPECT_NE(frag.find("constant FenyxMaterial& "), std::string::npos);
  EXPECT_NE(frag.find("[[buffer(2)]]"), std::string::npos);
  EXPECT_NE(frag.find("p_specularMap [[texture(1)]]"), std::string::npos);
  EXPECT_NE(frag.find("s_specularMap [[sampler(1)]]"), std::string::npos);
}

// --target msl writes the Metal files and the layout only; the layout is the default one but for
// the stages' file names and the msl_* fields; glsl,msl's GLSL files are the default run's bytes.
TEST(MslTarget, TheCliWritesTheMslFilesAndTheLayoutOnly) {
  for (const char* graph : {"brick_wall.json", "tonemap.json"}) {
    SCOPED_TRACE(graph);
    const std::string path = (graphsDir() / graph).string(), stem = fs::path(graph).stem().string();
    TempDir all, msl, both, defaults;
    ASSERT_EQ(fenyx({"compile", path, "-o", all.path().string()}).exitCode, 0);
    ASSERT_EQ(fenyx({"compile", path, "--target", "glsl,hlsl", "-o", defaults.path().string()}).exitCode, 0);
    const ProcessResult r = fenyx({"compile", path, "--target", "msl", "-o", msl.path().string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    ASSERT_EQ(fenyx({"compile", path, "--target", "glsl,msl", "-o", both.path().string()}).exitCode, 0);
    const std::map<std::string, std::string> everything = readTree(all.path());
    EXPECT_EQ(readTree(defaults.path()), everything);
    const std::map<std::string, std::string> files = readTree(msl.path());
    json layout = json::parse(files.at(stem + ".layout.json"));
    std::set<std::string> expected{stem + ".layout.json"}, written;
    for (json& s : layout.at("stages")) {
      EXPECT_FALSE(s.contains("glsl") || s.contains("hlsl") || s.contains("spirv_glsl") ||
                   s.contains("spirv_hlsl"));
      expected.insert(s.at("msl").get<std::string>());
      EXPECT_TRUE(s.at("msl").get<std::string>().ends_with(".metal"));
    }
    for (const auto& [name, bytes] : files) written.insert(name);
    EXPECT_EQ(written, expected);
    // The same layout as the default run's without the Metal fields and file names.
    json plain = json::parse(everything.at(stem + ".layout.json"));
    for (json& s : plain.at("stages"))
      for (const char* key : {"glsl", "hlsl", "spirv_glsl", "spirv_hlsl"}) s.erase(key);
    for (json& s : layout.at("stages")) s.erase("msl");
    layout.erase("msl_vertex_buffer");
    for (const char* list : {"uniform_blocks", "textures", "samplers", "storage_images"})
      if (layout.contains(list))
        for (json& e : layout.at(list))
          for (const char* key : {"msl_buffer", "msl_texture", "msl_sampler"}) e.erase(key);
    EXPECT_EQ(layout, plain);
    // glsl,msl: the GLSL files are the default's, the Metal files msl's, the layout lists both.
    for (const auto& [name, bytes] : readTree(both.path())) {
      if (name.ends_with(".layout.json")) continue;
      const auto& from = name.ends_with(".metal") ? files : everything;
      ASSERT_TRUE(from.count(name)) << name;
      EXPECT_EQ(bytes, from.at(name)) << name;
    }
  }
}

// With --cache, a second compile takes the SPIR-V from the cache and still writes the same Metal.
TEST(MslTarget, ACachedCompileWritesTheSameMetal) {
  TempDir cache, first, second, uncached;
  const std::string path = (graphsDir() / "textured.json").string();
  for (const fs::path& out : {first.path(), second.path()}) {
    const ProcessResult r =
        fenyx({"compile", path, "--target", "msl", "--cache", cache.path().string(), "-o", out.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
  }
  ASSERT_EQ(fenyx({"compile", path, "--target", "msl", "-o", uncached.path().string()}).exitCode, 0);
  EXPECT_FALSE(readTree(first.path()).empty());
  EXPECT_EQ(readTree(second.path()), readTree(first.path()));
  EXPECT_EQ(readTree(uncached.path()), readTree(first.path()));
}

// A geometry stage (a per-triangle value, or sprites) or tessellation: an input error at the graph
// place that asked for the stage, exit 1, nothing written, in a list of targets too.
TEST(MslTarget, StagesMetalHasNoneOfAreInputErrors) {
  struct Case {
    const char* graph;
    std::string where;  // "FILE: POINTER: error: " without FILE
    const char* why;
  };
  for (const Case& c :
       {Case{"flat_shaded.json", "/nodes/faceNormal", "'face_normal' is computed per triangle"},
        Case{"wireframe.json", "/nodes/bary", "'barycentric' is computed per triangle"},
        Case{"particles.json", "/sprites", "cannot compile sprites"},
        Case{"displaced.json", "/tessellation", "cannot compile a tessellated material"}}) {
    for (const char* list : {"msl", "glsl,hlsl,msl"}) {
      SCOPED_TRACE(std::string(c.graph) + " " + list);
      TempDir out;
      const fs::path dir = out.path() / "made";
      const std::string path = (graphsDir() / c.graph).string();
      const ProcessResult r = fenyx({"compile", path, "--target", list, "-o", dir.string()});
      EXPECT_EQ(r.exitCode, 1);
      EXPECT_EQ(r.err.rfind(path + ": " + c.where + ": error: the msl target ", 0), 0u) << r.err;
      EXPECT_NE(r.err.find(c.why), std::string::npos) << r.err;
      EXPECT_NE(r.err.find("docs/formats.md, \"Metal (MSL)\""), std::string::npos) << r.err;
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
      EXPECT_FALSE(fs::exists(dir));
    }
  }
}

// A layout with the Metal fields reads back and writes the same bytes; a hand-edited collision of
// Metal indices, or a Metal file for a stage Metal lacks, is refused at its place.
TEST(MslTarget, TheLayoutRoundTripsWithTheMslFields) {
  for (const char* graph : {"textured.json", "tonemap.json", "seed_phong.json"})
    for (const LanguageTargets targets : {withMsl(false, false), withMsl(true, true)}) {
      SCOPED_TRACE(graph);
      CompileOptions options;
      options.targets = targets;
      options.spirv = false;
      const CompileResult r = compileFile((graphsDir() / graph).string(), options);
      ASSERT_TRUE(r.output) << r.diags.format();
      const LayoutReadResult back = readLayoutJson(r.output->layoutJson);
      ASSERT_TRUE(back.layout) << back.error;
      EXPECT_TRUE(back.layout->targets.msl);
      EXPECT_EQ(back.layout->targets.glsl, targets.glsl);
      EXPECT_EQ(back.fileBase, fs::path(graph).stem().string());
      EXPECT_EQ(layoutJson(*back.layout, back.fileBase), r.output->layoutJson);
    }
  CompileOptions options;
  options.targets = withMsl(false, false);
  options.spirv = false;
  const CompileResult r = compileFile((graphsDir() / "textured.json").string(), options);
  ASSERT_TRUE(r.output);
  json j = json::parse(r.output->layoutJson);
  ASSERT_EQ(j.at("uniform_blocks").at(2).at("msl_buffer"), 2);
  ASSERT_EQ(j.at("textures").at(1).at("msl_texture"), 1);
  ASSERT_EQ(j.at("samplers").at(0).at("msl_sampler"), 0);
  ASSERT_EQ(j.at("msl_vertex_buffer"), 30);
  json clash = j;
  clash["uniform_blocks"][2]["msl_buffer"] = 30;
  LayoutReadResult bad = readLayoutJson(clash.dump());
  EXPECT_FALSE(bad.layout);
  EXPECT_NE(
      bad.error.find("/uniform_blocks/2/msl_buffer: msl_buffer 30 is already used by /msl_vertex_buffer"),
      std::string::npos)
      << bad.error;
  clash = j;
  clash["samplers"][1]["msl_sampler"] = 0;
  bad = readLayoutJson(clash.dump());
  EXPECT_NE(bad.error.find("/samplers/1/msl_sampler: msl_sampler 0 is already used by /samplers/0"),
            std::string::npos)
      << bad.error;
  // Without the msl target's files the Metal indices are not checked (a Vulkan layout may use binding 30).
  json vulkan = j;
  for (json& s : vulkan["stages"]) s.erase("msl");
  for (json& s : vulkan["stages"])
    s["glsl"] = "textured" + std::string(s["stage"] == "vertex" ? ".vert.glsl" : ".frag.glsl");
  vulkan["uniform_blocks"][2]["msl_buffer"] = 30;
  EXPECT_TRUE(readLayoutJson(vulkan.dump()).layout) << readLayoutJson(vulkan.dump()).error;
  // A geometry stage's Metal file.
  CompileOptions glsl;
  glsl.spirv = false;
  const CompileResult flat = compileFile((graphsDir() / "flat_shaded.json").string(), glsl);
  ASSERT_TRUE(flat.output);
  json geometry = json::parse(flat.output->layoutJson);
  geometry["stages"][0]["msl"] = "flat_shaded.vert.metal";
  geometry["stages"][1]["msl"] = "flat_shaded.geom.metal";
  bad = readLayoutJson(geometry.dump());
  EXPECT_FALSE(bad.layout);
  EXPECT_NE(bad.error.find("/stages/1/msl: Metal has no geometry stage"), std::string::npos) << bad.error;
}

TEST(MslTarget, TheSpirvCrossVersionIsDebians) {
  EXPECT_EQ(spirvCrossVersion(), "0.54.0");
}

}  // namespace
}  // namespace fenyx::test
