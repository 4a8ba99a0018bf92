// Material instances ("kind": "material_instance", docs/formats.md "Material instances") through the
// CLI: the instance's bytes fill the base's layout at its offsets, an instance renders as its base
// with the same parameters in a scene (CPU reference, GLSL, HLSL and, where OpenGL runs, the GL
// paths), a batch compiles each base once, an edited instance recompiles nothing (the cache and
// FENYX_STATS), and every bad instance is one diagnostic at its place, exit 1, nothing written.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <nlohmann/json.hpp>
#include <regex>

#include "test_support.h"

namespace fenyx::test {
namespace {

using nlohmann::json;

// A folder with the textured example (its graph and PNGs), where instances of it are written.
class MaterialInstance : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::copy_file(graphsDir() / "textured.json", dir_ / "textured.json");
    fs::copy_file(graphsDir() / "seed_phong.json", dir_ / "seed_phong.json");
    fs::copy(graphsDir() / "textures", dir_ / "textures");
  }
  fs::path write(const std::string& name, const json& document) {
    writeFile(dir_ / name, document.dump(2));
    return dir_ / name;
  }
  static json instance(const std::string& base, const json& parameters,
                       const json& textures = json::object()) {
    return {{"fenyx", 1},
            {"kind", "material_instance"},
            {"base", base},
            {"parameters", parameters},
            {"textures", textures}};
  }
  ProcessResult compile(const std::vector<fs::path>& files, const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args{"compile"};
    for (const fs::path& f : files) args.push_back(f.string());
    args.insert(args.end(), {"-o", (dir_ / "out").string()});
    args.insert(args.end(), extra.begin(), extra.end());
    return fenyx(args);
  }
  TempDir dir_;
};

// `fenyx render`. Under ASan, lavapipe's and llvmpipe's JIT code shows up as leaks of unknown
// modules (as in render_tests and reliability's failure_test.cpp): leak detection is off for the
// renders on a GPU driver, so their exit status is fenyx's own; the CPU reference keeps it.
ProcessResult renderScene(const fs::path& scene, const fs::path& png, const std::string& via) {
  testcommon::ProcessOptions options;
  if (via != "cpu") {
    const char* current = std::getenv("ASAN_OPTIONS");
    options.env = {{"ASAN_OPTIONS",
                    std::string(current && *current ? std::string(current) + ":" : "") + "detect_leaks=0"}};
  }
  return testcommon::run({kFenyx, "render", scene.string(), "-o", png.string(), "--via", via}, options);
}

std::vector<uint8_t> fromHex(const std::string& hex) {
  std::vector<uint8_t> bytes;
  for (size_t i = 0; i + 1 < hex.size(); i += 2)
    bytes.push_back(uint8_t(std::stoi(hex.substr(i, 2), nullptr, 16)));
  return bytes;
}

float floatAt(const std::vector<uint8_t>& bytes, size_t offset) {
  float f = 0;
  EXPECT_LE(offset + 4, bytes.size());
  if (offset + 4 <= bytes.size()) std::memcpy(&f, bytes.data() + offset, 4);
  return f;
}

int errorLines(const std::string& err) {
  int n = 0;
  for (size_t at = err.find(": error: "); at != std::string::npos; at = err.find(": error: ", at + 1)) ++n;
  return n;
}

TEST_F(MaterialInstance, BytesFillTheBaseLayoutAtItsOffsets) {
  const json overrides = {{"tiling", {3, 0.5}}, {"power", 48}};
  write("red.json", instance("textured.json", overrides, {{"albedoMap", "textures/brick_albedo.png"}}));
  const ProcessResult r = compile({dir_ / "red.json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  // The base's own files, named after the base.
  for (const char* f :
       {"textured.layout.json", "textured.glsl.frag.spv", "textured.hlsl.vert.spv", "red.instance.json"})
    EXPECT_TRUE(fs::exists(dir_ / "out" / f)) << f;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "red.layout.json"));
  const json values = json::parse(readFile(dir_ / "out" / "red.instance.json"));
  const json layout = json::parse(readFile(dir_ / "out" / "textured.layout.json"));
  EXPECT_EQ(values["kind"], "material_instance_values");
  EXPECT_EQ(values["base"], "textured");
  EXPECT_EQ(values["layout"], "textured.layout.json");
  json material;
  for (const json& b : layout["uniform_blocks"])
    if (b["name"] == "FenyxMaterial") material = b;
  ASSERT_TRUE(material.is_object());
  ASSERT_EQ(values["blocks"].size(), 1u);
  const json& block = values["blocks"][0];
  EXPECT_EQ(block["binding"], material["binding"]);
  EXPECT_EQ(block["size"], material["size"]);
  const std::vector<uint8_t> bytes = fromHex(block["bytes"]);
  ASSERT_EQ(bytes.size(), size_t(material["size"]));
  // Every member at the layout's offset: the instance's value, else the base graph's default.
  const json base = json::parse(readFile(dir_ / "textured.json"));
  std::vector<bool> used(bytes.size(), false);
  for (const json& m : material["members"]) {
    const std::string name = m["name"];
    json v = overrides.contains(name) ? overrides[name] : base["nodes"][name]["default"];
    if (!v.is_array()) v = json::array({v});
    const size_t offset = m["offset"];
    for (size_t k = 0; k < v.size(); ++k) {
      EXPECT_EQ(floatAt(bytes, offset + 4 * k), float(v[k].get<double>())) << name << "[" << k << "]";
      used[offset + 4 * k] = used[offset + 4 * k + 1] = used[offset + 4 * k + 2] = used[offset + 4 * k + 3] =
          true;
    }
  }
  for (size_t i = 0; i < bytes.size(); ++i)
    if (!used[i]) {
      EXPECT_EQ(bytes[i], 0) << "unused byte " << i << " is not zero";
    }
  // The parameters list says the same, and the textures their bindings and files.
  for (const json& p : values["parameters"]) {
    if (p["name"] != "power") continue;
    EXPECT_EQ(p["value"], 48);
    EXPECT_EQ(p["from"], "instance");
  }
  ASSERT_EQ(values["textures"].size(), 2u);
  EXPECT_EQ(values["textures"][0]["name"], "albedoMap");
  EXPECT_EQ(values["textures"][0]["binding"], layout["textures"][0]["binding"]);
  EXPECT_EQ(values["textures"][0]["file"], "../textures/brick_albedo.png");
  EXPECT_EQ(values["textures"][1]["file"], "../textures/specular_mask.png");
  EXPECT_EQ(values["textures"][1]["from"], "base");
}

// "N requested, M compiled" of FENYX_STATS.
std::pair<int, int> stagesOf(const std::string& err) {
  std::smatch m;
  if (!std::regex_search(err, m, std::regex(R"(stages: (\d+) requested, (\d+) compiled)"))) return {-1, -1};
  return {std::stoi(m[1]), std::stoi(m[2])};
}

TEST_F(MaterialInstance, ABatchCompilesEachBaseOnce) {
  setenv("FENYX_STATS", "1", 1);
  const ProcessResult alone = compile({dir_ / "seed_phong.json"});
  ASSERT_EQ(alone.exitCode, 0) << alone.err;
  write("a.json", instance("seed_phong.json", {{"specularPower", 8}}));
  write("b.json", instance("./seed_phong.json", {{"diffuseColor", {0, 1, 0, 1}}}));
  fs::remove_all(dir_ / "out");
  const ProcessResult batch = compile({dir_ / "a.json", dir_ / "seed_phong.json", dir_ / "b.json"});
  unsetenv("FENYX_STATS");
  ASSERT_EQ(batch.exitCode, 0) << batch.err;
  EXPECT_EQ(stagesOf(batch.err), stagesOf(alone.err)) << alone.err << batch.err;
  EXPECT_TRUE(fs::exists(dir_ / "out" / "a.instance.json"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "b.instance.json"));
}

TEST_F(MaterialInstance, EditingAnInstanceRecompilesNothing) {
  setenv("FENYX_STATS", "1", 1);
  const fs::path inst = write("wood.json", instance("seed_phong.json", {{"specularPower", 8}}));
  const std::vector<std::string> cache{"--cache", (dir_ / "cache").string()};
  const ProcessResult cold = compile({dir_ / "seed_phong.json", inst}, cache);
  ASSERT_EQ(cold.exitCode, 0) << cold.err;
  EXPECT_GT(stagesOf(cold.err).second, 0) << cold.err;
  const std::string before = readFile(dir_ / "out" / "wood.instance.json");
  const auto layoutTime = fs::last_write_time(dir_ / "out" / "seed_phong.layout.json");
  write("wood.json", instance("seed_phong.json", {{"specularPower", 96}}));
  const ProcessResult warm = compile({dir_ / "seed_phong.json", inst}, cache);
  unsetenv("FENYX_STATS");
  ASSERT_EQ(warm.exitCode, 0) << warm.err;
  EXPECT_EQ(stagesOf(warm.err).second, 0) << "a stage reached glslang: " << warm.err;
  EXPECT_NE(warm.err.find("0 misses"), std::string::npos) << warm.err;
  const std::string after = readFile(dir_ / "out" / "wood.instance.json");
  EXPECT_NE(after, before);
  EXPECT_EQ(json::parse(after)["parameters"][3]["value"], 96);
  EXPECT_EQ(fs::last_write_time(dir_ / "out" / "seed_phong.layout.json"), layoutTime)
      << "the base was rewritten";
}

TEST_F(MaterialInstance, RendersAsItsBaseWithTheSameParameters) {
  // The scene's own override (power) applies on top of the instance's values.
  write("red.json", instance("textured.json", {{"tiling", {3, 1}}, {"power", 48}},
                             {{"albedoMap", "textures/brick_albedo.png"}}));
  const json scene = {{"fenyx", 1},
                      {"mesh", "plane"},
                      {"width", 48},
                      {"height", 48},
                      {"camera", {{"eye", {0, 0, 5}}, {"orthographic", {{"half_height", 1}}}}},
                      {"ambient", {0.3, 0.3, 0.3, 1}},
                      {"lights", json::array({{{"type", "point"}, {"position", {0.3, 0.2, 2}}}})}};
  json viaInstance = scene, viaBase = scene;
  viaInstance["material"] = "red.json";
  viaInstance["parameters"] = {{"power", 10}};
  viaBase["material"] = "textured.json";
  viaBase["parameters"] = {{"tiling", {3, 1}}, {"power", 10}, {"albedoMap", "textures/brick_albedo.png"}};
  json plainBase = viaBase;
  plainBase["parameters"] = json::object();
  write("instance.scene.json", viaInstance);
  write("base.scene.json", viaBase);
  write("plain.scene.json", plainBase);
  for (const std::string via : {"cpu", "glsl", "hlsl", "gl410", "gl330"}) {
    const bool gl = via.starts_with("gl4") || via.starts_with("gl3");
    std::map<std::string, std::string> png;
    for (const std::string s : {"base", "instance", "plain"}) {
      const fs::path out = dir_ / (s + "." + via + ".png");
      const ProcessResult r = renderScene(dir_ / (s + ".scene.json"), out, via);
      if (gl && s == "base" && r.exitCode == 3) break;  // no OpenGL here (opengl_render_test skips too)
      ASSERT_EQ(r.exitCode, 0) << via << " " << s << ": " << r.err;
      png[s] = readFile(out);
    }
    if (png.empty()) {
      std::printf("--via %s: OpenGL is unavailable, not compared\n", via.c_str());
      continue;
    }
    EXPECT_EQ(png["instance"], png["base"]) << "--via " << via;
    EXPECT_NE(png["instance"], png["plain"]) << "--via " << via << ": the instance's values changed nothing";
  }
}

struct BadInstance {
  const char* what;
  json document;
  const char* pointer;  // where the one diagnostic is
  const char* says;     // part of its message
};

TEST_F(MaterialInstance, EveryErrorIsOneDiagnosticAtItsPlaceAndNothingIsWritten) {
  writeFile(dir_ / "constant.json", R"({"fenyx": 1, "nodes": {
    "k": {"op": "constant", "value": [1, 0, 0, 1]},
    "power": {"op": "parameter", "type": "float", "default": 8},
    "surface": {"op": "phong", "inputs": {"ambientColor": "k", "diffuseColor": "k", "specularColor": "k",
                                          "specularPower": "power"}}}, "output": "surface"})");
  writeFile(dir_ / "broken.json", R"({"fenyx": 1, "nodes": {"s": {"op": "nope"}}, "output": "s"})");
  write("middle.json", instance("seed_phong.json", json::object()));
  // A base with a static switch: an instance of it has no one layout to fill (it renders in a scene,
  // which picks the variant), and its static parameter chooses code, not a value.
  writeFile(dir_ / "switched.json", R"({"fenyx": 1, "nodes": {
    "lit": {"op": "parameter", "type": "bool", "static": true},
    "power": {"op": "parameter", "type": "float", "default": 8},
    "a": {"op": "constant", "value": [1, 0, 0, 1]},
    "b": {"op": "constant", "value": [0, 1, 0, 1]},
    "k": {"op": "static_switch", "inputs": {"switch": "lit", "true": "a", "false": "b"}},
    "surface": {"op": "phong", "inputs": {"ambientColor": "k", "diffuseColor": "k", "specularColor": "k",
                                          "specularPower": "power"}}}, "output": "surface"})");
  writeFile(dir_ / "definition.json", R"({"fenyx": 1, "kind": "node", "library": "mylib", "name": "k",
    "outputs": {"v": "float4"}, "nodes": {"k": {"op": "constant", "value": [1, 0, 0, 1]}}, "results": {"v": "k"}})");
  const std::vector<BadInstance> cases = {
      {"unknown parameter", instance("seed_phong.json", {{"shine", 1}}), "/parameters/shine",
       "(parameters of the base: ambientColor, diffuseColor, specularColor, specularPower)"},
      {"wrong type", instance("seed_phong.json", {{"specularPower", true}}), "/parameters/specularPower",
       "expected a number for float"},
      {"wrong arity", instance("seed_phong.json", {{"diffuseColor", {1, 0}}}), "/parameters/diffuseColor",
       "expected 4 numbers for float4, got 2"},
      {"a texture for a number",
       instance("seed_phong.json", json::object(), {{"specularPower", "textures/checker.png"}}),
       "/textures/specularPower", "not a texture"},
      {"a number for a texture", instance("textured.json", {{"albedoMap", 1}}), "/parameters/albedoMap",
       "under \"textures\""},
      {"a constant", instance("constant.json", {{"k", {0, 1, 0, 1}}}), "/parameters/k",
       "never what changes the code"},
      {"a missing base", instance("nowhere.json", json::object()), "/base", "not found"},
      {"a folder as the base", instance("textures", json::object()), "/base",
       "base material 'textures' is a directory, not a graph file"},
      {"a base with errors", instance("broken.json", json::object()), "/base", "in base 'broken.json': "},
      {"an instance of an instance", instance("middle.json", json::object()), "/base",
       "itself a material instance"},
      {"a base outside the folder", instance("../elsewhere.json", json::object()), "/base", ""},
      {"a base with static parameters", instance("switched.json", {{"power", 4}}), "/base",
       "the base material has static parameters"},
      {"a static parameter", instance("switched.json", {{"lit", true}}), "/parameters/lit",
       "'lit' is a static parameter of the base"},
      {"a node definition as the base", instance("definition.json", json::object()), "/base",
       "this is a node definition"},
      {"a missing texture", instance("textured.json", json::object(), {{"albedoMap", "textures/none.png"}}),
       "/textures/albedoMap", "file not found"},
      // The base's files are written under that name too: `check` used to pass it, and `compile`
      // wrote the base's nine files before refusing the instance.
      {"its base's name",
       [] {
         json doc = instance("seed_phong.json", json::object());
         doc["name"] = "seed_phong";
         return doc;
       }(),
       "/name", "the instance's name is its base's ('seed_phong')"},
  };
  for (const BadInstance& c : cases) {
    const fs::path file = write("bad.json", c.document);
    const ProcessResult r = compile({file});
    EXPECT_EQ(r.exitCode, 1) << c.what << ": " << r.err;
    EXPECT_EQ(errorLines(r.err), 1) << c.what << ": " << r.err;
    EXPECT_NE(r.err.find("bad.json: " + std::string(c.pointer) + ": "), std::string::npos)
        << c.what << ": " << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.what << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "out")) << c.what << ": something was written";
  }
}

}  // namespace
}  // namespace fenyx::test
