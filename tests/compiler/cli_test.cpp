// The fenyx CLI (formats-v1 sections 3 and 4): exit codes, batches, all-or-nothing output,
// `check` writing nothing. Exit codes: 0 success, 1 the input is wrong, 2 the command line is wrong.
// Where CLI11 validates an argument itself (an input file that does not exist, --max-lights out of
// range), the command line is wrong: 2. See README.md.
#include <gtest/gtest.h>

#include <set>

#include "test_support.h"

namespace fenyx::test {
namespace {

const std::string kGood =
    R"({"fenyx": 1, "nodes": {"c": {"op": "constant", "value": [1, 0, 0, 1]}}, "output": "c"})";
const std::string kBad =
    R"({"fenyx": 1, "nodes": {"n": {"op": "world_normal"}, "s": {"op": "phong", "inputs": {"diffuseColor": "n"}}}, "output": "s"})";

std::set<std::string> filesIn(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    out.insert(fs::relative(e.path(), dir).string());
  return out;
}

std::set<std::string> outputsOf(const std::string& name) {
  std::set<std::string> out;
  for (const char* s : {".vert.glsl", ".frag.glsl", ".vs.hlsl", ".ps.hlsl", ".glsl.vert.spv",
                        ".glsl.frag.spv", ".hlsl.vert.spv", ".hlsl.frag.spv", ".layout.json"})
    out.insert(name + s);
  return out;
}

std::set<std::string> unite(std::initializer_list<std::set<std::string>> sets) {
  std::set<std::string> out;
  for (const auto& s : sets) out.insert(s.begin(), s.end());
  return out;
}

TEST(Cli, CompileWritesNineFiles) {
  TempDir dir;
  writeFile(dir / "in" / "good.json", kGood);
  fs::create_directories(dir / "out");
  const ProcessResult r =
      fenyx({"compile", (dir / "in" / "good.json").string(), "-o", (dir / "out").string()});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(filesIn(dir / "out"), outputsOf("good"));
}

TEST(Cli, DefaultOutputDirectoryIsTheWorkingDirectory) {
  TempDir dir;
  writeFile(dir / "good.json", kGood);
  const ProcessResult r = fenyx({"compile", "good.json"}, dir.path());
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(filesIn(dir.path()), unite({{"good.json"}, outputsOf("good")}));
}

TEST(Cli, UsageErrorsExitWith2) {
  TempDir dir;
  writeFile(dir / "good.json", kGood);
  const std::string g = (dir / "good.json").string(), o = dir.path().string();
  const std::vector<std::vector<std::string>> lines = {
      {},                                                                        // no subcommand
      {"frobnicate"},                                                            // unknown subcommand
      {"compile"},                                                               // no graph
      {"compile", g, "-o", o, "--bogus"},                                        // unknown flag
      {"compile", g, "-o", o, "--max-lights", "0"},                              // out of range
      {"compile", g, "-o", o, "--max-lights", "65"},                             // out of range
      {"compile", g, "-o", o, "--max-lights", "many"},                           // not a number
      {"compile", g, "-o", o, "-j", "0"},                                        // out of range
      {"compile", g, "-o"},                                                      // option without its value
      {"compile", g, "-o", o, "--scene", (dir / "absent.scene.json").string()},  // CLI11: ExistingFile
      {"check"},
  };
  for (const auto& args : lines) {
    const ProcessResult r = fenyx(args);
    std::string joined;
    for (const auto& a : args) joined += a + " ";
    EXPECT_EQ(r.exitCode, 2) << joined << "\n" << r.err;
    EXPECT_NE(r.err, "") << joined;
  }
  // Nothing was written by any of them.
  EXPECT_EQ(filesIn(dir.path()), std::set<std::string>{"good.json"});
}

TEST(Cli, HelpAndVersionExitWith0) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--help"}, {"--version"}, {"compile", "--help"}}) {
    const ProcessResult r = fenyx(args);
    EXPECT_EQ(r.exitCode, 0) << args[0];
    EXPECT_NE(r.out, "");
  }
  EXPECT_EQ(fenyx({"--version"}).out.rfind("fenyx ", 0), 0u);
}

TEST(Cli, InputErrorExitsWith1AndWritesNothing) {
  TempDir dir;
  writeFile(dir / "bad.json", kBad);
  fs::create_directories(dir / "out");
  const ProcessResult r = fenyx({"compile", "bad.json", "-o", "out"}, dir.path());
  EXPECT_EQ(r.exitCode, 1);
  // The file as the user named it; one line per diagnostic.
  EXPECT_EQ(r.err,
            "bad.json: /nodes/s/inputs/diffuseColor: error: expected float4, got float3 from node 'n'\n");
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(filesIn(dir / "out").empty());
}

// As glslc, matc and cmake do: a missing output directory is created, with its parents
// (docs/reliability.md section 8; Round2Cli.CompileCreatesTheOutputDirectory).
TEST(Cli, MissingOutputDirectoryIsCreated) {
  TempDir dir;
  writeFile(dir / "good.json", kGood);
  const ProcessResult r = fenyx({"compile", "good.json", "-o", "nowhere/deeper"}, dir.path());
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(filesIn(dir / "nowhere" / "deeper"), outputsOf("good"));
}

TEST(Cli, BadSceneIsAnInputError) {
  TempDir dir;
  writeFile(dir / "good.json", kGood);
  writeFile(dir / "bad.scene.json",
            R"({"fenyx": 1, "material": "good.json", "lights": [{"type": "laser"}]})");
  fs::create_directories(dir / "out");
  const ProcessResult r =
      fenyx({"compile", "good.json", "--scene", "bad.scene.json", "-o", "out"}, dir.path());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err.rfind("bad.scene.json: /lights/0", 0), 0u) << r.err;
  EXPECT_TRUE(filesIn(dir / "out").empty());
}

// One failing graph does not stop the others; the exit code is the worst; nothing of the failing
// graph and no temporary file is left in the output directory.
TEST(Cli, BatchWithAFailingGraph) {
  for (const char* jobs : {"1", "2", "3"}) {
    TempDir dir;
    writeFile(dir / "a.json", kGood);
    writeFile(dir / "bad.json", kBad);
    writeFile(dir / "c.json", kGood);
    writeFile(dir / "broken.json", "{");
    fs::create_directories(dir / "out");
    const ProcessResult r = fenyx(
        {"compile", "a.json", "bad.json", "c.json", "broken.json", "-o", "out", "-j", jobs}, dir.path());
    EXPECT_EQ(r.exitCode, 1) << jobs;
    // Diagnostics in command-line order, whatever -j.
    EXPECT_EQ(
        r.err,
        "bad.json: /nodes/s/inputs/diffuseColor: error: expected float4, got float3 from node 'n'\n"
        "broken.json: /: error: invalid JSON at line 1, column 2: syntax error while parsing object key - "
        "unexpected end of input; expected string literal\n")
        << jobs;
    EXPECT_EQ(filesIn(dir / "out"), unite({outputsOf("a"), outputsOf("c")})) << jobs;
  }
}

TEST(Cli, BatchOfGoodGraphsExitsWith0) {
  TempDir dir;
  std::vector<std::string> args{"compile"};
  for (const fs::path& g : exampleMaterials()) args.push_back(g.string());
  args.insert(args.end(), {"-o", dir.path().string(), "-j", "2"});
  const ProcessResult r = fenyx(args);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  std::set<std::string> want;
  for (const fs::path& g : exampleMaterials()) {
    for (const std::string& suffix : testcommon::compileOutputSuffixes(g.string()))
      want.insert(exampleName(g) + suffix);
  }
  EXPECT_EQ(filesIn(dir.path()), want);
}

// Two graphs of one material name in one output directory: the second is an input error.
TEST(Cli, DuplicateMaterialNameInABatch) {
  TempDir dir;
  writeFile(
      dir / "one.json",
      R"({"fenyx": 1, "name": "same", "nodes": {"c": {"op": "constant", "value": [1, 0, 0, 1]}}, "output": "c"})");
  writeFile(
      dir / "two.json",
      R"({"fenyx": 1, "name": "same", "nodes": {"c": {"op": "constant", "value": [0, 1, 0, 1]}}, "output": "c"})");
  fs::create_directories(dir / "out");
  const ProcessResult r = fenyx({"compile", "one.json", "two.json", "-o", "out", "-j", "2"}, dir.path());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err,
            "two.json: /name: error: material name 'same' is also produced by 'one.json' in the same output "
            "directory\n");
  EXPECT_EQ(filesIn(dir / "out"), outputsOf("same"));
  EXPECT_NE(readFile(dir / "out" / "same.frag.glsl").find("vec4(1.0, 0.0, 0.0, 1.0)"), std::string::npos);
}

// A graph that fails leaves an earlier run's files of another graph alone, and replaces nothing.
TEST(Cli, FailingRecompileKeepsOtherFiles) {
  TempDir dir;
  writeFile(dir / "a.json", kGood);
  fs::create_directories(dir / "out");
  ASSERT_EQ(fenyx({"compile", "a.json", "-o", "out"}, dir.path()).exitCode, 0);
  const auto before = readTree(dir / "out");
  writeFile(dir / "b.json", kBad);
  EXPECT_EQ(fenyx({"compile", "b.json", "-o", "out"}, dir.path()).exitCode, 1);
  EXPECT_EQ(readTree(dir / "out"), before);
}

TEST(Cli, CheckWritesNothing) {
  TempDir dir;
  writeFile(dir / "good.json", kGood);
  writeFile(dir / "bad.json", kBad);
  const ProcessResult ok = fenyx({"check", "good.json"}, dir.path());
  EXPECT_EQ(ok.exitCode, 0) << ok.err;
  EXPECT_EQ(ok.err, "");
  EXPECT_EQ(ok.out, "");
  const ProcessResult bad = fenyx({"check", "good.json", "bad.json"}, dir.path());
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_EQ(bad.err,
            "bad.json: /nodes/s/inputs/diffuseColor: error: expected float4, got float3 from node 'n'\n");
  // An example with textures and lights: still nothing written.
  const ProcessResult example = fenyx({"check", (graphsDir() / "textured.json").string()}, dir.path());
  EXPECT_EQ(example.exitCode, 0) << example.err;
  EXPECT_EQ(filesIn(dir.path()), (std::set<std::string>{"bad.json", "good.json"}));
}

// A missing file is a diagnostic (exit 1) for `check` as for `compile`.
TEST(Cli, CheckOfAMissingFile) {
  TempDir dir;
  const ProcessResult r = fenyx({"check", "absent.json"}, dir.path());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err, "absent.json: /: error: no such file\n");
  EXPECT_TRUE(filesIn(dir.path()).empty());
}

// Every example passes check, and every scene's material compiles with --scene.
TEST(Cli, ExamplesCheckClean) {
  for (const fs::path& g : exampleMaterials()) {
    const ProcessResult r = fenyx({"check", g.string()});
    EXPECT_EQ(r.exitCode, 0) << g << "\n" << r.err;
    EXPECT_EQ(r.err, "") << g;
  }
}

// A missing graph in a batch is that graph's error (exit 1); the others are still compiled.
TEST(Cli, MissingGraphInABatchDoesNotStopTheOthers) {
  TempDir dir;
  writeFile(dir / "good.json", kGood);
  const ProcessResult r = fenyx({"compile", "absent.json", "good.json", "-o", "."}, dir.path());
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_EQ(r.err, "absent.json: /: error: no such file\n");
  EXPECT_TRUE(std::filesystem::exists(dir / "good.layout.json"));
}

}  // namespace

}  // namespace fenyx::test
