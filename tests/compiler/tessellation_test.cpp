// Tessellated and displaced materials: the stages and the layout, and a diagnostic for every bad
// displacement or tessellation setting.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "fenyx/compiler.h"

namespace fenyx::test {
namespace {

using nlohmann::json;

// A lit material displaced by `d` (a node of `nodes`), with `tessellation` as written.
std::string displaced(const std::string& extraNodes, const std::string& displacement,
                      const std::string& tessellation, const std::string& output = "s") {
  return R"({"fenyx": 1, "name": "t", "nodes": {
    "p": { "op": "world_position" },
    "px": { "op": "swizzle", "components": "x", "inputs": { "a": "p" } },
    "d": { "op": "sin", "inputs": { "a": "px" } },
    "s": { "op": "phong" })" +
         extraNodes + R"(
  }, "output": ")" +
         output + R"(", "displacement": ")" + displacement + R"(", "tessellation": )" + tessellation + "}";
}

std::string errorsOf(const std::string& graph) {
  const api::CompileResult r = api::compileString(graph, "g.json");
  EXPECT_EQ(r.status, api::Status::InputError) << graph;
  return r.formattedDiagnostics();
}

TEST(Tessellation, StagesAndLayout) {
  const api::CompileResult r = api::compileString(displaced("", "d", R"({"factor": 12})"));
  ASSERT_TRUE(r.ok()) << r.formattedDiagnostics();
  const json layout = json::parse(r.material->layoutJson);
  std::vector<std::string> stages;
  for (const json& s : layout.at("stages")) stages.push_back(s.at("stage"));
  EXPECT_EQ(stages, (std::vector<std::string>{"vertex", "tessellation_control", "tessellation_evaluation",
                                              "fragment"}));
  EXPECT_EQ(layout.at("tessellation").at("factor"), 12);
  EXPECT_EQ(layout.at("tessellation").at("partitioning"), "integer");
  EXPECT_EQ(layout.at("tessellation").at("displaced"), true);
  const api::UniformBlock* frame = r.material->layout.block("FenyxFrame");
  ASSERT_NE(frame, nullptr);
  EXPECT_NE(frame->member("viewProjection"), nullptr);
  bool evaluation = false;
  for (const json& b : layout.at("uniform_blocks"))
    if (b.at("name") == "FenyxFrame")
      for (const json& s : b.at("stages")) evaluation |= s == "tessellation_evaluation";
  EXPECT_TRUE(evaluation) << "the evaluation stage projects with viewProjection";
  EXPECT_EQ(r.material->files().size(), 17u);  // four stages of each language, their SPIR-V, the layout
}

TEST(Tessellation, LodIsComputedPerEdge) {
  const api::CompileResult r =
      api::compileString(displaced("", "d", R"({"lod": {"near": 2, "far": 8, "max": 24, "min": 3}})"));
  ASSERT_TRUE(r.ok()) << r.formattedDiagnostics();
  const json layout = json::parse(r.material->layoutJson);
  EXPECT_EQ(layout.at("tessellation").at("lod").at("max"), 24);
  const std::vector<api::OutputFile> files = r.material->files();
  std::string control;
  for (const api::OutputFile& f : files)
    if (f.name == "t.tesc.glsl") control = f.contents;
  EXPECT_NE(control.find("edgeFactor(inWorldPosition[1], inWorldPosition[2])"), std::string::npos) << control;
}

TEST(Tessellation, Diagnostics) {
  EXPECT_EQ(errorsOf(R"({"fenyx": 1, "nodes": {"s": {"op": "phong"}, "d": {"op": "constant", "value": 1}},
                        "output": "s", "displacement": "d"})"),
            "g.json: /displacement: error: displacement needs a 'tessellation' setting ({\"factor\": N} or "
            "{\"lod\": {...}})\n");
  EXPECT_EQ(errorsOf(displaced("", "p", R"({"factor": 4})")),
            "g.json: /displacement: error: expected a float, got float3 from node 'p'\n");
  EXPECT_EQ(errorsOf(displaced("", "d", R"({"factor": 0})")),
            "g.json: /tessellation/factor: error: expected a number from 1 to 64\n");
  EXPECT_EQ(errorsOf(displaced("", "d", R"({"lod": {"near": 5, "far": 2}})")),
            "g.json: /tessellation/lod: error: near must be less than far\n");
  // A distance out of its range is its own error, with the range; near and far are not compared.
  EXPECT_EQ(errorsOf(displaced("", "d", R"({"lod": {"near": 1e20, "far": 1e31}})")),
            "g.json: /tessellation/lod/far: error: expected a number from 0 to 1e30\n");
  EXPECT_EQ(errorsOf(displaced("", "nowhere", R"({"factor": 4})")).find("/displacement: error: "),
            8u);  // "g.json: " first
  // Per-light and geometry-stage values cannot feed it.
  EXPECT_EQ(
      errorsOf(displaced(R"(, "b": { "op": "barycentric" },
                                   "bx": { "op": "swizzle", "components": "x", "inputs": { "a": "b" } })",
                         "bx", R"({"factor": 4})")),
      "g.json: /nodes/b: error: 'barycentric' cannot feed the displacement: it is evaluated per vertex of "
      "the tessellated surface, before the lights and the geometry stage\n");
  // An unlit output that reads no normal.
  EXPECT_EQ(
      errorsOf(
          displaced(R"(, "c": { "op": "constant", "value": [1, 0, 0, 1] })", "d", R"({"factor": 4})", "c")),
      "g.json: /displacement: error: the output 'c' is unlit and reads no normal, so the displaced normal "
      "would go unused: light it (phong, or world_normal) or drop the displacement\n");
  // A post-process has no surface.
  EXPECT_EQ(errorsOf(R"({"fenyx": 1, "kind": "post_process", "nodes": {"c": {"op": "image"},
                        "d": {"op": "constant", "value": 1}}, "output": "c", "displacement": "d",
                        "tessellation": {"factor": 2}})"),
            "g.json: /displacement: error: a post-process graph has no surface to displace\n");
}

}  // namespace
}  // namespace fenyx::test
