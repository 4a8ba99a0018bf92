// Post-process graphs ("kind": "post_process"): one compute stage in each language, a layout with the
// two storage images and the parameters, and diagnostics for ops of the wrong kind of graph.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "fenyx/compiler.h"

namespace fenyx::test {
namespace {

using nlohmann::json;

std::string post(const std::string& nodes, const std::string& output = "c") {
  return R"({"fenyx": 1, "name": "p", "kind": "post_process", "nodes": {)" + nodes + R"(}, "output": ")" +
         output + R"("})";
}

std::string errorsOf(const std::string& graph) {
  const api::CompileResult r = api::compileString(graph, "g.json");
  EXPECT_EQ(r.status, api::Status::InputError);
  return r.formattedDiagnostics();
}

TEST(PostProcess, OneComputeStageAndItsLayout) {
  const api::CompileResult r =
      api::compileString(post(R"("exposure": { "op": "parameter", "type": "float", "default": 2 },
              "i": { "op": "image" },
              "c": { "op": "multiply", "inputs": { "a": "i", "b": "exposure" } })"));
  ASSERT_TRUE(r.ok()) << r.formattedDiagnostics();
  const api::CompiledMaterial& m = *r.material;
  for (const api::ShaderPair* pair : {&m.glsl, &m.hlsl}) {
    EXPECT_TRUE(pair->vertex.source.empty());
    EXPECT_TRUE(pair->fragment.source.empty());
    EXPECT_FALSE(pair->compute.spirv.empty());
  }
  EXPECT_EQ(m.glsl.compute.sourceFile, "p.comp.glsl");
  EXPECT_EQ(m.hlsl.compute.sourceFile, "p.cs.hlsl");
  EXPECT_EQ(m.glsl.compute.spirvFile, "p.glsl.comp.spv");
  EXPECT_EQ(m.files().size(), 5u);
  EXPECT_NE(m.glsl.compute.source.find("imageStore(targetImage, pixel, "), std::string::npos);
  EXPECT_NE(m.hlsl.compute.source.find("[numthreads(8, 8, 1)]"), std::string::npos);
  const json layout = json::parse(m.layoutJson);
  EXPECT_EQ(layout.at("kind"), "post_process");
  EXPECT_EQ(layout.at("stages").size(), 1u);
  EXPECT_EQ(layout.at("stages")[0].at("stage"), "compute");
  EXPECT_EQ(layout.at("stages")[0].at("local_size"), json({8, 8, 1}));
  EXPECT_EQ(layout.at("storage_images")[0].at("name"), "source");
  EXPECT_EQ(layout.at("storage_images")[0].at("access"), "read");
  EXPECT_EQ(layout.at("storage_images")[1].at("binding"), 1);
  EXPECT_EQ(layout.at("storage_images")[1].at("access"), "write");
  const api::UniformBlock* block = m.layout.block("FenyxMaterial");
  ASSERT_NE(block, nullptr);
  EXPECT_EQ(block->binding, 2u);
  EXPECT_TRUE(block->compute);
  EXPECT_FALSE(block->fragment);
  EXPECT_EQ(m.layout.computeEntryPoint, "main");
  EXPECT_EQ(m.layout.block("FenyxFrame"), nullptr);
}

TEST(PostProcess, SurfaceOpsAreErrorsInAPostProcessGraph) {
  EXPECT_EQ(errorsOf(post(R"("n": { "op": "world_normal" },
                              "l": { "op": "phong" },
                              "i": { "op": "image" },
                              "c": { "op": "combine", "inputs": { "x": "n", "w": 1 } })")),
            "g.json: /nodes/n: error: 'world_normal' reads a surface (its varyings or lights), which a "
            "post-process graph does not have\n"
            "g.json: /nodes/l: error: 'phong' reads a surface (its varyings or lights), which a post-process "
            "graph does not have\n");
}

TEST(PostProcess, ImageOpsAreErrorsInAMaterial) {
  EXPECT_EQ(
      errorsOf(R"({"fenyx": 1, "nodes": { "c": { "op": "image" } }, "output": "c"})"),
      "g.json: /nodes/c: error: 'image' works on the rendered image: only a post-process graph (\"kind\": "
      "\"post_process\") has one\n");
}

TEST(PostProcess, OutputIsAColourAndTexturesAreNotAvailable) {
  EXPECT_EQ(errorsOf(post(R"("t": { "op": "parameter", "type": "texture2d" },
                              "p": { "op": "pixel_coord" }, "s": { "op": "image_size" },
                              "uv": { "op": "divide", "inputs": { "a": "p", "b": "s" } },
                              "c": { "op": "sample", "inputs": { "texture": "t", "uv": "uv" } })")),
            "g.json: /nodes/t: error: a post-process graph cannot have texture parameters yet\n");
  EXPECT_EQ(errorsOf(post(R"("c": { "op": "unlit", "inputs": { "color": [1, 0, 0, 1] } })")),
            "g.json: /output: error: a post-process graph's output is a float4 colour, got surface from node "
            "'c'\n");
}

TEST(PostProcess, UnknownKind) {
  EXPECT_EQ(
      errorsOf(
          R"({"fenyx": 1, "kind": "compute", "nodes": { "c": { "op": "constant", "value": [1, 1, 1, 1] } }, "output": "c"})"),
      "g.json: /kind: error: unknown kind 'compute' (kinds: material, post_process)\n");
}

}  // namespace
}  // namespace fenyx::test
