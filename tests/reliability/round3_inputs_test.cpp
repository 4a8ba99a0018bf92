// Round 3 (docs/reliability.md section 9), items 2 to 6: the texture budget blames the textures at
// fault, judged from every PNG's header before anything is decoded; CPU renders have a budget of
// work; messages about files a document names quote them as written; --allow-path must name an
// existing folder; render checks its output path before it renders.
#include <gtest/gtest.h>

#include "driver/budgets.h"
#include "driver/compile.h"
#include "image/png.h"
#include "scene/file_io.h"
#include "scene/scene.h"
#include "support.h"

namespace fenyx::reliability {
namespace {

const fs::path kSeed = kSourceDir / "graphs" / "seed_phong.json";

bool mentions(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A PNG that is only a signature and an IHDR declaring width x height: enough for the header
// check; decoding it would fail ("corrupt png"), so a test that sees no such message knows that
// nothing was decoded.
std::string headerOnlyPng(uint32_t width, uint32_t height) {
  auto be32 = [](uint32_t v) { return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; };
  return "\x89PNG\r\n\x1a\n" + be32(13) + "IHDR" + be32(width) + be32(height) +
         std::string("\x08\x06\x00\x00\x00", 5) + be32(0);
}

// A material that samples three texture parameters, a, b and c, whose defaults are a.png, b.png, c.png.
const char* kThreeTextures = R"({"fenyx": 1, "name": "m", "nodes": {
  "a": {"op": "parameter", "type": "texture2d", "default": "a.png"},
  "b": {"op": "parameter", "type": "texture2d", "default": "b.png"},
  "c": {"op": "parameter", "type": "texture2d", "default": "c.png"},
  "uv": {"op": "texcoord"},
  "sa": {"op": "sample", "inputs": {"texture": "a", "uv": "uv"}},
  "sb": {"op": "sample", "inputs": {"texture": "b", "uv": "uv"}},
  "sc": {"op": "sample", "inputs": {"texture": "c", "uv": "uv"}},
  "ab": {"op": "add", "inputs": {"a": "sa", "b": "sb"}},
  "abc": {"op": "add", "inputs": {"a": "ab", "b": "sc"}},
  "u": {"op": "unlit", "inputs": {"color": "abc"}}}, "output": "u"})";

std::string scene(const std::string& material, const std::string& extra = "", uint32_t size = 16,
                  int lights = 0) {
  std::string s = R"({"fenyx": 1, "material": ")" + material + R"(", "mesh": "plane", "width": )" +
                  std::to_string(size) + R"(, "height": )" + std::to_string(size) +
                  R"(, "camera": {"eye": [0, 0, 4], "perspective": {"fov_y_deg": 45}})" + extra +
                  R"(, "lights": [)";
  for (int i = 0; i < lights; ++i)
    s += std::string(i ? "," : "") + R"({"type": "directional", "direction": [0, 0, -1]})";
  return s + "]}";
}

// Item 2. b (scene override, 8192 x 8192: the whole budget) comes before a (4096 x 4096) in
// decoding order; decoding in order and blaming whichever crossed the sum blamed a. Judged from
// the headers, b is the texture at fault: without it the rest fit. Nothing is decoded.
TEST(Round3Textures, TexelBudgetBlamesTheTexturesAtFault) {
  TempDir dir;
  writeFile(dir / "m.json", kThreeTextures);
  writeFile(dir / "a.png", headerOnlyPng(4096, 4096));
  writeFile(dir / "big.png", headerOnlyPng(8192, 8192));
  writeFile(dir / "c.png", headerOnlyPng(16, 16));
  writeFile(dir / "b.png", headerOnlyPng(16, 16));
  const std::string s = (dir / "s.scene.json").string();
  writeFile(s, scene("m.json", R"(, "parameters": {"b": "big.png"})"));
  for (const char* via : {"cpu", "glsl"}) {
    SCOPED_TRACE(via);
    const ChildResult r = run({kFenyx, "render", s, "--via", via, "-o", (dir / "o.png").string()});
    EXPECT_EQ(r.exitCode, 1) << r.err;
    ASSERT_EQ(lines(r.err).size(), 1u) << r.err;
    EXPECT_TRUE(
        r.err.starts_with(s +
                          ": /parameters/b: error: texture 'big.png': png is 8192x8192 (67108864 texels), "
                          "the largest of the scene's 3 textures, which have 83886336 texels together, "
                          "over the texture budget (67108864 texels"))
        << r.err;
    EXPECT_FALSE(mentions(r.err, "corrupt")) << r.err;  // judged from the headers: nothing decoded
    EXPECT_FALSE(fs::exists(dir / "o.png"));
  }
  // Two textures over it together, a graph default among them: the larger one is named, at the
  // graph's place; the one left fits.
  writeFile(dir / "a.png", headerOnlyPng(8192, 8192));
  writeFile(dir / "big.png", headerOnlyPng(6000, 6000));
  const ChildResult r = run({kFenyx, "render", s, "--via", "cpu", "-o", (dir / "o.png").string()});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  ASSERT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_TRUE(r.err.starts_with((dir / "m.json").string() +
                                ": /nodes/a/default: error: texture 'a.png': png is 8192x8192"))
      << r.err;
}

// The budget is the whole scene's: every object decodes its own textures, so 32 objects naming one
// 8192 x 8192 PNG took 8.7 GB. The second object's texture alone fits, but not beside the texels
// the first object decoded: it is refused at its place, and the message says how many those were.
TEST(Round3Textures, TheBudgetIsSharedByTheScenesObjects) {
  TempDir dir;
  writeFile(dir / "t.json", R"({"fenyx": 1, "name": "t", "nodes": {
    "map": {"op": "parameter", "type": "texture2d", "default": "small.png"},
    "uv": {"op": "texcoord"},
    "s": {"op": "sample", "inputs": {"texture": "map", "uv": "uv"}},
    "u": {"op": "unlit", "inputs": {"color": "s"}}}, "output": "u"})");
  Image big;  // 4096 x 4096, all one colour: it compresses to a few kilobytes
  big.width = big.height = 4096;
  big.rgba.assign(size_t(4096) * 4096 * 4, 200);
  std::string error;
  ASSERT_TRUE(writePng((dir / "big.png").string(), big, error)) << error;
  writeFile(dir / "small.png", headerOnlyPng(16, 16));
  writeFile(dir / "wide.png", headerOnlyPng(8192, 7000));  // 57,344,000 texels: alone within it
  const std::string s = (dir / "s.scene.json").string();
  writeFile(
      s,
      R"({"fenyx": 1, "width": 16, "height": 16, "camera": {"eye": [0, 0, 4], "perspective": {"fov_y_deg": 45}},
    "objects": [{"material": "t.json", "mesh": "plane", "parameters": {"map": "big.png"}},
                {"material": "t.json", "mesh": "plane", "parameters": {"map": "wide.png"}}]})");
  const ChildResult r = run({kFenyx, "render", s, "--via", "cpu", "-o", (dir / "o.png").string()});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_EQ(lines(r.err),
            (std::vector<std::string>{
                s + ": /objects/1/parameters/map: error: texture 'wide.png': png is 8192x7000 (57344000 "
                    "texels), over the texture budget (67108864 texels for all of a scene's textures, of "
                    "which the objects before this one decoded 16777216)"}));
  EXPECT_FALSE(fs::exists(dir / "o.png"));
}

// Item 2: a texture that alone is over the budget is named as such, and the scene's other texture
// errors (a missing file) are still all reported, each at its place.
TEST(Round3Textures, EveryHeaderIsReadBeforeTheBudgetIsJudged) {
  TempDir dir;
  writeFile(dir / "m.json", kThreeTextures);
  writeFile(dir / "a.png", headerOnlyPng(16384, 16384));
  writeFile(dir / "c.png", "not a png");
  const std::string s = (dir / "s.scene.json").string();
  writeFile(s, scene("m.json"));
  const ChildResult r = run({kFenyx, "render", s, "--via", "cpu", "-o", (dir / "o.png").string()});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  const std::string g = (dir / "m.json").string();
  EXPECT_EQ(lines(r.err), (std::vector<std::string>{
                              g + ": /nodes/b/default: error: cannot load texture 'b.png': file not found",
                              g + ": /nodes/c/default: error: cannot load texture 'c.png': not a png file"}));
  writeFile(dir / "b.png", headerOnlyPng(16, 16));
  writeFile(dir / "c.png", headerOnlyPng(16, 16));
  const ChildResult over = run({kFenyx, "render", s, "--via", "cpu", "-o", (dir / "o.png").string()});
  EXPECT_EQ(lines(over.err),
            (std::vector<std::string>{
                g + ": /nodes/a/default: error: texture 'a.png': png is 16384x16384 (268435456 texels), "
                    "the largest of the scene's 3 textures, which have 268435968 texels together, "
                    "over the texture budget (67108864 texels for all of a scene's textures)"}));
}

// Item 3: a big image with a big per-pixel shader (16384 x 16384, the seed material unrolled for
// 64 lights: hours of interpreting) is refused before the render starts, exit 1, no PNG.
TEST(Round3CpuBudget, BigImageTimesBigShaderIsRefusedBeforeItStarts) {
  TempDir dir;
  const std::string s = (dir / "s.scene.json").string();
  writeFile(s, scene(kSeed.string(), "", 16384, 64));
  const ChildResult r = run({kFenyx, "render", s, "--via", "cpu", "-o", (dir / "o.png").string(),
                             "--allow-path", kSeed.parent_path().string()});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  ASSERT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_TRUE(r.err.starts_with(s + ": /: error: a CPU render of this scene would interpret ")) << r.err;
  EXPECT_TRUE(mentions(r.err, "268435456 pixels x ")) << r.err;
  EXPECT_TRUE(mentions(r.err, "over the budget of 68719476736")) << r.err;
  EXPECT_FALSE(fs::exists(dir / "o.png"));
  // The GPU paths are not bounded by it.
  budgets::CpuRenderWork w;
  w.pixels = 16384ull * 16384;
  w.fragmentInstructions = 256;
  EXPECT_EQ(budgets::cpuRenderWork(w), budgets::kMaxCpuRenderWork);
  EXPECT_FALSE(budgets::cpuRenderOverBudget(w));
  w.postInstructions = 1;
  EXPECT_TRUE(budgets::cpuRenderOverBudget(w));
}

// Item 3: generous: every example scene needs less than a thousandth of it.
TEST(Round3CpuBudget, ExampleScenesAreFarBelowIt) {
  int scenes = 0;
  for (const fs::path& scene : testcommon::exampleFiles(kSourceDir, testcommon::Examples::Scenes)) {
    SCOPED_TRACE(scene.string());
    DiagnosticList diags;
    const std::optional<Scene> s = loadScene(scene.string(), diags);
    ASSERT_TRUE(s) << diags.format();
    const std::optional<Material> m = loadMaterial(s->objects[0].materialPath, diags);
    ASSERT_TRUE(m) << diags.format();
    budgets::CpuRenderWork w;
    w.pixels = uint64_t(s->width) * s->height;
    w.fragmentInstructions = budgets::unrolledInstructionCount(m->module, s->lights.size());
    EXPECT_LT(budgets::cpuRenderWork(w), budgets::kMaxCpuRenderWork / 1000);
    ++scenes;
  }
  EXPECT_GE(scenes, 5);
}

// Item 4: run from another folder than the scene's, the messages quote the paths as the scene
// wrote them (a refused one with what it resolves to), not as joined to the cwd.
TEST(Round3Paths, MessagesQuoteThePathAsTheDocumentWroteIt) {
  TempDir dir;
  fs::create_directories(dir / "scenes");
  writeFile(dir / "m.json", kThreeTextures);
  writeFile(dir / "scenes" / "m.json", kThreeTextures);
  const std::string outside = (dir / "scenes" / "outside.scene.json").string();
  writeFile(outside, scene("../m.json"));
  ChildOptions o;
  o.cwd = dir.path();
  ChildResult r = run({kFenyx, "render", "scenes/outside.scene.json", "--via", "cpu", "-o", "o.png"}, o);
  EXPECT_EQ(r.exitCode, 1) << r.err;
  const std::string resolved = fs::weakly_canonical(dir / "m.json").string();
  EXPECT_TRUE(mentions(r.err,
                       "scenes/outside.scene.json: /material: error: the path '../m.json' is outside the "
                       "document's folder '"))
      << r.err;
  EXPECT_TRUE(mentions(r.err, "(it resolves to '" + resolved + "', symlinks resolved)")) << r.err;
  // Inside: a missing texture and a missing mesh, named as written.
  writeFile(dir / "scenes" / "in.scene.json",
            scene("m.json", R"(, "parameters": {"a": "tex/none.png"})")
                .replace(scene("m.json").find(R"("mesh": "plane")"), 15, R"("mesh": "meshes/none.obj")"));
  r = run({kFenyx, "render", "scenes/in.scene.json", "--via", "cpu", "-o", "o.png"}, o);
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_TRUE(mentions(
      r.err, "scenes/in.scene.json: /mesh: error: cannot load mesh 'meshes/none.obj': file not found"))
      << r.err;
  // An OBJ error's FILE:LINE names the file as written too.
  fs::create_directories(dir / "scenes" / "meshes");
  writeFile(dir / "scenes" / "meshes" / "bad.obj", "v nan 0 0\n");
  writeFile(
      dir / "scenes" / "obj.scene.json",
      scene("m.json").replace(scene("m.json").find(R"("mesh": "plane")"), 15, R"("mesh": "meshes/bad.obj")"));
  r = run({kFenyx, "render", "scenes/obj.scene.json", "--via", "cpu", "-o", "o.png"}, o);
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_TRUE(mentions(
      r.err, "/mesh: error: cannot load mesh 'meshes/bad.obj': meshes/bad.obj:1: value 1 of the line"))
      << r.err;
  writeFile(dir / "scenes" / "in.scene.json", scene("m.json", R"(, "parameters": {"a": "tex/none.png"})"));
  r = run({kFenyx, "render", "scenes/in.scene.json", "--via", "cpu", "-o", "o.png"}, o);
  EXPECT_TRUE(mentions(r.err,
                       "scenes/in.scene.json: /parameters/a: error: cannot load texture 'tex/none.png': file "
                       "not found"))
      << r.err;
  EXPECT_TRUE(
      mentions(r.err, "scenes/m.json: /nodes/b/default: error: cannot load texture 'b.png': file not found"))
      << r.err;
  // A graph's texture default outside its folder, from check.
  writeFile(dir / "scenes" / "t.json",
            std::string(kThreeTextures).replace(std::string(kThreeTextures).find("a.png"), 5, "../a.png"));
  r = run({kFenyx, "check", "scenes/t.json"}, o);
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_TRUE(mentions(r.err, "scenes/t.json: /nodes/a/default: error: the path '../a.png' is outside"))
      << r.err;
}

// Item 5: --allow-path "" / a missing path / a file: usage errors (exit 2) of every command that
// takes it, before anything is read or written.
TEST(Round3Cli, AllowPathMustBeAnExistingFolder) {
  TempDir dir;
  writeFile(dir / "file.txt", "x");
  const std::string s = (dir / "s.scene.json").string();
  writeFile(s, scene(kSeed.string(), "", 16, 1));
  const std::string out = (dir / "out").string();
  struct Case {
    std::string value, message;
  };
  const Case cases[] = {{"", "the path is empty"},
                        {(dir / "missing").string(), "does not exist (it must name a folder)"},
                        {(dir / "file.txt").string(), "is not a folder"}};
  for (const Case& c : cases) {
    for (const std::vector<std::string>& command :
         {std::vector<std::string>{"compile", kSeed.string(), "-o", out},
          std::vector<std::string>{"check", kSeed.string()},
          std::vector<std::string>{"render", s, "--via", "cpu", "-o", (dir / "o.png").string()}}) {
      SCOPED_TRACE(command[0] + " --allow-path '" + c.value + "'");
      std::vector<std::string> argv = {kFenyx};
      argv.insert(argv.end(), command.begin(), command.end());
      argv.insert(argv.end(), {"--allow-path", c.value});
      const ChildResult r = run(argv);
      EXPECT_EQ(r.exitCode, 2) << r.err;
      EXPECT_TRUE(mentions(r.err, "--allow-path")) << r.err;
      EXPECT_TRUE(mentions(r.err, c.message)) << r.err;
      EXPECT_FALSE(fs::exists(out));
      EXPECT_FALSE(fs::exists(dir / "o.png"));
    }
  }
  // An existing folder is still accepted.
  EXPECT_EQ(run({kFenyx, "check", kSeed.string(), "--allow-path", dir.path().string()}).exitCode, 0);
}

// Item 6: -o into a folder that does not exist fails before the render (a scene with an error of
// its own shows that: the output's message comes, the scene's does not), with the message the
// write at the end gives, exit 1, nothing written, the folder not created.
TEST(Round3Cli, RenderChecksItsOutputBeforeRendering) {
  TempDir dir;
  const std::string good = (dir / "s.scene.json").string();
  writeFile(good, scene(kSeed.string(), "", 16, 1));
  const std::string bad = (dir / "bad.scene.json").string();
  writeFile(
      bad,
      scene(kSeed.string(), "", 16, 1).replace(scene(kSeed.string(), "", 16, 1).find("plane"), 5, "teapot"));
  const std::string png = (dir / "missing" / "o.png").string();
  std::string expected;
  ASSERT_FALSE(writeFileAtomic(png, "x", 1, expected));  // what the write at the end says
  for (const std::string& s : {good, bad}) {
    SCOPED_TRACE(s);
    const ChildResult r =
        run({kFenyx, "render", s, "--via", "cpu", "-o", png, "--allow-path", kSeed.parent_path().string()});
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_EQ(lines(r.err), (std::vector<std::string>{png + ": error: " + expected})) << r.err;
    EXPECT_FALSE(fs::exists(dir / "missing"));
  }
  // An output path that is a folder: refused first too, as the final rename would.
  fs::create_directory(dir / "folder.png");
  const ChildResult r = run({kFenyx, "render", bad, "--via", "cpu", "-o", (dir / "folder.png").string(),
                             "--allow-path", kSeed.parent_path().string()});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_TRUE(mentions(r.err, "folder.png: error: cannot write file: is a directory")) << r.err;
  EXPECT_TRUE(readDir(dir / "folder.png").empty());
  // And a writable one renders as before.
  EXPECT_EQ(run({kFenyx, "render", good, "--via", "cpu", "-o", (dir / "o.png").string(), "--allow-path",
                 kSeed.parent_path().string()})
                .exitCode,
            0);
  EXPECT_TRUE(fs::is_regular_file(dir / "o.png"));
}

}  // namespace
}  // namespace fenyx::reliability
