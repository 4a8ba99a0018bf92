// Layout parity: spirv-cross --reflect on the four SPIR-V modules of every example (dynamic lights,
// and static for every scene) must show the same uniform blocks, images, samplers and interface
// locations for the GLSL and the HLSL module of a stage, and exactly what NAME.layout.json says
// (blocks, textures and samplers per their "stages"; the vertex stage reads a subset of
// "vertex_inputs"; the varyings are the vertex outputs and the fragment inputs).
// HLSL's row_major cbuffer matrices reflect as column-major after glslang's operand swap, so
// majorness is not compared; matrix stride and offset are.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <tuple>

#include "test_support.h"

namespace fenyx::test {
namespace {

using nlohmann::json;

std::string reflectedType(const std::string& layoutType) {
  if (layoutType == "float2") return "vec2";
  if (layoutType == "float3") return "vec3";
  if (layoutType == "float4") return "vec4";
  if (layoutType == "float4x4") return "mat4";
  if (layoutType == "float3x3") return "mat3";
  return layoutType;  // float, uint
}

// What one module declares, in a form the two languages can be compared in.
struct Reflection {
  json ubos = json::object();      // name -> {set, binding, block_size, members: [...]}
  json images = json::object();    // name -> {set, binding}
  json samplers = json::object();  // name -> {set, binding}
  json inputs = json::object();    // location -> type
  json outputs = json::object();   // location -> type
  json entryPoints = json::array();
  json raw;
};

Reflection reflect(const fs::path& spv) {
  const ProcessResult r = run({kSpirvCross, spv.string(), "--reflect"});
  if (r.exitCode != 0)
    throw std::runtime_error("spirv-cross --reflect failed on " + spv.string() + ":\n" + r.err);
  Reflection out;
  out.raw = json::parse(r.out);
  const json& j = out.raw;
  for (const json& ubo : j.value("ubos", json::array())) {
    json block = {
        {"set", ubo.at("set")}, {"binding", ubo.at("binding")}, {"block_size", ubo.at("block_size")}};
    json members = json::array();
    for (const json& m : j.at("types").at(ubo.at("type").get<std::string>()).at("members")) {
      json member = {{"name", m.at("name")}, {"type", m.at("type")}, {"offset", m.at("offset")}};
      if (m.contains("array")) {
        member["array"] = m.at("array");
        member["array_stride"] = m.at("array_stride");
      }
      if (m.contains("matrix_stride")) member["matrix_stride"] = m.at("matrix_stride");
      members.push_back(member);
    }
    block["members"] = members;
    out.ubos[ubo.at("name").get<std::string>()] = block;
  }
  for (const json& i : j.value("separate_images", json::array()))
    out.images[i.at("name").get<std::string>()] = {
        {"set", i.at("set")}, {"binding", i.at("binding")}, {"type", i.at("type")}};
  for (const json& s : j.value("separate_samplers", json::array()))
    out.samplers[s.at("name").get<std::string>()] = {{"set", s.at("set")}, {"binding", s.at("binding")}};
  for (const json& i : j.value("inputs", json::array()))
    out.inputs[std::to_string(i.at("location").get<int>())] = i.at("type");
  for (const json& o : j.value("outputs", json::array()))
    out.outputs[std::to_string(o.at("location").get<int>())] = o.at("type");
  out.entryPoints = j.at("entryPoints");
  // Kinds of resources the layout has no words for must not appear at all.
  for (const char* kind :
       {"ssbos", "textures", "images", "push_constants", "storage_images", "acceleration_structures"})
    if (j.contains(kind) && !j.at(kind).empty())
      throw std::runtime_error(spv.string() + " declares " + kind + ", which layout.json cannot describe");
  return out;
}

bool hasStage(const json& entry, const std::string& stage) {
  for (const json& s : entry.at("stages"))
    if (s == stage) return true;
  return false;
}

// One stage's reflection against layout.json.
void expectMatchesLayout(const Reflection& r, const json& layout, const std::string& stage,
                         const std::string& what) {
  SCOPED_TRACE(what);
  // Entry point.
  ASSERT_EQ(r.entryPoints.size(), 1u);
  for (const json& s : layout.at("stages"))
    if (s.at("stage") == stage) {
      EXPECT_EQ(r.entryPoints[0].at("name"), s.at("entry_point"));
    }
  EXPECT_EQ(r.entryPoints[0].at("mode"), stage == "vertex" ? "vert" : stage == "geometry" ? "geom" : "frag");
  // Uniform blocks: those the layout gives this stage, and no others.
  size_t declared = 0;
  for (const json& b : layout.at("uniform_blocks")) {
    const std::string name = b.at("name");
    if (!hasStage(b, stage)) {
      EXPECT_FALSE(r.ubos.contains(name)) << name << " is declared, but layout.json does not list " << stage;
      continue;
    }
    ++declared;
    ASSERT_TRUE(r.ubos.contains(name)) << name << " is missing, but layout.json lists " << stage;
    const json& got = r.ubos.at(name);
    EXPECT_EQ(got.at("set"), b.at("set")) << name;
    EXPECT_EQ(got.at("binding"), b.at("binding")) << name;
    const json& members = b.at("members");
    ASSERT_EQ(got.at("members").size(), members.size()) << name << ": " << got.dump();
    uint32_t end = 0;
    for (size_t i = 0; i < members.size(); ++i) {
      const json& want = members[i];
      const json& m = got.at("members")[i];
      const std::string symbol = want.at("symbol");
      EXPECT_EQ(m.at("name"), want.at("symbol")) << name << " member " << i;
      EXPECT_EQ(m.at("type"), reflectedType(want.at("type"))) << name << "." << symbol;
      EXPECT_EQ(m.at("offset"), want.at("offset")) << name << "." << symbol;
      if (want.contains("array_size")) {
        EXPECT_EQ(m.value("array", json::array()), json::array({want.at("array_size")}))
            << name << "." << symbol;
        EXPECT_EQ(m.value("array_stride", 0u), want.at("array_stride").get<uint32_t>())
            << name << "." << symbol;
        EXPECT_EQ(want.at("size").get<uint32_t>(),
                  want.at("array_size").get<uint32_t>() * want.at("array_stride").get<uint32_t>());
      } else {
        EXPECT_FALSE(m.contains("array")) << name << "." << symbol;
      }
      if (want.at("type") == "float4x4" || want.at("type") == "float3x3") {
        EXPECT_EQ(m.value("matrix_stride", 0u), 16u) << name << "." << symbol;
      }
      end = std::max(end, want.at("offset").get<uint32_t>() + want.at("size").get<uint32_t>());
    }
    // spirv-cross reports the declared size (the end of the last member); layout.json the size an
    // engine allocates, rounded up to 16 bytes (std140 and cbuffer packing).
    EXPECT_EQ(got.at("block_size").get<uint32_t>(), end) << name;
    EXPECT_EQ(b.at("size").get<uint32_t>(), (end + 15) / 16 * 16) << name;
  }
  EXPECT_EQ(r.ubos.size(), declared) << "blocks the layout does not list: " << r.ubos.dump();
  // Textures and samplers (name in the module = the layout's symbol).
  for (const auto& [kind, table] : {std::pair{"textures", &r.images}, std::pair{"samplers", &r.samplers}}) {
    size_t count = 0;
    for (const json& t : layout.at(kind)) {
      const std::string symbol = t.at("symbol");
      if (!hasStage(t, stage)) {
        EXPECT_FALSE(table->contains(symbol)) << kind << " " << symbol << " is declared in " << stage;
        continue;
      }
      ++count;
      ASSERT_TRUE(table->contains(symbol)) << kind << " " << symbol << " is missing in " << stage;
      EXPECT_EQ(table->at(symbol).at("set"), t.at("set")) << symbol;
      EXPECT_EQ(table->at(symbol).at("binding"), t.at("binding")) << symbol;
      if (std::string(kind) == "textures") {
        EXPECT_EQ(table->at(symbol).at("type"), "texture2D") << symbol;
      }
    }
    EXPECT_EQ(table->size(), count) << kind << " the layout does not list: " << table->dump();
  }
  // Interface. The runtime binds all three vertex inputs (docs/formats.md); the vertex stage reads
  // position and those the varyings need. The varyings are exactly the vertex stage's outputs and
  // the fragment stage's inputs.
  auto byLocation = [](const json& list) {
    json out = json::object();
    for (const json& v : list) out[std::to_string(v.at("location").get<int>())] = reflectedType(v.at("type"));
    return out;
  };
  const json varyings = byLocation(layout.at("varyings"));
  // With a geometry stage between them, the vertex stage writes geometry_inputs.
  const json vertexOutputs =
      layout.contains("geometry_inputs") ? byLocation(layout.at("geometry_inputs")) : varyings;
  if (stage == "vertex") {
    json bound = json::object();
    for (const json& v : layout.at("vertex_inputs"))
      bound[std::to_string(v.at("location").get<int>())] = reflectedType(v.at("type"));
    EXPECT_TRUE(r.inputs.contains("0")) << "position";
    for (const auto& [location, type] : r.inputs.items()) {
      EXPECT_TRUE(bound.contains(location))
          << "vertex input at location " << location << " is not in vertex_inputs";
      if (bound.contains(location)) {
        EXPECT_EQ(type, bound.at(location)) << location;
      }
    }
    EXPECT_EQ(r.inputs.contains("1"), vertexOutputs.contains("1"))
        << "normal is read when worldNormal is a varying";
    EXPECT_EQ(r.inputs.contains("2"), vertexOutputs.contains("2")) << "uv is read when uv is a varying";
    EXPECT_EQ(r.outputs, vertexOutputs);
  } else if (stage == "geometry") {
    EXPECT_EQ(r.inputs, vertexOutputs);
    EXPECT_EQ(r.outputs, varyings);
  } else {
    EXPECT_EQ(r.inputs, varyings);
    EXPECT_EQ(r.outputs, json({{"0", "vec4"}})) << "one float4 colour at location 0";
  }
  // No binding is used twice.
  std::set<std::pair<int, int>> bindings;
  auto claim = [&](const json& table) {
    for (const auto& [name, v] : table.items())
      EXPECT_TRUE(bindings.insert({v.at("set").get<int>(), v.at("binding").get<int>()}).second) << name;
  };
  claim(r.ubos);
  claim(r.images);
  claim(r.samplers);
}

}  // namespace

void checkLayoutParity(const fs::path& dir, const std::string& material) {
  const json layout = json::parse(readFile(dir / (material + ".layout.json")));
  EXPECT_EQ(layout.at("material"), material);
  const Reflection glslVert = reflect(dir / (material + ".glsl.vert.spv"));
  const Reflection hlslVert = reflect(dir / (material + ".hlsl.vert.spv"));
  const Reflection glslFrag = reflect(dir / (material + ".glsl.frag.spv"));
  const Reflection hlslFrag = reflect(dir / (material + ".hlsl.frag.spv"));
  // The two languages declare the same thing, stage by stage.
  for (const auto& [stage, g, h] :
       {std::tuple{"vertex", &glslVert, &hlslVert}, std::tuple{"fragment", &glslFrag, &hlslFrag}}) {
    SCOPED_TRACE(stage);
    EXPECT_EQ(g->ubos, h->ubos);
    EXPECT_EQ(g->images, h->images);
    EXPECT_EQ(g->samplers, h->samplers);
    EXPECT_EQ(g->inputs, h->inputs);
    EXPECT_EQ(g->outputs, h->outputs);
  }
  bool geometry = false;
  for (const json& s : layout.at("stages")) geometry |= s.at("stage") == "geometry";
  if (geometry) {
    const Reflection glslGeom = reflect(dir / (material + ".glsl.geom.spv"));
    const Reflection hlslGeom = reflect(dir / (material + ".hlsl.geom.spv"));
    EXPECT_EQ(glslGeom.inputs, hlslGeom.inputs);
    EXPECT_EQ(glslGeom.outputs, hlslGeom.outputs);
    EXPECT_EQ(glslGeom.ubos, hlslGeom.ubos);
    EXPECT_EQ(glslVert.outputs, glslGeom.inputs);
    EXPECT_EQ(glslGeom.outputs, glslFrag.inputs);
    EXPECT_EQ(hlslGeom.outputs, hlslFrag.inputs);
    expectMatchesLayout(glslGeom, layout, "geometry", "GLSL geometry");
    expectMatchesLayout(hlslGeom, layout, "geometry", "HLSL geometry");
  } else {
    EXPECT_EQ(glslVert.outputs, glslFrag.inputs);
    EXPECT_EQ(hlslVert.outputs, hlslFrag.inputs);
  }
  expectMatchesLayout(glslVert, layout, "vertex", "GLSL vertex");
  expectMatchesLayout(hlslVert, layout, "vertex", "HLSL vertex");
  expectMatchesLayout(glslFrag, layout, "fragment", "GLSL fragment");
  expectMatchesLayout(hlslFrag, layout, "fragment", "HLSL fragment");
}

namespace {

std::string nameOf(const ::testing::TestParamInfo<fs::path>& info) {
  return exampleName(info.param);
}

class LayoutParityMaterial : public ::testing::TestWithParam<fs::path> {};
class LayoutParityScene : public ::testing::TestWithParam<fs::path> {};

TEST_P(LayoutParityMaterial, DynamicLights) {
  TempDir out;
  const ProcessResult c = fenyx({"compile", GetParam().string(), "-o", out.path().string()});
  ASSERT_EQ(c.exitCode, 0) << c.err;
  checkLayoutParity(out.path(), exampleName(GetParam()));
}

TEST_P(LayoutParityScene, StaticLights) {
  TempDir out;
  const SceneLights lights = readSceneLights(GetParam());
  const ProcessResult c =
      fenyx({"compile", lights.material.string(), "--scene", GetParam().string(), "-o", out.path().string()});
  ASSERT_EQ(c.exitCode, 0) << c.err;
  const std::string material = exampleName(lights.material);
  checkLayoutParity(out.path(), material);
  // The light arrays have one entry per light of the scene.
  const json layout = json::parse(readFile(out / (material + ".layout.json")));
  for (const json& b : layout.at("uniform_blocks"))
    if (b.at("name") == "FenyxLights")
      for (const json& m : b.at("members"))
        if (m.contains("array_size")) {
          EXPECT_EQ(m.at("array_size").get<size_t>(), lights.types.size()) << m.dump();
        }
  EXPECT_EQ(layout.at("lights").at("types").size(), lights.types.size());
}

INSTANTIATE_TEST_SUITE_P(Examples, LayoutParityMaterial, ::testing::ValuesIn(exampleMaterials()), nameOf);
INSTANTIATE_TEST_SUITE_P(Examples, LayoutParityScene, ::testing::ValuesIn(exampleScenes()), nameOf);

// The layout of the dynamic light array follows --max-lights.
TEST(LayoutParity, MaxLightsSizesTheLightArrays) {
  TempDir out;
  const fs::path graph = graphsDir() / "seed_phong.json";
  const ProcessResult c = fenyx({"compile", graph.string(), "--max-lights", "3", "-o", out.path().string()});
  ASSERT_EQ(c.exitCode, 0) << c.err;
  checkLayoutParity(out.path(), "seed_phong");
  const json layout = json::parse(readFile(out / "seed_phong.layout.json"));
  EXPECT_EQ(layout.at("lights").at("max_lights"), 3);
  bool found = false;
  for (const json& b : layout.at("uniform_blocks"))
    if (b.at("name") == "FenyxLights") {
      found = true;
      EXPECT_EQ(b.at("members")[1].at("array_size"), 3);
    }
  EXPECT_TRUE(found);
  EXPECT_NE(readFile(out / "seed_phong.frag.glsl").find("min(lightCount, 3u)"), std::string::npos);
}

// The check itself can fail: a layout.json that disagrees with the modules in one offset, one
// binding or one stage list is caught.
TEST(LayoutParity, DetectsATamperedLayout) {
  TempDir out;
  const ProcessResult c =
      fenyx({"compile", (graphsDir() / "textured.json").string(), "-o", out.path().string()});
  ASSERT_EQ(c.exitCode, 0) << c.err;
  const fs::path file = out / "textured.layout.json";
  const json original = json::parse(readFile(file));
  const std::vector<std::function<void(json&)>> tamperings = {
      [](json& j) { j["uniform_blocks"][2]["members"][1]["offset"] = 4; },
      [](json& j) { j["uniform_blocks"][0]["binding"] = 7; },
      [](json& j) { j["textures"][1]["binding"] = 9; },
      [](json& j) { j["samplers"][0]["symbol"] = "p_other"; },
      [](json& j) { j["uniform_blocks"][1]["stages"] = json::array(); },
      [](json& j) { j["uniform_blocks"][1]["members"][2]["array_size"] = 4; },
      [](json& j) { j["varyings"].erase(0); },
  };
  for (size_t i = 0; i < tamperings.size(); ++i) {
    json j = original;
    tamperings[i](j);
    writeFile(file, j.dump(2));
    ::testing::TestPartResultArray failures;
    {
      ::testing::ScopedFakeTestPartResultReporter reporter(
          ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &failures);
      checkLayoutParity(out.path(), "textured");
    }
    EXPECT_GT(failures.size(), 0) << "tampering " << i << " went unnoticed";
  }
  // And the untouched file passes.
  writeFile(file, original.dump(2));
  checkLayoutParity(out.path(), "textured");
}

// A scene without lights: no light block at all, in either language.
TEST(LayoutParity, SceneWithoutLights) {
  TempDir out;
  writeFile(out / "dark.scene.json",
            R"({"fenyx": 1, "material": ")" + (graphsDir() / "toon.json").string() +
                R"(", "camera": {"eye": [0, 0, 5], "orthographic": {"half_height": 1}}})");
  // The scene lies in a temporary folder and names the material in graphs/: --allow-path.
  const ProcessResult c =
      fenyx({"compile", (graphsDir() / "toon.json").string(), "--scene", (out / "dark.scene.json").string(),
             "--allow-path", graphsDir().string(), "-o", out.path().string()});
  ASSERT_EQ(c.exitCode, 0) << c.err;
  checkLayoutParity(out.path(), "toon");
  const json layout = json::parse(readFile(out / "toon.layout.json"));
  for (const json& b : layout.at("uniform_blocks")) EXPECT_NE(b.at("name"), "FenyxLights");
  EXPECT_EQ(readFile(out / "toon.frag.glsl").find("light"), std::string::npos);
}

// --no-optimize: the unoptimized modules are valid and declare what the layout says, too.
TEST(LayoutParity, Unoptimized) {
  TempDir out;
  std::vector<std::string> args{"compile"};
  for (const fs::path& g : exampleMaterials()) args.push_back(g.string());
  args.insert(args.end(), {"--no-optimize", "-o", out.path().string()});
  const ProcessResult c = fenyx(args);
  ASSERT_EQ(c.exitCode, 0) << c.err;
  for (const fs::path& g : exampleMaterials()) {
    const std::string name = exampleName(g);
    SCOPED_TRACE(name);
    checkLayoutParity(out.path(), name);
    for (const char* suffix : {".glsl.vert.spv", ".glsl.frag.spv", ".hlsl.vert.spv", ".hlsl.frag.spv"}) {
      const ProcessResult v = run({kSpirvVal, "--target-env", "vulkan1.1", (out / (name + suffix)).string()});
      EXPECT_EQ(v.exitCode, 0) << suffix << "\n" << v.out << v.err;
    }
  }
}

}  // namespace
}  // namespace fenyx::test
