// User node definitions ("kind": "node" documents) and the imports that bring them into a graph
// (frontend/node_definitions.h, docs/formats.md "Node definitions and imports"): where imports are
// found, the diagnostics of each way they go wrong (one line, exit 1, nothing written), named
// outputs, and that a use of a definition compiles to the code of the same nodes written inline.
#include <gtest/gtest.h>

#include "test_support.h"

namespace fenyx::test {
namespace {

// mylib.tint: a colour scaled by an amount (default 0.5), and the luminance of the result.
constexpr const char* kTint = R"({"fenyx": 1, "kind": "node", "library": "mylib", "name": "tint",
  "description": "a colour scaled, and its luminance",
  "inputs": {"color": "float3", "amount": {"type": "float", "default": 0.5}},
  "outputs": {"color": "float3", "luma": "float"},
  "nodes": {
    "scaled": {"op": "multiply", "inputs": {"a": "$color", "b": "$amount"}},
    "luma": {"op": "dot", "inputs": {"a": "scaled", "b": [0.2126, 0.7152, 0.0722]}}
  },
  "results": {"color": "scaled", "luma": "luma"}})";

// A material that uses mylib.tint's two outputs.
constexpr const char* kWall = R"({"fenyx": 1, "imports": ["lib/tint.json"],
  "nodes": {
    "base": {"op": "parameter", "type": "float3", "default": [0.8, 0.4, 0.2]},
    "t": {"op": "mylib.tint", "inputs": {"color": "base"}},
    "out": {"op": "combine", "inputs": {"x": "t", "y": "t.luma"}}
  },
  "output": "out"})";

// kWall with mylib.tint's nodes written out in the graph.
constexpr const char* kWallInline = R"({"fenyx": 1, "name": "wall",
  "nodes": {
    "base": {"op": "parameter", "type": "float3", "default": [0.8, 0.4, 0.2]},
    "scaled": {"op": "multiply", "inputs": {"a": "base", "b": 0.5}},
    "luma": {"op": "dot", "inputs": {"a": "scaled", "b": [0.2126, 0.7152, 0.0722]}},
    "out": {"op": "combine", "inputs": {"x": "scaled", "y": "luma"}}
  },
  "output": "out"})";

// A definition of `qualified` ("lib.name") with one float output, a constant, importing `imports`.
std::string constantDefinition(const std::string& library, const std::string& name, double value,
                               const std::string& imports = "[]") {
  return R"({"fenyx": 1, "kind": "node", "library": ")" + library + R"(", "name": ")" + name +
         R"(", "imports": )" + imports + R"(, "outputs": {"v": "float"},
    "nodes": {"k": {"op": "constant", "value": )" +
         std::to_string(value) + R"(}}, "results": {"v": "k"}})";
}

// A material whose red channel is op `op`'s output, importing `imports`.
std::string materialUsing(const std::string& imports, const std::string& op) {
  return R"({"fenyx": 1, "imports": )" + imports + R"(, "nodes": {"d": {"op": ")" + op +
         R"("}, "out": {"op": "combine", "inputs": {"x": "d", "y": 0, "z": 0, "w": 1}}}, "output": "out"})";
}

// The diagnostics of loading and typing `graph` with `paths`; `ok` whether it loaded.
std::string load(const fs::path& graph, const PathPolicy& paths = {}, bool* ok = nullptr) {
  DiagnosticList diags;
  const std::optional<Material> m = loadMaterial(graph.string(), diags, paths);
  if (ok) *ok = m.has_value();
  return diags.format();
}

// The lines of `source` but its comments: what the code is, whatever the comments say.
std::string withoutComments(const std::string& source) {
  std::string out;
  for (const std::string& line : testcommon::lines(source))
    if (line.find_first_not_of(' ') == std::string::npos ||
        line.compare(line.find_first_not_of(' '), 2, "//") != 0)
      out += line + "\n";
  return out;
}

TEST(NodeDefinitions, ImportIsFoundBesideTheImportingFile) {
  TempDir dir;
  writeFile(dir / "graphs" / "lib" / "tint.json", kTint);
  writeFile(dir / "graphs" / "wall.json", kWall);
  bool ok = false;
  EXPECT_EQ(load(dir / "graphs" / "wall.json", {}, &ok), "");
  EXPECT_TRUE(ok);
}

TEST(NodeDefinitions, ImportNotBesideTheGraphIsLookedUpInEachLibraryDirInOrder) {
  TempDir dir;
  // Both library folders hold lib/d.json, defining different names: the first -L folder's wins.
  writeFile(dir / "L1" / "lib" / "d.json", constantDefinition("first", "d", 1));
  writeFile(dir / "L2" / "lib" / "d.json", constantDefinition("second", "d", 2));
  writeFile(dir / "g" / "uses_first.json", materialUsing(R"(["lib/d.json"])", "first.d"));
  const fs::path graph = dir / "g" / "uses_first.json";
  const std::string l1 = (dir / "L1").string(), l2 = (dir / "L2").string();
  bool ok = false;
  EXPECT_EQ(load(graph, {{}, {l1, l2}}, &ok), "");
  EXPECT_TRUE(ok);
  // In the other order L2's file is found, which does not define first.d.
  const std::string reversed = load(graph, {{}, {l2, l1}}, &ok);
  EXPECT_FALSE(ok);
  EXPECT_EQ(reversed,
            graph.string() +
                ": /nodes/d/op: error: unknown op 'first.d' (no import of this document defines it: "
                "add its file to \"imports\")\n");
  // A file beside the graph comes before every library folder.
  writeFile(dir / "g" / "lib" / "d.json", constantDefinition("beside", "d", 3));
  EXPECT_NE(load(graph, {{}, {l1, l2}}, &ok), "");
  EXPECT_FALSE(ok);
}

TEST(NodeDefinitions, DefinitionsImportTheirOwnDependenciesRelativeToThemselves) {
  TempDir dir;
  writeFile(dir / "lib" / "inner" / "k.json", constantDefinition("base", "k", 0.25));
  // outer.twice: base.k + base.k, base.k imported relative to lib/outer.json.
  writeFile(dir / "lib" / "outer.json", R"({"fenyx": 1, "kind": "node", "library": "outer", "name": "twice",
    "imports": ["inner/k.json"], "outputs": {"v": "float"},
    "nodes": {"a": {"op": "base.k"}, "b": {"op": "base.k"}, "s": {"op": "add", "inputs": {"a": "a", "b": "b"}}},
    "results": {"v": "s"}})");
  writeFile(dir / "m.json", materialUsing(R"(["lib/outer.json"])", "outer.twice"));
  bool ok = false;
  EXPECT_EQ(load(dir / "m.json", {}, &ok), "");
  EXPECT_TRUE(ok);
}

// Each way an import goes wrong: one diagnostic, exit 1, nothing written.
struct BadCase {
  const char* name;
  std::map<std::string, std::string> files;  // relative path -> contents; the graph is "g/m.json"
  std::vector<std::string> libraryDirs;      // relative to the temporary folder
  std::string expected;                      // with @ for the temporary folder
};

const std::vector<BadCase>& badCases() {
  static const std::vector<BadCase> cases = {
      {"MissingImport",
       {{"g/m.json", materialUsing(R"(["lib/absent.json"])", "mylib.absent")}},
       {"L"},
       "@/g/m.json: /imports/0: error: no such import 'lib/absent.json' (looked in: @/g/lib/absent.json, "
       "@/L/lib/absent.json)\n"},
      {"CycleAcrossThreeFiles",
       {{"g/m.json", materialUsing(R"(["lib/a.json"])", "cyc.a")},
        {"g/lib/a.json", constantDefinition("cyc", "a", 1, R"(["b.json"])")},
        {"g/lib/b.json", constantDefinition("cyc", "b", 1, R"(["c.json"])")},
        {"g/lib/c.json", constantDefinition("cyc", "c", 1, R"(["a.json"])")}},
       {},
       "@/g/m.json: /imports/0: in import: @/g/lib/a.json: /imports/0: in import: @/g/lib/b.json: "
       "/imports/0: in import: @/g/lib/c.json: /imports/0: error: import cycle: @/g/lib/a.json -> "
       "@/g/lib/b.json -> @/g/lib/c.json -> @/g/lib/a.json\n"},
      {"TypeMismatchAtADefinitionsInput",
       {{"g/lib/tint.json", kTint}, {"g/m.json", R"({"fenyx": 1, "imports": ["lib/tint.json"], "nodes": {
           "c": {"op": "constant", "value": [1, 1]},
           "t": {"op": "mylib.tint", "inputs": {"color": "c"}},
           "out": {"op": "combine", "inputs": {"x": "t", "y": 1}}}, "output": "out"})"}},
       {},
       "@/g/m.json: /nodes/t/inputs/color: error: expected float3, got float2 from node 'c'\n"},
      {"UnknownOutputName",
       {{"g/lib/tint.json", kTint}, {"g/m.json", R"({"fenyx": 1, "imports": ["lib/tint.json"], "nodes": {
           "c": {"op": "constant", "value": [1, 1, 1]},
           "t": {"op": "mylib.tint", "inputs": {"color": "c"}},
           "out": {"op": "combine", "inputs": {"x": "t", "y": "t.lum"}}}, "output": "out"})"}},
       {},
       "@/g/m.json: /nodes/out/inputs/y: error: node 't' has no output 'lum' (outputs: color, luma)\n"},
      {"TwoLibrariesDefineTheSameName",
       {{"g/m.json", materialUsing(R"(["lib/one.json", "lib/two.json"])", "mylib.d")},
        {"L1/lib/one.json", constantDefinition("mylib", "d", 1)},
        {"L2/lib/two.json", constantDefinition("mylib", "d", 2)}},
       {"L1", "L2"},
       "@/g/m.json: /imports/1: error: 'mylib.d' is defined by both @/L1/lib/one.json and "
       "@/L2/lib/two.json (a qualified name has one definition; rename one library)\n"},
      {"ImportOfAMaterial",
       {{"g/m.json", materialUsing(R"(["other.json"])", "mylib.d")}, {"g/other.json", kWallInline}},
       {},
       "@/g/m.json: /imports/0: error: '@/g/other.json' is not a node definition (a document with "
       "\"kind\": \"node\")\n"},
      {"ImportOutsideTheAllowedFolders",
       {{"g/m.json", materialUsing(R"(["../elsewhere/d.json"])", "mylib.d")},
        {"elsewhere/d.json", constantDefinition("mylib", "d", 1)}},
       {},
       "@/g/m.json: /imports/0: error: the path '../elsewhere/d.json' is outside the document's folder "
       "'@/g' (it resolves to '@/elsewhere/d.json', symlinks resolved); name a file inside it, or allow "
       "another folder with --allow-path DIR\n"},
      // An error in a definition's body: at the first use, traced to the definition's own place,
      // and once for the definition however many nodes use it.
      {"ErrorInsideADefinitionReportedOnceThroughItsFirstUse",
       {{"g/lib/broken.json", R"({"fenyx": 1, "kind": "node", "library": "mylib", "name": "broken",
           "inputs": {"color": "float3"}, "outputs": {"color": "float3"},
           "nodes": {"m": {"op": "multiply", "inputs": {"a": "$color", "b": [1, 2]}}},
           "results": {"color": "m"}})"},
        {"g/m.json", R"({"fenyx": 1, "imports": ["lib/broken.json"], "nodes": {
           "c": {"op": "constant", "value": [1, 1, 1]},
           "bricks": {"op": "mylib.broken", "inputs": {"color": "c"}},
           "again": {"op": "mylib.broken", "inputs": {"color": "c"}},
           "out": {"op": "combine", "inputs": {"x": "again", "y": 1}}}, "output": "out"})"}},
       {},
       "@/g/m.json: /nodes/bricks: in node 'bricks' (op mylib.broken): @/g/lib/broken.json: "
       "/nodes/m/inputs/b: error: expected float3, got float2 (constant)\n"},
      {"StructuralErrorInsideADefinitionTracedThroughTheImport",
       {{"g/lib/bad.json", R"({"fenyx": 1, "kind": "node", "library": "mylib", "name": "bad",
           "outputs": {"v": "float"}, "nodes": {"p": {"op": "parameter", "type": "float"}}, "results": {"v": "p"}})"},
        {"g/m.json", materialUsing(R"(["lib/bad.json"])", "mylib.bad")}},
       {},
       "@/g/m.json: /imports/0: in import: @/g/lib/bad.json: /nodes/p/op: error: a node definition takes "
       "its values through its 'inputs': parameters belong to the material that uses it\n"},
      // The parameter is the error; the node that reads it is not reported as reading an unknown node.
      {"ParameterInABodyReadByAnotherNode",
       {{"g/lib/bad.json", R"({"fenyx": 1, "kind": "node", "library": "mylib", "name": "bad",
           "outputs": {"v": "float"}, "nodes": {"p": {"op": "parameter", "type": "float"},
             "twice": {"op": "multiply", "inputs": {"a": "p", "b": 2}}}, "results": {"v": "twice"}})"},
        {"g/m.json", materialUsing(R"(["lib/bad.json"])", "mylib.bad")}},
       {},
       "@/g/m.json: /imports/0: in import: @/g/lib/bad.json: /nodes/p/op: error: a node definition takes "
       "its values through its 'inputs': parameters belong to the material that uses it\n"},
      {"StaticSwitchInADefinition",
       {{"g/lib/bad.json", R"({"fenyx": 1, "kind": "node", "library": "mylib", "name": "bad",
           "inputs": {"on": "bool"}, "outputs": {"v": "float"},
           "nodes": {"s": {"op": "static_switch", "inputs": {"switch": "$on", "true": 1, "false": 0}}},
           "results": {"v": "s"}})"},
        {"g/m.json", materialUsing(R"(["lib/bad.json"])", "mylib.bad")}},
       {},
       "@/g/m.json: /imports/0: in import: @/g/lib/bad.json: /nodes/s/op: error: a static_switch selects by "
       "a static parameter, and a node definition has none (its parameters belong to the material that "
       "uses it): switch in the material, between uses of definitions\n"},
      // A definition compiled as if it were a material: one error, not one per field of a definition.
      {"DefinitionCompiledAsAMaterial",
       {{"g/m.json", constantDefinition("mylib", "d", 1)}},
       {},
       "@/g/m.json: /kind: error: this is a node definition (\"kind\": \"node\"), not a material: a graph "
       "uses it by listing it in its \"imports\" (`fenyx check` checks it alone)\n"},
      {"OutputOfTheWrongDeclaredType",
       {{"g/lib/bad.json", R"({"fenyx": 1, "kind": "node", "library": "mylib", "name": "bad",
           "outputs": {"v": "float3"}, "nodes": {"k": {"op": "constant", "value": 2}}, "results": {"v": "k"}})"},
        {"g/m.json", materialUsing(R"(["lib/bad.json"])", "mylib.bad")}},
       {},
       "@/g/m.json: /nodes/d: in node 'd' (op mylib.bad): @/g/lib/bad.json: /outputs/v: error: output "
       "'v' "
       "is declared float3, but its result 'k' is float\n"},
  };
  return cases;
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

class BadImport : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadImport, OneDiagnosticExit1NothingWritten) {
  const BadCase& c = GetParam();
  TempDir dir;
  const fs::path root = fs::canonical(dir.path());  // as the messages show resolved folders
  for (const auto& [path, text] : c.files) writeFile(root / path, text);
  std::vector<std::string> args = {"compile", (root / "g" / "m.json").string(), "-o",
                                   (root / "out").string()};
  for (const std::string& l : c.libraryDirs) {
    fs::create_directories(root / l);
    args.insert(args.end(), {"-L", (root / l).string()});
  }
  const ProcessResult r = fenyx(args);
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_EQ(r.err, replaceAll(c.expected, "@", root.string()));
  EXPECT_FALSE(fs::exists(root / "out"));
}

INSTANTIATE_TEST_SUITE_P(Cases, BadImport, ::testing::ValuesIn(badCases()),
                         [](const ::testing::TestParamInfo<BadCase>& info) {
                           return std::string(info.param.name);
                         });

TEST(NodeDefinitions, UseCompilesToTheCodeOfTheSameNodesWrittenInline) {
  TempDir dir;
  writeFile(dir / "lib" / "tint.json", kTint);
  writeFile(dir / "wall.json", kWall);
  writeFile(dir / "inline" / "wall.json", kWallInline);
  CompileOptions options;
  options.spirv = false;
  const CompileResult used = compileFile((dir / "wall.json").string(), options);
  const CompileResult written = compileFile((dir / "inline" / "wall.json").string(), options);
  ASSERT_TRUE(used.output) << used.diags.format();
  ASSERT_TRUE(written.output) << written.diags.format();
  const auto a = sourcesOf(*used.output), b = sourcesOf(*written.output);
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [suffix, source] : a)
    EXPECT_EQ(withoutComments(source), withoutComments(b.at(suffix))) << suffix;
  EXPECT_EQ(used.output->layoutJson, written.output->layoutJson);
  // The comments name the use (graph node #1, 't') and the definition's node.
  const std::string& frag = a.at("frag.glsl");
  EXPECT_NE(frag.find("// graph node #1 (mylib.tint: scaled)"), std::string::npos) << frag;
  EXPECT_NE(frag.find("// graph node #1 (mylib.tint: luma)"), std::string::npos) << frag;
}

TEST(NodeDefinitions, GenericInputTakesTheTypeOfEachUse) {
  TempDir dir;
  // mylib.halve: x / 2 for any float T.
  writeFile(dir / "lib" / "halve.json", R"({"fenyx": 1, "kind": "node", "library": "mylib", "name": "halve",
    "inputs": {"x": "T"}, "outputs": {"half": "T"},
    "nodes": {"h": {"op": "multiply", "inputs": {"a": "$x", "b": 0.5}}}, "results": {"half": "h"}})");
  writeFile(dir / "m.json", R"({"fenyx": 1, "imports": ["lib/halve.json"], "nodes": {
    "s": {"op": "mylib.halve", "inputs": {"x": 1}},
    "v": {"op": "mylib.halve", "inputs": {"x": [1, 0.5, 0.25]}},
    "out": {"op": "combine", "inputs": {"x": "v", "y": "s"}}}, "output": "out"})");
  bool ok = false;
  EXPECT_EQ(load(dir / "m.json", {}, &ok), "");
  EXPECT_TRUE(ok);
}

TEST(NodeDefinitions, DefinitionsThatMultiplyWhenInlinedAreRefusedBeforeInlining) {
  TempDir dir;
  // d_k uses d_(k-1) twice: inlined, d_k has 2^k constants. d_17 passes the 200,000-node limit.
  writeFile(dir / "lib" / "d0.json", constantDefinition("chain", "d0", 1));
  for (int k = 1; k <= 20; ++k) {
    const std::string prev = "chain.d" + std::to_string(k - 1);
    writeFile(dir / "lib" / ("d" + std::to_string(k) + ".json"),
              R"({"fenyx": 1, "kind": "node", "library": "chain", "name": "d)" + std::to_string(k) +
                  R"(", "imports": ["d)" + std::to_string(k - 1) + R"(.json"], "outputs": {"v": "float"},
        "nodes": {"a": {"op": ")" +
                  prev + R"("}, "b": {"op": ")" + prev +
                  R"("}, "s": {"op": "add", "inputs": {"a": "a", "b": "b"}}}, "results": {"v": "s"}})");
  }
  writeFile(dir / "m.json", materialUsing(R"(["lib/d20.json"])", "chain.d20"));
  bool ok = true;
  const std::string diags = load(dir / "m.json", {}, &ok);
  EXPECT_FALSE(ok);
  EXPECT_EQ(testcommon::lines(diags).size(), 1u) << diags;
  EXPECT_NE(diags.find("/d17.json: /nodes: error: inlined, the definition makes more than 200000 nodes"),
            std::string::npos)
      << diags;
}

TEST(NodeDefinitions, DepfileListsTheGraphItsImportsTheirImportsAndTextures) {
  TempDir dir;
  const fs::path root = fs::canonical(dir.path());
  writeFile(root / "lib" / "inner" / "k.json", constantDefinition("base", "k", 0.25));
  writeFile(root / "lib" / "outer.json", constantDefinition("outer", "d", 1, R"(["inner/k.json"])"));
  writeFile(root / "m.json", R"({"fenyx": 1, "imports": ["lib/outer.json"], "nodes": {
    "t": {"op": "parameter", "type": "texture2d", "default": "tex/a.png"},
    "d": {"op": "outer.d"},
    "uv": {"op": "texcoord"},
    "s": {"op": "sample", "inputs": {"texture": "t", "uv": "uv"}},
    "out": {"op": "multiply", "inputs": {"a": "s", "b": "d"}}}, "output": "out"})");
  const ProcessResult r = fenyx({"compile", (root / "m.json").string(), "-o", (root / "out").string(),
                                 "--target", "glsl", "--depfile", (root / "out" / "m.d").string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string d = root.string();
  EXPECT_EQ(readFile(root / "out" / "m.d"), d + "/out/m.layout.json: \\\n  " + d + "/m.json \\\n  " + d +
                                                "/lib/inner/k.json \\\n  " + d + "/lib/outer.json \\\n  " +
                                                d + "/tex/a.png\n");
  // (A file comes after the files it imports.) It names one graph's dependencies.
  EXPECT_EQ(fenyx({"compile", (root / "m.json").string(), (root / "m.json").string(), "-o",
                   (root / "o2").string(), "--depfile", (root / "o2.d").string()})
                .exitCode,
            2);
}

TEST(NodeDefinitions, CheckTakesADefinitionAlone) {
  TempDir dir;
  writeFile(dir / "tint.json", kTint);
  writeFile(dir / "bad.json", R"({"fenyx": 1, "kind": "node", "library": "mylib", "name": "bad",
    "inputs": {"x": "T"}, "outputs": {"v": "float"},
    "nodes": {"n": {"op": "negate", "inputs": {"a": "$y"}}}, "results": {"v": "n"}})");
  const ProcessResult good = fenyx({"check", (dir / "tint.json").string()});
  EXPECT_EQ(good.exitCode, 0) << good.err;
  EXPECT_EQ(good.err, "");
  const ProcessResult bad = fenyx({"check", (dir / "bad.json").string()});
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_EQ(bad.err,
            (dir / "bad.json").string() + ": /nodes/n/inputs/a: error: unknown input '$y' (inputs: $x)\n");
}

TEST(NodeDefinitions, LibraryDirMustBeAnExistingFolder) {
  TempDir dir;
  writeFile(dir / "m.json", kWallInline);
  const ProcessResult r = fenyx({"compile", (dir / "m.json").string(), "-L", (dir / "absent").string()});
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("does not exist (it must name a folder)"), std::string::npos) << r.err;
}

// A glslang rejection of a statement inlined from a definition names the use and the definition's
// node (reportRejection, the one place such errors are mapped): fed the line of that statement.
TEST(NodeDefinitions, RejectionOfInlinedCodeNamesTheUseAndTheDefinitionsNode) {
  TempDir dir;
  writeFile(dir / "lib" / "tint.json", kTint);
  writeFile(dir / "wall.json", kWall);
  CompileOptions options;
  options.spirv = false;
  const CompileResult r = compileFile((dir / "wall.json").string(), options);
  ASSERT_TRUE(r.output) << r.diags.format();
  const StageOutput* frag = r.output->find(Stage::Fragment, Language::Glsl);
  ASSERT_NE(frag, nullptr);
  const std::vector<std::string> lines = testcommon::lines(frag->source);
  size_t line = 0;
  while (line < lines.size() && lines[line].find(" t1_dot = ") == std::string::npos) ++line;
  ASSERT_LT(line, lines.size()) << frag->source;
  SpirvResult rejected;
  rejected.errorLine = int(line) + 1;
  rejected.log = "ERROR: 0:" + std::to_string(line + 1) + ": 'dot' : no matching overloaded function found";
  DiagnosticList diags;
  reportRejection(*r.output, *frag, rejected, "wall.json", diags);
  ASSERT_EQ(diags.all().size(), 1u);
  const Diagnostic& d = diags.all()[0];
  EXPECT_EQ(d.pointer, "/nodes/t");
  EXPECT_EQ(d.trace,
            "in node 't' (op mylib.tint): " + (dir / "lib" / "tint.json").string() + ": /nodes/luma");
}

}  // namespace
}  // namespace fenyx::test
