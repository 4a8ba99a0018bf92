// Round 2 (docs/reliability.md section 8): a graph's output files appear all together or not at
// all, a failed write leaves the previous files as they were, and every output name (and every
// temporary name on the way) fits in a file name of 255 bytes.
#include <gtest/gtest.h>

#include <regex>

#include "support.h"

namespace fenyx::reliability {
namespace {

const fs::path kSeed = kSourceDir / "graphs" / "seed_phong.json";

// The seed material under another name, written to dir/FILE.
std::string seedNamed(const fs::path& dir, const std::string& name, const std::string& file = "g.json") {
  const std::string text = std::regex_replace(readFile(kSeed), std::regex("\"name\"\\s*:\\s*\"seed_phong\""),
                                              "\"name\": \"" + name + "\"");
  writeFile(dir / file, text);
  return (dir / file).string();
}

// The names in dir other than `except`, sorted (readDir lists files only: directories count too).
std::vector<std::string> entries(const fs::path& dir, const std::string& except = "") {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename() != except) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

// 229 to 233 characters used to overflow the temporary's name (".NAME.glsl.vert.spv.tmp-PID-N"),
// 234 to 256 the output names themselves: now 241 (255 bytes minus ".glsl.tese.spv") is the limit.
TEST(Round2Outputs, LongestMaterialNameWritesEveryFile) {
  for (size_t length : {229u, 233u, 241u}) {
    TempDir dir;
    const fs::path out = dir / "out";
    fs::create_directory(out);
    const std::string name(length, 'm');
    const std::string graph = seedNamed(dir.path(), name);
    ChildResult r = run({kFenyx, "compile", graph, "-o", out.string()});
    EXPECT_EQ(r.exitCode, 0) << length << ": " << r.err;
    std::vector<std::string> expected;
    for (const std::string& suffix : testcommon::compileOutputSuffixes(kSeed.string()))
      expected.push_back(name + suffix);
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(entries(out), expected) << length;  // all of them, and no temporary left
    EXPECT_NE(readFile(out / (name + ".layout.json")).find("\"" + name + "\""), std::string::npos);
  }
}

TEST(Round2Outputs, MaterialNameLimit) {
  for (size_t length : {242u, 256u}) {
    TempDir dir;
    const std::string graph = seedNamed(dir.path(), std::string(length, 'm'));
    ChildResult r = run({kFenyx, "compile", graph, "-o", dir.path().string()});
    EXPECT_EQ(r.exitCode, 1) << length << ": " << r.err;
    EXPECT_NE(r.err.find("/name: error: name is longer than 241 characters"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("255 bytes"), std::string::npos) << r.err;
    EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"g.json"});
  }
  // Without "name", the file's stem decides it: the same limit, the same diagnostic's reason.
  TempDir dir;
  const std::string stem(245, 's');
  std::string text = std::regex_replace(readFile(kSeed), std::regex("\"name\"\\s*:\\s*\"seed_phong\",?"), "");
  writeFile(dir / (stem + ".json"), text);
  ChildResult r = run({kFenyx, "compile", (dir / (stem + ".json")).string(), "-o", dir.path().string()});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("longer than 241 characters"), std::string::npos) << r.err;
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{stem + ".json"});
}

// The OpenGL targets' suffixes are longer than the default targets' (".essl300.tese.glsl", 18 bytes):
// a name within the limit whose files would not fit is one error at /name and nothing written (it
// used to be exit 3, "File name too long", after the output directory was made).
TEST(Round2Outputs, LongNameWithALongerTargetSuffix) {
  TempDir dir;
  const fs::path out = dir / "out";
  ChildResult tooLong = run({kFenyx, "compile", seedNamed(dir.path(), std::string(241, 'm')), "-o",
                             out.string(), "--target", "essl300"});
  EXPECT_EQ(tooLong.exitCode, 1) << tooLong.err;
  EXPECT_NE(tooLong.err.find("/name: error: the output file '" + std::string(241, 'm') +
                             ".essl300.vert.glsl' would be 259 bytes long"),
            std::string::npos)
      << tooLong.err;
  EXPECT_FALSE(fs::exists(out));
  // 237 bytes and the 18 of the suffix make the longest file name there may be.
  ChildResult fits = run({kFenyx, "compile", seedNamed(dir.path(), std::string(237, 'm')), "-o", out.string(),
                          "--target", "essl300"});
  EXPECT_EQ(fits.exitCode, 0) << fits.err;
  EXPECT_TRUE(fs::exists(out / (std::string(237, 'm') + ".essl300.frag.glsl")));
}

// One rename fails (NAME.layout.json, the last, is a directory): the eight files renamed before it
// get their previous contents back, and nothing else is left in the folder.
TEST(Round2Outputs, FailedRenameRestoresThePreviousFiles) {
  TempDir dir;
  const fs::path out = dir / "out";
  fs::create_directory(out);
  const std::string graph = seedNamed(dir.path(), "m");
  const std::vector<std::string> suffixes = testcommon::compileOutputSuffixes(kSeed.string());
  ASSERT_EQ(suffixes.back(), ".layout.json");
  std::map<std::string, std::string> before;
  for (const std::string& suffix : suffixes)
    if (suffix != ".layout.json") before["m" + suffix] = "previous m" + suffix + "\n";
  for (const auto& [name, contents] : before) writeFile(out / name, contents);
  fs::create_directory(out / "m.layout.json");
  writeFile(out / "m.layout.json" / "inside", "kept");

  ChildResult r = run({kFenyx, "compile", graph, "-o", out.string()});
  EXPECT_EQ(r.exitCode, 3) << r.err;
  EXPECT_NE(r.err.find("m.layout.json"), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_EQ(readDir(out), before);  // the eight old files, byte for byte, and no hidden file
  EXPECT_EQ(entries(out).size(), before.size() + 1);
  EXPECT_EQ(readFile(out / "m.layout.json" / "inside"), "kept");

  // Where nothing was there before, nothing is left.
  const fs::path fresh = dir / "fresh";
  fs::create_directory(fresh);
  fs::create_directory(fresh / "m.layout.json");
  ChildResult f = run({kFenyx, "compile", graph, "-o", fresh.string()});
  EXPECT_EQ(f.exitCode, 3) << f.err;
  EXPECT_EQ(entries(fresh), std::vector<std::string>{"m.layout.json"});
}

// A successful rewrite replaces every file and leaves no hidden backup behind.
TEST(Round2Outputs, RewriteLeavesNoBackups) {
  TempDir dir;
  const fs::path out = dir / "out";
  fs::create_directory(out);
  const std::string graph = seedNamed(dir.path(), "m");
  ASSERT_EQ(run({kFenyx, "compile", graph, "-o", out.string()}).exitCode, 0);
  const auto first = readDir(out);
  for (const auto& [name, contents] : first) writeFile(out / name, "old\n");
  ChildResult r = run({kFenyx, "compile", graph, "-o", out.string()});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(readDir(out), first);
  EXPECT_EQ(entries(out).size(), first.size());
}

}  // namespace
}  // namespace fenyx::reliability
