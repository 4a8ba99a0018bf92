// A malformed layout document is one clear error naming where, never a crash.
#include "vulkan/layout.h"

#include <gtest/gtest.h>

#include "test_support.h"

namespace fenyx::vk {
namespace {

using test::Json;

std::string parseError(const Json& document) {
  MaterialLayout layout;
  std::string error;
  EXPECT_FALSE(parseLayout(document, &layout, &error));
  return error;
}

TEST(Layout, ParsesTheTestLayouts) {
  MaterialLayout layout;
  std::string error;
  ASSERT_TRUE(parseLayout(test::probeLayout(), &layout, &error)) << error;
  EXPECT_EQ(layout.vertexEntry, "main");
  ASSERT_EQ(layout.vertexInputs.size(), 3u);
  EXPECT_EQ(layout.vertexInputs[0].name, "uv");
  EXPECT_EQ(layout.vertexInputs[0].offset, 24u);
  EXPECT_EQ(layout.vertexInputs[1].offset, 12u);
  EXPECT_EQ(layout.vertexInputs[2].offset, 0u);
  ASSERT_EQ(layout.uniformBlocks.size(), 1u);
  EXPECT_EQ(layout.uniformBlocks[0].stages, uint32_t(kStageVertex | kStageFragment));
  EXPECT_TRUE(layout.uniformBlocks[0].members[1].rowMajor);
  EXPECT_FALSE(layout.uniformBlocks[0].members[2].rowMajor);
  EXPECT_EQ(layout.uniformBlocks[0].members[3].arraySize, 3u);
  ASSERT_TRUE(parseLayout(test::texturedLayout(), &layout, &error)) << error;
  EXPECT_EQ(layout.samplers.size(), 1u);
}

TEST(Layout, TheSpecExampleParses) {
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
  MaterialLayout layout;
  std::string error;
  EXPECT_TRUE(parseLayout(document, &layout, &error)) << error;
}

TEST(Layout, NotAnObject) {
  EXPECT_EQ(parseError(Json::array()), "layout /: expected a JSON object");
}

TEST(Layout, WrongVersion) {
  Json document = test::quadLayout();
  document["fenyx_layout"] = 2;
  EXPECT_EQ(parseError(document), "layout /fenyx_layout: expected the integer 1");
}

TEST(Layout, MissingFragmentStage) {
  Json document = test::quadLayout();
  document["stages"].erase(1);
  EXPECT_EQ(parseError(document), "layout /stages: no fragment stage");
}

TEST(Layout, UnknownVertexInputName) {
  Json document = test::quadLayout();
  document["vertex_inputs"][1]["name"] = "tangent";
  std::string error = parseError(document);
  EXPECT_EQ(error.rfind("layout /vertex_inputs/1/name: unknown vertex input 'tangent'", 0), 0u) << error;
}

TEST(Layout, VertexInputOfTheWrongType) {
  Json document = test::quadLayout();
  document["vertex_inputs"][0]["type"] = "float3";
  EXPECT_EQ(parseError(document),
            "layout /vertex_inputs/0/type: vertex input 'uv' must be float2, got float3");
}

TEST(Layout, UnsupportedMemberType) {
  Json document = test::uniformColorLayout();
  document["uniform_blocks"][0]["members"][4]["type"] = "float5";
  std::string error = parseError(document);
  EXPECT_EQ(error.rfind("layout /uniform_blocks/0/members/4/type: unsupported member type 'float5'", 0), 0u)
      << error;
}

TEST(Layout, MemberPastTheEndOfTheBlock) {
  Json document = test::uniformColorLayout();
  document["uniform_blocks"][0]["members"][4]["offset"] = 52;
  EXPECT_EQ(parseError(document),
            "layout /uniform_blocks/0/members/4: member 'color' ends at byte 68, past the end of block "
            "'Material' (64 "
            "bytes)");
}

TEST(Layout, ArrayPastTheEndOfTheBlock) {
  Json document = test::probeLayout();
  document["uniform_blocks"][0]["members"][4]["array_size"] = 6;  // 192 + 5*16 + 4 > 272
  document["uniform_blocks"][0]["members"][4].erase("size");
  std::string error = parseError(document);
  EXPECT_NE(error.find("/uniform_blocks/0/members/4: member 'weights' ends at byte 276"), std::string::npos)
      << error;
}

TEST(Layout, NegativeOrFractionalOffset) {
  Json document = test::uniformColorLayout();
  document["uniform_blocks"][0]["members"][0]["offset"] = -4;
  EXPECT_EQ(parseError(document),
            "layout /uniform_blocks/0/members/0/offset: expected a non-negative integer");
  document["uniform_blocks"][0]["members"][0]["offset"] = 4.5;
  EXPECT_EQ(parseError(document),
            "layout /uniform_blocks/0/members/0/offset: expected a non-negative integer");
}

TEST(Layout, StrideSmallerThanTheElement) {
  Json document = test::probeLayout();
  document["uniform_blocks"][0]["members"][3]["array_stride"] = 12;
  std::string error = parseError(document);
  EXPECT_EQ(error.rfind("layout /uniform_blocks/0/members/3/array_stride:", 0), 0u) << error;
}

TEST(Layout, DuplicateBinding) {
  Json document = test::texturedLayout();
  document["samplers"][0]["binding"] = 3;
  EXPECT_EQ(parseError(document), "layout /samplers/0/binding: binding 3 is already used by /textures/0");
}

TEST(Layout, UnboundEntriesMayShareBindingsAndSets) {
  Json document = test::texturedLayout();
  document["samplers"][0]["binding"] = 3;
  document["samplers"][0]["set"] = 1;
  document["samplers"][0]["stages"] = Json::array();
  MaterialLayout layout;
  std::string error;
  EXPECT_TRUE(parseLayout(document, &layout, &error)) << error;
}

TEST(Layout, OnlySetZero) {
  Json document = test::uniformColorLayout();
  document["uniform_blocks"][0]["set"] = 1;
  EXPECT_EQ(parseError(document), "layout /uniform_blocks/0/set: only descriptor set 0 is supported, got 1");
}

TEST(Layout, UnknownStageName) {
  Json document = test::uniformColorLayout();
  document["uniform_blocks"][0]["stages"][0] = "pixel";
  EXPECT_EQ(parseError(document),
            "layout /uniform_blocks/0/stages/0: expected \"vertex\", \"tessellation_control\", "
            "\"tessellation_evaluation\" or \"fragment\"");
}

TEST(Layout, UnsupportedSamplerFilter) {
  Json document = test::texturedLayout();
  document["samplers"][0]["filter"] = "nearest";
  EXPECT_EQ(parseError(document), "layout /samplers/0/filter: unsupported filter 'nearest' (linear)");
}

TEST(Layout, SamplerForAnUnknownTexture) {
  Json document = test::texturedLayout();
  document["samplers"][0]["texture"] = "normalMap";
  EXPECT_EQ(parseError(document), "layout /samplers/0/texture: no texture named 'normalMap'");
}

std::string postError(const Json& document) {
  PostProcessLayout layout;
  std::string error;
  EXPECT_FALSE(parsePostProcessLayout(document, &layout, &error));
  return error;
}

TEST(PostProcessLayout, ParsesTheCompilersExample) {
  PostProcessLayout layout;
  std::string error;
  ASSERT_TRUE(parsePostProcessLayout(test::postProcessLayout(), &layout, &error)) << error;
  EXPECT_EQ(layout.computeEntry, "main");
  EXPECT_EQ(layout.localSize[0], 8u);
  EXPECT_EQ(layout.localSize[1], 8u);
  EXPECT_EQ(layout.localSize[2], 1u);
  EXPECT_EQ(layout.source.binding, 0u);
  EXPECT_EQ(layout.source.stages, uint32_t(kStageCompute));
  EXPECT_EQ(layout.target.binding, 1u);
  ASSERT_EQ(layout.uniformBlocks.size(), 1u);
  EXPECT_EQ(layout.uniformBlocks[0].stages, uint32_t(kStageCompute));
  EXPECT_EQ(layout.uniformBlocks[0].binding, 2u);
  ASSERT_EQ(layout.uniformBlocks[0].members.size(), 2u);
  EXPECT_EQ(layout.uniformBlocks[0].members[1].offset, 16u);
  EXPECT_EQ(layout.uniformBlocks[0].members[1].type, MemberType::Float4);
}

TEST(PostProcessLayout, WithoutUniformBlocks) {
  Json document = test::postProcessLayout();
  document.erase("uniform_blocks");
  PostProcessLayout layout;
  std::string error;
  ASSERT_TRUE(parsePostProcessLayout(document, &layout, &error)) << error;
  EXPECT_TRUE(layout.uniformBlocks.empty());
}

TEST(PostProcessLayout, KindAndStages) {
  Json document = test::postProcessLayout();
  document.erase("kind");
  EXPECT_EQ(postError(document), "layout /kind: expected \"post_process\" (a post-process graph's layout)");
  document = test::postProcessLayout();
  document["stages"][0]["stage"] = "fragment";
  EXPECT_EQ(postError(document), "layout /stages/0/stage: expected \"compute\", got \"fragment\"");
  document = test::postProcessLayout();
  document["stages"].push_back(document["stages"][0]);
  EXPECT_EQ(postError(document), "layout /stages: a post-process has exactly one stage, compute");
  document = test::postProcessLayout();
  document["stages"][0].erase("local_size");
  EXPECT_EQ(postError(document), "layout /stages/0/local_size: expected an array of 3 positive integers");
  document = test::postProcessLayout();
  document["stages"][0]["local_size"][2] = -1;
  EXPECT_EQ(postError(document), "layout /stages/0/local_size/2: expected a positive integer");
}

TEST(PostProcessLayout, StorageImages) {
  Json document = test::postProcessLayout();
  document["storage_images"].erase(1);
  EXPECT_EQ(postError(document), "layout /storage_images: no 'target' storage image");
  document = test::postProcessLayout();
  document["storage_images"][0]["access"] = "write";
  EXPECT_EQ(postError(document),
            "layout /storage_images/0/access: storage image 'source' must be \"read\", got \"write\"");
  document = test::postProcessLayout();
  document["storage_images"][1]["name"] = "history";
  EXPECT_EQ(postError(document),
            "layout /storage_images/1/name: unknown storage image 'history' (a post-process reads 'source' "
            "and writes 'target')");
  document = test::postProcessLayout();
  document["storage_images"][1]["name"] = "source";
  EXPECT_EQ(postError(document), "layout /storage_images/1/name: storage image 'source' appears twice");
  document = test::postProcessLayout();
  document["storage_images"][1]["stages"] = Json::array();
  EXPECT_EQ(postError(document),
            "layout /storage_images: the 'target' storage image is used by no stage; it is the result");
  document = test::postProcessLayout();
  document["storage_images"][1]["binding"] = 0;
  EXPECT_EQ(postError(document),
            "layout /storage_images/1/binding: binding 0 is already used by /storage_images/0");
}

TEST(PostProcessLayout, NoTexturesOrSamplers) {
  Json document = test::postProcessLayout();
  document["textures"].push_back(Json::parse(R"({"name": "lut", "set": 0, "binding": 3, "stages": []})"));
  EXPECT_EQ(postError(document),
            "layout /textures: a post-process cannot bind textures (only its storage images and uniform "
            "blocks)");
}

TEST(PostProcessLayout, MaterialLayoutsStayVertexAndFragment) {
  Json document = test::uniformColorLayout();
  document["uniform_blocks"][0]["stages"][0] = "compute";
  EXPECT_EQ(parseError(document),
            "layout /uniform_blocks/0/stages/0: expected \"vertex\", \"tessellation_control\", "
            "\"tessellation_evaluation\" or \"fragment\"");
  EXPECT_EQ(parseError(test::postProcessLayout()),
            "layout /kind: a post-process layout, not a material's (it belongs in DrawRequest::post)");
}

}  // namespace
}  // namespace fenyx::vk
