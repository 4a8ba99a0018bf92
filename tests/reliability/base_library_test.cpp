// fenyx_base as the one home of what graphs, scenes, the CLI and fenyx-embed share (issue 11, item
// 1): the one JSON layer, the one atomic writer, the naming rules and the light constants. Each
// test states a behaviour that two copies used to keep apart, and fails when a copy drifts back.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <string>
#include <vector>

#include "base/atomic_file.h"
#include "base/json.h"
#include "base/lights.h"
#include "base/names.h"
#include "fenyx/compiler.h"
#include "frontend/graph_document.h"
#include "scene/scene.h"
#include "spirv/cache.h"
#include "support.h"

namespace fenyx::reliability {
namespace {

std::string graphErrors(const std::string& text) {
  DiagnosticList diags;
  EXPECT_FALSE(parseGraph(text, "g.json", diags));
  return diags.format();
}

std::string sceneErrors(const std::string& text) {
  DiagnosticList diags;
  EXPECT_FALSE(parseScene(text, "g.json", diags));
  return diags.format();
}

// ---- the one JSON layer

// A syntax error found on a line break (a literal cut by the end of the line) used to be placed on
// the next line at column 0 in a scene and on the line itself in a graph: one parser, one place.
TEST(BaseJson, GraphsAndScenesPlaceASyntaxErrorAlike) {
  const std::string text = "{\"fenyx\": tru\n}";
  const std::string graph = graphErrors(text);
  EXPECT_EQ(graph, sceneErrors(text));
  EXPECT_NE(graph.find("g.json: /fenyx: error: invalid JSON at line 1, column 14: "), std::string::npos)
      << graph;
}

// nlohmann's exception ids never reach a message, from any document.
TEST(BaseJson, MessagesCarryNoExceptionId) {
  const std::string text = R"({"fenyx": 1e400})";
  const std::string expected =
      "g.json: /fenyx: error: invalid JSON at line 1, column 15: number overflow parsing '1e400'\n";
  EXPECT_EQ(graphErrors(text), expected);
  EXPECT_EQ(sceneErrors(text), expected);
  const JsonParseResult parsed = parseJson("[1, }");
  EXPECT_EQ(parsed.error.find("json.exception"), std::string::npos) << parsed.error;
  EXPECT_EQ(parsed.error.find("parse error"), std::string::npos) << parsed.error;
}

// The parser finds every duplicate key: graphs report the first problem, scenes all of them.
TEST(BaseJson, EveryDuplicateKeyIsFoundAndTheFirstNamed) {
  const JsonParseResult parsed = parseJson(R"({"a": 1, "b": {"c": 1, "c": 2}, "a": 3})");
  ASSERT_FALSE(parsed.value);
  EXPECT_EQ(parsed.pointer, "/b/c");
  EXPECT_EQ(parsed.error, "duplicate key 'c'");
  ASSERT_EQ(parsed.errors.size(), 2u);
  EXPECT_EQ(parsed.errors[1].pointer, "/a");
  // After a syntax error nothing else is known: it is the only one.
  const JsonParseResult broken = parseJson(R"({"a": 1, "a": 2, )");
  ASSERT_EQ(broken.errors.size(), 1u);
  EXPECT_EQ(broken.errors[0].message.rfind("invalid JSON at line 1", 0), 0u) << broken.errors[0].message;
  EXPECT_EQ(broken.error, "duplicate key 'a'");  // the first problem found
}

// Scene numbers are read from the one DOM and still shown as they always were.
TEST(BaseJson, SceneNumbersReadFromTheOneDocumentModel) {
  const std::string head =
      R"({"fenyx": 1, "material": "m.json", "camera": {"eye": [0, 0, 5], "orthographic": {}}, )";
  EXPECT_EQ(sceneErrors(head + R"("width": 1e3})"),
            "g.json: /width: error: expected a positive integer, got 1000.0\n");
  EXPECT_EQ(sceneErrors(head + R"("width": 12345678901234567890})"),
            "g.json: /width: error: width 12345678901234567890 is larger than the maximum 16384\n");
  EXPECT_EQ(sceneErrors(head + R"("width": -3})"),
            "g.json: /width: error: expected a positive integer, got -3\n");
  EXPECT_EQ(sceneErrors(
                R"({"fenyx": 1.0, "material": "m.json", "camera": {"eye": [0, 0, 5], "orthographic": {}}})"),
            "g.json: /fenyx: error: expected the integer 1, got 1.0\n");
  DiagnosticList diags;
  const auto scene = parseScene(head + R"("parameters": {"kd": [0.25, 0.5, 1], "ks": 2}})", "g.json", diags);
  ASSERT_TRUE(scene) << diags.format();
  ASSERT_EQ(scene->objects[0].parameters.size(), 2u);
  ASSERT_TRUE(scene->objects[0].parameters[0].value.isArray());
  EXPECT_EQ(scene->objects[0].parameters[0].value.items[1].number, 0.5);
  EXPECT_EQ(scene->objects[0].parameters[1].value.number, 2.0);
}

// Each document keeps where its nesting error points and how it quotes a key.
TEST(BaseJson, NestingAndKeyQuotingFollowTheDocument) {
  const std::string deep = "{\"a\": " + std::string(70, '[') + std::string(70, ']') + "}";
  JsonParseLimits scene;
  scene.depthErrorAtDeeperValue = true;
  scene.quoteKeysEscaped = true;
  const JsonParseResult atOpen = parseJson(deep);
  const JsonParseResult atDeeper = parseJson(deep, scene);
  EXPECT_EQ(atOpen.error, "nesting is deeper than 64 levels");
  EXPECT_EQ(atDeeper.pointer, atOpen.pointer + "/0");
  const JsonParseResult quoted = parseJson("{\"a\\\"b\": 1, \"a\\\"b\": 2}", scene);
  EXPECT_EQ(quoted.error, "duplicate key 'a\\\"b'");
  EXPECT_EQ(parseJson("{\"a\\\"b\": 1, \"a\\\"b\": 2}").error, "duplicate key 'a\"b'");
}

// ---- the one atomic writer

// The regular files directly in `dir`, by name.
std::vector<std::string> filesIn(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : readDir(dir)) names.push_back(entry.first);
  return names;
}

TEST(BaseAtomicFile, ReplacesWholeWithModeAndLeavesNoTemporary) {
  TempDir dir;
  const std::string path = (dir.path() / "out.bin").string();
  writeFile(path, "old contents, longer than the new");
  ::chmod(path.c_str(), 0600);
  std::string error;
  ASSERT_TRUE(writeFileAtomic(path, "new", 3, error)) << error;
  EXPECT_EQ(readFile(path), "new");
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);
  EXPECT_EQ(filesIn(dir.path()), std::vector<std::string>{"out.bin"});
  // A target that is a directory: refused, and nothing is left next to it.
  fs::create_directory(dir.path() / "sub");
  EXPECT_FALSE(writeFileAtomic((dir.path() / "sub").string(), "x", 1, error));
  EXPECT_EQ(error.rfind("cannot write file: ", 0), 0u) << error;
  EXPECT_EQ(filesIn(dir.path()), std::vector<std::string>{"out.bin"});
  EXPECT_TRUE(fs::is_directory(dir.path() / "sub"));
}

// The SPIR-V cache stores its entries through the same writer: whole, 0644, no temporary left.
TEST(BaseAtomicFile, CacheEntriesGoThroughTheOneWriter) {
  TempDir dir;
  SpirvCache cache((dir.path() / "cache").string());
  ASSERT_TRUE(cache.ok()) << cache.error();
  const std::string key(64, 'a');
  const std::vector<uint32_t> words = {0x07230203u, 1, 2, 3};
  ASSERT_TRUE(cache.store(key, words));
  EXPECT_EQ(cache.load(key), words);
  for (const auto& e : fs::recursive_directory_iterator(dir.path())) {
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(name == "CACHEDIR.TAG" || name == "aa" || name.rfind(".fenyx-", 0) != 0) << name;
    EXPECT_EQ(name.find(".tmp"), std::string::npos) << name;
  }
}

// ---- naming rules

TEST(BaseNames, OneIdentifierRuleAndOneStemRule) {
  EXPECT_TRUE(isIdentifier("_a9"));
  EXPECT_TRUE(isIdentifier("Phong"));
  EXPECT_FALSE(isIdentifier(""));
  EXPECT_FALSE(isIdentifier("9a"));
  EXPECT_FALSE(isIdentifier("a-b"));
  EXPECT_FALSE(isIdentifier("a\xc3\xa9"));
  EXPECT_EQ(identifierFromStem("9 lives-x"), "_9_lives_x");
  EXPECT_EQ(identifierFromStem(""), "_");
  EXPECT_EQ(identifierFromStem("phong"), "phong");
  // The graph loader and the scene loader apply the same rule.
  const std::string graph = graphErrors(R"({"fenyx": 1, "name": "9a", "nodes": {}, "output": "x"})");
  EXPECT_NE(graph.find("/name: error: name '9a' is not an identifier"), std::string::npos) << graph;
  const std::string scene = sceneErrors(
      R"({"fenyx": 1, "material": "m.json", "camera": {"eye": [0, 0, 5], "orthographic": {}}, "parameters": {"9a": 1}})");
  EXPECT_EQ(scene, "g.json: /parameters/9a: error: parameter name '9a' is not an identifier\n");
}

TEST(BaseNames, MaterialNameLimitIsTheOneConstant) {
  EXPECT_EQ(GraphLimits{}.maxMaterialNameLength, kMaxMaterialNameLength);
  const std::string name(kMaxMaterialNameLength + 1, 'n');
  const std::string errors =
      graphErrors(R"({"fenyx": 1, "name": ")" + name + R"(", "nodes": {}, "output": "x"})");
  EXPECT_NE(errors.find("name is longer than " + std::to_string(kMaxMaterialNameLength) + " characters"),
            std::string::npos)
      << errors;
}

// ---- light constants

TEST(BaseConstants, LightCountsComeFromBaseLights) {
  EXPECT_EQ(api::LightOptions{}.maxLights, kDefaultMaxLights);
  api::CompileOptions options;
  options.spirv = false;
  options.lights = api::LightOptions::Dynamic(kMaxLights + 1);
  const api::CompileResult r =
      api::compileFile((kSourceDir / "graphs" / "seed_phong.json").string(), options);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].message, "the dynamic light array takes 1 to " + std::to_string(kMaxLights) +
                                          " lights, not " + std::to_string(kMaxLights + 1));
  const ChildResult help = run({kFenyx, "compile", "--help"});
  EXPECT_NE(help.out.find("(default " + std::to_string(kDefaultMaxLights) + ")"), std::string::npos)
      << help.out;
}

}  // namespace
}  // namespace fenyx::reliability
