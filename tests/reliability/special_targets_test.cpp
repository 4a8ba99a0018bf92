// An output path that names something other than a file (a device, a FIFO) is refused, never
// replaced: renaming a new file over /dev/full or /dev/null as root would silently replace the
// device node for every process on the machine. Every writer goes through base/atomic_file.h, so
// the one rule there is tested directly and through the CLI's two kinds of output (a render's PNG,
// a compile's set of files). The tests use a FIFO of their own, so a regression replaces nothing
// shared; /dev/null is only asked about, never written.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include "base/atomic_file.h"
#include "support.h"

namespace fenyx::reliability {
namespace {

bool isFifo(const fs::path& p) {
  struct stat st {};
  return ::lstat(p.c_str(), &st) == 0 && S_ISFIFO(st.st_mode);
}

const char* kRefused = "which an output never replaces";

TEST(SpecialTargets, TheAtomicWriterRefusesDevicesAndFifos) {
  TempDir dir;
  const fs::path fifo = dir / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  std::string error;
  EXPECT_FALSE(writeFileAtomic(fifo.string(), "x", 1, error));
  EXPECT_NE(error.find("it is a FIFO, " + std::string(kRefused)), std::string::npos) << error;
  EXPECT_TRUE(isFifo(fifo));
  EXPECT_EQ(readDir(dir.path()).size(), 0u);  // no temporary left beside it (readDir lists files)
  error.clear();
  EXPECT_FALSE(canWriteFileAtomic(fifo.string(), error));
  EXPECT_NE(error.find("a FIFO"), std::string::npos) << error;
  error.clear();
  EXPECT_FALSE(canWriteFileAtomic("/dev/null", error));
  EXPECT_NE(error.find("it is a device, " + std::string(kRefused)), std::string::npos) << error;
  EXPECT_EQ(unreplaceableTarget((dir / "missing").string()), "");
  // A symbolic link is replaced (the link, not what it names), as before.
  fs::create_symlink(fifo, dir / "link");
  EXPECT_EQ(unreplaceableTarget((dir / "link").string()), "");
}

TEST(SpecialTargets, RenderRefusesBeforeItRenders) {
  TempDir dir;
  const fs::path fifo = dir / "out.png";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const ChildResult r = run({kFenyx, "render", (kSourceDir / "graphs" / "seed_phong.scene.json").string(),
                             "--via", "cpu", "-o", fifo.string()});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_EQ(lines(r.err),
            std::vector<std::string>{fifo.string() + ": error: cannot write file: it is a FIFO, " + kRefused +
                                     " (name a file instead)"})
      << r.err;
  EXPECT_TRUE(isFifo(fifo));
}

TEST(SpecialTargets, CompileWritesNoneOfItsFiles) {
  TempDir dir;
  ASSERT_EQ(::mkfifo((dir / "seed_phong.layout.json").c_str(), 0644), 0);
  const ChildResult r = run(
      {kFenyx, "compile", (kSourceDir / "graphs" / "seed_phong.json").string(), "-o", dir.path().string()});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("seed_phong.layout.json': it is a FIFO, " + std::string(kRefused)), std::string::npos)
      << r.err;
  EXPECT_TRUE(readDir(dir.path()).empty());  // all or nothing: not one shader beside it
  EXPECT_TRUE(isFifo(dir / "seed_phong.layout.json"));
}

}  // namespace
}  // namespace fenyx::reliability
