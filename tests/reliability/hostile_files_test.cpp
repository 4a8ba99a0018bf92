// Round 2, special files (docs/reliability.md section 7): every file fenyx opens goes through
// readInputFile (base/input_file.h), which refuses what is not a regular file before reading a
// byte. A FIFO used to block forever, /dev/stdin read the terminal, /dev/zero was read to 512 MiB.
// The CLI runs under `timeout`, so a regression fails the test (exit 124) instead of hanging it.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include "base/input_file.h"
#include "scene/meshes.h"
#include "support.h"

namespace fenyx::reliability {
namespace {

const fs::path kGraphs = kSourceDir / "graphs";

// A scene in `dir` drawing the seed material (copied there), 16x16, with `extra` members.
void writeScene(const TempDir& dir, const std::string& extra) {
  writeFile(dir / "m.json", readFile(kGraphs / "seed_phong.json"));
  writeFile(dir / "s.json", R"({"fenyx": 1, "material": "m.json", "width": 16, "height": 16,
    "camera": {"eye": [0, 0, 4], "perspective": {"fov_y_deg": 45}})" +
                                (extra.empty() ? "" : ", " + extra) + "}");
}

// fenyx with a time limit: a special file that blocks shows as exit 124, not as a hung test.
ChildResult fenyx(std::vector<std::string> args) {
  args.insert(args.begin(), {"/usr/bin/timeout", "60", kFenyx});
  return run(args);
}

void expectRefused(const ChildResult& r, const std::string& text) {
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_NE(r.err.find(text), std::string::npos) << r.err;
}

void makeFifo(const fs::path& p) {
  ASSERT_EQ(::mkfifo(p.c_str(), 0600), 0);
}

TEST(HostileFiles, ReaderRefusesWhatIsNotARegularFile) {
  TempDir dir;
  makeFifo(dir / "fifo");
  fs::create_symlink("loop2", dir / "loop1");
  fs::create_symlink("loop1", dir / "loop2");
  writeFile(dir / "ok.txt", "twelve bytes");
  struct Case {
    std::string path;
    InputFileError error;
    std::string message;
  };
  const std::vector<Case> cases = {
      {(dir / "fifo").string(), InputFileError::NotRegular, "not a regular file (a fifo)"},
      {"/dev/zero", InputFileError::NotRegular, "not a regular file (a character device)"},
      {"/dev/stdin", InputFileError::NotRegular, "not a regular file"},
      {dir.path().string(), InputFileError::Directory, "is a directory, not a file"},
      {(dir / "loop1").string(), InputFileError::SymlinkLoop, "too many levels of symbolic links"},
      {(dir / "absent").string(), InputFileError::NotFound, "file not found"},
      {(dir / "ok.txt" / "x").string(), InputFileError::NotFound, "file not found"},
  };
  // /dev/stdin is whatever this process was given; only a regular file would be read.
  struct stat in {};
  const bool stdinSpecial = ::fstat(0, &in) == 0 && !S_ISREG(in.st_mode) && !S_ISDIR(in.st_mode);
  for (const Case& c : cases) {
    if (c.path == "/dev/stdin" && !stdinSpecial) continue;
    std::string out = "untouched";
    const InputFileResult r = readInputFile(c.path, 1 << 20, out);
    EXPECT_EQ(r.error, c.error) << c.path << ": " << r.message;
    EXPECT_NE(r.message.find(c.message), std::string::npos) << c.path << ": " << r.message;
    EXPECT_EQ(out, "untouched") << c.path;
  }
  std::string out;
  EXPECT_TRUE(readInputFile((dir / "ok.txt").string(), 12, out)) << "exactly at the limit";
  EXPECT_EQ(out, "twelve bytes");
  const InputFileResult big = readInputFile((dir / "ok.txt").string(), 11, out);
  EXPECT_EQ(big.error, InputFileError::TooLarge);
  EXPECT_EQ(big.message, "file is larger than 11 bytes");
}

TEST(HostileFiles, FifoAsObjMeshDoesNotBlock) {
  TempDir dir;
  makeFifo(dir / "mesh.obj");
  writeScene(dir, R"("mesh": "mesh.obj")");
  const ChildResult r =
      fenyx({"render", (dir / "s.json").string(), "--via", "cpu", "-o", (dir / "x.png").string()});
  expectRefused(r, "/mesh: error: cannot load mesh 'mesh.obj': not a regular file (a fifo)");
  EXPECT_FALSE(fs::exists(dir / "x.png"));
}

// A symlink out of the scene's folder is refused by the path policy first (hostile_paths_test);
// --allow-path / lets it through to the reader, which refuses the device.
TEST(HostileFiles, DevicesAsObjMeshAreRefusedBeforeReading) {
  TempDir dir;
  fs::create_symlink("/dev/stdin", dir / "stdin.obj");
  fs::create_symlink("/dev/zero", dir / "zero.obj");
  for (const char* mesh : {"stdin.obj", "zero.obj"}) {
    writeScene(dir, std::string(R"("mesh": ")") + mesh + "\"");
    const ChildResult r = fenyx({"render", (dir / "s.json").string(), "--via", "cpu", "-o",
                                 (dir / "x.png").string(), "--allow-path", "/"});
    expectRefused(r, std::string("/mesh: error: cannot load mesh '") + mesh + "': not a regular file (a ");
  }
}

// Every kind of file fenyx opens, as a FIFO: graphs (check, compile), scenes (render, compile
// --scene), the material, the post graph, a texture (scene parameter and graph default) and a mesh.
TEST(HostileFiles, FifoIsRefusedByEveryReader) {
  TempDir dir;
  makeFifo(dir / "fifo.json");
  makeFifo(dir / "fifo.png");
  const std::string scene = (dir / "s.json").string(), out = (dir / "out").string();
  fs::create_directory(out);
  // The graph readers.
  expectRefused(fenyx({"check", (dir / "fifo.json").string()}),
                "fifo.json: /: error: not a regular file (a fifo)");
  expectRefused(fenyx({"compile", (dir / "fifo.json").string(), "-o", out}), "not a regular file (a fifo)");
  // The scene readers.
  writeScene(dir, "");
  expectRefused(fenyx({"render", (dir / "fifo.json").string(), "--via", "cpu", "-o", out + "/x.png"}),
                "not a regular file (a fifo)");
  expectRefused(
      fenyx({"compile", (dir / "m.json").string(), "--scene", (dir / "fifo.json").string(), "-o", out}),
      "not a regular file (a fifo)");
  // What a scene names.
  struct Named {
    std::string member;
    std::string expected;
  };
  const std::vector<Named> named = {
      {R"("material": "fifo.json")", "not a regular file (a fifo)"},
      {R"("post": "fifo.json")", "not a regular file (a fifo)"},
  };
  for (const Named& n : named) {
    writeFile(dir / "m.json", readFile(kGraphs / "seed_phong.json"));
    std::string text = R"({"fenyx": 1, "material": "m.json", "width": 16, "height": 16,
      "camera": {"eye": [0, 0, 4], "perspective": {"fov_y_deg": 45}}, )" +
                       n.member + "}";
    if (n.member.find("\"material\"") != std::string::npos)
      text = R"({"fenyx": 1, "width": 16, "height": 16, "camera": {"eye": [0, 0, 4],
        "perspective": {"fov_y_deg": 45}}, )" +
             n.member + "}";
    writeFile(scene, text);
    const ChildResult r = fenyx({"render", scene, "--via", "cpu", "-o", out + "/x.png"});
    EXPECT_EQ(r.exitCode, 1) << n.member << ": " << r.err;
    EXPECT_NE(r.err.find(n.expected), std::string::npos) << n.member << ": " << r.err;
  }
  // A texture, as the scene's parameter and as the graph's default.
  writeFile(dir / "t.json", readFile(kGraphs / "textured.json"));
  writeFile(scene, R"({"fenyx": 1, "material": "t.json", "width": 16, "height": 16,
    "parameters": {"albedoMap": "fifo.png"},
    "camera": {"eye": [0, 0, 4], "orthographic": {"half_height": 1}}})");
  ChildResult r = fenyx({"render", scene, "--via", "cpu", "-o", out + "/x.png"});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("not a regular file (a fifo)"), std::string::npos) << r.err;
  std::string graph = readFile(kGraphs / "textured.json");
  graph.replace(graph.find("textures/checker.png"), std::string("textures/checker.png").size(), "fifo.png");
  writeFile(dir / "t.json", graph);
  writeFile(scene, R"({"fenyx": 1, "material": "t.json", "width": 16, "height": 16,
    "parameters": {"specularMap": "fifo.png"},
    "camera": {"eye": [0, 0, 4], "orthographic": {"half_height": 1}}})");
  r = fenyx({"render", scene, "--via", "cpu", "-o", out + "/x.png"});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("not a regular file (a fifo)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out + "/x.png"));
}

TEST(HostileFiles, SymlinkLoopIsNamedAsSuch) {
  TempDir dir;
  fs::create_symlink("b.json", dir / "a.json");
  fs::create_symlink("a.json", dir / "b.json");
  expectRefused(fenyx({"check", (dir / "a.json").string()}),
                "a.json: /: error: too many levels of symbolic links (a symlink loop)");
  fs::create_symlink("n2.obj", dir / "n1.obj");
  fs::create_symlink("n1.obj", dir / "n2.obj");
  Mesh mesh;
  std::string error;
  EXPECT_FALSE(loadObj((dir / "n1.obj").string(), mesh, error));
  EXPECT_EQ(error, "too many levels of symbolic links (a symlink loop)");
  writeScene(dir, R"("mesh": "n1.obj")");
  expectRefused(fenyx({"render", (dir / "s.json").string(), "--via", "cpu", "-o", (dir / "x.png").string()}),
                "/mesh: error: cannot load mesh 'n1.obj': too many levels of symbolic links");
}

// fenyx-embed reads its layout and SPIR-V through the same reader: a special file is refused at
// once, never read without end or waited on.
TEST(HostileFiles, EmbedRefusesWhatIsNotARegularFile) {
  TempDir dir;
  makeFifo(dir / "fifo.layout.json");
  for (const std::string& layout : {(dir / "fifo.layout.json").string(), std::string("/dev/zero")}) {
    const ChildResult r = run({"/usr/bin/timeout", "60", kFenyxEmbed, "--layout", layout, "--header",
                               (dir / "m.h").string(), "--source", (dir / "m.cpp").string()});
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.err.find("not a regular file"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "m.h"));
    EXPECT_FALSE(fs::exists(dir / "m.cpp"));
  }
}

// fenyx-embed --variants (a material's NAME.variants.json): an index that is not one, a variant
// whose layout is not beside the index or is missing, and a FIFO are each one error, exit 1, and
// nothing written.
TEST(HostileFiles, EmbedVariantsRefusesABrokenIndex) {
  TempDir dir;
  makeFifo(dir / "fifo.variants.json");
  const std::string variant = R"({"key": "q=a", "values": {"q": "a"}, "layout": ")";
  const std::string head = R"({"fenyx": 1, "kind": "variants", "material": "m", "parameters":
      [{"name": "q", "type": "enum", "values": ["a"], "default": "a"}], "variants": [)";
  writeFile(dir / "layout.variants.json", R"({"fenyx_layout": 1, "material": "m", "stages": []})");
  writeFile(dir / "outside.variants.json", head + variant + R"(../m.q-a.layout.json"}]})");
  writeFile(dir / "missing.variants.json", head + variant + R"(m.q-a.layout.json"}]})");
  writeFile(dir / "truncated.variants.json", head + variant);
  const std::pair<std::string, std::string> cases[] = {
      {"layout.variants.json", "error: /kind: not a variants index"},
      {"outside.variants.json",
       "error: /variants/0/layout: '../m.q-a.layout.json' is not a file beside the index"},
      {"missing.variants.json", "error: cannot read '"},
      {"truncated.variants.json", "error: not JSON (a truncated or corrupt NAME.variants.json?)"},
      {"fifo.variants.json", "not a regular file"}};
  for (const auto& [index, message] : cases) {
    SCOPED_TRACE(index);
    const ChildResult r = run({"/usr/bin/timeout", "60", kFenyxEmbed, "--variants", (dir / index).string(),
                               "--header", (dir / "m.h").string(), "--source", (dir / "m.cpp").string()});
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "m.h"));
    EXPECT_FALSE(fs::exists(dir / "m.cpp"));
  }
  // --variants writes code only: without --header and --source it is a usage error.
  EXPECT_EQ(run({kFenyxEmbed, "--variants", (dir / "missing.variants.json").string()}).exitCode, 2);
}

}  // namespace
}  // namespace fenyx::reliability
