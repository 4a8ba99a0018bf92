// Scale: long chains and wide graphs go through loading, typing, the passes, both printers and
// glslang without deep recursion anywhere (a 3000-node chain would overflow a recursive walk's
// stack only with large frames, so the chain also runs inside a light_sum and as a cycle).
#include <gtest/gtest.h>

#include <chrono>

#include "test_support.h"

namespace fenyx::test {
namespace {

std::string id(const char* prefix, int i) {
  return std::string(prefix) + std::to_string(i);
}

// p -> n0 = p + p -> n1 = n0 + p -> ... -> n{N-1}; a float4 output (unlit).
std::string chainGraph(int n) {
  std::string s =
      R"({"fenyx": 1, "name": "chain", "nodes": {"p": {"op": "parameter", "type": "float4", "default": [0.001, 0, 0, 1]})";
  for (int i = 0; i < n; ++i)
    s += ",\n\"" + id("n", i) + R"(": {"op": "add", "inputs": {"a": ")" +
         (i ? id("n", i - 1) : std::string("p")) + R"(", "b": "p"}})";
  return s + "}, \"output\": \"" + id("n", n - 1) + "\"}";
}

// A chain inside a light_sum: every link is per-light.
std::string perLightChainGraph(int n) {
  std::string s =
      R"({"fenyx": 1, "name": "light_chain", "nodes": {"d": {"op": "light_diffuse"}, "k": {"op": "parameter", "type": "float", "default": 0.999})";
  for (int i = 0; i < n; ++i)
    s += ",\n\"" + id("n", i) + R"(": {"op": "multiply", "inputs": {"a": ")" +
         (i ? id("n", i - 1) : std::string("d")) + R"(", "b": "k"}})";
  return s + ",\n\"sum\": {\"op\": \"light_sum\", \"inputs\": {\"value\": \"" + id("n", n - 1) +
         "\"}}}, \"output\": \"sum\"}";
}

// `leaves` independent values of uv, summed by a balanced tree.
std::string wideGraph(int leaves) {
  std::string s = R"({"fenyx": 1, "name": "wide", "nodes": {"uv": {"op": "texcoord"})";
  std::vector<std::string> level;
  for (int i = 0; i < leaves; ++i) {
    s += ",\n\"" + id("m", i) + R"(": {"op": "multiply", "inputs": {"a": "uv", "b": )" +
         std::to_string(i + 1) + "}}";
    s += ",\n\"" + id("s", i) + R"(": {"op": "sin", "inputs": {"a": ")" + id("m", i) + "\"}}";
    level.push_back(id("s", i));
  }
  int sums = 0;
  while (level.size() > 1) {
    std::vector<std::string> next;
    for (size_t i = 0; i + 1 < level.size(); i += 2) {
      next.push_back(id("t", sums++));
      s += ",\n\"" + next.back() + R"(": {"op": "add", "inputs": {"a": ")" + level[i] + R"(", "b": ")" +
           level[i + 1] + "\"}}";
    }
    if (level.size() % 2) next.push_back(level.back());
    level = next;
  }
  s += ",\n\"color\": {\"op\": \"combine\", \"inputs\": {\"x\": \"" + level[0] + "\", \"z\": 0, \"w\": 1}}";
  return s + "}, \"output\": \"color\"}";
}

std::string ringGraph(int n) {
  std::string s = R"({"fenyx": 1, "nodes": {)";
  for (int i = 0; i < n; ++i)
    s += std::string(i ? ",\n" : "") + "\"" + id("r", i) + R"(": {"op": "negate", "inputs": {"a": ")" +
         id("r", (i + n - 1) % n) + "\"}}";
  return s + "}, \"output\": \"r0\"}";
}

CompiledMaterial compileText(const std::string& text, const std::string& file, bool optimize) {
  TempDir dir;
  writeFile(dir / file, text);
  CompileOptions options;
  options.optimize = optimize;
  CompileResult r = compileFile((dir / file).string(), options);
  EXPECT_EQ(r.status, Status::Ok) << r.diags.format().substr(0, 2000);
  if (!r.output) throw std::runtime_error("no output");
  EXPECT_FALSE(r.output->spirv(Stage::Fragment, Language::Glsl).empty());
  EXPECT_FALSE(r.output->spirv(Stage::Fragment, Language::Hlsl).empty());
  return *r.output;
}

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

TEST(Scale, ChainOf3000Nodes) {
  const auto start = std::chrono::steady_clock::now();
  const CompiledMaterial m = compileText(chainGraph(3000), "chain.json", true);
  // Every link survives (nothing folds: each reads a parameter), one statement each.
  EXPECT_GE(count(m.source(Stage::Fragment, Language::Glsl), " + p_p;"), 3000u);
  EXPECT_GE(count(m.source(Stage::Fragment, Language::Hlsl), " + p_p;"), 3000u);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 30.0);
}

TEST(Scale, ChainOf3000NodesUnoptimized) {
  const CompiledMaterial m = compileText(chainGraph(3000), "chain.json", false);
  EXPECT_GE(count(m.source(Stage::Fragment, Language::Glsl), " + p_p;"), 3000u);
}

TEST(Scale, ChainOf3000NodesInsideALightSum) {
  const CompiledMaterial m = compileText(perLightChainGraph(3000), "light_chain.json", true);
  EXPECT_GE(count(m.source(Stage::Fragment, Language::Glsl), " * p_k;"), 3000u);
}

TEST(Scale, WideGraph) {
  const CompiledMaterial m = compileText(wideGraph(1024), "wide.json", true);
  EXPECT_EQ(count(m.source(Stage::Fragment, Language::Glsl), "= sin("), 1024u);
  EXPECT_EQ(count(m.source(Stage::Fragment, Language::Hlsl), "= sin("), 1024u);
}

TEST(Scale, RingOf3000NodesIsOneCycle) {
  bool ok = true;
  const std::string diags = checkText(ringGraph(3000), "ring.json", &ok);
  EXPECT_FALSE(ok);
  EXPECT_EQ(count(diags, "\n"), 1u);
  EXPECT_EQ(diags.rfind("ring.json: /nodes/r0: error: cycle: 'r0' -> 'r1' -> 'r2' -> ", 0), 0u)
      << diags.substr(0, 200);
  EXPECT_NE(diags.find("'r2999' -> 'r0'\n"), std::string::npos);
}

TEST(Scale, ChainThroughTheCli) {
  TempDir dir;
  writeFile(dir / "chain.json", chainGraph(3000));
  const ProcessResult r = fenyx({"compile", (dir / "chain.json").string(), "-o", dir.path().string()});
  EXPECT_EQ(r.exitCode, 0) << r.err.substr(0, 2000);
  EXPECT_EQ(r.signal, 0);
  EXPECT_TRUE(fs::exists(dir / "chain.glsl.frag.spv"));
}

}  // namespace
}  // namespace fenyx::test
