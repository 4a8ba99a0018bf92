// Round 2 (docs/reliability.md section 8): running out of memory is a resource failure of one
// graph or one scene (exit 3, one line naming it), never an abort, and in a batch every other
// graph is still compiled and written. The memory is capped with RLIMIT_AS in the child, which
// does not work under ASan (it reserves terabytes of address space): these tests skip there.
#include <gtest/gtest.h>

#include <cstdint>

#include "support.h"

namespace fenyx::reliability {
namespace {

const fs::path kSeed = kSourceDir / "graphs" / "seed_phong.json";

#define SKIP_UNDER_SANITIZER()                                                           \
  if (builtWithSanitizer()) GTEST_SKIP() << "RLIMIT_AS does not work under a sanitizer"; \
  static_assert(true)

// A chain of `count` sin nodes from a float4 parameter to an unlit output.
std::string sinChain(size_t count) {
  std::string s =
      R"({"fenyx":1,"name":"chain","nodes":{"p":{"op":"parameter","type":"float4","default":[1,2,3,4]})";
  s.reserve(count * 48);
  for (size_t i = 0; i < count; ++i)
    s += ",\"s" + std::to_string(i) + "\":{\"op\":\"sin\",\"inputs\":{\"a\":\"" +
         (i ? "s" + std::to_string(i - 1) : std::string("p")) + "\"}}";
  s += ",\"u\":{\"op\":\"unlit\",\"inputs\":{\"color\":\"s" + std::to_string(count - 1) +
       "\"}}},\"output\":\"u\"}";
  return s;
}

ChildOptions capped(unsigned long long bytes) {
  ChildOptions o;
  o.addressSpaceLimit = bytes;
  return o;
}

bool mentions(const std::string& err, const std::string& text) {
  return err.find(text) != std::string::npos;
}

TEST(Round2Memory, BatchWritesEveryGraphThatFits) {
  SKIP_UNDER_SANITIZER();
  TempDir dir;
  const fs::path chain = dir / "chain.json";
  writeFile(chain, sinChain(100000));
  const fs::path ref = dir / "ref", out = dir / "out";
  fs::create_directory(ref);
  fs::create_directory(out);
  ASSERT_EQ(run({kFenyx, "compile", kSeed.string(), "-o", ref.string()}).exitCode, 0);

  ChildResult r = run({kFenyx, "compile", chain.string(), kSeed.string(), "-j", "2", "-o", out.string()},
                      capped(400000ull * 1024));
  EXPECT_EQ(r.signal, 0) << r.err;
  EXPECT_EQ(r.exitCode, 3) << r.err;
  const std::vector<std::string> errLines = lines(r.err);
  ASSERT_EQ(errLines.size(), 1u) << r.err;
  EXPECT_TRUE(errLines[0].starts_with(chain.string() + ": error: out of memory")) << r.err;
  EXPECT_EQ(readDir(out), readDir(ref));  // the seed material, all of it, and nothing of the chain
}

TEST(Round2Memory, CpuRenderOutOfMemoryIsExit3) {
  SKIP_UNDER_SANITIZER();
  TempDir dir;
  const std::string scene = (dir / "big.scene.json").string();
  writeFile(scene, R"({"fenyx": 1, "material": ")" + kSeed.string() +
                       R"(", "mesh": "plane", "width": 16384, "height": 16384,
                       "camera": {"eye": [0, 0, 4], "perspective": {"fov_y_deg": 45}},
                       "lights": [{"type": "directional", "direction": [0, 0, -1]}]})");
  const fs::path png = dir / "big.png";
  ChildResult r = run({kFenyx, "render", scene, "--via", "cpu", "-o", png.string(), "--allow-path",
                       kSeed.parent_path().string()},
                      capped(1500000ull * 1024));
  EXPECT_EQ(r.signal, 0) << r.err;
  EXPECT_EQ(r.exitCode, 3) << r.err;
  ASSERT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_TRUE(r.err.starts_with(scene + ": error: out of memory")) << r.err;
  EXPECT_FALSE(fs::exists(png));
}

// A PNG within the texel budget whose pixels do not fit in memory: exit 3, not "corrupt png".
TEST(Round2Memory, PngDecodeOutOfMemoryIsExit3) {
  SKIP_UNDER_SANITIZER();
  TempDir dir;
  // 8192 x 8192 RGBA (256 MiB decoded) declared by a header; stb_image allocates the decoded size
  // before it inflates the (here meaningless) data, and that allocation fails under the cap.
  auto be32 = [](uint32_t v) { return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; };
  std::string png = "\x89PNG\r\n\x1a\n";
  png += be32(13) + "IHDR" + be32(8192) + be32(8192) + std::string("\x08\x06\x00\x00\x00", 5) + be32(0);
  png += be32(16) + "IDAT" + std::string("\x78\x9c", 2) + std::string(14, '\0') + be32(0);
  png += be32(0) + "IEND" + be32(0);
  writeFile(dir / "big.png", png);
  writeFile(dir / "m.json", R"({"fenyx": 1, "name": "m", "nodes": {
    "t": {"op": "parameter", "type": "texture2d", "default": "big.png"},
    "uv": {"op": "texcoord"}, "s": {"op": "sample", "inputs": {"texture": "t", "uv": "uv"}},
    "u": {"op": "unlit", "inputs": {"color": "s"}}}, "output": "u"})");
  const std::string scene = (dir / "s.scene.json").string();
  writeFile(scene, R"({"fenyx": 1, "material": "m.json", "mesh": "plane", "width": 16, "height": 16,
    "camera": {"eye": [0, 0, 4], "perspective": {"fov_y_deg": 45}}})");
  ChildResult r = run({kFenyx, "render", scene, "--via", "cpu", "-o", (dir / "s.png").string()},
                      capped(200000ull * 1024));
  EXPECT_EQ(r.signal, 0) << r.err;
  EXPECT_EQ(r.exitCode, 3) << r.err;
  EXPECT_TRUE(mentions(r.err, "out of memory")) << r.err;
  EXPECT_FALSE(mentions(r.err, "corrupt")) << r.err;
  EXPECT_FALSE(fs::exists(dir / "s.png"));
}

}  // namespace
}  // namespace fenyx::reliability
