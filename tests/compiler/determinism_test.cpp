// Determinism (formats-v1 section 3: the same inputs give byte-identical files) and independence
// from node ids: renaming every non-parameter node changes no output byte, and ids or parameter
// names that are keywords of GLSL or HLSL compile through both paths.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_support.h"

namespace fenyx::test {
namespace {

using ordered_json = nlohmann::ordered_json;

std::vector<std::string> exampleArgs() {
  std::vector<std::string> args;
  for (const fs::path& g : exampleMaterials()) args.push_back(g.string());
  return args;
}

std::map<std::string, std::string> compileAll(const std::vector<std::string>& extra, const fs::path& out) {
  std::vector<std::string> args{"compile"};
  for (const std::string& g : exampleArgs()) args.push_back(g);
  args.insert(args.end(), {"-o", out.string()});
  args.insert(args.end(), extra.begin(), extra.end());
  const ProcessResult r = fenyx(args);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "");
  return readTree(out);
}

void expectSameTrees(const std::map<std::string, std::string>& a, const std::map<std::string, std::string>& b,
                     const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (const auto& [name, contents] : a) {
    ASSERT_TRUE(b.count(name)) << what << ": " << name << " is missing";
    EXPECT_TRUE(b.at(name) == contents) << what << ": " << name << " differs";
  }
}

TEST(Determinism, TwiceAndAcrossJobCounts) {
  TempDir a, b, c;
  const auto first = compileAll({"-j", "1"}, a.path());
  const auto second = compileAll({"-j", "1"}, b.path());
  const auto parallel = compileAll({"-j", "2"}, c.path());
  std::vector<std::string> graphs;
  for (const fs::path& g : exampleMaterials()) graphs.push_back(g.string());
  ASSERT_EQ(first.size(), testcommon::compileOutputCount(graphs)) << "four files per stage and the layout";
  expectSameTrees(first, second, "-j 1 twice");
  expectSameTrees(first, parallel, "-j 1 vs -j 2");
}

// Output does not depend on how the graph's path is spelled or on the working directory (texture
// defaults are written relative to the graph).
TEST(Determinism, PathSpellingAndWorkingDirectory) {
  TempDir a, b;
  const fs::path graph = graphsDir() / "textured.json";
  ASSERT_EQ(fenyx({"compile", graph.string(), "-o", a.path().string()}).exitCode, 0);
  const ProcessResult r = fenyx({"compile", "textured.json", "-o", b.path().string()}, graphsDir());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  expectSameTrees(readTree(a.path()), readTree(b.path()),
                  "absolute path vs relative path from the graph's folder");
}

// A SPIR-V cache (--cache DIR) serves the same bytes a fresh compile makes, cold and warm.
TEST(Determinism, CacheServesTheSameBytes) {
  TempDir plain, cold, warm, cache;
  const auto reference = compileAll({}, plain.path());
  const auto first = compileAll({"--cache", (cache / "spv").string()}, cold.path());
  const auto second = compileAll({"--cache", (cache / "spv").string()}, warm.path());
  expectSameTrees(reference, first, "no cache vs cold cache");
  expectSameTrees(reference, second, "no cache vs warm cache");
}

// In one process: no state carried from one compile to the next (the vertex-stage cache, the
// compound typing cache) changes an output.
TEST(Determinism, InProcessRepeatsAndInterleaving) {
  const auto materials = exampleMaterials();
  ASSERT_GE(materials.size(), 2u);
  CompileOptions options;
  auto compile = [&](const fs::path& g) {
    CompileResult r = compileFile(g.string(), options);
    EXPECT_TRUE(r.output) << r.diags.format();
    return r;
  };
  const CompileResult first = compile(materials[0]);
  for (size_t i = 1; i < materials.size(); ++i) compile(materials[i]);
  const CompileResult again = compile(materials[0]);
  ASSERT_TRUE(first.output && again.output);
  EXPECT_EQ(first.output->source(Stage::Fragment, Language::Glsl),
            again.output->source(Stage::Fragment, Language::Glsl));
  EXPECT_EQ(first.output->source(Stage::Fragment, Language::Hlsl),
            again.output->source(Stage::Fragment, Language::Hlsl));
  EXPECT_EQ(first.output->layoutJson, again.output->layoutJson);
  EXPECT_EQ(first.output->spirv(Stage::Fragment, Language::Glsl),
            again.output->spirv(Stage::Fragment, Language::Glsl));
  EXPECT_EQ(first.output->spirv(Stage::Fragment, Language::Hlsl),
            again.output->spirv(Stage::Fragment, Language::Hlsl));
  EXPECT_EQ(first.output->spirv(Stage::Vertex, Language::Glsl),
            again.output->spirv(Stage::Vertex, Language::Glsl));
}

// --- Id independence.

std::string renameReference(const std::string& ref, const std::map<std::string, std::string>& renames) {
  const size_t dot = ref.find('.');
  const std::string id = ref.substr(0, dot);
  auto it = renames.find(id);
  if (it == renames.end()) return ref;
  return it->second + (dot == std::string::npos ? std::string() : ref.substr(dot));
}

// Every non-parameter node id gets `prefix`; references follow; member order is kept.
std::string renameNodes(const std::string& text, const std::string& prefix, size_t* renamed) {
  ordered_json g = ordered_json::parse(text);
  std::map<std::string, std::string> renames;
  for (auto& [id, node] : g.at("nodes").items())
    if (node.at("op") != "parameter") renames[id] = prefix + id;
  ordered_json nodes = ordered_json::object();
  for (auto& [id, node] : g.at("nodes").items()) {
    ordered_json copy = node;
    if (copy.contains("inputs"))
      for (auto& [port, value] : copy.at("inputs").items())
        if (value.is_string()) value = renameReference(value.get<std::string>(), renames);
    nodes[renames.count(id) ? renames.at(id) : id] = copy;
  }
  g["nodes"] = nodes;
  g["output"] = renameReference(g.at("output").get<std::string>(), renames);
  if (g.contains("displacement"))
    g["displacement"] = renameReference(g.at("displacement").get<std::string>(), renames);
  *renamed = renames.size();
  return g.dump(2);
}

// Everything compileFile produces, as files would hold it.
std::map<std::string, std::string> outputsOf(const fs::path& graph, const LightConfig& lights) {
  CompileOptions options;
  options.lights = lights;
  CompileResult r = compileFile(graph.string(), options);
  EXPECT_TRUE(r.output) << r.diags.format();
  if (!r.output) return {};
  const CompiledMaterial& m = *r.output;
  auto bytes = [](const std::vector<uint32_t>& w) {
    return std::string(reinterpret_cast<const char*>(w.data()), w.size() * 4);
  };
  auto files = sourcesOf(m);
  files["glsl.vert.spv"] = bytes(m.spirv(Stage::Vertex, Language::Glsl));
  files["glsl.frag.spv"] = bytes(m.spirv(Stage::Fragment, Language::Glsl));
  files["hlsl.vert.spv"] = bytes(m.spirv(Stage::Vertex, Language::Hlsl));
  files["hlsl.frag.spv"] = bytes(m.spirv(Stage::Fragment, Language::Hlsl));
  files["layout.json"] = m.layoutJson;
  files["name"] = m.name;
  return files;
}

class RenamedIds : public ::testing::TestWithParam<fs::path> {};

TEST_P(RenamedIds, GiveIdenticalOutput) {
  TempDir copyDir;
  const fs::path graph = GetParam();
  size_t renamed = 0;
  const std::string text = renameNodes(readFile(graph), "renamed_", &renamed);
  ASSERT_GT(renamed, 0u);
  ASSERT_NE(text.find("\"renamed_"), std::string::npos);
  // Same file name (the default material name) and the same relative texture and import paths.
  const fs::path copy = copyDir / graph.filename().string();
  writeFile(copy, text);
  for (const char* folder : {"textures", "lib"})  // texture defaults and imported node definitions
    if (fs::exists(graphsDir() / folder))
      fs::copy(graphsDir() / folder, copyDir / folder, fs::copy_options::recursive);
  // Dynamic lights, and static lights for each scene of this material.
  std::vector<std::pair<std::string, LightConfig>> configs{{"dynamic", dynamicLights()}};
  for (const fs::path& scene : exampleScenes()) {
    const SceneLights lights = readSceneLights(scene);
    if (lights.material == graph.lexically_normal())
      configs.emplace_back(scene.filename().string(), staticLights(lights.types));
  }
  for (const auto& [what, lights] : configs) {
    const auto original = outputsOf(graph, lights), copied = outputsOf(copy, lights);
    expectSameTrees(original, copied, "renamed ids, " + what);
  }
}

INSTANTIATE_TEST_SUITE_P(Examples, RenamedIds, ::testing::ValuesIn(exampleMaterials()),
                         [](const ::testing::TestParamInfo<fs::path>& info) {
                           return exampleName(info.param);
                         });

// --- Keywords as ids and as parameter names.

const std::vector<std::string> kKeywords = {"main",    "texture", "float4",      "sampler",
                                            "cbuffer", "return",  "gl_Position", "input",
                                            "output",  "discard", "precision"};

// Keywords as parameter names: "texture" and "sampler" are textures, the rest numeric.
std::string keywordParameterGraph() {
  return R"({
  "fenyx": 1,
  "name": "keyword_parameters",
  "nodes": {
    "texture":     { "op": "parameter", "type": "texture2d", "default": "a.png" },
    "sampler":     { "op": "parameter", "type": "texture2d", "default": "b.png" },
    "main":        { "op": "parameter", "type": "float4", "default": [0.1, 0.2, 0.3, 1] },
    "float4":      { "op": "parameter", "type": "float4", "default": [0.5, 0.5, 0.5, 1] },
    "cbuffer":     { "op": "parameter", "type": "float", "default": 1 },
    "return":      { "op": "parameter", "type": "float", "default": 2 },
    "gl_Position": { "op": "parameter", "type": "float3", "default": [0, 1, 0] },
    "input":       { "op": "parameter", "type": "float2", "default": [2, 2] },
    "output":      { "op": "parameter", "type": "float", "default": 0.5 },
    "discard":     { "op": "parameter", "type": "float4", "default": [0, 0, 0, 1] },
    "precision":   { "op": "parameter", "type": "float", "default": 16 },
    "uv":     { "op": "texcoord" },
    "tiled":  { "op": "multiply", "inputs": { "a": "uv", "b": "input" } },
    "s1":     { "op": "sample", "inputs": { "texture": "texture", "uv": "tiled" } },
    "s2":     { "op": "sample", "inputs": { "texture": "sampler", "uv": "uv" } },
    "sum":    { "op": "add", "inputs": { "a": "s1", "b": "s2" } },
    "sum2":   { "op": "add", "inputs": { "a": "sum", "b": "main" } },
    "sum3":   { "op": "add", "inputs": { "a": "sum2", "b": "float4" } },
    "scaled": { "op": "multiply", "inputs": { "a": "sum3", "b": "cbuffer" } },
    "scaled2":{ "op": "multiply", "inputs": { "a": "scaled", "b": "return" } },
    "scaled3":{ "op": "multiply", "inputs": { "a": "scaled2", "b": "output" } },
    "n":      { "op": "combine", "inputs": { "x": "gl_Position", "w": 0 } },
    "tinted": { "op": "add", "inputs": { "a": "scaled3", "b": "n" } },
    "surface":{ "op": "phong", "inputs": { "diffuseColor": "tinted", "ambientColor": "discard",
                                           "specularPower": "precision", "specularColor": [1, 1, 1, 1] } }
  },
  "output": "surface"
})";
}

// Keywords as the ids of ordinary nodes.
std::string keywordNodeGraph() {
  return R"({
  "fenyx": 1,
  "name": "keyword_nodes",
  "nodes": {
    "tex":         { "op": "parameter", "type": "texture2d", "default": "a.png" },
    "main":        { "op": "texcoord" },
    "texture":     { "op": "sample", "inputs": { "texture": "tex", "uv": "main" } },
    "float4":      { "op": "multiply", "inputs": { "a": "texture", "b": 0.5 } },
    "sampler":     { "op": "world_normal" },
    "cbuffer":     { "op": "dot", "inputs": { "a": "sampler", "b": [0, 0, 1] } },
    "return":      { "op": "saturate", "inputs": { "a": "cbuffer" } },
    "gl_Position": { "op": "world_position" },
    "input":       { "op": "length", "inputs": { "a": "gl_Position" } },
    "discard":     { "op": "multiply", "inputs": { "a": "float4", "b": "return" } },
    "precision":   { "op": "add", "inputs": { "a": "discard", "b": "input" } },
    "l":           { "op": "light_diffuse" },
    "lit":         { "op": "multiply", "inputs": { "a": "l", "b": "precision" } },
    "output":      { "op": "light_sum", "inputs": { "value": "lit" } }
  },
  "output": "output"
})";
}

void compileThroughBothPaths(const std::string& text, const std::string& file, CompiledMaterial& out) {
  TempDir dir;
  writeFile(dir / file, text);
  for (const LightConfig& lights : {dynamicLights(), staticLights({0, 1, 2})}) {
    CompileOptions options;
    options.lights = lights;
    CompileResult r = compileFile((dir / file).string(), options);
    ASSERT_EQ(r.status, Status::Ok) << r.diags.format();
    ASSERT_TRUE(r.output);
    EXPECT_FALSE(r.output->spirv(Stage::Fragment, Language::Glsl).empty());
    EXPECT_FALSE(r.output->spirv(Stage::Fragment, Language::Hlsl).empty());
    out = *r.output;
  }
  // And through the CLI, with every binding where layout.json says.
  TempDir outDir;
  const ProcessResult r = fenyx({"compile", (dir / file).string(), "-o", outDir.path().string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  checkLayoutParity(outDir.path(), out.name);
  // The standalone tools take the sources as they are.
  TempDir scratch;
  for (const auto& [suffix, stage] : {std::pair{".frag.glsl", ""}, std::pair{".ps.hlsl", "frag"}}) {
    std::vector<std::string> argv{kGlslangValidator, "-V"};
    if (*stage) argv.insert(argv.end(), {"-D", "-e", "main", "-S", stage});
    argv.push_back((outDir / (out.name + suffix)).string());
    const ProcessResult v = run(argv, scratch.path());
    EXPECT_EQ(v.exitCode, 0) << v.out << v.err;
  }
}

TEST(Keywords, AsParameterNames) {
  CompiledMaterial m;
  compileThroughBothPaths(keywordParameterGraph(), "keyword_parameters.json", m);
  if (HasFatalFailure()) return;
  const nlohmann::json layout = nlohmann::json::parse(m.layoutJson);
  // The layout keeps the names; the code uses the mangled symbols.
  std::map<std::string, std::string> symbols;
  for (const auto& b : layout.at("uniform_blocks"))
    if (b.at("name") == "FenyxMaterial")
      for (const auto& member : b.at("members")) symbols[member.at("name")] = member.at("symbol");
  for (const auto& t : layout.at("textures")) symbols[t.at("name")] = t.at("symbol");
  for (const std::string& k : kKeywords) {
    ASSERT_TRUE(symbols.count(k)) << k << " is not in the layout";
    EXPECT_EQ(symbols.at(k), "p_" + k);
    EXPECT_NE(m.source(Stage::Fragment, Language::Glsl).find(" p_" + k), std::string::npos) << k;
    EXPECT_NE(m.source(Stage::Fragment, Language::Hlsl).find(" p_" + k), std::string::npos) << k;
  }
  // Numeric members in document order.
  std::vector<std::string> order;
  for (const auto& b : layout.at("uniform_blocks"))
    if (b.at("name") == "FenyxMaterial")
      for (const auto& member : b.at("members")) order.push_back(member.at("name"));
  EXPECT_EQ(order, (std::vector<std::string>{"main", "float4", "cbuffer", "return", "gl_Position", "input",
                                             "output", "discard", "precision"}));
  EXPECT_EQ(layout.at("samplers")[1].at("name"), "sampler_sampler");
  EXPECT_EQ(layout.at("samplers")[1].at("symbol"), "s_sampler");
}

// A numeric parameter named like a texture's sampler ("albedo" and "albedo_sampler") must not
// collide with it (once both were p_albedo_sampler and glslang rejected the fragment stage with
// "redefinition"). Samplers now have their own prefix, s_ (compiler/backend/decide_layout.cpp).
TEST(Keywords, ParameterNamedLikeATexturesSampler) {
  const std::string graph = R"({"fenyx": 1, "nodes": {
    "albedo": {"op": "parameter", "type": "texture2d", "default": "a.png"},
    "albedo_sampler": {"op": "parameter", "type": "float4", "default": [1, 1, 1, 1]},
    "uv": {"op": "texcoord"},
    "s": {"op": "sample", "inputs": {"texture": "albedo", "uv": "uv"}},
    "m": {"op": "multiply", "inputs": {"a": "s", "b": "albedo_sampler"}}}, "output": "m"})";
  CompiledMaterial m;
  compileThroughBothPaths(graph, "collision.json", m);
}

TEST(Keywords, AsNodeIds) {
  CompiledMaterial m;
  compileThroughBothPaths(keywordNodeGraph(), "keyword_nodes.json", m);
  if (HasFatalFailure()) return;
  // Node ids never reach the code: it is the same as with plain ids.
  size_t renamed = 0;
  const std::string plain = renameNodes(keywordNodeGraph(), "node_", &renamed);
  CompiledMaterial p;
  compileThroughBothPaths(plain, "keyword_nodes.json", p);
  EXPECT_EQ(m.source(Stage::Fragment, Language::Glsl), p.source(Stage::Fragment, Language::Glsl));
  EXPECT_EQ(m.source(Stage::Fragment, Language::Hlsl), p.source(Stage::Fragment, Language::Hlsl));
  EXPECT_EQ(m.layoutJson, p.layoutJson);
}

}  // namespace
}  // namespace fenyx::test
