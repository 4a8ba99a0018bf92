// Static switches and variants (docs/formats.md, "Static switches and variants"): a static
// parameter fixes a static_switch's branch at compile time, dead branches vanish before printing
// (their nodes and textures nowhere in the variant), `fenyx compile` builds every combination
// (or the ones --variant pins) under stable keys with NAME.variants.json, shares identical modules,
// and refuses more than budgets::kMaxVariants.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "driver/budgets.h"
#include "fenyx/compiler.h"
#include "test_support.h"

namespace fenyx::test {
namespace {

using nlohmann::json;

// quality (low, medium, high) x use_tint (false, true): low and medium take the same branch, so
// their variants are the same shaders; the texture `albedo` is read only when quality is high, the
// parameter `tint` only when use_tint is true.
const std::string kGraph = R"({"fenyx": 1, "name": "sw", "nodes": {
  "quality": {"op": "parameter", "type": "enum", "values": ["low", "medium", "high"], "static": true, "default": "medium"},
  "use_tint": {"op": "parameter", "type": "bool", "static": true},
  "albedo": {"op": "parameter", "type": "texture2d"},
  "uv": {"op": "texcoord"},
  "sampled": {"op": "sample", "inputs": {"texture": "albedo", "uv": "uv"}},
  "flat": {"op": "constant", "value": [0.25, 0.5, 0.75, 1]},
  "base": {"op": "static_switch", "inputs": {"switch": "quality", "low": "flat", "medium": "flat", "high": "sampled"}},
  "tint": {"op": "parameter", "type": "float4", "default": [1, 0.5, 0.5, 1]},
  "tinted": {"op": "multiply", "inputs": {"a": "base", "b": "tint"}},
  "color": {"op": "static_switch", "inputs": {"switch": "use_tint", "true": "tinted", "false": "base"}}
}, "output": "color"})";

const std::vector<std::string> kKeys = {"quality=low,use_tint=false",    "quality=low,use_tint=true",
                                        "quality=medium,use_tint=false", "quality=medium,use_tint=true",
                                        "quality=high,use_tint=false",   "quality=high,use_tint=true"};

std::set<std::string> filesIn(const fs::path& dir) {
  std::set<std::string> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

// "fenyx: stages: R requested, C compiled" (FENYX_STATS).
std::pair<int, int> stageCounts(const std::string& err) {
  std::smatch m;
  if (!std::regex_search(err, m, std::regex(R"(stages: (\d+) requested, (\d+) compiled)"))) return {-1, -1};
  return {std::stoi(m[1]), std::stoi(m[2])};
}

// The diagnostics without FENYX_STATS's counts after them.
std::string firstLine(const std::string& err) {
  return err.substr(0, err.find('\n') + 1);
}

ProcessResult compile(const fs::path& graph, const fs::path& out, std::vector<std::string> extra = {}) {
  testcommon::ProcessOptions options;
  options.env = {{"FENYX_STATS", "1"}};
  std::vector<std::string> argv = {kFenyx, "compile", graph.string(), "-o", out.string()};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return testcommon::run(argv, options);
}

CompiledMaterial compileVariant(const fs::path& graph, const StaticChoice& choice) {
  CompileOptions options;
  options.spirv = false;
  options.variant = choice;
  CompileResult r = compileFile(graph.string(), options);
  EXPECT_TRUE(r.output) << r.diags.format();
  return r.output ? std::move(*r.output) : CompiledMaterial{};
}

bool hasTexture(const Layout& layout, const std::string& name) {
  for (const TextureBinding& t : layout.textures)
    if (t.name == name) return true;
  return false;
}

bool hasMember(const Layout& layout, const std::string& name) {
  for (const UniformBlock& b : layout.blocks)
    for (const BlockMember& m : b.members)
      if (m.name == name) return true;
  return false;
}

TEST(StaticVariants, DeadBranchesAreNowhereInTheOutput) {
  TempDir dir;
  writeFile(dir / "sw.json", kGraph);
  const CompiledMaterial low = compileVariant(dir / "sw.json", {{"quality", "low"}, {"use_tint", "false"}});
  const CompiledMaterial high = compileVariant(dir / "sw.json", {{"quality", "high"}, {"use_tint", "true"}});
  for (const char* dead : {"(sample)", "albedo", "(multiply)", "tint", "static_switch", "quality"})
    for (const StageOutput& s : low.stages)
      EXPECT_EQ(s.source.find(dead), std::string::npos) << dead << "\n" << s.source;
  EXPECT_FALSE(hasTexture(low.layout, "albedo"));
  EXPECT_FALSE(hasMember(low.layout, "tint"));
  EXPECT_TRUE(hasTexture(high.layout, "albedo"));
  EXPECT_TRUE(hasMember(high.layout, "tint"));
  const std::string& frag = high.source(Stage::Fragment, Language::Glsl);
  // Comments name the graph's own nodes: "sampled" is node #4 of the document, "tinted" #8.
  EXPECT_NE(frag.find("// graph node #4 (sample)"), std::string::npos) << frag;
  EXPECT_NE(frag.find("// graph node #8 (multiply)"), std::string::npos) << frag;
  EXPECT_EQ(frag.find("#5"), std::string::npos) << frag;  // "flat", the constant only low and medium read
  // A static parameter is no uniform: it occupies no bytes; the layout names the variant's values.
  EXPECT_FALSE(hasMember(high.layout, "quality"));
  const json layout = json::parse(high.layoutJson);
  EXPECT_EQ(layout["variant"], "quality=high,use_tint=true");
  EXPECT_EQ(layout["static"], json::parse(R"({"quality": "high", "use_tint": true})"));
  EXPECT_EQ(layout["stages"][1]["spirv_glsl"], "sw.quality-high.use_tint-true.glsl.frag.spv");
}

TEST(StaticVariants, WithoutAVariantTheDefaultsAreBuilt) {
  TempDir dir;
  writeFile(dir / "sw.json", kGraph);
  CompileOptions options;
  options.spirv = false;
  CompileResult r = compileFile((dir / "sw.json").string(), options);
  ASSERT_TRUE(r.output) << r.diags.format();
  EXPECT_EQ(r.output->layout.variantKey, "quality=medium,use_tint=false");
  EXPECT_EQ(sourcesOf(*r.output),
            sourcesOf(compileVariant(dir / "sw.json", {{"quality", "medium"}, {"use_tint", "false"}})));
}

TEST(StaticVariants, CompileBuildsEveryVariantAndSharesIdenticalModules) {
  TempDir dir;
  writeFile(dir / "sw.json", kGraph);
  const ProcessResult r = compile(dir / "sw.json", dir / "out");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const json index = json::parse(readFile(dir / "out" / "sw.variants.json"));
  EXPECT_EQ(index["fenyx"], 1);
  EXPECT_EQ(index["kind"], "variants");
  EXPECT_EQ(index["parameters"], json::parse(R"([
    {"name": "quality", "type": "enum", "values": ["low", "medium", "high"], "default": "medium"},
    {"name": "use_tint", "type": "bool", "values": [false, true], "default": false}])"));
  ASSERT_EQ(index["variants"].size(), kKeys.size());
  std::set<std::string> named;
  for (size_t i = 0; i < kKeys.size(); ++i) {
    const json& v = index["variants"][i];
    EXPECT_EQ(v["key"], kKeys[i]);
    EXPECT_EQ(v["files"].size(), 8u);  // four sources and four modules per variant
    const std::string layoutName = v["layout"];
    const json layout = json::parse(readFile(dir / "out" / layoutName));
    EXPECT_EQ(layout["variant"], kKeys[i]);
    for (const auto& [suffix, file] : v["files"].items()) {
      named.insert(file.get<std::string>());
      EXPECT_TRUE(fs::exists(dir / "out" / file.get<std::string>())) << file;
    }
    // The layout's stages name the files the index does.
    EXPECT_EQ(layout["stages"][1]["spirv_hlsl"], v["files"]["hlsl.frag.spv"]);
  }
  // low and medium take one branch: medium's variants share low's files.
  EXPECT_EQ(index["variants"][2]["files"], index["variants"][0]["files"]);
  EXPECT_EQ(index["variants"][3]["files"], index["variants"][1]["files"]);
  EXPECT_NE(index["variants"][4]["files"]["glsl.frag.spv"], index["variants"][0]["files"]["glsl.frag.spv"]);
  // 6 variants x 4 stages asked for; distinct fragment stages: (flat or sampled) x (tinted or not),
  // in 2 languages, so 8; the vertex stages are shared as between any materials.
  const auto [requested, compiled] = stageCounts(r.err);
  EXPECT_EQ(requested, 24) << r.err;
  size_t fragments = 0, modules = 0;
  for (const std::string& f : filesIn(dir / "out")) {
    modules += f.ends_with(".spv");
    fragments += f.ends_with(".frag.spv");
  }
  EXPECT_EQ(fragments, 8u);
  EXPECT_EQ(size_t(compiled), modules) << r.err;  // each stage compiled once is one file written
  // Every file is one the index names, plus the six layouts and the index.
  EXPECT_EQ(filesIn(dir / "out").size(), named.size() + kKeys.size() + 1);
}

TEST(StaticVariants, VariantPinsAnAxis) {
  TempDir dir;
  writeFile(dir / "sw.json", kGraph);
  const ProcessResult r = compile(dir / "sw.json", dir / "out", {"--variant", "quality=high"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const json index = json::parse(readFile(dir / "out" / "sw.variants.json"));
  ASSERT_EQ(index["variants"].size(), 2u);
  EXPECT_EQ(index["variants"][0]["key"], "quality=high,use_tint=false");
  EXPECT_EQ(index["variants"][1]["key"], "quality=high,use_tint=true");
  EXPECT_EQ(stageCounts(r.err).first, 8) << r.err;
  const ProcessResult both =
      compile(dir / "sw.json", dir / "one", {"--variant", "quality=low", "--variant", "use_tint=true"});
  ASSERT_EQ(both.exitCode, 0) << both.err;
  EXPECT_EQ(json::parse(readFile(dir / "one" / "sw.variants.json"))["variants"].size(), 1u);
}

TEST(StaticVariants, BadPinsAreErrors) {
  TempDir dir;
  writeFile(dir / "sw.json", kGraph);
  const std::string g = (dir / "sw.json").string();
  const ProcessResult value = compile(g, dir / "out", {"--variant", "quality=ultra"});
  EXPECT_EQ(value.exitCode, 1) << value.err;
  EXPECT_EQ(firstLine(value.err),
            g + ": /nodes/quality: error: --variant quality=ultra: 'ultra' is not a value of static "
                "parameter 'quality' (values: low, medium, high)\n");
  const ProcessResult name = compile(g, dir / "out", {"--variant", "detail=on"});
  EXPECT_EQ(name.exitCode, 1) << name.err;
  EXPECT_EQ(firstLine(name.err),
            g + ": /: error: --variant detail=on: the graph has no static parameter 'detail' (static "
                "parameters: quality, use_tint)\n");
  for (const char* malformed : {"quality", "=high", "quality=", "quality=a b", "detail=1"}) {
    const ProcessResult usage = compile(g, dir / "out", {"--variant", malformed});
    EXPECT_EQ(usage.exitCode, 2) << malformed << "\n" << usage.err;
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(StaticVariants, MoreVariantsThanTheLimitIsOneErrorAndNothingWritten) {
  // 2^9 = 512 > 256 combinations, refused from the declarations alone.
  std::string nodes;
  for (int i = 0; i < 9; ++i)
    nodes += "\"b" + std::to_string(i) + R"(": {"op": "parameter", "type": "bool", "static": true},)";
  TempDir dir;
  writeFile(dir / "many.json", R"({"fenyx": 1, "nodes": {)" + nodes +
                                   R"("c": {"op": "constant", "value": [1, 0, 0, 1]}}, "output": "c"})");
  const ProcessResult r = compile(dir / "many.json", dir / "out");
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_EQ(
      firstLine(r.err),
      (dir / "many.json").string() +
          ": /nodes: error: the static parameters make 512 variants (2 (b0) x 2 (b1) x 2 (b2) x 2 (b3) x "
          "2 (b4) x 2 (b5) x 2 (b6) x 2 (b7) x 2 (b8)), more than the limit of " +
          std::to_string(budgets::kMaxVariants) +
          " a material may have: pin some with --variant NAME=VALUE, or make a parameter dynamic\n");
  EXPECT_FALSE(fs::exists(dir / "out"));
  // `fenyx check` applies the same limit, so that what it passes compiles.
  const ProcessResult check = fenyx({"check", (dir / "many.json").string()});
  EXPECT_EQ(check.exitCode, 1) << check.err;
  EXPECT_EQ(check.err, firstLine(r.err));
  // Pinned down to 256, it compiles.
  const ProcessResult pinned =
      compile(dir / "many.json", dir / "out", {"--variant", "b0=true", "--no-optimize"});
  EXPECT_EQ(pinned.exitCode, 0) << pinned.err;
}

TEST(StaticVariants, OutputIsDeterministic) {
  TempDir dir;
  writeFile(dir / "sw.json", kGraph);
  ASSERT_EQ(compile(dir / "sw.json", dir / "a", {"-j", "1"}).exitCode, 0);
  ASSERT_EQ(compile(dir / "sw.json", dir / "b", {"-j", "4"}).exitCode, 0);
  EXPECT_EQ(readTree(dir / "a"), readTree(dir / "b"));
}

TEST(StaticVariants, TheApiListsStaticParametersAndBuildsAVariant) {
  api::LoadResult loaded = api::parseGraph(kGraph, "sw.json");
  ASSERT_TRUE(loaded.ok()) << loaded.formattedDiagnostics();
  const auto& statics = loaded.graph->staticParameters();
  ASSERT_EQ(statics.size(), 2u);
  EXPECT_EQ(statics[0].name, "quality");
  EXPECT_EQ(statics[0].values, (std::vector<std::string>{"low", "medium", "high"}));
  EXPECT_EQ(statics[0].defaultValue, "medium");
  EXPECT_TRUE(statics[1].isBool);
  for (const api::Parameter& p : loaded.graph->parameters()) EXPECT_NE(p.name, "quality");
  api::CompileOptions options;
  options.spirv = false;
  const api::CompileResult defaults = api::compile(*loaded.graph, options);
  ASSERT_TRUE(defaults.ok()) << defaults.formattedDiagnostics();
  EXPECT_EQ(defaults.material->variantKey, "quality=medium,use_tint=false");
  EXPECT_EQ(defaults.material->layout.texture("albedo"), nullptr);
  options.variant = {{"quality", "high"}};
  const api::CompileResult high = api::compile(*loaded.graph, options);
  ASSERT_TRUE(high.ok()) << high.formattedDiagnostics();
  EXPECT_EQ(high.material->variantKey, "quality=high,use_tint=false");
  EXPECT_NE(high.material->layout.texture("albedo"), nullptr);
  EXPECT_EQ(high.material->glsl.fragment.spirvFile, "sw.quality-high.use_tint-false.glsl.frag.spv");
  EXPECT_EQ(high.material->files().back().name, "sw.quality-high.use_tint-false.layout.json");
  options.variant = {{"quality", "ultra"}};
  const api::CompileResult bad = api::compile(*loaded.graph, options);
  EXPECT_EQ(bad.status, api::Status::InputError);
  EXPECT_EQ(bad.formattedDiagnostics(),
            "sw.json: /nodes/quality: error: CompileOptions::variant quality=ultra: 'ultra' "
            "is not a value of static parameter 'quality' (values: low, medium, high)\n");
}

// `count` distinct enum value names, JSON-quoted and comma-separated: "v0", "v1", ...
std::string enumValues(int count) {
  std::string list;
  for (int i = 0; i < count; ++i) list += (i ? ", \"v" : "\"v") + std::to_string(i) + "\"";
  return list;
}

struct BadCase {
  const char* name;
  std::string nodes;
  std::string expected;
};

TEST(StaticVariants, EachMistakeIsOneErrorAtItsPointer) {
  const std::string quality =
      R"("q": {"op": "parameter", "type": "enum", "values": ["low", "high"], "static": true},
         "a": {"op": "constant", "value": [1, 0, 0, 1]}, "b": {"op": "constant", "value": [0, 1, 0, 1]},)";
  const std::vector<BadCase> cases = {
      {"MissingBranch", quality + R"("s": {"op": "static_switch", "inputs": {"switch": "q", "low": "a"}})",
       "bad.json: /nodes/s/inputs/high: error: missing branch 'high' of static parameter 'q' (values: low, "
       "high)\n"},
      {"UnknownBranch",
       quality +
           R"("s": {"op": "static_switch", "inputs": {"switch": "q", "low": "a", "high": "b", "mid": "a"}})",
       "bad.json: /nodes/s/inputs/mid: error: 'mid' is not a value of static parameter 'q' (values: low, "
       "high)\n"},
      {"SwitchNotStatic", quality + R"("p": {"op": "parameter", "type": "bool"},
                    "s": {"op": "static_switch", "inputs": {"switch": "p", "low": "a", "high": "b"}})",
       "bad.json: /nodes/s/inputs/switch: error: a static_switch's 'switch' is a static parameter "
       "(\"static\": "
       "true), got node 'p' (op parameter)\n"},
      {"BranchTypes", quality + R"("n": {"op": "world_normal"},
                    "s": {"op": "static_switch", "inputs": {"switch": "q", "low": "a", "high": "n"}})",
       "bad.json: /nodes/s/inputs/high: error: expected float4 (the type of branch 'low'), got float3 from "
       "node "
       "'n': every branch of a static_switch has one type\n"},
      {"StaticReadAsAValue",
       R"("t": {"op": "parameter", "type": "bool", "static": true},
          "a": {"op": "constant", "value": [1, 0, 0, 1]}, "b": {"op": "constant", "value": [0, 1, 0, 1]},
          "s": {"op": "select", "inputs": {"condition": "t", "a": "a", "b": "b"}})",
       "bad.json: /nodes/s/inputs/condition: error: static parameter 't' is fixed at compile time: only a "
       "static_switch's 'switch' reads it\n"},
      // Read by a port of a float type, it is still the one error: its bool is no value to type.
      {"StaticReadAsAFloat",
       R"("t": {"op": "parameter", "type": "bool", "static": true},
          "a": {"op": "constant", "value": [1, 0, 0, 1]},
          "s": {"op": "multiply", "inputs": {"a": "a", "b": "t"}})",
       "bad.json: /nodes/s/inputs/b: error: static parameter 't' is fixed at compile time: only a "
       "static_switch's 'switch' reads it\n"},
      {"EnumWithoutValues", R"("q": {"op": "parameter", "type": "enum", "static": true},
                               "s": {"op": "constant", "value": [1, 0, 0, 1]})",
       "bad.json: /nodes/q/values: error: a static enum needs \"values\": an array of one or more names\n"},
      {"DefaultNotAValue",
       R"("q": {"op": "parameter", "type": "enum", "values": ["low"], "default": "high", "static": true},
          "s": {"op": "constant", "value": [1, 0, 0, 1]})",
       "bad.json: /nodes/q/default: error: expected one of the values (low)\n"},
      // The branch named after it would be the static_switch's selector (it used to abort).
      {"ValueNamedSwitch",
       R"("q": {"op": "parameter", "type": "enum", "values": ["switch", "b"], "static": true},
          "c": {"op": "constant", "value": [1, 0, 0, 1]},
          "s": {"op": "static_switch", "inputs": {"switch": "q", "b": "c"}})",
       "bad.json: /nodes/q/values/0: error: 'switch' cannot be a value: a static_switch's branch would be "
       "its 'switch' input\n"},
      // Refused from the count, before any per-value work (missing-branch errors list every value).
      {"MoreValuesThanVariants",
       R"("q": {"op": "parameter", "type": "enum", "static": true, "values": [)" + enumValues(257) + R"(]},
          "s": {"op": "constant", "value": [1, 0, 0, 1]})",
       "bad.json: /nodes/q/values: error: a static enum has at most 256 values (each value is a variant, "
       "and a material has at most that many), got 257\n"},
      {"StaticFloat", R"("q": {"op": "parameter", "type": "float", "static": true},
                         "s": {"op": "constant", "value": [1, 0, 0, 1]})",
       "bad.json: /nodes/q/type: error: a static parameter has type bool or enum (with its \"values\"), got "
       "'float'\n"},
  };
  for (const BadCase& c : cases) {
    bool ok = true;
    EXPECT_EQ(checkText(R"({"fenyx": 1, "nodes": {)" + c.nodes + R"(}, "output": "s"})", "bad.json", &ok),
              c.expected)
        << c.name;
    EXPECT_FALSE(ok) << c.name;
  }
}

}  // namespace
}  // namespace fenyx::test
