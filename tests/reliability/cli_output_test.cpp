// Round 2 (docs/reliability.md section 8): what the CLI writes where. `render` writes its PNG as
// `compile` writes its files (an anonymous file, named only when complete), refuses an empty -o,
// and `compile -o DIR` creates a missing DIR with its parents.
#include <gtest/gtest.h>

#include <csignal>

#include "support.h"

namespace fenyx::reliability {
namespace {

const std::string kGraph = (kSourceDir / "graphs" / "seed_phong.json").string();
const std::string kScene = (kSourceDir / "graphs" / "seed_point.scene.json").string();

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

// A render killed while it writes its PNG (by SIGXFSZ, which a write past RLIMIT_FSIZE raises:
// a kill at exactly that moment) leaves nothing in the output folder: no partial PNG, and no
// named temporary (it used to leave `.out.png.tmp-XXXXXX`).
TEST(Round2Cli, RenderKilledWhileWritingLeavesNothing) {
  TempDir dir;
  const fs::path out = dir / "out", cwd = dir / "cwd";
  fs::create_directory(out);
  fs::create_directory(cwd);  // where a core file would go
  ChildOptions o;
  o.fileSizeLimit = 1000;  // the seed scene's PNG is larger
  o.cwd = cwd;
  ChildResult r = run({kFenyx, "render", kScene, "--via", "cpu", "-o", (out / "out.png").string()}, o);
  EXPECT_EQ(r.signal, SIGXFSZ) << r.exitCode << " " << r.err;
  EXPECT_EQ(entries(out), std::vector<std::string>{});
}

TEST(Round2Cli, EmptyOutputNameIsAUsageError) {
  TempDir dir;
  ChildOptions o;
  o.cwd = dir.path();
  ChildResult render = run({kFenyx, "render", kScene, "--via", "cpu", "-o", ""}, o);
  EXPECT_EQ(render.exitCode, 2) << render.err;
  EXPECT_NE(render.err.find("the name is empty"), std::string::npos) << render.err;
  ChildResult compile = run({kFenyx, "compile", kGraph, "-o", ""}, o);
  EXPECT_EQ(compile.exitCode, 2) << compile.err;
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{});  // no default-named PNG, no outputs
}

// A depfile under a file, or a folder named as the depfile: one line and exit 1 before anything is
// compiled, and no output directory made (it used to be exit 3 after compiling, with the output
// directory left behind, empty). A missing folder is created, as the output directory is.
TEST(Round2Cli, BadDepfilePathIsRefusedBeforeCompiling) {
  TempDir dir;
  writeFile(dir / "file", "x");
  fs::create_directories(dir / "folder");
  ChildResult made = run({kFenyx, "compile", kGraph, "-o", (dir / "o").string(), "--depfile",
                          (dir / "deps" / "sub" / "m.d").string()});
  EXPECT_EQ(made.exitCode, 0) << made.err;
  EXPECT_NE(readFile(dir / "deps" / "sub" / "m.d").find(".layout.json:"), std::string::npos);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {(dir / "file" / "m.d").string(), "which is not a directory"},
      {(dir / "file" / "sub" / "m.d").string(), "which is not a directory"},
      {(dir / "folder").string(), "is a directory"},
  };
  for (const auto& [depfile, says] : cases) {
    ChildResult r = run({kFenyx, "compile", kGraph, "-o", (dir / "out").string(), "--depfile", depfile});
    EXPECT_EQ(r.exitCode, 1) << depfile << ": " << r.err;
    EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out")) << depfile;
  }
}

TEST(Round2Cli, CompileCreatesTheOutputDirectory) {
  TempDir dir;
  const fs::path nested = dir / "a" / "b" / "c";
  ChildResult r = run({kFenyx, "compile", kGraph, "-o", nested.string()});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(readDir(nested).size(), testcommon::compileOutputSuffixes(kGraph).size());
  // A component that exists and is not a directory: exit 1, one line, nothing created.
  writeFile(dir / "file", "x");
  ChildResult notDir = run({kFenyx, "compile", kGraph, "-o", (dir / "file" / "sub").string()});
  EXPECT_EQ(notDir.exitCode, 1) << notDir.err;
  EXPECT_EQ(lines(notDir.err).size(), 1u) << notDir.err;
  EXPECT_NE(notDir.err.find("is not a directory"), std::string::npos) << notDir.err;
  EXPECT_EQ(readFile(dir / "file"), "x");
}

// Nothing written means no directory either: a run whose graphs all have errors creates none.
TEST(Round2Cli, ACompileWithErrorsCreatesNoOutputDirectory) {
  TempDir dir;
  writeFile(dir / "bad.json", R"({"fenyx": 1, "nodes": {}})");
  const fs::path nested = dir / "out" / "sub";
  ChildResult r = run({kFenyx, "compile", (dir / "bad.json").string(), "-o", nested.string()});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("/output: error:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  // With a good graph beside it, the directory is made for the good one's files alone.
  ChildResult mixed = run({kFenyx, "compile", (dir / "bad.json").string(), kGraph, "-o", nested.string()});
  EXPECT_EQ(mixed.exitCode, 1) << mixed.err;
  EXPECT_EQ(readDir(nested).size(), testcommon::compileOutputSuffixes(kGraph).size());
}

}  // namespace
}  // namespace fenyx::reliability
