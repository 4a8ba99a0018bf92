// The one layout reader (layout/read_json.h): every layout the compiler writes reads back to a
// model that writes the same bytes, and a malformed document is one error at its JSON pointer.
#include <gtest/gtest.h>

#include <functional>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "driver/variants.h"
#include "layout/read_json.h"
#include "test_support.h"

namespace fenyx::test {
namespace {

using nlohmann::ordered_json;

CompiledMaterial compiled(const fs::path& graph, const LightConfig& lights = dynamicLights()) {
  CompileOptions options;
  options.lights = lights;
  options.spirv = false;
  CompileResult r = compileFile(graph.string(), options);
  if (!r.output) throw std::runtime_error(graph.string() + ": " + r.diags.format());
  return std::move(*r.output);
}

void expectRoundTrip(const CompiledMaterial& m) {
  const LayoutReadResult read = readLayoutJson(m.layoutJson);
  ASSERT_TRUE(read.layout) << read.error;
  EXPECT_EQ(read.error, "");
  EXPECT_EQ(read.fileBase, m.name);
  EXPECT_EQ(layoutJson(*read.layout, read.fileBase), m.layoutJson);
  EXPECT_EQ(read.layout->stages(), m.layout.stages());
  ASSERT_EQ(read.layout->textures.size(), m.layout.textures.size());
  for (size_t i = 0; i < m.layout.textures.size(); ++i)
    EXPECT_EQ(read.layout->textures[i].samplerSymbol, m.layout.textures[i].samplerSymbol);
}

TEST(LayoutRead, EveryExampleReadsBackToTheSameBytes) {
  for (const fs::path& g : exampleMaterials()) {
    SCOPED_TRACE(g.string());
    expectRoundTrip(compiled(g));
  }
  for (const fs::path& g : examplePostProcesses()) {
    SCOPED_TRACE(g.string());
    expectRoundTrip(compiled(g));
  }
  for (const fs::path& scene : exampleScenes()) {
    SCOPED_TRACE(scene.string());
    const SceneLights s = readSceneLights(scene);
    expectRoundTrip(compiled(s.material, staticLights(s.types)));
  }
}

// What fenyx does not write but a layout written by hand may say survives the model: entry points
// of its own, column-major matrices, vertex inputs in another order.
TEST(LayoutRead, WhatAHandWrittenLayoutSaysIsWrittenBack) {
  ordered_json doc = ordered_json::parse(compiled(graphsDir() / "seed_phong.json").layoutJson);
  doc["stages"][1]["entry_point"] = "psMain";
  doc["uniform_blocks"][0]["members"][0]["matrix_layout"] = "column_major";
  std::swap(doc["vertex_inputs"][0], doc["vertex_inputs"][2]);
  doc["vertex_inputs"][0]["location"] = 5;
  const LayoutReadResult read = readLayoutJson(doc.dump());
  ASSERT_TRUE(read.layout) << read.error;
  EXPECT_EQ(read.layout->entryPoint(Stage::Fragment), "psMain");
  EXPECT_FALSE(read.layout->blocks[0].members[0].rowMajor);
  EXPECT_TRUE(read.layout->blocks[0].members[1].rowMajor);
  ASSERT_EQ(read.layout->vertexInputs.size(), 3u);
  EXPECT_EQ(read.layout->vertexInputs[0].name, "uv");
  EXPECT_EQ(read.layout->vertexInputs[0].location, 5u);
  EXPECT_EQ(ordered_json::parse(layoutJson(*read.layout, read.fileBase)), doc);
}

// A variant's layout (docs/formats.md, "Static switches and variants") names its variant and the
// files it shares with an earlier variant: each one reads back to the model that wrote it, with its
// own stem as fileBase, so that an engine reading NAME.variants.json's layouts (fenyx-embed, the
// runtime) can load every variant.
TEST(LayoutRead, EveryVariantsLayoutReadsBackWithItsSharedFiles) {
  CompileOptions options;
  options.spirv = false;
  options.paths.allowedDirs = {graphsDir().string()};
  VariantsResult r =
      compileVariants((graphsDir() / "variants" / "brick_variants.json").string(), options, {});
  ASSERT_EQ(r.outputs.size(), 6u) << r.diags.format();
  variantFiles(r.outputs);  // rewrites the layouts of the variants that share files
  size_t sharing = 0;
  for (const CompiledMaterial& m : r.outputs) {
    SCOPED_TRACE(m.layout.variantKey);
    const LayoutReadResult read = readLayoutJson(m.layoutJson);
    ASSERT_TRUE(read.layout) << read.error;
    EXPECT_EQ(read.fileBase, m.fileStem);
    EXPECT_EQ(read.layout->variantKey, m.layout.variantKey);
    EXPECT_EQ(read.layout->sharedFiles, m.layout.sharedFiles);
    EXPECT_EQ(layoutJson(*read.layout, read.fileBase), m.layoutJson);
    sharing += !m.layout.sharedFiles.empty();
  }
  EXPECT_GE(sharing, 4u);  // every variant but the first of each use_normal_map shares its vertex stage
  // A key that disagrees with the values, and a file of another material, are one error each.
  ordered_json doc = ordered_json::parse(r.outputs[1].layoutJson);
  doc["variant"] = "use_normal_map=true,quality=medium";
  EXPECT_EQ(readLayoutJson(doc.dump()).error,
            "layout /variant: expected \"use_normal_map=false,quality=medium\", the key of \"static\"");
  doc = ordered_json::parse(r.outputs[1].layoutJson);
  doc["stages"][0]["spirv_glsl"] = "other.glsl.vert.spv";
  EXPECT_EQ(readLayoutJson(doc.dump()).error,
            "layout /stages/0/spirv_glsl: expected "
            "\"brick_variants.use_normal_map-false.quality-medium.glsl.vert.spv\" "
            "or another variant's brick_variants.*.glsl.vert.spv");
}

// A compiled layout with one change, and the one error it must give.
struct Broken {
  const char* graph;
  std::function<void(ordered_json&)> edit;
  const char* error;
};

std::string readError(const fs::path& graph, const std::function<void(ordered_json&)>& edit) {
  ordered_json doc = ordered_json::parse(compiled(graph).layoutJson);
  edit(doc);
  const LayoutReadResult read = readLayoutJson(doc.dump());
  EXPECT_FALSE(read.layout);
  EXPECT_EQ(read.fileBase, "");
  return read.error;
}

TEST(LayoutRead, AMalformedDocumentIsOneErrorAtItsPointer) {
  const Broken cases[] = {
      {"seed_phong", [](ordered_json& j) { j = ordered_json::array(); }, "layout /: expected a JSON object"},
      {"seed_phong", [](ordered_json& j) { j["fenyx_layout"] = 2; },
       "layout /fenyx_layout: expected the integer 1"},
      {"seed_phong", [](ordered_json& j) { j.erase("material"); },
       "layout /material: missing required string"},
      {"seed_phong", [](ordered_json& j) { j["kind"] = "shader"; },
       "layout /kind: expected \"material\" or \"post_process\""},
      {"seed_phong", [](ordered_json& j) { j["stages"] = 1; }, "layout /stages: expected an array"},
      {"seed_phong", [](ordered_json& j) { j["stages"][0]["stage"] = "pixel"; },
       "layout /stages/0/stage: unknown stage \"pixel\""},
      {"seed_phong", [](ordered_json& j) { j["stages"][1] = j["stages"][0]; },
       "layout /stages/1: a second vertex stage"},
      {"seed_phong", [](ordered_json& j) { j["stages"].erase(1); },
       "layout /stages: expected the stages vertex, fragment"},
      {"seed_phong", [](ordered_json& j) { j["stages"][0]["entry_point"] = ""; },
       "layout /stages/0/entry_point: expected a non-empty string"},
      {"seed_phong", [](ordered_json& j) { j["stages"][1]["hlsl"] = "other.ps.hlsl"; },
       "layout /stages/1/hlsl: expected \"seed_phong.ps.hlsl\""},
      {"seed_phong", [](ordered_json& j) { j["lights"]["mode"] = "baked"; },
       "layout /lights/mode: expected \"dynamic\" or \"static\""},
      {"seed_phong", [](ordered_json& j) { j["lights"]["max_lights"] = -1; },
       "layout /lights/max_lights: expected a non-negative integer"},
      {"seed_phong", [](ordered_json& j) { j["vertex_inputs"][2]["type"] = "float3"; },
       "layout /vertex_inputs/2/type: vertex input 'uv' must be float2, got float3"},
      {"seed_phong", [](ordered_json& j) { j["varyings"][0]["location"] = 8; },
       "layout /varyings/0/location: no varying has location 8"},
      {"seed_phong", [](ordered_json& j) { j["uniform_blocks"][1] = j["uniform_blocks"][0]; },
       "layout /uniform_blocks/1/name: uniform block 'FenyxFrame' appears twice"},
      {"seed_phong", [](ordered_json& j) { j["uniform_blocks"][0]["hlsl_register"] = "t0"; },
       "layout /uniform_blocks/0/hlsl_register: expected b<N>"},
      {"seed_phong", [](ordered_json& j) { j["uniform_blocks"][0]["stages"][0] = "pixel"; },
       "layout /uniform_blocks/0/stages/0: expected one of \"vertex\", \"tessellation_control\", "
       "\"tessellation_evaluation\", \"geometry\", \"fragment\""},
      {"seed_phong", [](ordered_json& j) { j["uniform_blocks"][0]["members"][0]["type"] = "double"; },
       "layout /uniform_blocks/0/members/0/type: unsupported member type 'double' (float, int, uint or bool "
       "scalars and 2-4 vectors, float3x3 or float4x4)"},
      {"seed_phong",
       [](ordered_json& j) { j["uniform_blocks"][0]["members"][0]["matrix_layout"] = "transposed"; },
       "layout /uniform_blocks/0/members/0/matrix_layout: expected \"row_major\" or \"column_major\""},
      {"seed_phong", [](ordered_json& j) { j["uniform_blocks"][0]["size"] = 16; },
       "layout /uniform_blocks/0/members/0: member 'world' ends at byte 64, past the end of block "
       "'FenyxFrame' (16 bytes)"},
      {"seed_phong", [](ordered_json& j) { j["uniform_blocks"][0]["members"][1]["name"] = "world"; },
       "layout /uniform_blocks/0/members/1/name: member 'world' appears twice"},
      {"textured", [](ordered_json& j) { j["samplers"][0]["texture"] = "other"; },
       "layout /samplers/0/texture: expected \"albedoMap\""},
      {"textured", [](ordered_json& j) { j["samplers"][0]["filter"] = "cubic"; },
       "layout /samplers/0/filter: unsupported filter 'cubic' (linear or nearest)"},
      {"textured", [](ordered_json& j) { j["samplers"] = ordered_json::array(); },
       "layout /samplers: expected one sampler for each texture"},
      {"textured", [](ordered_json& j) { j["textures"][0]["stages"] = ordered_json::array({"vertex"}); },
       "layout /textures/0/stages/0: expected one of \"tessellation_evaluation\", \"fragment\""},
  };
  for (const Broken& c : cases) {
    SCOPED_TRACE(c.error);
    EXPECT_EQ(readError(graphsDir() / (std::string(c.graph) + ".json"), c.edit), c.error);
  }
}

// Read with the one JSON parser (base/json.h): what it refuses in a graph it refuses here.
TEST(LayoutRead, NotJsonIsOneError) {
  const LayoutReadResult read = readLayoutJson("{");
  EXPECT_FALSE(read.layout);
  EXPECT_EQ(read.error.rfind("layout /: invalid JSON at line 1, column 2", 0), 0u) << read.error;
  const LayoutReadResult twice = readLayoutJson(R"({"fenyx_layout": 1, "fenyx_layout": 1})");
  EXPECT_FALSE(twice.layout);
  EXPECT_EQ(twice.error.rfind("layout /fenyx_layout: ", 0), 0u) << twice.error;
  EXPECT_NE(twice.error.find("duplicate"), std::string::npos) << twice.error;
}

}  // namespace
}  // namespace fenyx::test
