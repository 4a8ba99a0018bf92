// Bad "sampler" and "color_space" fields of a texture parameter (docs/formats.md, "Texture
// sampling"; docs/reliability.md, "Texture sampling"): each gets exactly one diagnostic at the bad
// member's JSON pointer, exit 1, and `compile` writes nothing.
#include <gtest/gtest.h>

#include <string>

#include "support.h"

namespace fenyx::reliability {
namespace {

// A textured unlit graph whose texture parameter node gets `fields` (JSON object members, as text).
std::string graphWith(const std::string& fields) {
  return R"({"fenyx": 1, "name": "s", "nodes": {
    "tex": {"op": "parameter", "type": "texture2d", )" +
         fields + R"(},
    "k": {"op": "parameter", "type": "float", "default": 1},
    "uv": {"op": "texcoord"},
    "s": {"op": "sample", "inputs": {"texture": "tex", "uv": "uv"}},
    "m": {"op": "multiply", "inputs": {"a": "s", "b": "k"}},
    "out": {"op": "unlit", "inputs": {"color": "m"}}},
  "output": "out"})";
}

struct BadCase {
  const char* name;
  std::string graph;
  const char* pointer;
  const char* message;  // a part of it
};

std::vector<BadCase> badCases() {
  return {
      {"UnknownFilter", graphWith(R"("sampler": {"filter": "cubic"})"), "/nodes/tex/sampler/filter",
       "unknown value 'cubic' (expected nearest or linear)"},
      {"FilterNotAString", graphWith(R"("sampler": {"filter": 1})"), "/nodes/tex/sampler/filter",
       "expected a string"},
      {"MipmapsNotABool", graphWith(R"("sampler": {"mipmaps": "yes"})"), "/nodes/tex/sampler/mipmaps",
       "expected true or false"},
      {"UnknownWrap", graphWith(R"("sampler": {"wrap": "border"})"), "/nodes/tex/sampler/wrap",
       "unknown value 'border' (expected repeat, clamp or mirror)"},
      {"WrapPairOfOne", graphWith(R"("sampler": {"wrap": ["clamp"]})"), "/nodes/tex/sampler/wrap",
       "a pair [u, v]"},
      {"WrapPairBadV", graphWith(R"("sampler": {"wrap": ["clamp", "tile"]})"), "/nodes/tex/sampler/wrap/1",
       "unknown value 'tile'"},
      {"UnknownSamplerField", graphWith(R"("sampler": {"anisotropy": 16})"), "/nodes/tex/sampler/anisotropy",
       "unknown sampler field 'anisotropy'"},
      {"SamplerNotAnObject", graphWith(R"("sampler": "linear")"), "/nodes/tex/sampler", "expected an object"},
      {"UnknownColorSpace", graphWith(R"("color_space": "gamma22")"), "/nodes/tex/color_space",
       "unknown value 'gamma22' (expected linear or srgb)"},
      {"SamplerOnAFloat",
       R"({"fenyx": 1, "name": "s", "nodes": {
         "k": {"op": "parameter", "type": "float", "default": 1, "sampler": {"filter": "nearest"}},
         "c": {"op": "combine", "inputs": {"x": "k", "y": "k", "z": "k", "w": 1}},
         "out": {"op": "unlit", "inputs": {"color": "c"}}}, "output": "out"})",
       "/nodes/k/sampler", "'sampler' applies only to a texture2d parameter"},
  };
}

TEST(SamplerInput, EachBadValueGetsOneDiagnosticAtItsPointer) {
  for (const BadCase& c : badCases()) {
    SCOPED_TRACE(c.name);
    TempDir dir;
    const fs::path graph = dir / "g.json";
    writeFile(graph, c.graph);
    const fs::path out = dir / "out";
    fs::create_directory(out);
    for (const char* command : {"check", "compile"}) {
      std::vector<std::string> argv = {kFenyx, command, graph.string()};
      if (std::string(command) == "compile") argv.insert(argv.end(), {"-o", out.string()});
      const ChildResult r = run(argv);
      EXPECT_EQ(r.exitCode, 1) << command << ": " << r.err;
      const std::vector<std::string> diagnostics = lines(r.err);
      ASSERT_EQ(diagnostics.size(), 1u) << command << ": " << r.err;
      EXPECT_EQ(diagnostics[0].rfind(graph.string() + ": " + c.pointer + ": error: ", 0), 0u)
          << diagnostics[0];
      EXPECT_NE(diagnostics[0].find(c.message), std::string::npos) << diagnostics[0];
    }
    EXPECT_TRUE(fs::is_empty(out)) << "compile wrote files for a bad graph";
  }
}

// The good values pass the same checks (so the cases above fail for their bad member alone).
TEST(SamplerInput, EveryDocumentedValueIsAccepted) {
  TempDir dir;
  const fs::path graph = dir / "g.json";
  for (
      const char* fields :
      {R"("sampler": {"filter": "nearest", "mipmaps": true, "wrap": "mirror"}, "color_space": "srgb")",
       R"("sampler": {"filter": "linear", "mipmaps": false, "wrap": ["clamp", "repeat"]}, "color_space": "linear")",
       R"("sampler": {})"}) {
    writeFile(graph, graphWith(fields));
    const ChildResult r = run({kFenyx, "check", graph.string()});
    EXPECT_EQ(r.exitCode, 0) << fields << ": " << r.err;
  }
}

}  // namespace
}  // namespace fenyx::reliability
