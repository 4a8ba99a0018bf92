// Texture sampling through the public API (include/fenyx/compiler.h): the sampler and colour space
// a graph declares reach MaterialLayout, layout.json, and parseLayout reads them back; a graph
// without them keeps formats-v1's defaults and a layout.json without the new members.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "fenyx/compiler.h"

namespace api = fenyx::api;

namespace {

const std::string kGraph = std::string(FENYX_SOURCE_DIR) + "/tests/install/graphs/sampled.json";

void expectSampled(const api::MaterialLayout& layout) {
  const api::TextureBinding* albedo = layout.texture("albedo");
  const api::TextureBinding* mask = layout.texture("mask");
  ASSERT_TRUE(albedo && mask);
  EXPECT_EQ(albedo->filter, api::TextureFilter::Linear);
  EXPECT_TRUE(albedo->mipmaps);
  EXPECT_EQ(albedo->wrapU, api::TextureWrap::Repeat);
  EXPECT_EQ(albedo->wrapV, api::TextureWrap::Repeat);
  EXPECT_EQ(albedo->colorSpace, api::ColorSpace::Srgb);
  EXPECT_EQ(mask->filter, api::TextureFilter::Nearest);
  EXPECT_FALSE(mask->mipmaps);
  EXPECT_EQ(mask->wrapU, api::TextureWrap::Clamp);
  EXPECT_EQ(mask->wrapV, api::TextureWrap::Mirror);
  EXPECT_EQ(mask->colorSpace, api::ColorSpace::Linear);
}

TEST(SamplerApi, TheGraphsSamplersReachTheLayout) {
  const api::CompileResult r = api::compileFile(kGraph);
  ASSERT_TRUE(r.ok()) << r.formattedDiagnostics();
  expectSampled(r.material->layout);

  const nlohmann::json j = nlohmann::json::parse(r.material->layoutJson);
  ASSERT_EQ(j["samplers"].size(), 2u);
  EXPECT_EQ(j["textures"][0]["color_space"], "srgb");
  EXPECT_FALSE(j["textures"][1].contains("color_space"));  // linear: formats-v1's default, left out
  EXPECT_EQ(j["samplers"][0]["filter"], "linear");
  EXPECT_EQ(j["samplers"][0]["address_mode"], "repeat");
  EXPECT_EQ(j["samplers"][0]["mipmaps"], true);
  EXPECT_EQ(j["samplers"][1]["filter"], "nearest");
  EXPECT_EQ(j["samplers"][1]["address_mode"], nlohmann::json::array({"clamp", "mirror"}));
  EXPECT_FALSE(j["samplers"][1].contains("mipmaps"));

  std::string error;
  const std::optional<api::MaterialLayout> back = api::parseLayout(r.material->layoutJson, &error);
  ASSERT_TRUE(back) << error;
  expectSampled(*back);
}

TEST(SamplerApi, AGraphWithoutSamplersKeepsTheDefaults) {
  const api::CompileResult r = api::compileFile(std::string(FENYX_SOURCE_DIR) + "/graphs/textured.json");
  ASSERT_TRUE(r.ok()) << r.formattedDiagnostics();
  for (const api::TextureBinding& t : r.material->layout.textures) {
    EXPECT_EQ(t.filter, api::TextureFilter::Linear) << t.name;
    EXPECT_FALSE(t.mipmaps) << t.name;
    EXPECT_EQ(t.wrapU, api::TextureWrap::Repeat) << t.name;
    EXPECT_EQ(t.wrapV, api::TextureWrap::Repeat) << t.name;
    EXPECT_EQ(t.colorSpace, api::ColorSpace::Linear) << t.name;
  }
  // The samplers' members are formats-v1's two, as before.
  const nlohmann::json j = nlohmann::json::parse(r.material->layoutJson);
  for (const auto& s : j["samplers"]) {
    EXPECT_EQ(s["filter"], "linear");
    EXPECT_EQ(s["address_mode"], "repeat");
    EXPECT_FALSE(s.contains("mipmaps"));
  }
  for (const auto& t : j["textures"]) EXPECT_FALSE(t.contains("color_space"));
}

TEST(SamplerApi, ParseLayoutRefusesAnUnknownSamplerValue) {
  const api::CompileResult r = api::compileFile(kGraph);
  ASSERT_TRUE(r.ok()) << r.formattedDiagnostics();
  nlohmann::json j = nlohmann::json::parse(r.material->layoutJson);
  j["samplers"][1]["address_mode"] = {"clamp", "border"};
  std::string error;
  EXPECT_FALSE(api::parseLayout(j.dump(), &error));
  EXPECT_NE(error.find("/samplers/1/address_mode/1"), std::string::npos) << error;
  j = nlohmann::json::parse(r.material->layoutJson);
  j["textures"][0]["color_space"] = "gamma";
  EXPECT_FALSE(api::parseLayout(j.dump(), &error));
  EXPECT_NE(error.find("/textures/0/color_space"), std::string::npos) << error;
}

}  // namespace
