// The mesh attributes beyond position, normal and uv: a material's vertex inputs and varyings list
// tangent, color and uv1 only when it reads them (so every other material's layout is as before),
// the vertex stage transforms the tangent with World and flips w under a mirror, and the stages that
// cannot carry them refuse them with a diagnostic.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "fenyx/compiler.h"

namespace fenyx::test {
namespace {

using nlohmann::json;

std::string unlitOf(const std::string& nodes, const std::string& output, const std::string& extra = "") {
  return R"({"fenyx": 1, "name": "g", "nodes": {)" + nodes + R"(}, "output": ")" + output + "\"" + extra +
         "}";
}

api::CompiledMaterial compiled(const std::string& graph) {
  api::CompileResult r = api::compileString(graph, "g.json");
  if (!r.ok()) throw std::runtime_error(r.formattedDiagnostics());
  return *r.material;
}

std::string errorsOf(const std::string& graph) {
  const api::CompileResult r = api::compileString(graph, "g.json");
  EXPECT_EQ(r.status, api::Status::InputError);
  return r.formattedDiagnostics();
}

std::vector<std::string> inputNames(const api::CompiledMaterial& m) {
  std::vector<std::string> out;
  const json layout = json::parse(m.layoutJson);
  for (const json& v : layout.at("vertex_inputs"))
    out.push_back(v.at("name").get<std::string>() + "@" + std::to_string(v.at("location").get<int>()) + ":" +
                  v.at("type").get<std::string>());
  return out;
}

TEST(MeshAttributes, VertexInputsAndVaryingsListOnlyWhatIsRead) {
  using V = std::vector<std::string>;
  const V always = {"position@0:float3", "normal@1:float3", "uv@2:float2"};
  EXPECT_EQ(inputNames(compiled(unlitOf(R"("c": {"op": "constant", "value": [1, 0, 0, 1]})", "c"))), always);
  const api::CompiledMaterial all = compiled(unlitOf(R"("t": {"op": "tangent"}, "c": {"op": "color"},
      "u": {"op": "uv1"}, "tc": {"op": "add", "inputs": {"a": "t", "b": "c"}},
      "u4": {"op": "combine", "inputs": {"x": "u", "z": 0, "w": 0}},
      "out": {"op": "add", "inputs": {"a": "tc", "b": "u4"}})",
                                                     "out"));
  EXPECT_EQ(inputNames(all), (V{"position@0:float3", "normal@1:float3", "uv@2:float2", "tangent@3:float4",
                                "color@4:float4", "uv1@5:float2"}));
  json varyings = json::array();
  const json layout = json::parse(all.layoutJson);
  for (const json& v : layout.at("varyings"))
    varyings.push_back(v.at("name").get<std::string>() + "@" + std::to_string(v.at("location").get<int>()) +
                       ":" + v.at("type").get<std::string>() + ":" + v.at("stage").get<std::string>());
  EXPECT_EQ(varyings, json({"worldTangent@5:float4:vertex", "color@6:float4:vertex", "uv1@7:float2:vertex"}));
  // The reflection of the vertex SPIR-V agrees: the stage reads exactly these locations.
  const std::string& vertex = all.glsl.vertex.source;
  EXPECT_NE(vertex.find("layout(location = 3) in vec4 inTangent;"), std::string::npos) << vertex;
  EXPECT_NE(vertex.find("layout(location = 4) in vec4 inColor;"), std::string::npos) << vertex;
  EXPECT_NE(vertex.find("layout(location = 5) in vec2 inUv1;"), std::string::npos) << vertex;
  EXPECT_NE(vertex.find("determinant(mat3(world)) < 0.0 ? -1.0 : 1.0"), std::string::npos) << vertex;
  const std::string& hlsl = all.hlsl.vertex.source;
  // Position at 0, then a gap: the locations past it are stated (for SPIR-V only, docs/formats.md
  // "HLSL for D3D compilers").
  EXPECT_NE(hlsl.find("FENYX_LOCATION(3) float4 tangent : TANGENT;"), std::string::npos) << hlsl;
  EXPECT_NE(hlsl.find("FENYX_LOCATION(4) float4 color : COLOR0;"), std::string::npos) << hlsl;
  EXPECT_NE(hlsl.find("determinant(((float3x3)world)) < 0.0 ? -1.0 : 1.0"), std::string::npos) << hlsl;
  // Only one of them: only its input.
  EXPECT_EQ(inputNames(compiled(unlitOf(R"("c": {"op": "color"})", "c"))),
            (V{"position@0:float3", "normal@1:float3", "uv@2:float2", "color@4:float4"}));
}

TEST(MeshAttributes, NormalMapNeedsOnlyTheTangentAndTheNormal) {
  const api::CompiledMaterial m = compiled(unlitOf(R"(
      "t": {"op": "parameter", "type": "texture2d"}, "uv": {"op": "texcoord"},
      "s": {"op": "sample", "inputs": {"texture": "t", "uv": "uv"}},
      "n": {"op": "normal_map", "inputs": {"texel": "s", "strength": 0.5}},
      "lit": {"op": "phong", "inputs": {"normal": "n"}})",
                                                   "lit"));
  EXPECT_EQ(inputNames(m), (std::vector<std::string>{"position@0:float3", "normal@1:float3", "uv@2:float2",
                                                     "tangent@3:float4"}));
  // One statement per node, named after the stdlib's nodes inside normal_map.
  EXPECT_NE(m.glsl.fragment.source.find("frameBitangent"), std::string::npos) << m.glsl.fragment.source;
}

TEST(MeshAttributes, StagesThatCannotCarryThemSayWhy) {
  const std::string displaced = unlitOf(R"("c": {"op": "color"}, "r": {"op": "swizzle", "components": "x",
      "inputs": {"a": "c"}}, "lit": {"op": "phong"})",
                                        "lit", R"(, "displacement": "r", "tessellation": {"factor": 2})");
  EXPECT_EQ(
      errorsOf(displaced),
      "g.json: /nodes/c: error: 'color' cannot feed the displacement: it reads a mesh attribute (tangent, "
      "color or uv1) that the tessellation stages interpolate only after displacing\n");
  // A fragment builtin, through a compound: screen_uv reads frag_coord.
  EXPECT_EQ(
      errorsOf(unlitOf(R"("s": {"op": "screen_uv"}, "r": {"op": "swizzle", "components": "x",
      "inputs": {"a": "s"}}, "lit": {"op": "phong"})",
                       "lit", R"(, "displacement": "r", "tessellation": {"factor": 2})")),
      "g.json: /nodes/s: error: 'screen_uv' cannot feed the displacement: it exists only in the fragment "
      "stage\n");
  // bump takes derivatives.
  EXPECT_EQ(
      errorsOf(unlitOf(R"("h": {"op": "constant", "value": 0}, "b": {"op": "bump", "inputs": {"height": "h"}},
      "r": {"op": "swizzle", "components": "x", "inputs": {"a": "b"}}, "lit": {"op": "phong"})",
                       "lit", R"(, "displacement": "r", "tessellation": {"factor": 2})")),
      "g.json: /nodes/b: error: 'bump' cannot feed the displacement: it exists only in the fragment stage\n");
  // Through a compound too: normal_map reads the tangent.
  const std::string sprite =
      unlitOf(R"("t": {"op": "parameter", "type": "texture2d"}, "uv": {"op": "texcoord"},
      "s": {"op": "sample", "inputs": {"texture": "t", "uv": "uv"}},
      "n": {"op": "normal_map", "inputs": {"texel": "s"}},
      "c": {"op": "combine", "inputs": {"x": "n", "w": 1}})",
              "c", R"(, "sprites": {"size": 1})");
  EXPECT_EQ(
      errorsOf(sprite),
      "g.json: /nodes/n: error: 'normal_map' reads a mesh attribute (tangent, color or uv1), and a sprite "
      "material's points have none\n");
}

}  // namespace
}  // namespace fenyx::test
