// Bad scenes through Renderer::render on every path, and a few through the CLI: each gives status
// InputError (exit code 1), a diagnostic at the right JSON pointer of the right file, and no image
// (no output file).
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "image/png.h"
#include "render_support.h"

namespace fenyx::rtest {
namespace {

namespace fs = std::filesystem;

// A valid scene: the texels4 texture through an unlit material on the plane, lit by nothing.
struct BadSceneFiles {
  TempDir dir;
  std::string material;
  BadSceneFiles() {
    fs::copy_file(fs::path(sourceDir()) / "graphs" / "textures" / "texels4.png", dir.path() / "texels4.png");
    // A PNG signature followed by junk, a real PNG cut short, and a text file named .png.
    dir.write("corrupt.png", std::string("\x89PNG\r\n\x1a\n", 8) + std::string(64, 'x'));
    std::ifstream in(dir.path() / "texels4.png", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    dir.write("truncated.png", bytes.substr(0, std::min<size_t>(bytes.size(), 45)));
    dir.write("text.png", "this is not a png\n");
    // Faces that reference vertices that do not exist; a coordinate that is not finite as a float.
    dir.write("bad_index.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n");
    dir.write("bad_number.obj", "v 1e39 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n");
    const Json nodes = {
        {"tex", {{"op", "parameter"}, {"type", "texture2d"}, {"default", "texels4.png"}}},
        {"uv", {{"op", "texcoord"}}},
        {"s", {{"op", "sample"}, {"inputs", {{"texture", "tex"}, {"uv", "uv"}}}}},
        {"u", {{"op", "unlit"}, {"inputs", {{"color", "s"}}}}},
    };
    material = dir.write("tex.json", Json{{"fenyx", 1}, {"nodes", nodes}, {"output", "u"}});
    Json missingDefault = Json{{"fenyx", 1}, {"nodes", nodes}, {"output", "u"}};
    missingDefault["nodes"]["tex"]["default"] = "no_such_default.png";
    dir.write("missing_default.json", missingDefault);
  }
  Json base() const {
    return Json{{"fenyx", 1},
                {"material", "tex.json"},
                {"mesh", "plane"},
                {"camera", {{"eye", {0, 0, 5}}, {"orthographic", {{"half_height", 1}}}}},
                {"lights", Json::array({lightJson(LightDesc{})})},
                {"width", 16},
                {"height", 16}};
  }
};

struct BadCase {
  const char* name;
  std::function<void(Json&)> mutate;
  std::string pointer;
  bool inMaterial = false;  // the diagnostic names the material file, not the scene
};

// GoogleTest prints a parameter in test names and failure messages; the case's name says it all.
void PrintTo(const BadCase& c, std::ostream* os) {
  *os << c.name << " (" << c.pointer << ")";
}

Json spot(double cosInner, double cosOuter) {
  LightDesc l;
  l.type = LightDesc::Spot;
  l.position = {0, 0, 2};
  l.cosInner = cosInner;
  l.cosOuter = cosOuter;
  return Json::array({lightJson(l)});
}

// The scene as two objects of the tex material, the second changed by `change`.
std::function<void(Json&)> inSecondObject(std::function<void(Json&)> change) {
  return [change](Json& s) {
    Json first = {{"material", s["material"]}, {"mesh", s["mesh"]}};
    Json second = first;
    second["world"] = {{"translate", {0, 0, 0.5}}};
    change(second);
    for (const char* key : {"material", "mesh"}) s.erase(key);
    s["objects"] = Json::array({first, second});
  };
}

const std::vector<BadCase>& badCases() {
  static const std::vector<BadCase> cases = {
      {"SpotOuterAboveInner", [](Json& s) { s["lights"] = spot(0.9, 0.95); }, "/lights/0/cos_outer"},
      {"SpotOuterEqualsInner", [](Json& s) { s["lights"] = spot(0.9, 0.9); }, "/lights/0/cos_outer"},
      {"ZeroLightDirection",
       [](Json& s) {
         s["lights"][0]["direction"] = {0, 0, 0};
       },
       "/lights/0/direction"},
      {"EyeEqualsTarget",
       [](Json& s) {
         s["camera"]["eye"] = {1, 2, 3};
         s["camera"]["target"] = {1, 2, 3};
       },
       "/camera/eye"},
      {"MissingTexture",
       [](Json& s) {
         s["parameters"] = {{"tex", "missing.png"}};
       },
       "/parameters/tex"},
      {"MissingDefaultTexture", [](Json& s) { s["material"] = "missing_default.json"; }, "/nodes/tex/default",
       true},
      {"CorruptPng",
       [](Json& s) {
         s["parameters"] = {{"tex", "corrupt.png"}};
       },
       "/parameters/tex"},
      {"TruncatedPng",
       [](Json& s) {
         s["parameters"] = {{"tex", "truncated.png"}};
       },
       "/parameters/tex"},
      {"TextFileAsPng",
       [](Json& s) {
         s["parameters"] = {{"tex", "text.png"}};
       },
       "/parameters/tex"},
      {"CorruptObjIndex", [](Json& s) { s["mesh"] = "bad_index.obj"; }, "/mesh"},
      {"CorruptObjNumber", [](Json& s) { s["mesh"] = "bad_number.obj"; }, "/mesh"},
      {"MissingObj", [](Json& s) { s["mesh"] = "no_such.obj"; }, "/mesh"},
      {"UnknownParameter",
       [](Json& s) {
         s["parameters"] = {{"nosuch", 1}};
       },
       "/parameters/nosuch"},
      {"WidthZero", [](Json& s) { s["width"] = 0; }, "/width"},
      {"WidthOverDeviceLimit", [](Json& s) { s["width"] = 100000; }, "/width"},
      {"HeightOverDeviceLimit", [](Json& s) { s["height"] = 100000; }, "/height"},
      {"UnknownLightType",
       [](Json& s) {
         s["lights"] = Json::array({{{"type", "area"}}});
       },
       "/lights/0/type"},
      {"UnknownMesh", [](Json& s) { s["mesh"] = "teapot"; }, "/mesh"},
      // The same through an object of a scene of several: the pointer names the object.
      {"ObjectMissingTexture", inSecondObject([](Json& o) {
         o["parameters"] = {{"tex", "missing.png"}};
       }),
       "/objects/1/parameters/tex"},
      {"ObjectUnknownParameter", inSecondObject([](Json& o) {
         o["parameters"] = {{"nosuch", 1}};
       }),
       "/objects/1/parameters/nosuch"},
      {"ObjectMissingMaterial", inSecondObject([](Json& o) { o["material"] = "no_such_material.json"; }),
       "/objects/1/material"},
      {"ObjectPointsForAMeshMaterial", inSecondObject([](Json& o) {
         o["mesh"] = {{"points", Json::array({Json::array({0, 0, 0})})}};
       }),
       "/objects/1/mesh"},
      {"ObjectCorruptObj", inSecondObject([](Json& o) { o["mesh"] = "bad_index.obj"; }), "/objects/1/mesh"},
  };
  return cases;
}

class BadSceneTest : public RenderFixture, public ::testing::WithParamInterface<BadCase> {};

TEST_P(BadSceneTest, InputErrorWithPointerAndNoImage) {
  const BadCase& c = GetParam();
  BadSceneFiles files;
  Json doc = files.base();
  c.mutate(doc);
  const std::string scene = files.dir.write("bad.scene.json", doc);
  const std::string file = c.inMaterial ? files.dir.file("missing_default.json") : scene;
  for (const PathCase& path : allPaths()) {
    SCOPED_TRACE(path.name);
    const RenderResult r = renderer().render(scene, path.options);
    EXPECT_EQ(r.status, Status::InputError) << r.diags.format() << r.deviceError;
    EXPECT_FALSE(r.image.has_value());
    EXPECT_TRUE(r.deviceError.empty()) << r.deviceError;
    bool found = false;
    for (const Diagnostic& d : r.diags.all())
      if (d.severity == Severity::Error && d.file == file && d.pointer == c.pointer) found = true;
    EXPECT_TRUE(found) << "no error at " << file << ": " << c.pointer << "; got:\n" << r.diags.format();
    EXPECT_NE(r.diags.format().find(file + ": " + c.pointer + ": error: "), std::string::npos)
        << r.diags.format();
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, BadSceneTest, ::testing::ValuesIn(badCases()),
                         [](const ::testing::TestParamInfo<BadCase>& info) {
                           return std::string(info.param.name);
                         });

// The base scene itself renders, so each bad case fails for its own reason.
using BadSceneBase = RenderFixture;

TEST_F(BadSceneBase, IsValid) {
  BadSceneFiles files;
  const std::string scene = files.dir.write("good.scene.json", files.base());
  for (const PathCase& path : allPaths()) renderOk(scene, path, 16, 16);
}

// ---- The CLI ----------------------------------------------------------------------------------------

struct CliRun {
  int exitCode = -1;
  std::string output;  // stdout and stderr
};

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

CliRun runCli(const TempDir& dir, const std::string& args, bool gpu) {
  const std::string log = dir.file("cli.log");
  std::string env;
#if defined(__SANITIZE_ADDRESS__)
  // In a sanitizer build the CLI is sanitized too. Its Vulkan driver (lavapipe) leaks and is unloaded
  // before LeakSanitizer runs, so those leaks cannot be suppressed by module and would turn the exit
  // code into LeakSanitizer's. The Renderer's leaks are checked in this process (with the driver
  // pinned, render_support.cpp); the CLI's CPU runs keep leak detection on.
  if (gpu) env = "ASAN_OPTIONS=detect_leaks=0 ";
#else
  (void)gpu;
#endif
  const std::string command = env + quote(fenyxCli()) + " " + args + " > " + quote(log) + " 2>&1";
  const int status = std::system(command.c_str());
  CliRun r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  r.output = ss.str();
  return r;
}

struct CliCase {
  const char* name;
  const char* via;
  std::function<void(Json&)> mutate;
  std::string pointer;
};

TEST(CliBadScene, ExitCodeOneAndNoOutputFile) {
  const std::vector<CliCase> cases = {
      {"unknown mesh (glsl)", "glsl", [](Json& s) { s["mesh"] = "teapot"; }, "/mesh"},
      {"eye == target (hlsl)", "hlsl",
       [](Json& s) {
         s["camera"]["eye"] = {0, 0, 0};
       },
       "/camera/eye"},
      {"corrupt png (cpu)", "cpu",
       [](Json& s) {
         s["parameters"] = {{"tex", "corrupt.png"}};
       },
       "/parameters/tex"},
      {"width over the device limit (glsl)", "glsl", [](Json& s) { s["width"] = 100000; }, "/width"},
      {"spot cones (glsl, dynamic)", "glsl --lights dynamic", [](Json& s) { s["lights"] = spot(0.8, 0.9); },
       "/lights/0/cos_outer"},
  };
  for (const CliCase& c : cases) {
    SCOPED_TRACE(c.name);
    BadSceneFiles files;
    Json doc = files.base();
    c.mutate(doc);
    const std::string scene = files.dir.write("bad.scene.json", doc);
    const std::string out = files.dir.file("out.png");
    const CliRun r =
        runCli(files.dir, "render " + quote(scene) + " -o " + quote(out) + " --validation --via " + c.via,
               std::string(c.via) != "cpu");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_FALSE(fs::exists(out)) << "a failed render wrote " << out;
    EXPECT_NE(r.output.find(scene + ": " + c.pointer + ": error: "), std::string::npos) << r.output;
    // Nothing else was left in the directory either (no temporary PNG).
    for (const auto& e : fs::directory_iterator(files.dir.path()))
      EXPECT_EQ(e.path().filename().string().find(".out.png"), std::string::npos) << e.path();
  }
}

// The CLI's good path, for contrast: exit code 0 and the PNG of the scene's size, with the
// validation layer on and silent.
TEST(CliGoodScene, ExitCodeZeroAndThePng) {
  BadSceneFiles files;
  const std::string scene = files.dir.write("good.scene.json", files.base());
  for (const char* via : {"glsl", "hlsl", "cpu"}) {
    SCOPED_TRACE(via);
    const std::string out = files.dir.file(std::string("out_") + via + ".png");
    const CliRun r =
        runCli(files.dir, "render " + quote(scene) + " -o " + quote(out) + " --via " + via + " --validation",
               std::string(via) != "cpu");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    Image img;
    std::string error;
    ASSERT_TRUE(readPng(out, img, error)) << error;
    EXPECT_EQ(img.width, 16u);
    EXPECT_EQ(img.height, 16u);
  }
}

}  // namespace
}  // namespace fenyx::rtest
