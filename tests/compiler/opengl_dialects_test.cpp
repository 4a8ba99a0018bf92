// The OpenGL and OpenGL ES dialects of the GLSL printer (issue 16 item 1; docs/formats.md,
// "OpenGL and OpenGL ES"): for every example graph and each of glsl410, glsl330 and essl300,
// `fenyx compile --target` writes sources that glslangValidator links with OpenGL's rules (the
// stages together, so their varyings must match by location or by name), whose uniform block
// members sit at the layout's offsets by std140 alone (glslang's reflection), that state no
// Vulkan binding, and whose layout lists them and reads back to the same bytes. A material that
// needs a stage the language lacks is refused with one diagnostic at the place that asked for it.
// The pixels are proven on OpenGL itself by the render suite (tests/render/opengl_render_test.cpp).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "layout/read_json.h"
#include "test_support.h"

namespace fenyx::test {
namespace {

using nlohmann::json;

struct Dialect {
  const char* target;
  const char* version;  // the first line of every file
  bool geometry, tessellation;
};
constexpr Dialect kDialects[] = {{"glsl410", "#version 410 core", true, true},
                                 {"glsl330", "#version 330 core", false, false},
                                 {"essl300", "#version 300 es", false, false}};

constexpr std::pair<const char*, const char*> kStageSuffixes[] = {{"vertex", ".vert.glsl"},
                                                                  {"tessellation_control", ".tesc.glsl"},
                                                                  {"tessellation_evaluation", ".tese.glsl"},
                                                                  {"geometry", ".geom.glsl"},
                                                                  {"fragment", ".frag.glsl"}};

// Reflected uniform name -> offset, from `glslangValidator -l -q` over the linked stages.
std::map<std::string, int> reflectedOffsets(const std::string& out) {
  std::map<std::string, int> offsets;
  const std::regex line(R"(^(\w+): offset (\d+), type)");
  std::istringstream in(out);
  bool inUniforms = false;
  for (std::string l; std::getline(in, l);) {
    if (l.starts_with("Uniform reflection:"))
      inUniforms = true;
    else if (l.starts_with("Uniform block reflection:"))
      inUniforms = false;
    std::smatch m;
    if (inUniforms && std::regex_search(l, m, line)) offsets[m[1]] = std::stoi(m[2]);
  }
  return offsets;
}

// Whether the material's stages (those of its Vulkan compile) all exist in the dialect.
bool fits(const fs::path& graph, const Dialect& d) {
  CompileOptions options;
  options.spirv = false;
  const CompileResult r = compileFile(graph.string(), options);
  if (!r.output) throw std::runtime_error(r.diags.format());
  for (Stage stage : r.output->layout.stages()) {
    if (stage == Stage::Compute) return false;
    if (stage == Stage::Geometry && !d.geometry) return false;
    if ((stage == Stage::TessControl || stage == Stage::TessEvaluation) && !d.tessellation) return false;
  }
  return true;
}

class OpenGlDialects : public ::testing::TestWithParam<std::tuple<fs::path, int>> {};

TEST_P(OpenGlDialects, LinkInGlslangAtTheLayoutsOffsets) {
  const auto& [graph, dialectIndex] = GetParam();
  const Dialect& d = kDialects[dialectIndex];
  const std::string stem = exampleName(graph);
  TempDir out;
  const ProcessResult c = fenyx({"compile", graph.string(), "-o", out.path().string(), "--target", d.target});
  if (!fits(graph, d)) {
    EXPECT_EQ(c.exitCode, 1) << c.err;
    EXPECT_NE(c.err.find(std::string("error: target '") + d.target + "': "), std::string::npos) << c.err;
    EXPECT_EQ(std::count(c.err.begin(), c.err.end(), '\n'), 1) << c.err;
    EXPECT_TRUE(fs::is_empty(out.path()));
    return;
  }
  ASSERT_EQ(c.exitCode, 0) << c.err;
  const std::string layoutText = readFile(out.path() / (stem + ".layout.json"));
  const json layout = json::parse(layoutText);
  // Every stage's file, listed under the target's key, and nothing else written.
  std::vector<std::string> argv{kGlslangValidator, "-l", "-q"};
  std::set<std::string> expected{stem + ".layout.json"};
  for (const json& s : layout.at("stages")) {
    std::string suffix;
    for (const auto& [name, sfx] : kStageSuffixes)
      if (s.at("stage") == name) suffix = sfx;
    const std::string file = stem + "." + d.target + suffix;
    EXPECT_EQ(s.value(d.target, ""), file);
    EXPECT_FALSE(s.contains("glsl") || s.contains("spirv_glsl") || s.contains("hlsl"));
    expected.insert(file);
    const std::string text = readFile(out.path() / file);
    EXPECT_TRUE(text.starts_with(std::string(d.version) + "\n")) << file;
    // OpenGL states no descriptor set, and before 4.20 / ES 3.10 no binding or member offset.
    for (const char* vulkanOnly : {"set =", "binding =", "offset =", "texture2D", "uniform sampler "})
      EXPECT_EQ(text.find(vulkanOnly), std::string::npos) << file << ": " << vulkanOnly;
    if (std::string(d.target) == "essl300") {
      EXPECT_NE(text.find("precision highp float;"), std::string::npos) << file;
    }
    argv.push_back((out.path() / file).string());
  }
  std::set<std::string> written;
  for (const auto& e : fs::directory_iterator(out.path())) written.insert(e.path().filename().string());
  EXPECT_EQ(written, expected);
  const ProcessResult linked = run(argv);
  ASSERT_EQ(linked.exitCode, 0) << "glslangValidator does not link the " << d.target << " stages:\n"
                                << linked.out << linked.err;
  // std140 alone puts each member the stages read where the layout says (padding members fill gaps).
  const std::map<std::string, int> offsets = reflectedOffsets(linked.out);
  size_t checked = 0;
  for (const json& b : layout.at("uniform_blocks")) {
    EXPECT_EQ(b.at("gl_binding"), b.at("binding")) << b.at("name");
    for (const json& m : b.at("members"))
      if (auto it = offsets.find(m.at("symbol").get<std::string>()); it != offsets.end()) {
        EXPECT_EQ(it->second, m.at("offset").get<int>()) << m.at("symbol");
        ++checked;
      }
  }
  EXPECT_GT(checked, 0u);
  for (size_t k = 0; k < layout.at("textures").size(); ++k) EXPECT_EQ(layout["textures"][k].at("gl_unit"), k);
  // The layout reads back and writes the same bytes.
  const LayoutReadResult back = readLayoutJson(layoutText);
  ASSERT_TRUE(back.layout) << back.error;
  EXPECT_EQ(layoutJson(*back.layout, back.fileBase), layoutText);
}

std::string paramName(const ::testing::TestParamInfo<std::tuple<fs::path, int>>& info) {
  return exampleName(std::get<0>(info.param)) + "_" + kDialects[std::get<1>(info.param)].target;
}

std::vector<fs::path> allExamples() {
  std::vector<fs::path> all = exampleMaterials();
  for (const fs::path& p : examplePostProcesses()) all.push_back(p);
  return all;
}

INSTANTIATE_TEST_SUITE_P(Examples, OpenGlDialects,
                         ::testing::Combine(::testing::ValuesIn(allExamples()), ::testing::Range(0, 3)),
                         paramName);

// A block whose members std140 would pack tighter than the layout (a float after a float2, a float2
// after an int): every member, used by the fragment stage, is reflected at its layout offset.
TEST(OpenGlDialectsPadding, MembersOfEveryTypeKeepTheirOffsets) {
  TempDir dir;
  writeFile(dir.path() / "padding.json", R"({
  "fenyx": 1, "name": "padding",
  "nodes": {
    "a": { "op": "parameter", "type": "float", "default": 0.5 },
    "b": { "op": "parameter", "type": "float3", "default": [0.1, 0.2, 0.3] },
    "c": { "op": "parameter", "type": "float2", "default": [0.4, 0.5] },
    "d": { "op": "parameter", "type": "float", "default": 0.25 },
    "e": { "op": "parameter", "type": "float4x4", "default": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1] },
    "f": { "op": "parameter", "type": "float3x3", "default": [1,0,0, 0,1,0, 0,0,1] },
    "g": { "op": "parameter", "type": "int", "default": 3 },
    "h": { "op": "parameter", "type": "float2", "default": [0.6, 0.7] },
    "k": { "op": "parameter", "type": "bool2", "default": [true, false] },
    "gf": { "op": "to_float", "inputs": { "a": "g" } },
    "kf": { "op": "to_float", "inputs": { "a": "k" } },
    "fb": { "op": "mul", "inputs": { "a": "f", "b": "b" } },
    "ch": { "op": "add", "inputs": { "a": "c", "b": "h" } },
    "chk": { "op": "add", "inputs": { "a": "ch", "b": "kf" } },
    "rgb": { "op": "combine", "inputs": { "x": "chk", "y": "d" } },
    "sum": { "op": "add", "inputs": { "a": "rgb", "b": "fb" } },
    "scaled": { "op": "multiply", "inputs": { "a": "sum", "b": "a" } },
    "shifted": { "op": "add", "inputs": { "a": "scaled", "b": "gf" } },
    "h4": { "op": "combine", "inputs": { "x": "shifted", "w": 1 } },
    "out": { "op": "mul", "inputs": { "a": "e", "b": "h4" } }
  },
  "output": "out"
})");
  for (const Dialect& d : kDialects) {
    SCOPED_TRACE(d.target);
    TempDir out;
    const ProcessResult c = fenyx(
        {"compile", (dir.path() / "padding.json").string(), "-o", out.path().string(), "--target", d.target});
    ASSERT_EQ(c.exitCode, 0) << c.err;
    const std::string prefix = (out.path() / (std::string("padding.") + d.target)).string();
    const ProcessResult linked =
        run({kGlslangValidator, "-l", "-q", prefix + ".vert.glsl", prefix + ".frag.glsl"});
    ASSERT_EQ(linked.exitCode, 0) << linked.out << linked.err;
    const std::map<std::string, int> offsets = reflectedOffsets(linked.out);
    const json layout = json::parse(readFile(out.path() / "padding.layout.json"));
    const json* material = nullptr;
    for (const json& b : layout.at("uniform_blocks"))
      if (b.at("name") == "FenyxMaterial") material = &b;
    ASSERT_NE(material, nullptr);
    ASSERT_EQ(material->at("members").size(), 9u);
    for (const json& m : material->at("members")) {
      const std::string symbol = m.at("symbol");
      ASSERT_TRUE(offsets.count(symbol)) << symbol << " is not reflected:\n" << linked.out;
      EXPECT_EQ(offsets.at(symbol), m.at("offset").get<int>()) << symbol;
    }
    // The gaps are filled with floats named after their offset, e.g. p_d (48) after p_c (32, 8 bytes).
    EXPECT_NE(readFile(prefix + ".frag.glsl").find("float fenyxMaterialPad40;"), std::string::npos);
  }
}

// Screen space keeps Vulkan's meaning (y down from the top-left corner): desktop GL moves
// gl_FragCoord's origin, ES flips it with the render target's height (a uniform the layout lists
// for essl300 only), and every dialect negates dFdy. The pixels: tests/render.
TEST(OpenGlDialectsScreenSpace, FragCoordAndDdyAreFlippedToVulkansConvention) {
  TempDir dir;
  writeFile(dir.path() / "screen.json", R"({
  "fenyx": 1, "name": "screen",
  "nodes": {
    "p": { "op": "frag_coord" },
    "uv": { "op": "texcoord" },
    "dy": { "op": "ddy", "inputs": { "a": "uv" } },
    "sum": { "op": "add", "inputs": { "a": "p", "b": "dy" } },
    "out": { "op": "combine", "inputs": { "x": "sum", "z": 0, "w": 1 } }
  },
  "output": "out"
})");
  TempDir out;
  const ProcessResult c = fenyx({"compile", (dir.path() / "screen.json").string(), "-o", out.path().string(),
                                 "--target", "glsl,glsl410,glsl330,essl300"});
  ASSERT_EQ(c.exitCode, 0) << c.err;
  const std::string vulkan = readFile(out.path() / "screen.frag.glsl");
  EXPECT_NE(vulkan.find("= dFdy("), std::string::npos);
  EXPECT_EQ(vulkan.find("origin_upper_left"), std::string::npos);
  for (const char* desktop : {"glsl410", "glsl330"}) {
    const std::string gl = readFile(out.path() / (std::string("screen.") + desktop + ".frag.glsl"));
    EXPECT_NE(gl.find("layout(origin_upper_left) in vec4 gl_FragCoord;"), std::string::npos) << desktop;
    EXPECT_NE(gl.find("= -dFdy("), std::string::npos) << desktop;
    EXPECT_NE(gl.find("gl_FragCoord.xy"), std::string::npos) << desktop;
  }
  const std::string es = readFile(out.path() / "screen.essl300.frag.glsl");
  EXPECT_NE(es.find("uniform float fenyxViewportHeight;"), std::string::npos);
  EXPECT_NE(es.find("vec2(gl_FragCoord.x, fenyxViewportHeight - gl_FragCoord.y)"), std::string::npos);
  EXPECT_NE(es.find("= -dFdy("), std::string::npos);
  const json layout = json::parse(readFile(out.path() / "screen.layout.json"));
  ASSERT_TRUE(layout.contains("gl_uniforms"));
  EXPECT_EQ(layout["gl_uniforms"][0]["name"], "fenyxViewportHeight");
  EXPECT_EQ(layout["gl_uniforms"][0]["value"], "viewport_height");
  // Without essl300 the layout has no such uniform.
  TempDir desktopOnly;
  ASSERT_EQ(fenyx({"compile", (dir.path() / "screen.json").string(), "-o", desktopOnly.path().string(),
                   "--target", "glsl410"})
                .exitCode,
            0);
  EXPECT_FALSE(json::parse(readFile(desktopOnly.path() / "screen.layout.json")).contains("gl_uniforms"));
}

// mix(x, y, bvec) takes float vectors only before GLSL 4.50 and ES 3.10: a per-component select of
// int or bool vectors is written component by component in every dialect (440 for Vulkan too), and
// glslang takes it.
TEST(OpenGlDialectsSelect, IntegerAndBoolVectorsArePickedPerComponent) {
  TempDir dir;
  writeFile(dir.path() / "select.json", R"({
  "fenyx": 1, "name": "select",
  "nodes": {
    "a": { "op": "parameter", "type": "int3", "default": [1, 2, 3] },
    "b": { "op": "parameter", "type": "int3", "default": [4, 5, 6] },
    "c": { "op": "parameter", "type": "bool3", "default": [true, false, true] },
    "s": { "op": "select", "inputs": { "condition": "c", "a": "a", "b": "b" } },
    "f": { "op": "to_float", "inputs": { "a": "s" } },
    "bs": { "op": "select", "inputs": { "condition": "c", "a": "c", "b": [false, true, false] } },
    "bf": { "op": "to_float", "inputs": { "a": "bs" } },
    "sum": { "op": "add", "inputs": { "a": "f", "b": "bf" } },
    "out": { "op": "combine", "inputs": { "x": "sum", "w": 1 } }
  },
  "output": "out"
})");
  TempDir out;
  const ProcessResult c = fenyx({"compile", (dir.path() / "select.json").string(), "-o", out.path().string(),
                                 "--target", "glsl,glsl410,glsl330,essl300"});
  ASSERT_EQ(c.exitCode, 0) << c.err;
  for (const char* target : {"glsl", "glsl410", "glsl330", "essl300"}) {
    const std::string text = readFile(
        out.path() / (std::string("select.") +
                      (target == std::string("glsl") ? "" : std::string(target) + ".") + "frag.glsl"));
    EXPECT_NE(text.find("ivec3(p_c.x ? p_a.x : p_b.x, p_c.y ? p_a.y : p_b.y, p_c.z ? p_a.z : p_b.z)"),
              std::string::npos)
        << target;
    EXPECT_EQ(text.find("mix("), std::string::npos) << target;
  }
}

// The default targets write what they wrote before the dialects existed: no gl_ field, no file.
TEST(OpenGlDialectsDefault, TheDefaultLayoutHasNoOpenGlFields) {
  TempDir out;
  ASSERT_EQ(fenyx({"compile", (graphsDir() / "textured.json").string(), "-o", out.path().string()}).exitCode,
            0);
  const std::string layout = readFile(out.path() / "textured.layout.json");
  EXPECT_EQ(layout.find("gl_"), std::string::npos);
  EXPECT_EQ(layout.find("glsl410"), std::string::npos);
}

}  // namespace
}  // namespace fenyx::test
