// The documented limits (docs/reliability.md), each enforced with a clear error, and the absence
// of recursion over user-controlled depth.
#include <gtest/gtest.h>
#include <pthread.h>
#include <unistd.h>

#include <chrono>
#include <functional>

#include "driver/compile.h"
#include "frontend/build_ir.h"
#include "frontend/graph_document.h"
#include "frontend/type_check.h"
#include "image/png.h"
#include "scene/meshes.h"
#include "scene/scene.h"
#include "support.h"

namespace fenyx::reliability {
namespace {

std::string nodes(size_t count, const std::string& op = "texcoord") {
  std::string s;
  s.reserve(count * 32);
  for (size_t i = 0; i < count; ++i)
    s += (i ? ",\"n" : "\"n") + std::to_string(i) + "\":{\"op\":\"" + op + "\"}";
  return s;
}

std::string graphWith(const std::string& nodeTable, const std::string& output = "n0") {
  return "{\"fenyx\":1,\"name\":\"g\",\"nodes\":{" + nodeTable + "},\"output\":\"" + output + "\"}";
}

// A sparse file of `size` bytes (no disk space used).
void sparseFile(const fs::path& p, uintmax_t size) {
  writeFile(p, "");
  fs::resize_file(p, size);
}

TEST(Limits, GraphNodeCount) {
  EXPECT_EQ(GraphLimits{}.maxNodes, 200000u);
  DiagnosticList d;
  const std::string text = graphWith(nodes(GraphLimits{}.maxNodes + 1));
  const auto begin = std::chrono::steady_clock::now();
  EXPECT_FALSE(parseGraph(text, "big.json", d));
  // Linear time: the duplicate-key check once searched every earlier key (minutes for this).
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count(), 20.0);
  EXPECT_TRUE(hasError(d, "/nodes", "200001 nodes, more than the limit of 200000")) << d.format();
  EXPECT_EQ(d.errorCount(), 1u);  // refused before any node is read
  // The limit is a parameter; below it the same kind of graph loads.
  GraphLimits small;
  small.maxNodes = 10;
  DiagnosticList ok, over;
  EXPECT_TRUE(parseGraph(graphWith(nodes(10)), "ok.json", ok, NodeLibrary::builtin(), small)) << ok.format();
  EXPECT_FALSE(parseGraph(graphWith(nodes(11)), "over.json", over, NodeLibrary::builtin(), small));
}

TEST(Limits, InputsPerNodeAreTheOpsPorts) {
  // A node's inputs are its op's ports (add: a, b): any other name is an error, one per name, so
  // a node cannot carry more inputs than its op has ports and errors grow with the input only.
  std::string inputs = "\"a\":1,\"b\":2";
  for (int i = 0; i < 300; ++i) inputs += ",\"x" + std::to_string(i) + "\":1";
  DiagnosticList d;
  EXPECT_FALSE(parseGraph(graphWith("\"n0\":{\"op\":\"add\",\"inputs\":{" + inputs + "}}"), "g.json", d));
  EXPECT_EQ(d.errorCount(), 300u);
  EXPECT_TRUE(hasError(d, "/nodes/n0/inputs/x0", "unknown input 'x0' for op 'add' (inputs: a, b)"))
      << d.format();
  // A repeated port is a duplicate key, refused by the parser.
  DiagnosticList dup;
  EXPECT_FALSE(parseGraph(graphWith("\"n0\":{\"op\":\"add\",\"inputs\":{\"a\":1,\"a\":2}}"), "g.json", dup));
  EXPECT_TRUE(hasError(dup, "/nodes/n0/inputs/a", "duplicate key 'a'")) << dup.format();
}

TEST(Limits, IdentifierLength) {
  EXPECT_EQ(GraphLimits{}.maxIdentifierLength, 256u);
  // Material names have a lower limit of their own (Round2Outputs.MaterialNameLimit).
  EXPECT_EQ(GraphLimits{}.maxMaterialNameLength, 241u);
  const std::string ok(256, 'a'), tooLong(257, 'a'), okName(241, 'a');
  DiagnosticList d1, d2, d3;
  EXPECT_TRUE(parseGraph("{\"fenyx\":1,\"name\":\"" + okName + "\",\"nodes\":{\"" + ok +
                             "\":{\"op\":\"texcoord\"}},"
                             "\"output\":\"" +
                             ok + "\"}",
                         "g.json", d1))
      << d1.format();
  EXPECT_FALSE(parseGraph("{\"fenyx\":1,\"name\":\"" + tooLong +
                              "\",\"nodes\":{\"n0\":{\"op\":\"texcoord\"}},"
                              "\"output\":\"n0\"}",
                          "g.json", d2));
  EXPECT_TRUE(hasError(d2, "/name", "longer than 241 characters")) << d2.format();
  EXPECT_FALSE(parseGraph(graphWith("\"" + tooLong + "\":{\"op\":\"texcoord\"}", tooLong), "g.json", d3));
  EXPECT_TRUE(hasError(d3, "/nodes/" + tooLong, "node id is longer than 256 characters")) << d3.format();
}

TEST(Limits, GraphFileSize) {
  TempDir dir;
  const fs::path big = dir / "big.json";
  sparseFile(big, (uintmax_t(64) << 20) + 1);
  DiagnosticList d;
  EXPECT_FALSE(loadGraphFile(big.string(), d));
  EXPECT_TRUE(hasError(d, "", "larger than 64 MiB")) << d.format();
  // parseGraph checks the same limit on text it is given.
  GraphLimits small;
  small.maxFileBytes = 1 << 20;
  DiagnosticList d2;
  EXPECT_FALSE(parseGraph(std::string((1 << 20) + 1, ' '), "t.json", d2, NodeLibrary::builtin(), small));
  EXPECT_TRUE(hasError(d2, "", "larger than 1 MiB")) << d2.format();
}

TEST(Limits, JsonNestingDepth) {
  for (size_t depth : {65u, 1000000u}) {  // the second would overflow the stack of a recursive parser
    const std::string value = std::string(depth, '[') + std::string(depth, ']');
    DiagnosticList g, s;
    EXPECT_FALSE(parseGraph("{\"fenyx\":1,\"nodes\":{},\"output\":" + value + "}", "g.json", g));
    EXPECT_TRUE(hasError(g, "/output", "nesting is deeper than 64 levels") ||
                hasError(g, "/output/0", "nesting is deeper than 64 levels") ||
                g.format().find("deeper than 64") != std::string::npos)
        << g.format();
    EXPECT_FALSE(parseScene("{\"fenyx\":1,\"camera\":" + value + "}", "s.json", s));
    EXPECT_NE(s.format().find("nesting is deeper than 64 levels"), std::string::npos) << s.format();
  }
}

TEST(Limits, SceneFileSize) {
  TempDir dir;
  const fs::path big = dir / "big.scene.json";
  sparseFile(big, kMaxSceneFileBytes + 1);
  DiagnosticList d;
  EXPECT_FALSE(loadScene(big.string(), d));
  EXPECT_TRUE(hasError(d, "", "larger than 16 MiB")) << d.format();
}

std::string sceneWith(const std::string& extra) {
  return "{\"fenyx\":1,\"material\":\"m.json\",\"camera\":{\"eye\":[0,0,5],\"orthographic\":{}}" + extra +
         "}";
}

TEST(Limits, ImageDimensions) {
  EXPECT_EQ(SceneLimits{}.maxImageDimension, 16384u);
  DiagnosticList ok, wide, zero;
  EXPECT_TRUE(parseScene(sceneWith(",\"width\":16384,\"height\":1"), "s.json", ok)) << ok.format();
  EXPECT_FALSE(parseScene(sceneWith(",\"width\":16385"), "s.json", wide));
  EXPECT_TRUE(hasError(wide, "/width", "width 16385 is larger than the maximum 16384")) << wide.format();
  EXPECT_FALSE(parseScene(sceneWith(",\"height\":0"), "s.json", zero));
  EXPECT_TRUE(hasError(zero, "/height", "expected a positive integer")) << zero.format();
}

TEST(Limits, LightCount) {
  EXPECT_EQ(SceneLimits{}.maxLights, 64u);
  auto lights = [](int n) {
    std::string s = ",\"lights\":[";
    for (int i = 0; i < n; ++i)
      s += std::string(i ? "," : "") + "{\"type\":\"directional\",\"direction\":[0,0,-1]}";
    return s + "]";
  };
  DiagnosticList ok, over;
  std::optional<Scene> scene = parseScene(sceneWith(lights(64)), "s.json", ok);
  ASSERT_TRUE(scene) << ok.format();
  EXPECT_EQ(scene->lights.size(), 64u);
  EXPECT_FALSE(parseScene(sceneWith(lights(65)), "s.json", over));
  EXPECT_TRUE(hasError(over, "/lights", "too many lights: 65 (the limit is 64)")) << over.format();
  // The dynamic light array of `compile` has the same bound.
  TempDir out;
  const std::string graph = (kSourceDir / "graphs" / "seed_phong.json").string();
  ChildResult bad = run({kFenyx, "compile", graph, "-o", out.path().string(), "--max-lights", "65"});
  EXPECT_EQ(bad.exitCode, 2) << bad.err;
  ChildResult good =
      run({kFenyx, "compile", graph, "-o", out.path().string(), "--max-lights", "64", "--no-optimize"});
  EXPECT_EQ(good.exitCode, 0) << good.err;
}

// A PNG whose header says width x height, with no pixel data: the limit is checked before decoding.
std::string pngHeader(uint32_t width, uint32_t height) {
  std::string s("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR", 16);
  for (uint32_t v : {width, height})
    for (int shift = 24; shift >= 0; shift -= 8) s += char((v >> shift) & 0xff);
  s += std::string("\x08\x06\0\0\0", 5);
  s += std::string(4, '\0');  // CRC (not checked before the size)
  return s;
}

TEST(Limits, TextureDimensions) {
  TempDir dir;
  for (auto [w, h] : {std::pair<uint32_t, uint32_t>{16385, 1}, {1, 16385}, {0xffffffffu, 0xffffffffu}}) {
    const fs::path p = dir / "big.png";
    writeFile(p, pngHeader(w, h));
    Image img;
    std::string error;
    EXPECT_FALSE(readPng(p.string(), img, error));
    EXPECT_NE(error.find("larger than the maximum dimension 16384"), std::string::npos) << error;
  }
  const fs::path p = dir / "small.png";
  writeFile(p, pngHeader(64, 64));
  Image img;
  std::string error;
  EXPECT_FALSE(readPng(p.string(), img, error, 32));
  EXPECT_NE(error.find("larger than the maximum dimension 32"), std::string::npos) << error;
}

TEST(Limits, MeshFileSize) {
  TempDir dir;
  const fs::path big = dir / "big.obj";
  sparseFile(big, (uintmax_t(512) << 20) + 1);
  Mesh mesh;
  std::string error;
  EXPECT_FALSE(loadObj(big.string(), mesh, error));
  EXPECT_EQ(error, "file is larger than 512 MiB");
}

// Runs f on a thread with a small stack: code that recurses once per node of a long chain would
// overflow it and crash the test.
void onSmallStack(const std::function<void()>& f, size_t stackBytes) {
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstacksize(&attr, stackBytes);
  struct Call {
    const std::function<void()>* f;
  } call{&f};
  pthread_t thread;
  ASSERT_EQ(pthread_create(
                &thread, &attr,
                [](void* p) -> void* {
                  (*static_cast<Call*>(p)->f)();
                  return nullptr;
                },
                &call),
            0);
  pthread_join(thread, nullptr);
  pthread_attr_destroy(&attr);
}

TEST(Limits, NoRecursionOverGraphDepth) {
  // A chain n0 <- n1 <- ... : every stage (loading, typing, IR, passes, printing) must be iterative.
  const int kDepth = 100000;
  std::string table =
      "\"p\":{\"op\":\"parameter\",\"type\":\"float\",\"default\":0.5},\"n0\":{\"op\":\"sin\",\"inputs\":{"
      "\"a\":\"p\"}}";
  for (int i = 1; i < kDepth; ++i)
    table += ",\"n" + std::to_string(i) + "\":{\"op\":\"add\",\"inputs\":{\"a\":\"n" + std::to_string(i - 1) +
             "\",\"b\":\"p\"}}";
  table += ",\"c\":{\"op\":\"combine\",\"inputs\":{\"x\":\"n" + std::to_string(kDepth - 1) +
           "\",\"y\":\"p\",\"z\":\"p\",\"w\":1}},\"u\":{\"op\":\"unlit\",\"inputs\":{\"color\":\"c\"}}";
  const std::string text = graphWith(table, "u");
  bool compiled = false;
  std::string diagnostics;
  onSmallStack(
      [&] {
        DiagnosticList d;
        std::optional<GraphDoc> graph = parseGraph(text, "chain.json", d);
        std::optional<GraphTyping> typing;
        if (graph) typing = typeCheck(*graph, d);
        if (!typing) {
          diagnostics = d.format();
          return;
        }
        Material m = makeMaterial(std::move(*graph), std::move(*typing));
        CompileOptions options;
        options.spirv = false;  // glslang's own limits are not ours to test
        CompileResult r = compileMaterial(m, options);
        compiled = r.output.has_value();
        diagnostics = r.diags.format();
      },
      size_t(builtWithSanitizer() ? 4 : 1) << 20);
  EXPECT_TRUE(compiled) << diagnostics;
}

}  // namespace
}  // namespace fenyx::reliability
