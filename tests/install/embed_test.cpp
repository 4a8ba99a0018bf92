// fenyx_add_materials(... EMBED) inside fenyx's own build: the generated structs, SPIR-V arrays and
// layout text against what the library API compiles from the same graphs. (The static_asserts in
// the generated headers already checked every member offset when this file compiled.)
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string_view>
#include <type_traits>
#include <vector>

#include "fenyx/compiler.h"
#include "leaf.h"
#include "matrices.h"
#include "procedural.h"
#include "seed_phong.h"
#include "shiny_seed.h"
#include "static_toon/toon.h"
#include "textured.h"
#include "toon.h"
#include "variants/brick_variants.h"

namespace api = fenyx::api;
namespace m = fenyx_test_materials;

namespace {

std::string graphPath(const std::string& name) {
  return std::string(FENYX_SOURCE_DIR) + "/graphs/" + name;
}

void expectMatches(const fenyx::embed::Material& embedded, const std::string& graph,
                   const api::CompileOptions& options) {
  SCOPED_TRACE(graph);
  api::CompileResult r = api::compileFile(graphPath(graph), options);
  ASSERT_TRUE(r.ok()) << r.formattedDiagnostics();
  const api::CompiledMaterial& c = *r.material;
  EXPECT_EQ(embedded.name, c.name);
  EXPECT_EQ(std::string(embedded.layoutJson), c.layoutJson);
  auto words = [](const fenyx::embed::Spirv& s) {
    return std::vector<uint32_t>(s.words, s.words + s.wordCount);
  };
  EXPECT_EQ(words(embedded.glslVertex), c.glsl.vertex.spirv);
  EXPECT_EQ(words(embedded.glslFragment), c.glsl.fragment.spirv);
  EXPECT_EQ(words(embedded.hlslVertex), c.hlsl.vertex.spirv);
  EXPECT_EQ(words(embedded.hlslFragment), c.hlsl.fragment.spirv);
  EXPECT_STREQ(embedded.glslFragment.entryPoint, c.layout.fragmentEntryPoint.c_str());
  ASSERT_EQ(embedded.blockCount, c.layout.uniformBlocks.size());
  for (size_t b = 0; b < embedded.blockCount; ++b) {
    const fenyx::embed::Block& eb = embedded.blocks[b];
    const api::UniformBlock* lb = c.layout.block(eb.name);
    ASSERT_TRUE(lb) << eb.name;
    EXPECT_EQ(eb.size, lb->size);
    EXPECT_EQ(eb.binding, lb->binding);
    ASSERT_EQ(eb.memberCount, lb->members.size());
    for (size_t i = 0; i < eb.memberCount; ++i) {
      EXPECT_EQ(eb.members[i].name, lb->members[i].name);
      EXPECT_EQ(eb.members[i].offset, lb->members[i].offset);
      EXPECT_EQ(eb.members[i].size, lb->members[i].size);
      EXPECT_EQ(eb.members[i].arraySize, lb->members[i].arraySize);
    }
  }
  ASSERT_EQ(embedded.textureCount, c.layout.textures.size());
  for (size_t t = 0; t < embedded.textureCount; ++t) {
    EXPECT_EQ(embedded.textures[t].name, c.layout.textures[t].name);
    EXPECT_EQ(embedded.textures[t].binding, c.layout.textures[t].binding);
    EXPECT_EQ(embedded.textures[t].samplerBinding, c.layout.textures[t].samplerBinding);
  }
}

}  // namespace

TEST(Embed, GeneratedCodeMatchesTheCompiler) {
  expectMatches(m::seed_phong::material, "seed_phong.json", {});
  expectMatches(m::textured::material, "textured.json", {});
  expectMatches(m::toon::material, "toon.json", {});
  expectMatches(m::procedural::material, "procedural.json", {});
  {
    api::CompileResult r =
        api::compileFile(std::string(FENYX_SOURCE_DIR) + "/tests/install/graphs/matrices.json", {});
    ASSERT_TRUE(r.ok()) << r.formattedDiagnostics();
    EXPECT_EQ(std::string(m::matrices::material.layoutJson), r.material->layoutJson);
  }
  api::CompileOptions toonScene;  // graphs/toon.scene.json: a directional and a point light
  toonScene.lights = api::LightOptions::Static({api::LightType::Directional, api::LightType::Point});
  expectMatches(fenyx_static::toon::material, "toon.json", toonScene);
}

// The render state an engine builds the pipeline from, as the API reports it: masked and
// double-sided for the leaf, the defaults (opaque, no culling, depth test and write) for the others.
TEST(Embed, RenderStateMatchesTheLayout) {
  api::CompileResult r = api::compileFile(graphPath("leaf.json"), {});
  ASSERT_TRUE(r.ok()) << r.formattedDiagnostics();
  const api::RenderState& expected = r.material->layout.renderState;
  EXPECT_EQ(expected.blend, "masked");
  const fenyx::embed::RenderState& leaf = m::leaf::renderState;
  EXPECT_EQ(leaf.blend, fenyx::embed::BlendMode::Masked);
  EXPECT_FLOAT_EQ(leaf.alphaCutoff, float(expected.alphaCutoff));
  EXPECT_EQ(leaf.doubleSided, expected.doubleSided);
  EXPECT_TRUE(leaf.doubleSided);
  EXPECT_EQ(leaf.cull, fenyx::embed::CullMode::None);
  EXPECT_TRUE(leaf.depthTest && leaf.depthWrite);
  EXPECT_FALSE(leaf.blendEnable);
  const fenyx::embed::RenderState& phong = m::seed_phong::renderState;
  EXPECT_EQ(phong.blend, fenyx::embed::BlendMode::Opaque);
  EXPECT_FALSE(phong.doubleSided);
  EXPECT_EQ(phong.srcColor, fenyx::embed::BlendFactor::One);
  EXPECT_EQ(phong.dstColor, fenyx::embed::BlendFactor::Zero);
}

TEST(Embed, StructsFillBuffersByAssignment) {
  m::seed_phong::FenyxMaterial mat;
  mat.diffuseColor = {0.5f, 0.25f, 0.125f, 1.0f};
  mat.specularPower = 16.0f;
  unsigned char buffer[sizeof mat];
  std::memcpy(buffer, &mat, sizeof mat);  // what an engine does with a mapped uniform buffer
  const fenyx::embed::Member* diffuse = nullptr;
  for (size_t i = 0; i < m::seed_phong::FenyxMaterial::kBlock.memberCount; ++i)
    if (std::strcmp(m::seed_phong::FenyxMaterial_members[i].name, "diffuseColor") == 0)
      diffuse = &m::seed_phong::FenyxMaterial_members[i];
  ASSERT_TRUE(diffuse);
  float read[4];
  std::memcpy(read, buffer + diffuse->offset, sizeof read);
  EXPECT_EQ(read[1], 0.25f);

  auto values = fenyx::embed::uniformValues(mat);
  EXPECT_EQ(values["FenyxMaterial.diffuseColor"], (std::vector<double>{0.5, 0.25, 0.125, 1.0}));
  EXPECT_EQ(values["FenyxMaterial.specularPower"], (std::vector<double>{16.0}));

  m::seed_phong::FenyxFrame frame;
  frame.world[3] = 2.0f;  // row 0, column 3: the x translation
  frame.eyePosition = {0, 0, 5};
  auto f = fenyx::embed::uniformValues(frame);
  EXPECT_EQ(f["FenyxFrame.world"][3], 2.0);
  EXPECT_EQ(f["FenyxFrame.eyePosition"], (std::vector<double>{0, 0, 5}));

  fenyx_static::toon::FenyxLights lights;  // static: arrays of exactly the scene's two lights
  static_assert(std::tuple_size_v<decltype(lights.lightDiffuse)> == 2);
  lights.lightCount = 2;
  lights.lightDiffuse[1] = {1, 0.5f, 0.25f, 1};
  auto l = fenyx::embed::uniformValues(lights);
  EXPECT_EQ(l["FenyxLights.lightCount"], (std::vector<double>{2}));
  EXPECT_EQ(l["FenyxLights.lightDiffuse"][5], 0.5);
}

TEST(Embed, TexturesAreDescribed) {
  EXPECT_STREQ(m::textured::textures::albedoMap.name, "albedoMap");
  EXPECT_NE(std::string(m::textured::textures::albedoMap.defaultPath).find("checker.png"), std::string::npos);
  EXPECT_EQ(m::textured::textures::albedoMap.defaultPath[0], '/');  // absolute
  EXPECT_EQ(m::textured::material.textureCount, 2u);
  EXPECT_EQ(m::seed_phong::material.textureCount, 0u);
}

// Matrix parameters (docs/formats.md, "Matrices and spaces"): row-major, each row 16 bytes, so a
// float3x3 is 12 floats (element 4 * row + column, the fourth of each row unused); uniformValues
// reads them back row by row, as the runtime's uniforms take them.
TEST(Embed, MatrixMembersAreRowsOf16Bytes) {
  using Material = m::matrices::FenyxMaterial;
  Material mat;
  static_assert(std::is_same_v<decltype(mat.rotation), std::array<float, 12>>);
  static_assert(std::is_same_v<decltype(mat.projection), std::array<float, 16>>);
  static_assert(sizeof(mat.rotation) == 48 && sizeof(Material) == 128);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) mat.rotation[size_t(4 * r + c)] = float(10 * r + c);
  mat.projection[7] = 2.0f;  // row 1, column 3
  auto values = fenyx::embed::uniformValues(mat);
  EXPECT_EQ(values["FenyxMaterial.rotation"], (std::vector<double>{0, 1, 2, 10, 11, 12, 20, 21, 22}));
  EXPECT_EQ(values["FenyxMaterial.projection"][7], 2.0);
  const fenyx::embed::Member& rotation = m::matrices::FenyxMaterial_members[0];
  EXPECT_EQ(rotation.type, fenyx::embed::Type::Float3x3);
  EXPECT_TRUE(rotation.rowMajor);
  EXPECT_EQ(rotation.size, 48u);
  EXPECT_EQ(fenyx::embed::componentCount(fenyx::embed::Type::Float3x3), 9u);
}

// A material instance in fenyx_add_materials (graphs/shiny_seed.json, an instance of seed_phong):
// its generated block bytes are the base's block struct filled with the instance's values and the
// base's defaults for the rest.
TEST(Embed, AnInstanceGivesItsMaterialBlockBytes) {
  static_assert(m::shiny_seed::hasMaterialBlock);
  EXPECT_STREQ(m::shiny_seed::base, "seed_phong");
  EXPECT_EQ(m::shiny_seed::materialBlockBinding, m::seed_phong::FenyxMaterial::kBinding);
  m::seed_phong::FenyxMaterial expected{};
  expected.ambientColor = {0.2f, 0.05f, 0.05f, 1.0f};  // seed_phong.json's defaults
  expected.diffuseColor = {0.1f, 0.7f, 0.2f, 1.0f};    // the instance's
  expected.specularColor = {1.0f, 1.0f, 1.0f, 1.0f};
  expected.specularPower = 96.0f;  // the instance's
  ASSERT_EQ(sizeof m::shiny_seed::materialBlock, sizeof expected);
  unsigned char bytes[sizeof expected];
  std::memcpy(bytes, &expected, sizeof expected);
  for (size_t i = 0; i < sizeof bytes; ++i)
    EXPECT_EQ(m::shiny_seed::materialBlock[i], bytes[i]) << "byte " << i;
}

namespace {

std::string fileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<uint32_t> wordsOf(const fenyx::embed::Spirv& s) {
  return std::vector<uint32_t>(s.words, s.words + s.wordCount);
}

}  // namespace

// A material with static parameters in fenyx_add_materials (graphs/variants/brick_variants.json,
// docs/formats.md "Static switches and variants"): one namespace per variant and a table in the
// graph's order (the product of the static parameters' values, the first slowest), each variant's
// SPIR-V what the API compiles for it, and a module two variants share embedded once.
TEST(Embed, AVariantMaterialHasEveryVariantAndATableToPickOne) {
  namespace v = fenyx_test_variants::brick_variants;
  const std::string graph = graphPath("variants/brick_variants.json");
  // The keys from the graph: each static parameter's values in document order.
  const nlohmann::ordered_json doc = nlohmann::ordered_json::parse(fileText(graph));
  std::vector<std::vector<std::pair<std::string, std::string>>> choices = {{}};
  std::string defaultKey;
  for (const auto& [id, node] : doc["nodes"].items()) {
    if (!node.value("static", false)) continue;
    const bool isBool = node["type"] == "bool";
    const std::vector<std::string> values =
        isBool ? std::vector<std::string>{"false", "true"} : node["values"].get<std::vector<std::string>>();
    const std::string def =
        isBool ? (node["default"].get<bool>() ? "true" : "false") : node["default"].get<std::string>();
    defaultKey += (defaultKey.empty() ? "" : ",") + id + "=" + def;
    std::vector<std::vector<std::pair<std::string, std::string>>> next;
    for (const auto& c : choices)
      for (const std::string& value : values) {
        next.push_back(c);
        next.back().emplace_back(id, value);
      }
    choices = next;
  }
  ASSERT_EQ(v::variantCount, choices.size());
  EXPECT_EQ(v::variantCount, 6u);
  EXPECT_EQ(std::string(v::defaultVariantKey), defaultKey);
  EXPECT_STREQ(v::parameters[0], "use_normal_map");

  api::CompileOptions options;
  options.allowedPaths = {std::string(FENYX_SOURCE_DIR) + "/graphs"};
  const nlohmann::json index =
      nlohmann::json::parse(fileText(FENYX_VARIANTS_DIR "/brick_variants.variants.json"));
  std::vector<std::vector<uint32_t>> vertexWords;
  for (size_t i = 0; i < choices.size(); ++i) {
    std::string key;
    for (const auto& [name, value] : choices[i]) key += (key.empty() ? "" : ",") + name + "=" + value;
    SCOPED_TRACE(key);
    EXPECT_EQ(std::string(v::variants[i].key), key);
    EXPECT_EQ(v::findVariant(key), v::variants[i].material);
    const fenyx::embed::Material& embedded = *v::variants[i].material;
    // The SPIR-V is what the API compiles for the variant; the layout is the one the index names.
    options.variant = choices[i];
    const api::CompileResult r = api::compileFile(graph, options);
    ASSERT_TRUE(r.ok()) << r.formattedDiagnostics();
    EXPECT_EQ(r.material->variantKey, key);
    EXPECT_EQ(wordsOf(embedded.glslVertex), r.material->glsl.vertex.spirv);
    EXPECT_EQ(wordsOf(embedded.glslFragment), r.material->glsl.fragment.spirv);
    EXPECT_EQ(wordsOf(embedded.hlslVertex), r.material->hlsl.vertex.spirv);
    EXPECT_EQ(wordsOf(embedded.hlslFragment), r.material->hlsl.fragment.spirv);
    EXPECT_EQ(std::string(embedded.layoutJson),
              fileText(FENYX_VARIANTS_DIR "/" + index["variants"][i]["layout"].get<std::string>()));
    EXPECT_EQ(embedded.textureCount, r.material->layout.textures.size());
    // Variants whose vertex modules are the same bytes share one array.
    for (size_t j = 0; j < i; ++j)
      EXPECT_EQ(vertexWords[j] == r.material->glsl.vertex.spirv,
                v::variants[j].material->glslVertex.words == embedded.glslVertex.words)
          << "against " << v::variants[j].key;
    vertexWords.push_back(r.material->glsl.vertex.spirv);
  }
  EXPECT_EQ(v::findVariant("use_normal_map=true"), nullptr);
  EXPECT_EQ(v::findVariant("quality=high,use_normal_map=true"), nullptr);  // the order is the graph's
  // Each variant's constants are its own: the normal map exists where use_normal_map is true only.
  static_assert(std::string_view(v::use_normal_map_true_quality_low::textures::normalMap.name) ==
                "normalMap");
  EXPECT_EQ(v::use_normal_map_true_quality_low::material.textureCount, 1u);
  EXPECT_EQ(v::use_normal_map_false_quality_low::material.textureCount, 0u);
  EXPECT_STREQ(v::use_normal_map_false_quality_high::variantKey, "use_normal_map=false,quality=high");
}
