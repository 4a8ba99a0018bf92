// The geometry stage: present exactly when a material reads a per-triangle value (face_normal,
// barycentric), listed in the layout with the varyings it reads and writes, and the vertex stage
// writing what it needs (world position and normal for the face normal) even when the fragment
// stage reads neither.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "fenyx/compiler.h"

namespace fenyx::test {
namespace {

using nlohmann::json;

std::string unlitGraph(const std::string& op) {
  return R"({"fenyx": 1, "name": "g", "nodes": {
    "v": { "op": ")" +
         op + R"(" },
    "c": { "op": "combine", "inputs": { "x": "v", "w": 1 } }
  }, "output": "c"})";
}

api::CompiledMaterial compiled(const std::string& graph) {
  api::CompileResult r = api::compileString(graph);
  if (!r.ok()) throw std::runtime_error(r.formattedDiagnostics());
  return *r.material;
}

std::vector<std::string> stageNames(const json& layout) {
  std::vector<std::string> out;
  for (const json& s : layout.at("stages")) out.push_back(s.at("stage"));
  return out;
}

std::vector<std::string> names(const json& list) {
  std::vector<std::string> out;
  for (const json& v : list) out.push_back(v.at("name"));
  return out;
}

TEST(GeometryStage, OnlyWhenAPerTriangleValueIsRead) {
  const api::CompiledMaterial m = compiled(unlitGraph("world_normal"));
  const json layout = json::parse(m.layoutJson);
  EXPECT_EQ(stageNames(layout), (std::vector<std::string>{"vertex", "fragment"}));
  EXPECT_FALSE(layout.contains("geometry_inputs"));
  EXPECT_TRUE(m.glsl.geometry.source.empty());
  EXPECT_TRUE(m.hlsl.geometry.spirv.empty());
  EXPECT_EQ(m.layout.geometryEntryPoint, "");
  EXPECT_EQ(m.files().size(), 9u);
}

TEST(GeometryStage, FaceNormalNeedsPositionsAndNormalsFromTheVertexStage) {
  const api::CompiledMaterial m = compiled(unlitGraph("face_normal"));
  const json layout = json::parse(m.layoutJson);
  EXPECT_EQ(stageNames(layout), (std::vector<std::string>{"vertex", "geometry", "fragment"}));
  EXPECT_EQ(m.layout.geometryEntryPoint, "main");
  // The fragment stage reads the face normal only; the vertex stage writes what the geometry stage
  // computes it from.
  EXPECT_EQ(names(layout.at("varyings")), (std::vector<std::string>{"faceNormal"}));
  EXPECT_EQ(layout.at("varyings")[0].at("interpolation"), "flat");
  EXPECT_EQ(layout.at("varyings")[0].at("stage"), "geometry");
  EXPECT_EQ(names(layout.at("geometry_inputs")), (std::vector<std::string>{"worldPosition", "worldNormal"}));
  EXPECT_NE(m.glsl.vertex.source.find("vWorldNormal = "), std::string::npos);
  EXPECT_NE(m.glsl.geometry.source.find("layout(location = 3) flat out vec3 vFaceNormal;"), std::string::npos)
      << m.glsl.geometry.source;
  EXPECT_NE(m.hlsl.geometry.source.find("nointerpolation float3 faceNormal : TEXCOORD3;"), std::string::npos)
      << m.hlsl.geometry.source;
  EXPECT_NE(m.hlsl.fragment.source.find("nointerpolation float3 faceNormal : TEXCOORD3;"), std::string::npos);
  for (const api::ShaderPair* pair : {&m.glsl, &m.hlsl}) {
    EXPECT_FALSE(pair->geometry.spirv.empty());
    EXPECT_EQ(pair->geometry.entryPoint, "main");
  }
  EXPECT_EQ(m.glsl.geometry.sourceFile, "g.geom.glsl");
  EXPECT_EQ(m.hlsl.geometry.spirvFile, "g.hlsl.geom.spv");
  EXPECT_EQ(m.files().size(), 13u);
}

TEST(GeometryStage, BarycentricAloneNeedsNoVaryingsFromTheVertexStage) {
  const api::CompiledMaterial m = compiled(unlitGraph("barycentric"));
  const json layout = json::parse(m.layoutJson);
  EXPECT_EQ(names(layout.at("varyings")), (std::vector<std::string>{"barycentric"}));
  EXPECT_FALSE(layout.at("varyings")[0].contains("interpolation"));  // interpolated
  EXPECT_TRUE(layout.at("geometry_inputs").empty());
  EXPECT_EQ(m.glsl.vertex.source.find("out vec3"), std::string::npos) << m.glsl.vertex.source;
  EXPECT_NE(m.glsl.geometry.source.find("vBarycentric = corners[i];"), std::string::npos);
}

TEST(GeometryStage, PassesThroughWhatTheFragmentStageReads) {
  // uv and world position pass through the geometry stage alongside the barycentric coordinates.
  const api::CompiledMaterial m = compiled(R"({"fenyx": 1, "name": "g", "nodes": {
    "b": { "op": "barycentric" }, "uv": { "op": "texcoord" }, "p": { "op": "world_position" },
    "bx": { "op": "swizzle", "components": "x", "inputs": { "a": "b" } },
    "px": { "op": "swizzle", "components": "x", "inputs": { "a": "p" } },
    "s": { "op": "add", "inputs": { "a": "bx", "b": "px" } },
    "c": { "op": "combine", "inputs": { "x": "uv", "y": "s", "w": 1 } }
  }, "output": "c"})");
  const json layout = json::parse(m.layoutJson);
  EXPECT_EQ(names(layout.at("varyings")), (std::vector<std::string>{"worldPosition", "uv", "barycentric"}));
  EXPECT_EQ(names(layout.at("geometry_inputs")), (std::vector<std::string>{"worldPosition", "uv"}));
  EXPECT_NE(m.glsl.geometry.source.find("vUv = inUv[i];"), std::string::npos) << m.glsl.geometry.source;
  EXPECT_NE(m.hlsl.geometry.source.find("output.uv = input[i].uv;"), std::string::npos)
      << m.hlsl.geometry.source;
}

TEST(GeometryStage, OneLanguageOnly) {
  api::CompileOptions options;
  options.targets.hlsl = false;
  api::CompileResult r = api::compileString(unlitGraph("face_normal"), "<string>", options);
  ASSERT_TRUE(r.ok()) << r.formattedDiagnostics();
  EXPECT_FALSE(r.material->glsl.geometry.spirv.empty());
  EXPECT_TRUE(r.material->hlsl.geometry.source.empty());
  EXPECT_EQ(r.material->files().size(), 7u);  // three GLSL sources, three .spv, the layout
}

TEST(GeometryStage, SpritesExpandPointsIntoCameraFacingSquares) {
  const api::CompiledMaterial m = compiled(R"({"fenyx": 1, "name": "g", "sprites": {"size": 0.25}, "nodes": {
    "uv": { "op": "texcoord" }, "c": { "op": "combine", "inputs": { "x": "uv", "z": 0, "w": 1 } }
  }, "output": "c"})");
  const json layout = json::parse(m.layoutJson);
  EXPECT_EQ(stageNames(layout), (std::vector<std::string>{"vertex", "geometry", "fragment"}));
  EXPECT_EQ(layout.at("sprites").at("primitive"), "points");
  EXPECT_EQ(layout.at("sprites").at("size"), 0.25);
  EXPECT_EQ(names(layout.at("geometry_inputs")), (std::vector<std::string>{"worldPosition"}));
  EXPECT_EQ(names(layout.at("varyings")), (std::vector<std::string>{"uv"}));
  const api::UniformBlock* frame = m.layout.block("FenyxFrame");
  ASSERT_NE(frame, nullptr);
  EXPECT_NE(frame->member("cameraRight"), nullptr);
  EXPECT_NE(frame->member("cameraUp"), nullptr);
  EXPECT_NE(m.glsl.geometry.source.find("layout(points) in;"), std::string::npos) << m.glsl.geometry.source;
  EXPECT_NE(m.hlsl.geometry.source.find("[maxvertexcount(4)]"), std::string::npos);
  EXPECT_NE(m.glsl.geometry.source.find("(corners[i].x - 0.5) * 0.25 * cameraRight"), std::string::npos);
}

TEST(GeometryStage, SpriteDiagnostics) {
  auto errors = [](const std::string& graph) {
    const api::CompileResult r = api::compileString(graph, "g.json");
    EXPECT_EQ(r.status, api::Status::InputError);
    return r.formattedDiagnostics();
  };
  EXPECT_EQ(
      errors(
          R"({"fenyx": 1, "sprites": {"size": 0}, "nodes": {"c": {"op": "constant", "value": [1, 1, 1, 1]}}, "output": "c"})"),
      "g.json: /sprites/size: error: expected a number above 0 and at most 1e6\n");
  EXPECT_EQ(errors(R"({"fenyx": 1, "sprites": {"size": 1}, "nodes": {"b": {"op": "barycentric"},
                       "c": {"op": "combine", "inputs": {"x": "b", "w": 1}}}, "output": "c"})"),
            "g.json: /nodes/b: error: 'barycentric' reads the mesh's triangles, and a sprite material draws "
            "points\n");
  EXPECT_EQ(errors(R"({"fenyx": 1, "sprites": {"size": 1}, "tessellation": {"factor": 2},
                       "nodes": {"c": {"op": "constant", "value": [1, 1, 1, 1]}}, "output": "c"})"),
            "g.json: /sprites: error: sprites cannot be tessellated or displaced (drop 'tessellation' or "
            "'sprites')\n");
}

}  // namespace
}  // namespace fenyx::test
