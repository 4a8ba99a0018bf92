// transform in the compiler (docs/formats.md "Matrices and spaces"): its fields diagnosed at their
// JSON pointers, the frame members it needs added to the layout only when read, and the places a
// tangent-space transform cannot go (a sprite's points, a displacement) refused at the node.
#include <gtest/gtest.h>

#include "fenyx/compiler.h"
#include "test_support.h"

namespace fenyx::test {
namespace {

std::string graph(const std::string& transformFields, const std::string& extra = "") {
  return R"({"fenyx": 1, "name": "g", )" + extra + R"("nodes": {
      "t": {"op": "transform", )" +
         transformFields + R"(, "inputs": {"in": [0.5, 0, 1]}},
      "out": {"op": "combine", "inputs": {"x": "t", "w": 1}}}, "output": "out"})";
}

TEST(TransformOps, BadFieldsAreDiagnosedAtTheirPointers) {
  EXPECT_EQ(checkText(graph(R"("to": "world", "kind": "point")"), "g.json"),
            "g.json: /nodes/t/from: error: transform needs 'from' (object, world, view or tangent)\n");
  EXPECT_EQ(checkText(graph(R"("from": "clip", "to": "world", "kind": "vector")"), "g.json"),
            "g.json: /nodes/t/from: error: 'from' must be object, world, view or tangent, got 'clip'\n");
  EXPECT_EQ(checkText(graph(R"("from": "view", "to": 3, "kind": "direction")"), "g.json"),
            "g.json: /nodes/t/to: error: 'to' must be object, world, view or tangent, got number\n"
            "g.json: /nodes/t/kind: error: 'kind' must be point, vector or normal, got 'direction'\n");
  // A long value is quoted cut at 64 bytes, as every quoted document text is (base/json.h).
  EXPECT_EQ(
      checkText(graph(R"("from": ")" + std::string(100000, 'x') + R"(", "to": "world", "kind": "point")"),
                "g.json"),
      "g.json: /nodes/t/from: error: 'from' must be object, world, view or tangent, got '" +
          std::string(64, 'x') + "...'\n");
  EXPECT_EQ(
      checkText(graph(R"("from": "view", "to": "world", "kind": "point", "space": "x")"), "g.json"),
      "g.json: /nodes/t/space: error: unknown field 'space' for op 'transform' (fields: from, to, kind)\n");
}

// The frame block gains worldInverse, view and viewInverse only for the transforms that read them.
TEST(TransformOps, TheFrameGainsOnlyTheMatricesATransformReads) {
  auto frameMembers = [](const std::string& fields) {
    const api::CompileResult r = api::compileString(graph(fields), "g.json");
    EXPECT_TRUE(r.ok()) << r.formattedDiagnostics();
    std::vector<std::string> names;
    if (!r.ok()) return names;
    for (const api::UniformBlock& b : r.material->layout.uniformBlocks)
      if (b.name == "FenyxFrame")
        for (const api::BlockMember& m : b.members) names.push_back(m.name);
    return names;
  };
  auto has = [](const std::vector<std::string>& names, const char* name) {
    return std::find(names.begin(), names.end(), name) != names.end();
  };
  const auto objectToWorld = frameMembers(R"("from": "object", "to": "world", "kind": "point")");
  EXPECT_FALSE(has(objectToWorld, "worldInverse") || has(objectToWorld, "view") ||
               has(objectToWorld, "viewInverse"));
  const auto worldToObject = frameMembers(R"("from": "world", "to": "object", "kind": "point")");
  EXPECT_TRUE(has(worldToObject, "worldInverse"));
  EXPECT_FALSE(has(worldToObject, "view"));
  const auto viewToObject = frameMembers(R"("from": "view", "to": "object", "kind": "vector")");
  EXPECT_TRUE(has(viewToObject, "viewInverse") && has(viewToObject, "worldInverse"));
  EXPECT_FALSE(has(viewToObject, "view"));
  const auto toView = frameMembers(R"("from": "tangent", "to": "view", "kind": "normal")");
  EXPECT_TRUE(has(toView, "view"));
}

TEST(TransformOps, TangentSpaceNeedsTheMeshTangents) {
  const std::string tangent = R"("from": "tangent", "to": "world", "kind": "vector")";
  EXPECT_EQ(
      checkText(graph(tangent, R"("sprites": {"size": 0.1}, )"), "g.json"),
      "g.json: /nodes/t: error: 'transform' reads a mesh attribute (tangent, color or uv1), and a sprite "
      "material's points have none\n");
  // Object and world need no tangents: a sprite material may use them.
  bool ok = false;
  checkText(graph(R"("from": "object", "to": "world", "kind": "vector")", R"("sprites": {"size": 0.1}, )"),
            "g.json", &ok);
  EXPECT_TRUE(ok);
  EXPECT_EQ(
      checkText(R"({"fenyx": 1, "kind": "post_process", "nodes": {
      "t": {"op": "transform", "from": "object", "to": "world", "kind": "point", "inputs": {"in": [0, 0, 0]}},
      "out": {"op": "combine", "inputs": {"x": "t", "w": 1}}}, "output": "out"})",
                "g.json"),
      "g.json: /nodes/t: error: 'transform' reads a surface (its varyings or lights), which a post-process "
      "graph does not have\n");
}

}  // namespace
}  // namespace fenyx::test
