// The public library API (include/fenyx/compiler.h): loading from files and strings, errors as
// values, options (targets, lights, optimization), parity with `fenyx compile`, layout parsing and
// concurrent compiles.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "fenyx/compiler.h"

namespace fs = std::filesystem;
namespace api = fenyx::api;

namespace {

std::string graphPath(const std::string& name) {
  return std::string(FENYX_SOURCE_DIR) + "/graphs/" + name;
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const char* kRedGraph = R"({
  "fenyx": 1,
  "name": "red",
  "nodes": {
    "kd":      { "op": "parameter", "type": "float4", "default": [0.8, 0.1, 0.1, 1] },
    "power":   { "op": "parameter", "type": "float",  "default": 32 },
    "surface": { "op": "phong", "inputs": { "diffuseColor": "kd", "specularPower": "power",
                                            "specularColor": [1, 1, 1, 1] } }
  },
  "output": "surface"
})";

}  // namespace

TEST(Api, LoadsAGraphFile) {
  api::LoadResult r = api::loadGraph(graphPath("seed_phong.json"));
  ASSERT_TRUE(r.ok()) << r.formattedDiagnostics();
  EXPECT_EQ(r.graph->name(), "seed_phong");
  ASSERT_FALSE(r.graph->parameters().empty());
  for (const api::Parameter& p : r.graph->parameters()) EXPECT_FALSE(p.name.empty());
}

TEST(Api, ParsesAGraphString) {
  api::LoadResult r = api::parseGraph(kRedGraph);
  ASSERT_TRUE(r.ok()) << r.formattedDiagnostics();
  EXPECT_EQ(r.graph->name(), "red");
  ASSERT_EQ(r.graph->parameters().size(), 2u);
  EXPECT_EQ(r.graph->parameters()[0].name, "kd");
  EXPECT_EQ(r.graph->parameters()[0].type, api::ParameterType::Float4);
  EXPECT_EQ(r.graph->parameters()[0].defaultValue, (std::vector<double>{0.8, 0.1, 0.1, 1}));
  EXPECT_EQ(r.graph->parameters()[1].defaultValue, (std::vector<double>{32}));
}

TEST(Api, UserErrorsAreValues) {
  api::LoadResult missing = api::loadGraph("/no/such/graph.json");
  EXPECT_EQ(missing.status, api::Status::InputError);
  EXPECT_FALSE(missing.graph);
  ASSERT_EQ(missing.diagnostics.size(), 1u);
  EXPECT_EQ(missing.diagnostics[0].file, "/no/such/graph.json");

  api::LoadResult malformed = api::parseGraph("{ \"fenyx\": 1, ", "broken.json");
  EXPECT_EQ(malformed.status, api::Status::InputError);
  ASSERT_FALSE(malformed.diagnostics.empty());
  EXPECT_EQ(malformed.diagnostics[0].file, "broken.json");

  // Two independent errors, both reported, in document order, with their JSON pointers.
  api::CompileResult typed = api::compileString(R"({"fenyx": 1, "nodes": {
      "n": {"op": "world_normal"}, "uv": {"op": "texcoord"},
      "s": {"op": "phong", "inputs": {"diffuseColor": "n", "specularPower": "uv"}}}, "output": "s"})",
                                                "bad.json");
  EXPECT_EQ(typed.status, api::Status::InputError);
  EXPECT_FALSE(typed.material);
  ASSERT_EQ(typed.diagnostics.size(), 2u) << typed.formattedDiagnostics();
  EXPECT_EQ(typed.diagnostics[0].pointer, "/nodes/s/inputs/diffuseColor");
  EXPECT_NE(typed.diagnostics[0].message.find("float4"), std::string::npos);
  EXPECT_NE(typed.diagnostics[0].message.find("float3"), std::string::npos);
  EXPECT_EQ(
      api::formatDiagnostic(typed.diagnostics[0]).rfind("bad.json: /nodes/s/inputs/diffuseColor: error: ", 0),
      0u);

  api::CompileResult cycle = api::compileString(R"({"fenyx": 1, "nodes": {
      "a": {"op": "add", "inputs": {"a": "b", "b": 1}}, "b": {"op": "add", "inputs": {"a": "a", "b": 1}},
      "s": {"op": "unlit", "inputs": {"color": "a"}}}, "output": "s"})");
  EXPECT_EQ(cycle.status, api::Status::InputError);
  EXPECT_FALSE(cycle.diagnostics.empty());
}

TEST(Api, BadOptionsAreInputErrors) {
  api::LoadResult g = api::parseGraph(kRedGraph);
  ASSERT_TRUE(g.ok());
  api::CompileOptions none;
  none.targets = {false, false};
  EXPECT_EQ(api::compile(*g.graph, none).status, api::Status::InputError);
  api::CompileOptions zero;
  zero.lights = api::LightOptions::Dynamic(0);
  EXPECT_EQ(api::compile(*g.graph, zero).status, api::Status::InputError);
  api::CompileOptions many;
  many.lights = api::LightOptions::Dynamic(65);
  EXPECT_EQ(api::compile(*g.graph, many).status, api::Status::InputError);
}

// The library and the tool give the same bytes (the API wraps what `fenyx compile` runs).
TEST(Api, MatchesTheCli) {
  const fs::path dir = fs::temp_directory_path() / ("fenyx_api_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const char* name : {"seed_phong.json", "textured.json", "toon.json"}) {
    const std::string cmd = std::string(FENYX_BINARY) + " compile " + graphPath(name) + " -o " + dir.string();
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    api::CompileResult r = api::compileFile(graphPath(name));
    ASSERT_TRUE(r.ok()) << r.formattedDiagnostics();
    const std::vector<api::OutputFile> files = r.material->files();
    EXPECT_EQ(files.size(), 9u);
    for (const api::OutputFile& f : files) EXPECT_EQ(f.contents, readFile(dir / f.name)) << f.name;
  }
  fs::remove_all(dir);
}

TEST(Api, LayoutIsParsed) {
  api::CompileResult r = api::compileFile(graphPath("textured.json"));
  ASSERT_TRUE(r.ok()) << r.formattedDiagnostics();
  const api::MaterialLayout& l = r.material->layout;
  EXPECT_EQ(l.material, "textured");
  EXPECT_TRUE(l.lights.dynamic);
  EXPECT_EQ(l.lights.maxLights, 8u);
  ASSERT_EQ(l.vertexInputs.size(), 3u);
  EXPECT_EQ(l.vertexInputs[2].name, "uv");
  const api::UniformBlock* frame = l.block("FenyxFrame");
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->binding, 0u);
  EXPECT_TRUE(frame->member("world")->rowMajor);
  EXPECT_EQ(frame->member("eyePosition")->type, api::ValueType::Float3);
  const api::UniformBlock* lights = l.block("FenyxLights");
  ASSERT_TRUE(lights);
  EXPECT_EQ(lights->member("lightDiffuse")->arraySize, 8u);
  EXPECT_EQ(lights->member("lightDiffuse")->arrayStride, 16u);
  const api::TextureBinding* albedo = l.texture("albedoMap");
  ASSERT_TRUE(albedo);
  EXPECT_EQ(albedo->samplerName, "albedoMap_sampler");
  EXPECT_NE(albedo->binding, albedo->samplerBinding);
  EXPECT_EQ(albedo->defaultPath, "textures/checker.png");  // as written in the graph
  EXPECT_EQ(albedo->resolvedDefaultPath, graphPath("textures/checker.png"));
  EXPECT_TRUE(fs::exists(albedo->resolvedDefaultPath));

  std::string error;
  std::optional<api::MaterialLayout> again = api::parseLayout(r.material->layoutJson, &error);
  ASSERT_TRUE(again) << error;
  EXPECT_EQ(again->uniformBlocks.size(), l.uniformBlocks.size());
  EXPECT_FALSE(api::parseLayout("{", &error));
  EXPECT_FALSE(error.empty());
  EXPECT_FALSE(api::parseLayout(R"({"fenyx_layout": 1})", &error));
  EXPECT_NE(error.find("material"), std::string::npos) << error;
}

TEST(Api, TargetsAndSpirvOptions) {
  api::LoadResult g = api::loadGraph(graphPath("seed_phong.json"));
  ASSERT_TRUE(g.ok());
  api::CompileResult both = api::compile(*g.graph);
  ASSERT_TRUE(both.ok()) << both.formattedDiagnostics();
  EXPECT_FALSE(both.material->hlsl.fragment.spirv.empty());

  api::CompileOptions glslOnly;
  glslOnly.targets = {true, false};
  api::CompileResult glsl = api::compile(*g.graph, glslOnly);
  ASSERT_TRUE(glsl.ok()) << glsl.formattedDiagnostics();
  EXPECT_EQ(glsl.material->glsl.fragment.spirv, both.material->glsl.fragment.spirv);
  EXPECT_EQ(glsl.material->glsl.vertex.spirv, both.material->glsl.vertex.spirv);
  EXPECT_TRUE(glsl.material->hlsl.fragment.source.empty());
  EXPECT_TRUE(glsl.material->hlsl.fragment.spirv.empty());
  EXPECT_EQ(glsl.material->files().size(), 5u);  // 2 sources, 2 .spv, the layout

  api::CompileOptions hlslOnly;
  hlslOnly.targets = {false, true};
  api::CompileResult hlsl = api::compile(*g.graph, hlslOnly);
  ASSERT_TRUE(hlsl.ok()) << hlsl.formattedDiagnostics();
  EXPECT_EQ(hlsl.material->hlsl.fragment.spirv, both.material->hlsl.fragment.spirv);
  EXPECT_EQ(hlsl.material->hlsl.fragment.entryPoint, "main");
  EXPECT_EQ(hlsl.material->hlsl.fragment.sourceFile, "seed_phong.ps.hlsl");

  api::CompileOptions sourcesOnly;
  sourcesOnly.spirv = false;
  api::CompileResult src = api::compile(*g.graph, sourcesOnly);
  ASSERT_TRUE(src.ok());
  EXPECT_EQ(src.material->glsl.fragment.source, both.material->glsl.fragment.source);
  EXPECT_TRUE(src.material->glsl.fragment.spirv.empty());

  api::CompileOptions unoptimized;
  unoptimized.optimize = false;
  api::CompileResult u = api::compile(*g.graph, unoptimized);
  ASSERT_TRUE(u.ok());
  EXPECT_NE(u.material->glsl.fragment.spirv, both.material->glsl.fragment.spirv);
}

TEST(Api, StaticAndDynamicLights) {
  api::LoadResult g = api::parseGraph(kRedGraph);
  ASSERT_TRUE(g.ok());
  api::CompileOptions four;
  four.lights = api::LightOptions::Dynamic(4);
  api::CompileResult d = api::compile(*g.graph, four);
  ASSERT_TRUE(d.ok()) << d.formattedDiagnostics();
  EXPECT_EQ(d.material->layout.block("FenyxLights")->member("lightPosition")->arraySize, 4u);

  api::CompileOptions fixed;
  fixed.lights = api::LightOptions::Static({api::LightType::Spot, api::LightType::Point});
  api::CompileResult s = api::compile(*g.graph, fixed);
  ASSERT_TRUE(s.ok()) << s.formattedDiagnostics();
  EXPECT_FALSE(s.material->layout.lights.dynamic);
  EXPECT_EQ(s.material->layout.lights.staticTypes,
            (std::vector<api::LightType>{api::LightType::Spot, api::LightType::Point}));
  EXPECT_EQ(s.material->layout.block("FenyxLights")->member("lightPosition")->arraySize, 2u);
  EXPECT_NE(s.material->layoutJson.find("\"static\""), std::string::npos);
}

// Several threads compiling at once, one shared Graph and separate ones, give exactly what one
// thread gives.
TEST(Api, ConcurrentCompilesAreSafe) {
  const std::vector<std::string> names = {"seed_phong.json", "textured.json", "toon.json", "procedural.json"};
  std::vector<api::CompileResult> serial;
  for (const std::string& n : names) {
    serial.push_back(api::compileFile(graphPath(n)));
    ASSERT_TRUE(serial.back().ok()) << serial.back().formattedDiagnostics();
  }
  api::LoadResult shared = api::loadGraph(graphPath("seed_phong.json"));
  ASSERT_TRUE(shared.ok());
  constexpr int kThreads = 4, kRounds = 2;
  std::vector<std::vector<api::CompileResult>> results(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      for (int round = 0; round < kRounds; ++round) {
        results[t].push_back(api::compile(*shared.graph));  // the same Graph from every thread
        results[t].push_back(api::compileFile(graphPath(names[size_t(t + round) % names.size()])));
      }
    });
  for (std::thread& t : threads) t.join();
  for (int t = 0; t < kThreads; ++t)
    for (int round = 0; round < kRounds; ++round) {
      const api::CompileResult& s = results[t][size_t(2 * round)];
      const api::CompileResult& f = results[t][size_t(2 * round + 1)];
      ASSERT_TRUE(s.ok() && f.ok());
      EXPECT_EQ(s.material->files().size(), serial[0].material->files().size());
      for (size_t i = 0; i < s.material->files().size(); ++i)
        EXPECT_EQ(s.material->files()[i].contents, serial[0].material->files()[i].contents);
      const api::CompileResult& expected = serial[size_t(t + round) % names.size()];
      EXPECT_EQ(f.material->glsl.fragment.spirv, expected.material->glsl.fragment.spirv);
      EXPECT_EQ(f.material->hlsl.fragment.spirv, expected.material->hlsl.fragment.spirv);
      EXPECT_EQ(f.material->layoutJson, expected.material->layoutJson);
    }
}

TEST(Api, Version) {
  EXPECT_STREQ(api::version(), FENYX_VERSION_STRING);
  EXPECT_EQ(FENYX_VERSION, FENYX_VERSION_MAJOR * 10000 + FENYX_VERSION_MINOR * 100 + FENYX_VERSION_PATCH);
  EXPECT_FALSE(api::glslangVersion().empty());
}

namespace {

// A material instance through the API: the base's files, as compileFile of the base gives them, plus
// the instance's values (docs/formats.md, "Material instances").
TEST(Api, CompileFileOfAnInstanceGivesTheBaseAndTheInstanceValues) {
  const fs::path dir = fs::temp_directory_path() / ("fenyx_api_instance_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string instance = (dir / "shiny.json").string();
  std::ofstream(instance) << R"({"fenyx": 1, "kind": "material_instance", "base": ")" +
                                 graphPath("seed_phong.json") + R"(", "parameters": {"specularPower": 48}})";
  api::CompileOptions options;
  options.allowedPaths = {std::string(FENYX_SOURCE_DIR) + "/graphs"};
  const api::LoadResult loaded = api::loadGraph(instance, api::LoadOptions{options.allowedPaths, {}});
  ASSERT_TRUE(loaded.ok()) << loaded.formattedDiagnostics();
  EXPECT_EQ(loaded.graph->name(), "seed_phong");
  for (const api::Parameter& p : loaded.graph->parameters()) {
    if (p.name == "specularPower") {
      EXPECT_EQ(p.defaultValue, std::vector<double>{48});
    }
  }
  const api::CompileResult r = api::compileFile(instance, options);
  const api::CompileResult base = api::compileFile(graphPath("seed_phong.json"));
  fs::remove_all(dir);
  ASSERT_TRUE(r.ok()) << r.formattedDiagnostics();
  ASSERT_TRUE(base.ok()) << base.formattedDiagnostics();
  ASSERT_TRUE(r.material->instance.has_value());
  EXPECT_FALSE(base.material->instance.has_value());
  const api::InstanceValues& values = *r.material->instance;
  EXPECT_EQ(values.name, "shiny");
  std::vector<api::OutputFile> expected = base.material->files();
  expected.push_back({"shiny.instance.json", values.json});
  const std::vector<api::OutputFile> files = r.material->files();
  ASSERT_EQ(files.size(), expected.size());
  for (size_t i = 0; i < files.size(); ++i) {
    EXPECT_EQ(files[i].name, expected[i].name);
    EXPECT_EQ(files[i].contents, expected[i].contents) << files[i].name;
  }
  const api::UniformBlock* block = r.material->layout.block("FenyxMaterial");
  ASSERT_NE(block, nullptr);
  ASSERT_EQ(values.materialBlock.size(), block->size);
  const api::BlockMember* power = block->member("specularPower");
  ASSERT_NE(power, nullptr);
  float f = 0;
  std::memcpy(&f, values.materialBlock.data() + power->offset, 4);
  EXPECT_EQ(f, 48.0f);
}

// An instance's base is compiled at its defaults: a variant asked of an instance whose base has
// static parameters is an input error, never a crash (there is no unspecialized graph to build it).
TEST(Api, AnInstanceOfAVariantMaterialTakesNoVariant) {
  const fs::path dir =
      fs::temp_directory_path() / ("fenyx_api_instance_variant_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string instance = (dir / "plain.json").string();
  std::ofstream(instance) << R"({"fenyx": 1, "kind": "material_instance", "base": ")" +
                                 graphPath("variants/brick_variants.json") + R"(", "parameters": {}})";
  api::CompileOptions options;
  options.allowedPaths = {std::string(FENYX_SOURCE_DIR) + "/graphs"};
  options.variant = {{"quality", "low"}};
  const api::CompileResult r = api::compileFile(instance, options);
  options.variant.clear();
  const api::CompileResult defaults = api::compileFile(instance, options);
  fs::remove_all(dir);
  EXPECT_EQ(r.status, api::Status::InputError) << r.formattedDiagnostics();
  EXPECT_FALSE(r.material.has_value());
  ASSERT_TRUE(defaults.ok()) << defaults.formattedDiagnostics();
  EXPECT_TRUE(defaults.material->instance.has_value());
}

// compileVariants builds what `fenyx compile` builds for a graph with static parameters: the same
// variants in the same order, each with the bytes of the files NAME.variants.json names; pins
// narrow the set, and a set past the limit is one input error before anything is built.
TEST(Api, CompileVariantsGivesTheCliVariants) {
  const fs::path dir = fs::temp_directory_path() / ("fenyx_api_variants_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string graphs = std::string(FENYX_SOURCE_DIR) + "/graphs";
  const std::string graph = graphPath("variants/brick_variants.json");
  const std::string cmd =
      std::string(FENYX_BINARY) + " compile " + graph + " --allow-path " + graphs + " -o " + dir.string();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const nlohmann::json index = nlohmann::json::parse(readFile(dir / "brick_variants.variants.json"));

  api::LoadResult loaded = api::loadGraph(graph, api::LoadOptions{{graphs}, {}});
  ASSERT_TRUE(loaded.ok()) << formatDiagnostics(loaded.diagnostics);
  api::CompileOptions options;
  const api::VariantsResult all = api::compileVariants(*loaded.graph, options);
  ASSERT_TRUE(all.ok()) << all.formattedDiagnostics();
  ASSERT_EQ(all.variants.size(), 6u);  // use_normal_map (2) x quality (3)
  const char* keys[] = {"use_normal_map=false,quality=low",   "use_normal_map=false,quality=medium",
                        "use_normal_map=false,quality=high",  "use_normal_map=true,quality=low",
                        "use_normal_map=true,quality=medium", "use_normal_map=true,quality=high"};
  ASSERT_EQ(index["variants"].size(), 6u);
  for (size_t i = 0; i < 6; ++i) {
    const api::CompiledMaterial& v = all.variants[i];
    EXPECT_EQ(v.variantKey, keys[i]);
    // The index lists the variants in the same order, and names the file holding each module.
    EXPECT_EQ(index["variants"][i]["key"], keys[i]);
    const std::string name = index["variants"][i]["files"]["glsl.frag.spv"];
    const std::string bytes = readFile(dir / name);
    ASSERT_EQ(bytes.size(), v.glsl.fragment.spirv.size() * 4) << name;
    EXPECT_EQ(std::memcmp(bytes.data(), v.glsl.fragment.spirv.data(), bytes.size()), 0) << name;
  }
  options.variant = {{"quality", "high"}};
  const api::VariantsResult pinned = api::compileVariants(*loaded.graph, options);
  ASSERT_TRUE(pinned.ok()) << pinned.formattedDiagnostics();
  ASSERT_EQ(pinned.variants.size(), 2u);
  EXPECT_EQ(pinned.variants[1].variantKey, keys[5]);
  fs::remove_all(dir);

  // Nine static bools make 512 variants: refused, nothing compiled.
  std::string nodes;
  for (int b = 0; b < 9; ++b)
    nodes +=
        "\"b" + std::to_string(b) + "\": {\"op\": \"parameter\", \"type\": \"bool\", \"static\": true}, ";
  api::LoadResult many =
      api::parseGraph(R"({"fenyx": 1, "nodes": {)" + nodes +
                      R"("c": {"op": "constant", "value": [1, 0, 0, 1]}}, "output": "c"})");
  ASSERT_TRUE(many.ok()) << formatDiagnostics(many.diagnostics);
  const api::VariantsResult refused = api::compileVariants(*many.graph);
  EXPECT_EQ(refused.status, api::Status::InputError);
  EXPECT_TRUE(refused.variants.empty());
  EXPECT_NE(refused.formattedDiagnostics().find("512 variants"), std::string::npos)
      << refused.formattedDiagnostics();
  // A graph without static parameters is its one material.
  const api::VariantsResult one = api::compileVariants(*api::parseGraph(kRedGraph).graph);
  ASSERT_TRUE(one.ok()) << one.formattedDiagnostics();
  EXPECT_EQ(one.variants.size(), 1u);
  EXPECT_EQ(one.variants[0].variantKey, "");
}

}  // namespace
