// ddx, ddy and fwidth exist only in the fragment stage: used in a post-process (a compute stage) or
// feeding a displacement (evaluated per vertex) they are one diagnostic at the node, exit 1.
#include <gtest/gtest.h>

#include "support.h"

namespace fenyx::reliability {
namespace {

TEST(DerivativeInput, OutsideTheFragmentStageIsOneDiagnosticAtTheNode) {
  struct Case {
    const char* graph;
    const char* pointer;
    const char* message;
  };
  const Case cases[] = {
      {R"({"fenyx": 1, "name": "p", "kind": "post_process", "nodes": {
          "n": {"op": "image_sample", "inputs": {"offset": [0, 0]}},
          "d": {"op": "ddx", "inputs": {"a": "n"}}}, "output": "d"})",
       "/nodes/d", "'ddx' is a screen-space derivative, which only the fragment stage has"},
      {R"({"fenyx": 1, "name": "m", "nodes": {
          "p": {"op": "world_position"}, "x": {"op": "swizzle", "components": "x", "inputs": {"a": "p"}},
          "h": {"op": "fwidth", "inputs": {"a": "x"}},
          "s": {"op": "phong", "inputs": {"diffuseColor": [1, 1, 1, 1]}}},
        "output": "s", "displacement": "h", "tessellation": {"factor": 2}})",
       "/nodes/h", "'fwidth' cannot feed the displacement"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.pointer);
    TempDir dir;
    const fs::path graph = dir / "g.json";
    writeFile(graph, c.graph);
    const ChildResult r = run({kFenyx, "check", graph.string()});
    EXPECT_EQ(r.exitCode, 1) << r.err;
    const std::vector<std::string> diagnostics = lines(r.err);
    ASSERT_EQ(diagnostics.size(), 1u) << r.err;
    EXPECT_EQ(diagnostics[0].rfind(graph.string() + ": " + c.pointer + ": error: ", 0), 0u) << diagnostics[0];
    EXPECT_NE(diagnostics[0].find(c.message), std::string::npos) << diagnostics[0];
  }
}

}  // namespace
}  // namespace fenyx::reliability
