// The lighting models of issue 14 in the compiler: bad input to a model or to one of its pieces is
// diagnosed at its JSON pointer (a wrong type, a per-light piece outside a light_sum), a colour port
// of a model takes a float3 or a float4 (pbr_metallic_roughness's ambient: hemisphere_ambient or the
// scene's ambient_light, its default), and the PBR model's constant defaults fold away.
#include <gtest/gtest.h>

#include "fenyx/compiler.h"
#include "frontend/node_library.h"
#include "test_support.h"

namespace fenyx::test {
namespace {

TEST(LightingModelOps, BadInputToAModelIsDiagnosedAtItsPointer) {
  TempDir dir;
  const std::string graph = R"({"fenyx": 1, "name": "bad", "nodes": {
    "uv": {"op": "texcoord"},
    "g": {"op": "ggx_distribution", "inputs": {"nDotH": "uv", "roughness": 0.5}},
    "surface": {"op": "pbr_metallic_roughness", "inputs": {"metallic": "uv", "ambient": "uv"}}
  }, "output": "surface"})";
  writeFile(dir.path() / "bad.json", graph);
  const fs::path out = dir.path() / "out";
  const ProcessResult r = fenyx({"compile", "bad.json", "-o", out.string()}, dir.path());
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("bad.json: /nodes/g/inputs/nDotH: error: expected float, got float2 from node 'uv'\n"),
            std::string::npos)
      << r.err;
  EXPECT_NE(
      r.err.find("bad.json: /nodes/surface/inputs/metallic: error: expected float, got float2 from node "
                 "'uv'\n"),
      std::string::npos)
      << r.err;
  EXPECT_NE(
      r.err.find("bad.json: /nodes/surface/inputs/ambient: error: expected a float3 or float4 colour, got "
                 "float2 from node 'uv'\n"),
      std::string::npos)
      << r.err;
  EXPECT_TRUE(!fs::exists(out) || fs::is_empty(out));

  // half_vector differs per light: outside a light_sum it is an error at the node.
  writeFile(dir.path() / "outside.json", R"({"fenyx": 1, "name": "outside", "nodes": {
    "h": {"op": "half_vector"},
    "c": {"op": "combine", "inputs": {"x": "h", "w": 1}}
  }, "output": "c"})");
  const ProcessResult o = fenyx({"compile", "outside.json", "-o", out.string()}, dir.path());
  EXPECT_EQ(o.exitCode, 1) << o.out << o.err;
  EXPECT_EQ(o.err.rfind("outside.json: /nodes/h: error: ", 0), 0u) << o.err;
  EXPECT_TRUE(!fs::exists(out) || fs::is_empty(out));
}

// The ambient colour port takes a float3 (hemisphere_ambient), or by default the scene's float4
// ambient light; either way the model compiles in both languages, and with no ambient wired the
// uniform is read.
TEST(LightingModelOps, PbrAmbientTakesAFloat3OrDefaultsToTheSceneAmbient) {
  const std::string wired = R"({"fenyx": 1, "name": "wired", "nodes": {
    "sky": {"op": "hemisphere_ambient", "inputs": {"sky": [0.3, 0.3, 0.4]}},
    "surface": {"op": "pbr_metallic_roughness", "inputs": {"ambient": "sky", "metallic": 0}}
  }, "output": "surface"})";
  const std::string byDefault = R"({"fenyx": 1, "name": "by_default", "nodes": {
    "surface": {"op": "pbr_metallic_roughness", "inputs": {"metallic": 0}}
  }, "output": "surface"})";
  const api::CompileResult a = api::compileString(wired, "wired.json");
  ASSERT_TRUE(a.ok()) << a.formattedDiagnostics();
  const api::CompileResult b = api::compileString(byDefault, "by_default.json");
  ASSERT_TRUE(b.ok()) << b.formattedDiagnostics();
  for (const api::CompileResult* r : {&a, &b}) {
    EXPECT_FALSE(r->material->glsl.fragment.spirv.empty());
    EXPECT_FALSE(r->material->hlsl.fragment.spirv.empty());
  }
  EXPECT_EQ(a.material->glsl.fragment.source.find("ambientLight.xyz"), std::string::npos)
      << a.material->glsl.fragment.source;
  EXPECT_NE(b.material->glsl.fragment.source.find("ambientLight"), std::string::npos)
      << b.material->glsl.fragment.source;
  // Occlusion 1 and emission 0 are constants: no statement multiplies by the one or adds the other.
  EXPECT_EQ(b.material->glsl.fragment.source.find("ambientTerm"), std::string::npos)
      << b.material->glsl.fragment.source;
}

// A default op is instantiated with no arguments (pbr_metallic_roughness's ambient_light, phong's
// world_normal): a library whose default op takes inputs, or names no op, is refused when loaded.
TEST(LightingModelOps, ALibraryDefaultOpMustTakeNoInputs) {
  auto library = [](const std::string& defaultOp) {
    return R"({"fenyx_stdlib": 1, "ops": {
      "add": {"primitive": true, "inputs": {"a": "T", "b": "T"}, "output": "T"},
      "ambient_light": {"primitive": true, "domain": "surface", "inputs": {}, "output": "float4"},
      "shade": {"inputs": {"c": {"type": "float4", "default": {"op": ")" +
           defaultOp + R"("}}}, "output": "float4", "nodes": {}, "result": "$c"}}})";
  };
  std::string error;
  EXPECT_NE(NodeLibrary::fromJson(library("ambient_light"), error), nullptr) << error;
  EXPECT_EQ(NodeLibrary::fromJson(library("add"), error), nullptr);
  EXPECT_EQ(error, "op 'shade': the default of input 'c' must be an op without inputs, not 'add'");
  EXPECT_EQ(NodeLibrary::fromJson(library("nothing"), error), nullptr);
  EXPECT_EQ(error, "op 'shade': the default of input 'c' must be an op without inputs, not 'nothing'");
}

}  // namespace
}  // namespace fenyx::test
