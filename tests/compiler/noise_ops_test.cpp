// The noise ops in the compiler: bad fields and inputs at their JSON pointers; every op at both
// widths through glslang in GLSL and HLSL (dynamic and static lights, optimized or not), each helper
// function declared once per stage and only where an op needs it; constant noise folded to the
// documented value; and the documented ranges over many points of the CPU implementation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

#include "ir/ir_text.h"
#include "ir/noise.h"
#include "test_support.h"

namespace fenyx::test {
namespace {

std::string graphOf(const std::string& nodes, const std::string& output) {
  return R"({"fenyx": 1, "nodes": {"p": {"op": "world_position"}, "q": {"op": "swizzle", "components": "xy", )"
         R"("inputs": {"a": "p"}}, )" +
         nodes + R"(}, "output": ")" + output + "\"}";
}

// One fbm of Perlin noise over q, with `fields` in place of its octaves and noise.
std::string fbmWith(const std::string& fields) {
  return graphOf(R"("n": {"op": "fbm", )" + fields +
                     R"(, "inputs": {"p": "q"}}, )"
                     R"("c": {"op": "combine", "inputs": {"x": "n", "y": "n", "z": "n", "w": 1}})",
                 "c");
}

struct BadCase {
  const char* name;
  std::string graph;
  std::string diagnostic;
};

class NoiseDiagnostics : public ::testing::TestWithParam<BadCase> {};

TEST_P(NoiseDiagnostics, OneErrorAtItsPointer) {
  bool ok = true;
  EXPECT_EQ(checkText(GetParam().graph, "bad.json", &ok), GetParam().diagnostic);
  EXPECT_FALSE(ok);
}

const std::string kOctaves = "bad.json: /nodes/n/octaves: error: ";

INSTANTIATE_TEST_SUITE_P(
    Noise, NoiseDiagnostics,
    ::testing::Values(
        BadCase{"OctavesZero", fbmWith(R"("octaves": 0, "noise": "perlin")"),
                kOctaves + "octaves must be an integer from 1 to 8, got 0\n"},
        BadCase{"OctavesNine", fbmWith(R"("octaves": 9, "noise": "perlin")"),
                kOctaves + "octaves must be an integer from 1 to 8, got 9\n"},
        BadCase{"OctavesFraction", fbmWith(R"("octaves": 2.5, "noise": "perlin")"),
                kOctaves + "octaves must be an integer from 1 to 8, got 2.5\n"},
        BadCase{"OctavesString", fbmWith(R"("octaves": "4", "noise": "perlin")"),
                kOctaves + "octaves must be an integer from 1 to 8, got string\n"},
        BadCase{"OctavesMissing", fbmWith(R"("noise": "perlin")"),
                kOctaves + "fbm needs 'octaves' (an integer from 1 to 8)\n"},
        BadCase{
            "NoiseUnknown", fbmWith(R"("octaves": 4, "noise": "simplex")"),
            "bad.json: /nodes/n/noise: error: fbm needs 'noise': \"value\", \"perlin\" or \"cellular\"\n"},
        BadCase{"FieldOnAnotherOp",
                graphOf(R"("n": {"op": "value_noise", "octaves": 4, "inputs": {"p": "q"}})", "n"),
                "bad.json: /nodes/n/octaves: error: unknown field 'octaves' for op 'value_noise'\n"},
        BadCase{"ScalarPoint",
                graphOf(R"("n": {"op": "perlin_noise", "inputs": {"p": 0.5}}, )"
                        R"("c": {"op": "combine", "inputs": {"x": "n", "y": "n", "z": "n", "w": 1}})",
                        "c"),
                "bad.json: /nodes/n/inputs/p: error: expected float2 or float3, got float (constant)\n"},
        BadCase{"Float4Point",
                graphOf(R"("v": {"op": "color"}, "n": {"op": "cellular_noise", "inputs": {"p": "v"}}, )"
                        R"("c": {"op": "combine", "inputs": {"x": "n", "y": "n", "z": "n", "w": 1}})",
                        "c"),
                "bad.json: /nodes/n/inputs/p: error: expected float2 or float3, got float4 from node 'v'\n"}),
    [](const ::testing::TestParamInfo<BadCase>& info) { return std::string(info.param.name); });

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

CompiledMaterial compileText(const std::string& text, const CompileOptions& options) {
  TempDir dir;
  writeFile(dir / "noise.json", text);
  CompileResult r = compileFile((dir / "noise.json").string(), options);
  EXPECT_EQ(r.status, Status::Ok) << r.diags.format().substr(0, 4000);
  if (!r.output) throw std::runtime_error("no output");
  return *r.output;
}

// Every op at both widths: glslang compiles both languages (compileFile runs it), and each helper
// is declared once in the fragment stage although several ops call it.
TEST(NoiseOps, EveryOpAtBothWidthsCompilesWithEachHelperOnce) {
  const std::string nodes = R"(
    "v2": {"op": "value_noise", "inputs": {"p": "q"}}, "v3": {"op": "value_noise", "inputs": {"p": "p"}},
    "p2": {"op": "perlin_noise", "inputs": {"p": "q"}}, "p3": {"op": "perlin_noise", "inputs": {"p": "p"}},
    "c2": {"op": "cellular_noise", "inputs": {"p": "q"}}, "c3": {"op": "cellular_noise", "inputs": {"p": "p"}},
    "f1": {"op": "fbm", "octaves": 3, "noise": "value", "inputs": {"p": "q"}},
    "f2": {"op": "fbm", "octaves": 8, "noise": "perlin", "inputs": {"p": "p", "gain": 0.6}},
    "f3": {"op": "fbm", "octaves": 1, "noise": "cellular", "inputs": {"p": "q", "lacunarity": 3}},
    "f4": {"op": "fbm", "octaves": 2, "noise": "cellular", "inputs": {"p": "p"}},
    "f5": {"op": "fbm", "octaves": 5, "noise": "value", "inputs": {"p": "p"}},
    "f6": {"op": "fbm", "octaves": 4, "noise": "perlin", "inputs": {"p": "q"}},
    "s1": {"op": "add", "inputs": {"a": "v2", "b": "v3"}}, "s2": {"op": "add", "inputs": {"a": "p2", "b": "p3"}},
    "s3": {"op": "add", "inputs": {"a": "c2", "b": "c3"}}, "s4": {"op": "add", "inputs": {"a": "f1", "b": "f2"}},
    "s5": {"op": "add", "inputs": {"a": "f3", "b": "f4"}}, "s6": {"op": "add", "inputs": {"a": "f5", "b": "f6"}},
    "s7": {"op": "add", "inputs": {"a": "s4", "b": "s5"}}, "s8": {"op": "add", "inputs": {"a": "s7", "b": "s6"}},
    "c": {"op": "combine", "inputs": {"x": "s1", "y": "s2", "z": "s3", "w": "s8"}})";
  for (const bool optimize : {true, false}) {
    CompileOptions options;
    options.optimize = optimize;
    const CompiledMaterial m = compileText(graphOf(nodes, "c"), options);
    for (Language language : {Language::Glsl, Language::Hlsl}) {
      const std::string& text = m.source(Stage::Fragment, language);
      EXPECT_FALSE(m.spirv(Stage::Fragment, language).empty());
      const std::string v2 = language == Language::Glsl ? "vec2" : "float2";
      const std::string v3 = language == Language::Glsl ? "vec3" : "float3";
      EXPECT_EQ(count(text, "uint fenyx_hash(uint x) {"), 1u) << text;
      for (const char* noise : {"value", "perlin", "cellular"}) {
        EXPECT_EQ(count(text, std::string("float fenyx_") + noise + "_noise(" + v2 + " p) {"), 1u) << noise;
        EXPECT_EQ(count(text, std::string("float fenyx_") + noise + "_noise(" + v3 + " p) {"), 1u) << noise;
        EXPECT_EQ(count(text, std::string("float fenyx_fbm_") + noise + "(" + v2 + " p,"), 1u) << noise;
        EXPECT_EQ(count(text, std::string("float fenyx_fbm_") + noise + "(" + v3 + " p,"), 1u) << noise;
      }
      EXPECT_NE(text.find(", 8)"), std::string::npos) << "the octave count is passed as a constant";
      // The helpers are in the fragment stage only, where the graph is.
      EXPECT_EQ(count(m.source(Stage::Vertex, language), "fenyx_hash"), 0u);
    }
  }
}

// A stage declares only the helpers its ops call: value noise alone brings no gradient or fbm.
TEST(NoiseOps, OnlyTheHelpersAnOpNeeds) {
  CompileOptions options;
  options.spirv = false;
  const CompiledMaterial m =
      compileText(graphOf(R"("n": {"op": "value_noise", "inputs": {"p": "q"}}, )"
                          R"("c": {"op": "combine", "inputs": {"x": "n", "y": "n", "z": "n", "w": 1}})",
                          "c"),
                  options);
  const std::string& text = m.source(Stage::Fragment, Language::Glsl);
  EXPECT_EQ(count(text, "float fenyx_value_noise(vec2 p) {"), 1u);
  EXPECT_EQ(count(text, "float fenyx_value_noise(vec3 p) {"), 0u);
  EXPECT_EQ(count(text, "fenyx_gradient"), 0u);
  EXPECT_EQ(count(text, "fenyx_fbm"), 0u);
  EXPECT_EQ(count(text, "fenyx_cellular"), 0u);
}

// The helpers go to whichever stage evaluates the graph: a displacement's to the tessellation
// evaluation stage (not the fragment stage, whose graph has no noise), a post-process's to its
// compute stage; glslang compiles both languages.
TEST(NoiseOps, DisplacementAndPostProcessStagesDeclareTheirHelpers) {
  const CompiledMaterial displaced = compileText(
      R"({"fenyx": 1, "nodes": {"p": {"op": "world_position"},
          "n": {"op": "perlin_noise", "inputs": {"p": "p"}},
          "h": {"op": "multiply", "inputs": {"a": "n", "b": 0.1}},
          "s": {"op": "phong", "inputs": {"diffuseColor": [0.5, 0.5, 0.5, 1]}}},
          "output": "s", "displacement": "h", "tessellation": {"factor": 4}})",
      {});
  const CompiledMaterial post = compileText(
      R"({"fenyx": 1, "kind": "post_process", "nodes": {"c": {"op": "image"}, "x": {"op": "pixel_coord"},
          "q": {"op": "multiply", "inputs": {"a": "x", "b": 0.1}},
          "n": {"op": "fbm", "octaves": 2, "noise": "value", "inputs": {"p": "q"}},
          "o": {"op": "multiply", "inputs": {"a": "c", "b": "n"}}}, "output": "o"})",
      {});
  for (Language language : {Language::Glsl, Language::Hlsl}) {
    const std::string v3 = language == Language::Glsl ? "vec3" : "float3";
    const std::string v2 = language == Language::Glsl ? "vec2" : "float2";
    EXPECT_FALSE(displaced.spirv(Stage::TessEvaluation, language).empty());
    EXPECT_EQ(
        count(displaced.source(Stage::TessEvaluation, language), "float fenyx_perlin_noise(" + v3 + " p) {"),
        1u);
    EXPECT_EQ(count(displaced.source(Stage::Fragment, language), "fenyx_"), 0u);
    EXPECT_FALSE(post.spirv(Stage::Compute, language).empty());
    EXPECT_EQ(count(post.source(Stage::Compute, language), "float fenyx_fbm_value(" + v2 + " p,"), 1u);
  }
}

// fbm's octave count and noise are in the IR text (--dump-ir) and read back from it.
TEST(NoiseOps, FbmInTheIrText) {
  const std::string text =
      "%0: float2 = uv\n%1: float = constant [2]\n%2: float = constant [0.5]\n"
      "%3: float = fbm %0, %1, %2 octaves 4 cellular\n%4: float4 = splat %3\noutput %4\n";
  std::string error;
  const std::optional<ir::Module> m = ir::parseIr(text, error);
  ASSERT_TRUE(m) << error;
  EXPECT_EQ(m->insts[3].index, 4u);
  EXPECT_EQ(m->insts[3].field, uint32_t(ir::NoiseKind::Cellular));
  const std::string dumped = ir::dump(*m);
  EXPECT_NE(dumped.find("fbm %0, %1, %2 octaves 4 cellular"), std::string::npos) << dumped;
  std::string again;
  EXPECT_TRUE(ir::parseIr(dumped, again)) << again;
  for (const char* bad : {"octaves 9 cellular", "octaves 4 simplex", "4 cellular", ""}) {
    std::string badText = text;
    badText.replace(badText.find("octaves 4 cellular"), 18, bad);
    EXPECT_FALSE(ir::parseIr(badText, error)) << bad;
  }
}

uint32_t lowbias32(uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

// Noise of a constant is folded at compile time to the documented value: at the lattice point
// (3, -5) value noise is unit(hash(3, -5)), the top 24 bits of lowbias32(3 + lowbias32(-5)) over
// 2^24 (exact in float), and Perlin noise is 0.
TEST(NoiseOps, ConstantNoiseAtALatticePointFoldsToTheHash) {
  CompileOptions options;
  options.spirv = false;
  const CompiledMaterial m = compileText(
      R"({"fenyx": 1, "nodes": {"v": {"op": "value_noise", "inputs": {"p": [3, -5]}},
          "g": {"op": "perlin_noise", "inputs": {"p": [3, -5, 2]}},
          "c": {"op": "combine", "inputs": {"x": "v", "y": "g", "z": 0.25, "w": 1}}}, "output": "c"})",
      options);
  const uint32_t h = lowbias32(3u + lowbias32(uint32_t(-5)));
  const double expected = double(h >> 8) / 16777216.0;
  const std::string& text = m.source(Stage::Fragment, Language::Glsl);
  EXPECT_NE(text.find("vec4(" + floatLiteral(expected) + ", 0.0, 0.25, 1.0)"), std::string::npos) << text;
  EXPECT_EQ(count(text, "fenyx_"), 0u) << "folded: no helper is needed";
}

// The documented ranges over 200,000 points of [-50, 50]^3 (the CPU implementation; the render
// tests hold the GPU paths to it): value [0, 1], Perlin [-1, 1], cellular [0, sqrt(2)) in 2D and
// [0, sqrt(3)) in 3D, fbm in its noise's range. Each also spans most of its range, so a wrong
// scale shows.
TEST(NoiseOps, RangesOverManyPoints) {
  std::mt19937 random(14);
  std::uniform_real_distribution<double> coordinate(-50.0, 50.0);
  struct Span {
    double low = 1e9, high = -1e9;
    void add(double x) {
      low = std::min(low, x);
      high = std::max(high, x);
    }
  };
  Span value[2], perlin[2], cellular[2], fbm[2];
  for (int i = 0; i < 200000; ++i) {
    const double p[3] = {coordinate(random), coordinate(random), coordinate(random)};
    for (int dims : {2, 3}) {
      value[dims - 2].add(ir::valueNoise(p, dims));
      perlin[dims - 2].add(ir::perlinNoise(p, dims));
      cellular[dims - 2].add(ir::cellularNoise(p, dims));
      if (i % 8 == 0) fbm[dims - 2].add(ir::fbm(ir::NoiseKind::Perlin, p, dims, 2.0, 0.5, 5));
    }
  }
  for (int d = 0; d < 2; ++d) {
    SCOPED_TRACE(d + 2);
    EXPECT_GE(value[d].low, 0.0);
    EXPECT_LE(value[d].high, 1.0);
    EXPECT_LT(value[d].low, 0.1);
    EXPECT_GT(value[d].high, 0.9);
    EXPECT_GE(perlin[d].low, -1.0);
    EXPECT_LE(perlin[d].high, 1.0);
    EXPECT_LT(perlin[d].low, -0.6);
    EXPECT_GT(perlin[d].high, 0.6);
    EXPECT_GE(cellular[d].low, 0.0);
    EXPECT_LT(cellular[d].high, std::sqrt(double(d + 2)));
    EXPECT_GT(cellular[d].high, 0.7);
    EXPECT_GE(fbm[d].low, -1.0);
    EXPECT_LE(fbm[d].high, 1.0);
  }
}

// Far out the lattice index saturates instead of overflowing int (a defined value on every path).
TEST(NoiseOps, CoordinatesBeyondTheIntRangeClampTheirCell) {
  EXPECT_EQ(ir::noiseCell(-3.5), uint32_t(-4));
  EXPECT_EQ(ir::noiseCell(1e30), uint32_t(2147483520));
  EXPECT_EQ(ir::noiseCell(-1e30), uint32_t(INT32_MIN));
  EXPECT_EQ(ir::noiseCell(std::nan("")), uint32_t(INT32_MIN));
}

}  // namespace
}  // namespace fenyx::test
