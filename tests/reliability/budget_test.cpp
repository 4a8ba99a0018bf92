// Round 2 (docs/reliability.md sections 3 and 8): work whose cost grows faster than its input is
// bounded by one budget per kind (compiler/driver/budgets.h), checked before the work starts and refused
// with a diagnostic that names the budget (exit 1); and the peak memory of a CPU render is what
// the documentation says per pixel.
#include <gtest/gtest.h>

#include <regex>

#include "driver/budgets.h"
#include "driver/compile.h"
#include "spirv/spirv.h"
#include "support.h"

namespace fenyx::reliability {
namespace {

const fs::path kSeed = kSourceDir / "graphs" / "seed_phong.json";

bool mentions(const std::string& err, const std::string& text) {
  return err.find(text) != std::string::npos;
}

const std::string kOverBudget = "over the budget of " + std::to_string(budgets::kMaxIrInstructions);

// `count` sin nodes inside a light_sum: each is repeated once per static light when unrolled.
std::string perLightChain(size_t count) {
  std::string s = R"({"fenyx":1,"name":"lit","nodes":{"d":{"op":"light_diffuse"})";
  for (size_t i = 0; i < count; ++i)
    s += ",\"s" + std::to_string(i) + "\":{\"op\":\"sin\",\"inputs\":{\"a\":\"" +
         (i ? "s" + std::to_string(i - 1) : std::string("d")) + "\"}}";
  s += ",\"sum\":{\"op\":\"light_sum\",\"inputs\":{\"value\":\"s" + std::to_string(count - 1) +
       "\"}},\"u\":{\"op\":\"unlit\",\"inputs\":{\"color\":\"sum\"}}},\"output\":\"u\"}";
  return s;
}

std::string sceneWithLights(const std::string& material, int lights, const std::string& extra = "") {
  std::string s =
      R"({"fenyx": 1, "material": ")" + material + R"(", "mesh": "plane", "width": 16, "height": 16)" +
      R"(, "camera": {"eye": [0, 0, 4], "perspective": {"fov_y_deg": 45}})" + extra + R"(, "lights": [)";
  for (int i = 0; i < lights; ++i)
    s += std::string(i ? "," : "") + R"({"type": "directional", "direction": [0, 0, -1]})";
  return s + "]}";
}

TEST(Round2Budgets, StaticLightUnrollingIsRefusedBeforeItStarts) {
  TempDir dir;
  writeFile(dir / "lit.json", perLightChain(8000));  // 8,000 x 64 lights: over 400,000
  const std::string scene = (dir / "s.scene.json").string();
  writeFile(scene, sceneWithLights("lit.json", 64));
  ChildResult r =
      run({kFenyx, "compile", (dir / "lit.json").string(), "--scene", scene, "-o", dir.path().string()});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  ASSERT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_TRUE(mentions(r.err, "with 64 static lights")) << r.err;
  EXPECT_TRUE(mentions(r.err, kOverBudget)) << r.err;
  EXPECT_FALSE(fs::exists(dir / "lit.layout.json"));
  // render --lights static compiles the same unrolled shader; the CPU reference does that work
  // per pixel (each light_sum block once per light), so the same budget bounds it.
  for (const char* via : {"glsl", "cpu"}) {
    ChildResult render = run({kFenyx, "render", scene, "--via", via, "-o", (dir / "s.png").string()});
    EXPECT_EQ(render.exitCode, 1) << via << ": " << render.err;
    EXPECT_TRUE(mentions(render.err, kOverBudget)) << render.err;
    EXPECT_FALSE(fs::exists(dir / "s.png"));
  }

  // The count itself: the light block once per light, the rest once.
  DiagnosticList diags;
  std::optional<Material> m = loadMaterial((dir / "lit.json").string(), diags);
  ASSERT_TRUE(m) << diags.format();
  const uint64_t one = budgets::unrolledInstructionCount(m->module, 1);
  const uint64_t two = budgets::unrolledInstructionCount(m->module, 2);
  EXPECT_EQ(one, m->module.insts.size());
  EXPECT_GE(two - one, 8000u);
  EXPECT_EQ(budgets::unrolledInstructionCount(m->module, 64), one + 63 * (two - one));
}

// Each object of a scene may cover every pixel: the CPU budget adds up their work, so two objects
// of a material that one object's render stays under are refused before the render starts.
TEST(Round2Budgets, CpuWorkIsSummedOverTheObjects) {
  TempDir dir;
  writeFile(dir / "lit.json", perLightChain(2000));
  DiagnosticList diags;
  std::optional<Material> m = loadMaterial((dir / "lit.json").string(), diags);
  ASSERT_TRUE(m) << diags.format();
  const uint64_t perPixel = budgets::unrolledInstructionCount(m->module, 1);
  const uint64_t width = 16384, height = budgets::kMaxCpuRenderWork / (width * perPixel);
  ASSERT_GE(height, 1u);
  budgets::CpuRenderWork one;
  one.pixels = width * height;
  one.fragmentInstructions = perPixel;
  ASSERT_FALSE(budgets::cpuRenderOverBudget(one)) << "one object is within the budget";
  const std::string object = R"({"material": "lit.json", "mesh": "plane"})";
  const std::string scene = (dir / "s.scene.json").string();
  writeFile(scene, R"({"fenyx": 1, "objects": [)" + object + ", " + object + R"(], "width": )" +
                       std::to_string(width) + R"(, "height": )" + std::to_string(height) +
                       R"(, "camera": {"eye": [0, 0, 4], "perspective": {"fov_y_deg": 45}},)" +
                       R"( "lights": [{"type": "directional", "direction": [0, 0, -1]}]})");
  ChildResult r = run({kFenyx, "render", scene, "--via", "cpu", "-o", (dir / "s.png").string()});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_TRUE(mentions(r.err, std::to_string(2 * perPixel) + " fragment instructions")) << r.err;
  EXPECT_TRUE(mentions(r.err, "over the budget of")) << r.err;
  EXPECT_FALSE(fs::exists(dir / "s.png"));
}

// `terms` view_direction nodes added up in a chain (2 x terms nodes): each term is several
// instructions once expanded (world position, eye, subtract, normalize), about 5 with its add.
std::string viewDirectionSum(size_t terms) {
  std::string s = R"({"fenyx":1,"name":"wide","nodes":{"a0":{"op":"view_direction"})";
  for (size_t i = 1; i < terms; ++i)
    s += ",\"v" + std::to_string(i) + "\":{\"op\":\"view_direction\"},\"a" + std::to_string(i) +
         "\":{\"op\":\"add\",\"inputs\":{\"a\":\"a" + std::to_string(i - 1) + "\",\"b\":\"v" +
         std::to_string(i) + "\"}}";
  s += ",\"c\":{\"op\":\"combine\",\"inputs\":{\"x\":\"a" + std::to_string(terms - 1) +
       "\",\"y\":1}},\"u\":{\"op\":\"unlit\",\"inputs\":{\"color\":\"c\"}}},\"output\":\"u\"}";
  return s;
}

TEST(Round2Budgets, ExpandedIrIsBounded) {
  // Nodes within the node limit whose standard-library expansion is not.
  TempDir dir;
  writeFile(dir / "wide.json", viewDirectionSum(90000));  // 180,000 nodes; about 450,000 instructions
  ChildResult r = run({kFenyx, "check", (dir / "wide.json").string()});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_TRUE(mentions(r.err, "IR instructions")) << r.err;
  EXPECT_TRUE(mentions(r.err, kOverBudget)) << r.err;
}

// Issue 17 target 4: a 100,000-node graph whose ops expand to more than two instructions a node
// on average fits the budget (bench/README.md, "Scale", times its compile).
TEST(Round2Budgets, HundredThousandNodesFitTheBudget) {
  TempDir dir;
  writeFile(dir / "wide.json", viewDirectionSum(50000));  // 100,001 nodes
  DiagnosticList diags;
  std::optional<Material> m = loadMaterial((dir / "wide.json").string(), diags);
  ASSERT_TRUE(m) << diags.format();
  EXPECT_GT(m->module.insts.size(), 2 * 100000u) << "the graph should expand past two instructions a node";
  EXPECT_LE(m->module.insts.size(), budgets::kMaxIrInstructions);
}

TEST(Round2Budgets, TessellationIsRefusedBeforeItStarts) {
  TempDir dir;
  std::string text = readFile(kSeed);
  text.insert(text.rfind('}'), R"(, "tessellation": {"factor": 64})");
  writeFile(dir / "t.json", text);
  const std::string scene = (dir / "t.scene.json").string();
  // The built-in sphere (4,096 triangles) at factor 64: 16.8 million triangles.
  writeFile(scene, std::regex_replace(sceneWithLights("t.json", 1), std::regex("\"plane\""), "\"sphere\""));
  for (const char* via : {"cpu", "glsl"}) {
    ChildResult r = run({kFenyx, "render", scene, "--via", via, "-o", (dir / "t.png").string()});
    EXPECT_EQ(r.exitCode, 1) << via << ": " << r.err;
    EXPECT_TRUE(mentions(r.err, "/mesh: error: tessellating the mesh's")) << r.err;
    EXPECT_TRUE(mentions(r.err, "over the budget of 4194304")) << r.err;
    EXPECT_FALSE(fs::exists(dir / "t.png"));
  }
}

TEST(Round2Budgets, SceneTexelBudgetIsCheckedFromTheHeader) {
  TempDir dir;
  // A header declaring 16384 x 16384 (a gigabyte decoded) and no pixel data at all.
  auto be32 = [](uint32_t v) { return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; };
  std::string png = "\x89PNG\r\n\x1a\n";
  png += be32(13) + "IHDR" + be32(16384) + be32(16384) + std::string("\x08\x06\x00\x00\x00", 5) + be32(0);
  writeFile(dir / "huge.png", png);
  writeFile(dir / "m.json", R"({"fenyx": 1, "name": "m", "nodes": {
    "t": {"op": "parameter", "type": "texture2d", "default": "huge.png"},
    "uv": {"op": "texcoord"}, "s": {"op": "sample", "inputs": {"texture": "t", "uv": "uv"}},
    "u": {"op": "unlit", "inputs": {"color": "s"}}}, "output": "u"})");
  const std::string scene = (dir / "s.scene.json").string();
  writeFile(scene, sceneWithLights("m.json", 0));
  ChildResult r = run({kFenyx, "render", scene, "--via", "cpu", "-o", (dir / "s.png").string()});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_TRUE(mentions(r.err, "texture budget (67108864 texels")) << r.err;
  EXPECT_FALSE(mentions(r.err, "corrupt")) << r.err;
}

// The child's peak resident memory, as `fenyx render` reports it with FENYX_STATS (VmHWM:
// counted from its exec; wait4's ru_maxrss would include this test process's memory at the fork).
double peakBytes(const ChildResult& r) {
  const std::string key = "fenyx: peak memory:";
  const size_t at = r.err.find(key);
  if (at == std::string::npos) return -1;
  return double(std::stoull(r.err.substr(at + key.size()))) * 1024.0;  // "  123456 kB"
}

TEST(Round2Budgets, CpuRenderPeakMemoryPerPixel) {
  if (builtWithSanitizer()) GTEST_SKIP() << "a sanitizer's allocator changes the figures";
  TempDir dir;
  auto renderAt = [&](uint32_t size) {
    const std::string scene = (dir / ("s" + std::to_string(size) + ".scene.json")).string();
    writeFile(
        scene,
        R"({"fenyx": 1, "material": ")" + kSeed.string() + R"(", "mesh": "plane", "width": )" +
            std::to_string(size) + R"(, "height": )" + std::to_string(size) +
            R"(, "camera": {"eye": [0, 0, 40], "perspective": {"fov_y_deg": 45}}, "lights": [{"type": "directional", "direction": [0, 0, -1]}]})");
    ChildOptions o;
    o.env = {{"FENYX_STATS", "1"}};
    const ChildResult r = run({kFenyx, "render", scene, "--via", "cpu", "-o", (dir / "o.png").string(),
                               "--allow-path", kSeed.parent_path().string()},
                              o);
    EXPECT_EQ(r.exitCode, 0) << size << ": " << r.err;
    EXPECT_GT(peakBytes(r), 0) << r.err;
    return peakBytes(r);
  };
  const double small = renderAt(64), large = renderAt(2048);
  const double perPixel = (large - small) / (2048.0 * 2048.0 - 64.0 * 64.0);
  // Within a quarter of the documented figure, either way.
  EXPECT_LT(perPixel, double(budgets::kCpuRenderBytesPerPixel) * 1.25) << perPixel << " bytes per pixel";
  EXPECT_GT(perPixel, double(budgets::kCpuRenderBytesPerPixel) * 0.75) << perPixel << " bytes per pixel";
}

// Issue 17 target 5 (bench/README.md, "Peak memory"): a large graph's GLSL and HLSL fragment
// stages (sources over kLargeStageSourceBytes) compile one after the other, so two threads in one
// process peak no higher than one thread does; compiled at once, they peaked some 30% higher.
TEST(Round2Budgets, LargeStagesCompileOneAtATime) {
  if (builtWithSanitizer()) GTEST_SKIP() << "a sanitizer's allocator changes the figures";
  std::string s =
      R"({"fenyx":1,"name":"chain","nodes":{"p":{"op":"world_position"},"s0":{"op":"sin","inputs":{"a":"p"}})";
  const int links = 4000;  // 8,001 nodes: each stage's source is about 1 MiB
  for (int i = 1; i <= links; ++i) {
    const std::string id = std::to_string(i), prev = "s" + std::to_string(i - 1);
    s += ",\"a" + id + "\":{\"op\":\"add\",\"inputs\":{\"a\":\"" + prev + "\",\"b\":\"p\"}}";
    s += ",\"s" + id + "\":{\"op\":\"sin\",\"inputs\":{\"a\":\"a" + id + "\"}}";
  }
  s += ",\"c\":{\"op\":\"combine\",\"inputs\":{\"x\":\"s" + std::to_string(links) +
       "\",\"w\":1}},\"u\":{\"op\":\"unlit\",\"inputs\":{\"color\":\"c\"}}},\"output\":\"u\"}";
  TempDir dir;
  writeFile(dir / "chain.json", s);
  auto peakWith = [&](const char* jobs) {
    ChildOptions o;
    o.env = {{"FENYX_STATS", "1"}, {"FENYX_HELPER", "0"}};  // both languages in this one process
    const ChildResult r =
        run({kFenyx, "compile", (dir / "chain.json").string(), "-j", jobs, "-o", dir.path().string()}, o);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_GT(peakBytes(r), 0) << r.err;
    return peakBytes(r);
  };
  const double one = peakWith("1"), two = peakWith("2");
  ASSERT_GT(fs::file_size(dir / "chain.frag.glsl"), kLargeStageSourceBytes);
  ASSERT_GT(fs::file_size(dir / "chain.ps.hlsl"), kLargeStageSourceBytes);
  EXPECT_LT(two, one * 1.1) << "-j 1: " << one << " bytes, -j 2: " << two << " bytes";
}

}  // namespace
}  // namespace fenyx::reliability
