// HLSL that D3D's own compilers take (issue 16 item 3; docs/formats.md, "HLSL for D3D compilers").
// FXC and DXC do not run here, so what they need is asserted on the HLSL `fenyx compile` writes for
// every example graph (materials with geometry and tessellation stages, and the post-process's
// compute stage): no `[[` attribute outside an `#ifdef __spirv__` block (FXC does not parse `[[`),
// every file compiles through glslangValidator both with and without -D__spirv__, the registers
// alone give the layout's bindings (binding = register number, set = space: glslang's default),
// with the define the modules' reflection is the layout's (checkLayoutParity), and without it the
// stages still agree on their varyings (declaration order numbers them; D3D links by semantic).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "test_support.h"

namespace fenyx::test {
namespace {

using nlohmann::json;

// The lines of an HLSL source that some compiler without __spirv__ reads: outside every
// `#ifdef __spirv__` block, and inside its `#else` branch.
std::vector<std::string> unguardedLines(const std::string& source) {
  std::vector<std::string> lines;
  std::vector<bool> guarded;  // one per open #if: whether it hides its lines from D3D
  size_t start = 0;
  while (start < source.size()) {
    size_t end = source.find('\n', start);
    if (end == std::string::npos) end = source.size();
    const std::string line = source.substr(start, end - start);
    start = end + 1;
    if (line.starts_with("#ifdef __spirv__")) {
      guarded.push_back(true);
    } else if (line.starts_with("#if")) {
      guarded.push_back(false);
    } else if (line.starts_with("#else") && !guarded.empty()) {
      guarded.back() = false;  // #ifndef-like branches are not generated: the else branch is D3D's
    } else if (line.starts_with("#endif") && !guarded.empty()) {
      guarded.pop_back();
    } else if (std::find(guarded.begin(), guarded.end(), true) == guarded.end()) {
      lines.push_back(line);
    }
  }
  return lines;
}

TEST(HlslPortability, TheGuardScannerSeesAttributesOutsideTheGuard) {
  const std::string source =
      "#ifdef __spirv__\n#define A [[vk::location(5)]]\n#else\n[[outside]] int b;\n#endif\n[[x]] int c;\n";
  const std::vector<std::string> lines = unguardedLines(source);
  EXPECT_EQ(lines, (std::vector<std::string>{"[[outside]] int b;", "[[x]] int c;"}));
}

// The HLSL files `fenyx compile` wrote, by glslangValidator stage name, and the stage names the
// layout and the .spv files use.
struct HlslStage {
  const char* suffix;     // NAME.vs.hlsl
  const char* shortName;  // -S vert, NAME.hlsl.vert.spv
  const char* layoutName;
};
constexpr HlslStage kHlslStages[] = {{".vs.hlsl", "vert", "vertex"},
                                     {".ps.hlsl", "frag", "fragment"},
                                     {".gs.hlsl", "geom", "geometry"},
                                     {".hs.hlsl", "tesc", "tessellation_control"},
                                     {".ds.hlsl", "tese", "tessellation_evaluation"},
                                     {".cs.hlsl", "comp", "compute"}};

bool listsStage(const json& entry, const std::string& stage) {
  for (const json& s : entry.at("stages"))
    if (s == stage) return true;
  return false;
}

// name -> [set, binding] of what the layout gives one stage: blocks by name, the others by symbol.
json layoutBindings(const json& layout, const std::string& stage) {
  json out = json::object();
  for (const char* kind : {"uniform_blocks", "textures", "samplers", "storage_images"})
    for (const json& e : layout.value(kind, json::array()))
      if (listsStage(e, stage))
        out[std::string(kind) + " " + e.value("symbol", e.at("name").get<std::string>())] = {e.at("set"),
                                                                                             e.at("binding")};
  return out;
}

// The same from spirv-cross's reflection of a module; and its stage inputs and outputs.
struct Reflected {
  json bindings = json::object();
  json inputs = json::object(), outputs = json::object();  // location -> type
};
Reflected reflect(const fs::path& spv) {
  const ProcessResult r = run({kSpirvCross, spv.string(), "--reflect"});
  if (r.exitCode != 0)
    throw std::runtime_error("spirv-cross --reflect failed on " + spv.string() + ":\n" + r.err);
  const json j = json::parse(r.out);
  Reflected out;
  for (const auto& [reflectedKind, kind] :
       {std::pair{"ubos", "uniform_blocks"}, std::pair{"separate_images", "textures"},
        std::pair{"separate_samplers", "samplers"}, std::pair{"images", "storage_images"}})
    for (const json& e : j.value(reflectedKind, json::array()))
      out.bindings[std::string(kind) + " " + e.at("name").get<std::string>()] = {e.at("set"),
                                                                                 e.at("binding")};
  for (const json& i : j.value("inputs", json::array()))
    out.inputs[std::to_string(i.at("location").get<int>())] = i.at("type");
  for (const json& o : j.value("outputs", json::array()))
    out.outputs[std::to_string(o.at("location").get<int>())] = o.at("type");
  return out;
}

// glslangValidator on one HLSL file, as docs/formats.md tells an engine to run it.
void compileHlsl(const fs::path& source, const HlslStage& stage, bool spirvDefine, const fs::path& spv) {
  std::vector<std::string> argv{kGlslangValidator, "-V", "-D", "-e", "main", "-S", stage.shortName};
  if (spirvDefine) argv.push_back("-D__spirv__");
  argv.insert(argv.end(), {source.string(), "-o", spv.string()});
  const ProcessResult r = run(argv);
  ASSERT_EQ(r.exitCode, 0) << "glslangValidator " << (spirvDefine ? "-D__spirv__ " : "") << "rejects "
                           << source.filename() << ":\n"
                           << r.out << r.err;
}

class HlslPortability : public ::testing::TestWithParam<fs::path> {};

TEST_P(HlslPortability, CompilesForD3DAndForSpirv) {
  TempDir out, without;
  const std::string stem = exampleName(GetParam());
  const ProcessResult c = fenyx({"compile", GetParam().string(), "-o", out.path().string()});
  ASSERT_EQ(c.exitCode, 0) << c.err;
  const json layout = json::parse(readFile(out.path() / (stem + ".layout.json")));
  std::map<std::string, Reflected> plain;  // compiled without the define, by stage
  for (const HlslStage& stage : kHlslStages) {
    const fs::path source = out.path() / (stem + stage.suffix);
    if (!fs::exists(source)) continue;
    SCOPED_TRACE(source.filename().string());
    const std::string text = readFile(source);
    // Registers, no Vulkan attribute: FXC's syntax.
    for (const std::string& line : unguardedLines(text))
      EXPECT_EQ(line.find("[["), std::string::npos) << "outside #ifdef __spirv__: " << line;
    EXPECT_EQ(text.find("vk::binding"), std::string::npos);
    // Both ways through glslang. With the define the module replaces the in-process one, so
    // checkLayoutParity below judges what an engine's own glslang (or DXC -spirv) would make.
    const fs::path withSpv = out.path() / (stem + ".hlsl." + stage.shortName + ".spv");
    const fs::path plainSpv = without.path() / (stem + ".hlsl." + stage.shortName + ".spv");
    ASSERT_NO_FATAL_FAILURE(compileHlsl(source, stage, true, withSpv));
    ASSERT_NO_FATAL_FAILURE(compileHlsl(source, stage, false, plainSpv));
    // The registers give the bindings whether or not the define is there.
    const json want = layoutBindings(layout, stage.layoutName);
    EXPECT_EQ(reflect(withSpv).bindings, want) << "with -D__spirv__";
    plain[stage.shortName] = reflect(plainSpv);
    EXPECT_EQ(plain[stage.shortName].bindings, want) << "without -D__spirv__";
  }
  ASSERT_FALSE(plain.empty());
  if (plain.count("vert")) checkLayoutParity(out.path(), stem);  // materials (not the post-process)
  // Without the define, each stage's outputs are the next one's inputs: declaration order numbers
  // both sides alike.
  const Reflected* before = nullptr;
  for (const char* stage : {"vert", "tesc", "tese", "geom", "frag"}) {
    if (!plain.count(stage)) continue;
    if (before) {
      EXPECT_EQ(before->outputs, plain.at(stage).inputs) << "into " << stage;
    }
    before = &plain.at(stage);
  }
}

// The layout states each register, and it is the binding: t3 for a texture at binding 3, s4 for its
// sampler at 4 (formats: texture parameter k at 3 + 2k, its sampler at 4 + 2k).
TEST(HlslPortability, EveryRegisterIsItsBinding) {
  TempDir out;
  const ProcessResult c =
      fenyx({"compile", (graphsDir() / "brick_wall.json").string(), "-o", out.path().string()});
  ASSERT_EQ(c.exitCode, 0) << c.err;
  const json layout = json::parse(readFile(out.path() / "brick_wall.layout.json"));
  ASSERT_EQ(layout.at("textures").size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(layout["textures"][k]["hlsl_register"], "t" + std::to_string(3 + 2 * k));
    EXPECT_EQ(layout["samplers"][k]["hlsl_register"], "s" + std::to_string(4 + 2 * k));
  }
  const std::string ps = readFile(out.path() / "brick_wall.ps.hlsl");
  for (const auto& [kind, letter] :
       {std::pair{"uniform_blocks", "b"}, std::pair{"textures", "t"}, std::pair{"samplers", "s"}})
    for (const json& e : layout.at(kind)) {
      const std::string reg = letter + std::to_string(e.at("binding").get<int>());
      EXPECT_EQ(e.at("hlsl_register"), reg) << kind;
      if (listsStage(e, "fragment")) {
        EXPECT_NE(ps.find(" : register(" + reg + ")"), std::string::npos) << kind << " " << reg;
      }
    }
}

// FXC's samplers end at s15: texture parameter k's sampler is s(4 + 2k), so the seventh (k = 6,
// s16) is past it, and its line says so; the sixth's (s14) is not. The file still compiles.
TEST(HlslPortability, SamplersPastFxcsRangeAreMarked) {
  TempDir dir;
  fs::copy_file(graphsDir() / "textures" / "checker.png", dir.path() / "checker.png");
  const int kTextures = 7;
  std::string nodes = R"("uv": { "op": "texcoord" })", sum;
  for (int k = 0; k < kTextures; ++k) {
    const std::string t = "t" + std::to_string(k), s = "s" + std::to_string(k);
    nodes += ",\n\"" + t + R"(": { "op": "parameter", "type": "texture2d", "default": "checker.png" })";
    nodes += ",\n\"" + s + R"(": { "op": "sample", "inputs": { "texture": ")" + t + R"(", "uv": "uv" } })";
    if (k == 0) {
      sum = s;
    } else {
      const std::string a = "a" + std::to_string(k);
      nodes +=
          ",\n\"" + a + R"(": { "op": "add", "inputs": { "a": ")" + sum + R"(", "b": ")" + s + R"(" } })";
      sum = a;
    }
  }
  writeFile(dir.path() / "many.json",
            R"({"fenyx": 1, "name": "many", "nodes": {)" + nodes + R"(}, "output": ")" + sum + R"("})");
  const ProcessResult c = fenyx({"compile", (dir.path() / "many.json").string(), "-o", dir.path().string()});
  ASSERT_EQ(c.exitCode, 0) << c.err;
  const std::string ps = readFile(dir.path() / "many.ps.hlsl");
  for (int k = 0; k < kTextures; ++k) {
    const uint32_t sampler = 4 + 2 * uint32_t(k);
    const std::string line =
        "SamplerState s_t" + std::to_string(k) + " : register(s" + std::to_string(sampler) + ");";
    const size_t at = ps.find(line);
    ASSERT_NE(at, std::string::npos) << line << "\n" << ps;
    const std::string rest = ps.substr(at + line.size(), ps.find('\n', at) - at - line.size());
    EXPECT_EQ(rest.find("past FXC's range") != std::string::npos, sampler > 15) << line << rest;
  }
  ASSERT_NO_FATAL_FAILURE(
      compileHlsl(dir.path() / "many.ps.hlsl", kHlslStages[1], true, dir.path() / "a.spv"));
  ASSERT_NO_FATAL_FAILURE(
      compileHlsl(dir.path() / "many.ps.hlsl", kHlslStages[1], false, dir.path() / "b.spv"));
}

std::vector<fs::path> allExamples() {
  std::vector<fs::path> all = exampleMaterials();
  for (const fs::path& p : examplePostProcesses()) all.push_back(p);
  return all;
}

std::string nameOf(const ::testing::TestParamInfo<fs::path>& info) {
  return exampleName(info.param);
}

INSTANTIATE_TEST_SUITE_P(Examples, HlslPortability, ::testing::ValuesIn(allExamples()), nameOf);

}  // namespace
}  // namespace fenyx::test
