// Round 2, untrusted documents (docs/reliability.md section 7, docs/formats.md "Paths"): every path
// a document names stays inside the document's folder tree, symlinks resolved, unless --allow-path
// (CLI), LoadOptions/CompileOptions::allowedPaths (include/fenyx/compiler.h) or fenyx_add_materials'
// ALLOW_PATHS widen it; and no diagnostic quotes the bytes of a file that is not the document.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include "fenyx/compiler.h"
#include "support.h"

namespace fenyx::reliability {
namespace {

const fs::path kGraphs = kSourceDir / "graphs";

// A scene `scene/s.json` under `root`, 16x16, with these members besides the camera.
void writeScene(const fs::path& scene, const std::string& members) {
  writeFile(scene, R"({"fenyx": 1, "width": 16, "height": 16,
    "camera": {"eye": [0, 0, 4], "orthographic": {"half_height": 1}}, )" +
                       members + "}");
}

ChildResult render(const fs::path& scene, std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {"/usr/bin/timeout",
                                   "60",
                                   kFenyx,
                                   "render",
                                   scene.string(),
                                   "--via",
                                   "cpu",
                                   "-o",
                                   (scene.parent_path() / "x.png").string()};
  args.insert(args.end(), extra.begin(), extra.end());
  return run(args);
}

void expectOutside(const ChildResult& r, const std::string& pointer) {
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_NE(r.err.find(": " + pointer + ": error: the path '"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("is outside the document's folder"), std::string::npos) << r.err;
}

// Each member a scene names, pointing out of the scene's folder ("../") and to an absolute path;
// then the same scene with --allow-path for the folder it points into renders.
TEST(HostilePaths, SceneMembersStayInTheScenesFolder) {
  TempDir root;
  const fs::path inner = root / "scene", other = root / "other";
  fs::create_directories(inner);
  fs::create_directories(other);
  writeFile(other / "m.json", readFile(kGraphs / "seed_phong.json"));
  writeFile(other / "post.json", readFile(kGraphs / "tonemap.json"));
  writeFile(other / "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  for (const fs::path& dir : {other, inner}) {
    fs::create_directories(dir / "textures");
    for (const char* png : {"checker.png", "specular_mask.png"})
      fs::copy_file(kGraphs / "textures" / png, dir / "textures" / png);
  }
  writeFile(other / "t.json", readFile(kGraphs / "textured.json"));
  writeFile(inner / "m.json", readFile(kGraphs / "seed_phong.json"));
  writeFile(inner / "t.json", readFile(kGraphs / "textured.json"));
  const fs::path scene = inner / "s.json";
  const std::string abs = other.string();
  struct Case {
    std::string members, pointer;
  };
  const std::vector<Case> cases = {
      {R"("material": "../other/m.json")", "/material"},
      {R"("material": ")" + abs + R"(/m.json")", "/material"},
      {R"("material": "m.json", "mesh": "../other/tri.obj")", "/mesh"},
      {R"("material": "m.json", "post": ")" + abs + R"(/post.json")", "/post"},
      {R"("material": "t.json", "parameters": {"albedoMap": "../other/textures/checker.png"})",
       "/parameters/albedoMap"},
  };
  for (const Case& c : cases) {
    writeScene(scene, c.members);
    SCOPED_TRACE(c.members);
    fs::remove(inner / "x.png");  // the previous case's allowed render
    expectOutside(render(scene), c.pointer);
    EXPECT_FALSE(fs::exists(inner / "x.png"));
    const ChildResult allowed = render(scene, {"--allow-path", other.string()});
    EXPECT_EQ(allowed.exitCode, 0) << allowed.err;
    EXPECT_EQ(allowed.err.find("outside"), std::string::npos) << allowed.err;
  }
}

// `../../etc/passwd` as a material, and a secret's first line: neither is opened nor quoted.
TEST(HostilePaths, OutsideFilesAreNeitherOpenedNorQuoted) {
  TempDir root;
  fs::create_directories(root / "a" / "b");
  writeFile(root / "secret.json", "\"TOPSECRET-first-line\" and more\n");
  ::mkfifo((root / "fifo.obj").c_str(), 0600);  // would block if it were opened
  const fs::path scene = root / "a" / "b" / "s.json";
  writeScene(scene, R"("material": "../../secret.json")");
  ChildResult r = render(scene);
  expectOutside(r, "/material");
  EXPECT_EQ(r.err.find("TOPSECRET"), std::string::npos) << r.err;
  writeScene(scene, R"("material": "../../../../../../../../etc/passwd")");
  expectOutside(render(scene), "/material");
  writeFile(root / "a" / "b" / "m.json", readFile(kGraphs / "seed_phong.json"));
  writeScene(scene, R"("material": "m.json", "mesh": "../../fifo.obj")");
  expectOutside(render(scene), "/mesh");
  // Inside the folder, a file that is not JSON where a graph is expected: its bytes are not quoted.
  for (const std::string& name : {std::string("png.json"), std::string("obj.json")}) {
    writeFile(root / "a" / "b" / name, name == "png.json" ? std::string("\x89PNG\r\n\x1a\nSECRETBYTES", 19)
                                                          : std::string("v SECRETBYTES 0 0\nf 1 2 3\n"));
    writeScene(scene, R"("material": ")" + name + "\"");
    r = render(scene);
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_EQ(r.err.find("SECRET"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("/material"), std::string::npos) << r.err;
  }
}

TEST(HostilePaths, SymlinkOutOfTheFolderIsOutside) {
  TempDir root;
  fs::create_directories(root / "scene");
  fs::create_directories(root / "other");
  writeFile(root / "other" / "m.json", readFile(kGraphs / "seed_phong.json"));
  fs::create_symlink(root / "other" / "m.json", root / "scene" / "m.json");
  fs::create_symlink(root / "other", root / "scene" / "dir");
  const fs::path scene = root / "scene" / "s.json";
  for (const char* material : {"m.json", "dir/m.json"}) {
    writeScene(scene, std::string(R"("material": ")") + material + "\"");
    expectOutside(render(scene), "/material");
    EXPECT_EQ(render(scene, {"--allow-path", (root / "other").string()}).exitCode, 0);
  }
  // A symlink that stays inside is fine.
  writeFile(root / "scene" / "real.json", readFile(kGraphs / "seed_phong.json"));
  fs::create_symlink("real.json", root / "scene" / "alias.json");
  writeScene(scene, R"("material": "alias.json")");
  EXPECT_EQ(render(scene).exitCode, 0);
}

// A graph's texture default, through check, compile, compile --scene and the public API.
// "\u0000" in a path: the system would open the part before it ("textures/checker.png"), so such a
// path is an error at its pointer, for a graph's texture default, an import and a scene's material.
TEST(HostilePaths, APathWithANulCharacterIsRefused) {
  TempDir root;
  fs::copy(kGraphs / "textures", root / "textures");
  std::string graph = readFile(kGraphs / "textured.json");
  const std::string png = "textures/checker.png";
  graph.replace(graph.find(png), png.size(), png + "\\u0000.jpg");
  writeFile(root / "t.json", graph);
  ChildResult r = run({kFenyx, "compile", (root / "t.json").string(), "-o", (root / "out").string()});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("t.json: /nodes/albedoMap/default: error: the path 'textures/checker.png\\u0000.jpg' "
                       "holds a NUL character"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(root / "out"));
  writeFile(root / "lib.json", R"({"fenyx": 1, "imports": ["t.json\u0000x"], "nodes": {
    "c": {"op": "constant", "value": [1, 0, 0, 1]}}, "output": "c"})");
  r = run({kFenyx, "check", (root / "lib.json").string()});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("/imports/0: error: the path"), std::string::npos) << r.err;
  writeScene(root / "s.json", R"("material": "t.json\u0000")");
  r = render(root / "s.json");
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("s.json: /material: error: the path 't.json\\u0000' holds a NUL character"),
            std::string::npos)
      << r.err;
}

TEST(HostilePaths, GraphTextureDefaultsStayInTheGraphsFolder) {
  TempDir root;
  fs::create_directories(root / "g");
  fs::create_directories(root / "out");
  fs::copy(kGraphs / "textures", root / "textures");
  std::string graph = readFile(kGraphs / "textured.json");
  for (const char* png : {"textures/checker.png", "textures/specular_mask.png"})
    graph.replace(graph.find(png), std::string(png).size(), std::string("../") + png);
  writeFile(root / "g" / "t.json", graph);
  const std::string g = (root / "g" / "t.json").string(), out = (root / "out").string();
  ChildResult r = run({kFenyx, "check", g});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("t.json: /nodes/albedoMap/default: error: the path '"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("t.json: /nodes/specularMap/default: error: the path '"), std::string::npos) << r.err;
  EXPECT_EQ(run({kFenyx, "compile", g, "-o", out}).exitCode, 1);
  EXPECT_TRUE(readDir(out).empty());
  EXPECT_EQ(run({kFenyx, "check", g, "--allow-path", (root / "textures").string()}).exitCode, 0);
  r = run({kFenyx, "compile", g, "--allow-path", root.path().string(), "-o", out});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  // The public API: refused by default, accepted with allowedPaths.
  EXPECT_FALSE(api::loadGraph(g).ok());
  EXPECT_TRUE(api::loadGraph(g, api::LoadOptions{{(root / "textures").string()}, {}}).ok());
  EXPECT_FALSE(api::parseGraph(graph, g).ok());
  EXPECT_TRUE(api::parseGraph(graph, g, api::LoadOptions{{root.path().string()}, {}}).ok());
  api::CompileOptions options;
  options.spirv = false;
  EXPECT_FALSE(api::compileFile(g, options).ok());
  options.allowedPaths = {root.path().string()};
  EXPECT_TRUE(api::compileFile(g, options).ok());
  // compile --scene: the scene's own paths are checked too.
  writeScene(root / "g" / "s.json", R"("material": "../elsewhere.json")");
  r = run({kFenyx, "compile", g, "--allow-path", root.path().string(), "--scene",
           (root / "g" / "s.json").string(), "-o", out});
  EXPECT_EQ(r.exitCode, 0) << "allowed: " << r.err;
  r = run({kFenyx, "compile", (kGraphs / "seed_phong.json").string(), "--scene",
           (root / "g" / "s.json").string(), "-o", out});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("s.json: /material: error: the path '"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace fenyx::reliability
