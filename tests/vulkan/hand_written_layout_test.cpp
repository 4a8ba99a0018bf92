// Layouts written by hand for SPIR-V of one's own (formats-v1 section 3: "the runtime fills its
// buffers from this file alone"): what the one reader (layout/read_json.h) accepts beyond what fenyx
// writes, what it refuses with one clear line naming where, and what the renderer's binding plan
// (vulkan/binding_plan.h) makes of a layout.
#include <gtest/gtest.h>
#include <vulkan/vulkan.h>

#include "test_support.h"
#include "vulkan/binding_plan.h"

namespace fenyx::vk {
namespace {

using test::Json;
using test::layoutError;

MaterialPlan plan(const Json& document) {
  MaterialPlan out;
  std::string error;
  EXPECT_TRUE(planMaterial(test::readLayout(document), &out, &error)) << error;
  return out;
}

TEST(HandWrittenLayout, InputsInAnyOrderAndColumnMajorMatrices) {
  const MaterialPlan p = plan(test::probeLayout());
  EXPECT_EQ(p.entryPoint(Stage::Vertex), "main");
  EXPECT_FALSE(p.listed(Stage::Geometry));
  ASSERT_EQ(p.vertexInputs.size(), 3u);
  EXPECT_EQ(p.vertexInputs[0].name, "uv");
  EXPECT_EQ(p.vertexInputs[0].location, 0u);
  EXPECT_EQ(p.vertexInputs[0].offset, 24u);
  EXPECT_EQ(p.vertexInputs[1].offset, 12u);
  EXPECT_EQ(p.vertexInputs[2].offset, 0u);
  ASSERT_EQ(p.uniformBlocks.size(), 1u);
  EXPECT_EQ(p.uniformBlocks[0].stages, uint32_t(VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT));
  EXPECT_TRUE(p.uniformBlocks[0].members[1].rowMajor);
  EXPECT_FALSE(p.uniformBlocks[0].members[2].rowMajor);
  EXPECT_EQ(p.uniformBlocks[0].members[3].arraySize, 3u);
  EXPECT_EQ(p.uniformBlocks[0].members[3].pointer, "/uniform_blocks/0/members/3");
  const MaterialPlan textured = plan(test::texturedLayout());
  ASSERT_EQ(textured.textures.size(), 1u);
  EXPECT_EQ(textured.textures[0].binding, 3u);
  EXPECT_EQ(textured.textures[0].samplerBinding, 4u);
}

TEST(HandWrittenLayout, EntryPointsOfTheirOwnAndNoFileNames) {
  Json document = test::quadLayout();
  document["stages"][0]["entry_point"] = "vsMain";
  document["stages"][1]["entry_point"] = "psMain";
  const MaterialPlan p = plan(document);
  EXPECT_EQ(p.entryPoint(Stage::Vertex), "vsMain");
  EXPECT_EQ(p.entryPoint(Stage::Fragment), "psMain");
}

TEST(HandWrittenLayout, TheSpecExampleReads) {
  Json document = Json::parse(R"({
    "fenyx_layout": 1, "material": "red_spot", "lights": {"mode": "dynamic", "max_lights": 8},
    "stages": [
      {"stage": "vertex", "entry_point": "main", "glsl": "red_spot.vert.glsl"},
      {"stage": "fragment", "entry_point": "main", "glsl": "red_spot.frag.glsl"}],
    "vertex_inputs": [
      {"name": "position", "location": 0, "type": "float3", "semantic": "POSITION"},
      {"name": "normal", "location": 1, "type": "float3", "semantic": "NORMAL"},
      {"name": "uv", "location": 2, "type": "float2", "semantic": "TEXCOORD0"}],
    "uniform_blocks": [
      {"name": "FenyxFrame", "set": 0, "binding": 0, "size": 224, "stages": ["vertex", "fragment"],
       "members": [
         {"name": "world", "symbol": "world", "type": "float4x4", "offset": 0, "size": 64, "matrix_layout": "row_major"},
         {"name": "eyePosition", "symbol": "eyePosition", "type": "float3", "offset": 192, "size": 12},
         {"name": "lightPosition", "symbol": "lightPosition", "type": "float4", "offset": 16, "size": 128,
          "array_size": 8, "array_stride": 16}]}],
    "textures": [{"name": "albedo", "symbol": "p_albedo", "set": 0, "binding": 3, "stages": ["fragment"]}],
    "samplers": [{"name": "albedo_sampler", "symbol": "p_albedo_sampler", "texture": "albedo", "set": 0,
                  "binding": 4, "stages": ["fragment"], "filter": "linear", "address_mode": "repeat"}]
  })");
  EXPECT_EQ(layoutError(document), "");
  document["stages"][1]["glsl"] = "blue.frag.glsl";
  EXPECT_EQ(layoutError(document), "layout /stages/1/glsl: expected \"red_spot.frag.glsl\"");
}

TEST(HandWrittenLayout, DocumentAndStages) {
  EXPECT_EQ(layoutError(Json::array()), "layout /: expected a JSON object");
  Json document = test::quadLayout();
  document["fenyx_layout"] = 2;
  EXPECT_EQ(layoutError(document), "layout /fenyx_layout: expected the integer 1");
  document = test::quadLayout();
  document["stages"].erase(1);
  EXPECT_EQ(layoutError(document), "layout /stages: expected the stages vertex, fragment");
  document = test::quadLayout();
  document["stages"][0]["entry_point"] = "";
  EXPECT_EQ(layoutError(document), "layout /stages/0/entry_point: expected a non-empty string");
}

TEST(HandWrittenLayout, VertexInputs) {
  Json document = test::quadLayout();
  document["vertex_inputs"][1]["name"] = "bitangent";
  EXPECT_EQ(layoutError(document),
            "layout /vertex_inputs/1/name: unknown vertex input 'bitangent' (the mesh provides position, "
            "normal, uv, tangent, color and uv1)");
  document = test::quadLayout();
  document["vertex_inputs"][1]["name"] = "tangent";
  EXPECT_EQ(layoutError(document),
            "layout /vertex_inputs/1/type: vertex input 'tangent' must be float4, got float3");
  document = test::quadLayout();
  document["vertex_inputs"][0]["type"] = "float3";
  EXPECT_EQ(layoutError(document),
            "layout /vertex_inputs/0/type: vertex input 'uv' must be float2, got float3");
  document = test::quadLayout();
  document["vertex_inputs"][1]["location"] = 0;
  EXPECT_EQ(layoutError(document), "layout /vertex_inputs/1/location: location 0 is used twice");
  document = test::quadLayout();
  document["vertex_inputs"][1]["name"] = "uv";
  document["vertex_inputs"][1]["type"] = "float2";
  EXPECT_EQ(layoutError(document), "layout /vertex_inputs/1: vertex input 'uv' appears twice");
}

TEST(HandWrittenLayout, Members) {
  Json document = test::uniformColorLayout();
  document["uniform_blocks"][0]["members"][4]["type"] = "float5";
  EXPECT_EQ(
      layoutError(document),
      "layout /uniform_blocks/0/members/4/type: unsupported member type 'float5' (float, int, uint or bool "
      "scalars and 2-4 vectors, float3x3 or float4x4)");
  document = test::uniformColorLayout();
  document["uniform_blocks"][0]["members"][4]["offset"] = 52;
  EXPECT_EQ(layoutError(document),
            "layout /uniform_blocks/0/members/4: member 'color' ends at byte 68, past the end of block "
            "'Material' (64 bytes)");
  document = test::probeLayout();
  document["uniform_blocks"][0]["members"][4]["array_size"] = 6;  // 192 + 5*16 + 4 > 272
  document["uniform_blocks"][0]["members"][4].erase("size");
  EXPECT_EQ(layoutError(document),
            "layout /uniform_blocks/0/members/4: member 'weights' ends at byte 276, past the end of block "
            "'Probe' (272 bytes)");
  document = test::uniformColorLayout();
  document["uniform_blocks"][0]["members"][0]["offset"] = -4;
  EXPECT_EQ(layoutError(document),
            "layout /uniform_blocks/0/members/0/offset: expected a non-negative integer");
  document["uniform_blocks"][0]["members"][0]["offset"] = 4.5;
  EXPECT_EQ(layoutError(document),
            "layout /uniform_blocks/0/members/0/offset: expected a non-negative integer");
  document["uniform_blocks"][0]["members"][0]["offset"] = 2;
  EXPECT_EQ(layoutError(document),
            "layout /uniform_blocks/0/members/0/offset: offset is not a multiple of 4");
  document = test::probeLayout();
  document["uniform_blocks"][0]["members"][3]["array_stride"] = 12;
  EXPECT_EQ(
      layoutError(document),
      "layout /uniform_blocks/0/members/3/array_stride: array_stride must be a multiple of 4 and at least "
      "16");
  document = test::probeLayout();
  document["uniform_blocks"][0]["members"][3]["size"] = 40;
  EXPECT_EQ(layoutError(document),
            "layout /uniform_blocks/0/members/3/size: size 40 is smaller than the 48 bytes its type takes");
  document = test::probeLayout();
  document["uniform_blocks"][0]["members"][1]["matrix_layout"] = "diagonal";
  EXPECT_EQ(layoutError(document),
            "layout /uniform_blocks/0/members/1/matrix_layout: expected \"row_major\" or \"column_major\"");
  document = test::uniformColorLayout();
  document["uniform_blocks"][0]["size"] = 0;
  EXPECT_EQ(layoutError(document), "layout /uniform_blocks/0/size: a uniform block cannot be empty");
}

TEST(HandWrittenLayout, BindingsAndStages) {
  Json document = test::texturedLayout();
  document["samplers"][0]["binding"] = 3;
  EXPECT_EQ(layoutError(document), "layout /samplers/0/binding: binding 3 is already used by /textures/0");
  document = test::uniformColorLayout();
  document["uniform_blocks"][0]["stages"][0] = "pixel";
  EXPECT_EQ(layoutError(document),
            "layout /uniform_blocks/0/stages/0: expected one of \"vertex\", \"tessellation_control\", "
            "\"tessellation_evaluation\", \"geometry\", \"fragment\"");
  document = test::uniformColorLayout();
  document["uniform_blocks"][0]["stages"][0] = "compute";
  EXPECT_EQ(layoutError(document),
            "layout /uniform_blocks/0/stages/0: expected one of \"vertex\", \"tessellation_control\", "
            "\"tessellation_evaluation\", \"geometry\", \"fragment\"");
}

TEST(HandWrittenLayout, UnboundEntriesMayShareBindingsAndSets) {
  Json document = test::uniformColorLayout();
  document["uniform_blocks"].push_back(
      Json::parse(R"({"name": "Spare", "set": 1, "binding": 1, "size": 16, "stages": [], "members": []})"));
  EXPECT_EQ(layoutError(document), "");
  EXPECT_EQ(plan(document).uniformBlocks[1].stages, 0u);
}

TEST(HandWrittenLayout, Samplers) {
  // The sampler state of docs/formats.md ("Texture sampling") reaches the plan; other values do not.
  Json document = test::texturedLayout();
  document["samplers"][0]["filter"] = "nearest";
  document["samplers"][0]["address_mode"] = Json::array({"clamp", "mirror"});
  document["samplers"][0]["mipmaps"] = true;
  document["textures"][0]["color_space"] = "srgb";
  EXPECT_EQ(layoutError(document), "");
  const TextureSampling s = plan(document).textures[0].sampling;
  EXPECT_EQ(s.filter, TextureFilter::Nearest);
  EXPECT_EQ(s.wrapU, TextureWrap::Clamp);
  EXPECT_EQ(s.wrapV, TextureWrap::Mirror);
  EXPECT_TRUE(s.mipmaps);
  EXPECT_EQ(s.colorSpace, ColorSpace::Srgb);
  document = test::texturedLayout();
  document["samplers"][0]["filter"] = "cubic";
  EXPECT_EQ(layoutError(document),
            "layout /samplers/0/filter: unsupported filter 'cubic' (linear or nearest)");
  document = test::texturedLayout();
  document["samplers"][0]["address_mode"] = "border";
  EXPECT_EQ(layoutError(document),
            "layout /samplers/0/address_mode: expected an address mode (repeat, clamp or mirror)");
  document = test::texturedLayout();
  document["samplers"][0]["texture"] = "normalMap";
  EXPECT_EQ(layoutError(document), "layout /samplers/0/texture: expected \"albedo\"");
  document = test::texturedLayout();
  document["samplers"] = Json::array();
  EXPECT_EQ(layoutError(document), "layout /samplers: expected one sampler for each texture");
}

TEST(BindingPlan, OnlyDescriptorSetZero) {
  Json document = test::uniformColorLayout();
  document["uniform_blocks"][0]["set"] = 1;
  MaterialPlan out;
  std::string error;
  EXPECT_FALSE(planMaterial(test::readLayout(document), &out, &error));
  EXPECT_EQ(error, "layout /uniform_blocks/0/set: only descriptor set 0 is supported, got 1");
}

TEST(BindingPlan, PostProcessResources) {
  PostProcessResources out;
  std::string error;
  ASSERT_TRUE(planPostProcessResources(test::readLayout(test::postProcessLayout()), &out, &error)) << error;
  EXPECT_EQ(out.computeEntry, "main");
  EXPECT_EQ(out.localSize[0], 8u);
  EXPECT_EQ(out.localSize[1], 8u);
  EXPECT_EQ(out.localSize[2], 1u);
  EXPECT_EQ(out.source.binding, 0u);
  EXPECT_EQ(out.source.stages, uint32_t(VK_SHADER_STAGE_COMPUTE_BIT));
  EXPECT_EQ(out.target.binding, 1u);
  ASSERT_EQ(out.uniformBlocks.size(), 1u);
  EXPECT_EQ(out.uniformBlocks[0].stages, uint32_t(VK_SHADER_STAGE_COMPUTE_BIT));
  EXPECT_EQ(out.uniformBlocks[0].binding, 2u);
  ASSERT_EQ(out.uniformBlocks[0].members.size(), 2u);
  EXPECT_EQ(out.uniformBlocks[0].members[1].offset, 16u);
  EXPECT_EQ(out.uniformBlocks[0].members[1].type, Type::Float4);
  Json document = test::postProcessLayout();
  document["textures"].push_back(Json::parse(R"({"name": "lut", "set": 0, "binding": 3, "stages": []})"));
  document["samplers"].push_back(
      Json::parse(R"({"name": "lut_sampler", "texture": "lut", "set": 0, "binding": 4, "stages": []})"));
  EXPECT_FALSE(planPostProcessResources(test::readLayout(document), &out, &error));
  EXPECT_EQ(
      error,
      "layout /textures: a post-process cannot bind textures (only its storage images and uniform blocks)");
}

TEST(PostProcessLayout, KindStagesAndStorageImages) {
  Json document = test::postProcessLayout();
  document["uniform_blocks"] = Json::array();
  EXPECT_EQ(layoutError(document), "");
  document = test::postProcessLayout();
  document["stages"][0]["stage"] = "fragment";
  EXPECT_EQ(layoutError(document), "layout /stages: expected the stages vertex, fragment");
  document = test::postProcessLayout();
  document["stages"].push_back(document["stages"][0]);
  EXPECT_EQ(layoutError(document), "layout /stages/1: a second compute stage");
  document = test::postProcessLayout();
  document["stages"][0].erase("local_size");
  EXPECT_EQ(layoutError(document), "layout /stages/0/local_size: missing required array");
  document = test::postProcessLayout();
  document["stages"][0]["local_size"][2] = -1;
  EXPECT_EQ(layoutError(document), "layout /stages/0/local_size/2: expected a positive integer");
  document = test::postProcessLayout();
  document["storage_images"].erase(1);
  EXPECT_EQ(layoutError(document), "layout /storage_images: no 'target' storage image");
  document = test::postProcessLayout();
  document["storage_images"][1]["name"] = "history";
  EXPECT_EQ(
      layoutError(document),
      "layout /storage_images/1/name: unknown storage image 'history' (a post-process reads 'source' and "
      "writes 'target')");
  document = test::postProcessLayout();
  document["storage_images"][1]["name"] = "source";
  EXPECT_EQ(layoutError(document), "layout /storage_images/1/name: storage image 'source' appears twice");
  document = test::postProcessLayout();
  document["storage_images"][1]["binding"] = 0;
  EXPECT_EQ(layoutError(document),
            "layout /storage_images/1/binding: binding 0 is already used by /storage_images/0");
}

}  // namespace
}  // namespace fenyx::vk
