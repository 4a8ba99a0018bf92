// Failure handling of the CLI (docs/reliability.md): no Vulkan device, device loss and allocation
// failure, unwritable output folders, a full disk (RLIMIT_FSIZE with SIGXFSZ ignored), read-only
// and unreadable inputs.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdlib>

#include "support.h"

namespace fenyx::reliability {
namespace {

const std::string kGraph = (kSourceDir / "graphs" / "seed_phong.json").string();
const std::string kScene = (kSourceDir / "graphs" / "seed_point.scene.json").string();

// No Vulkan driver anywhere: the loader finds only a manifest path that does not exist.
ChildOptions noVulkan() {
  ChildOptions o;
  o.env = {{"VK_ICD_FILENAMES", "/nonexistent/icd.json"},
           {"VK_DRIVER_FILES", std::nullopt},
           {"VK_ADD_DRIVER_FILES", std::nullopt},
           {"VK_LOADER_DEBUG", "all"}};
  return o;
}

// Under ASan, lavapipe's JIT code shows up as leaks of unknown modules (as in render_tests): leak
// detection is off for the children that render on Vulkan, so their exit status is fenyx's own.
std::string asanWithoutLeakCheck() {
  const char* current = std::getenv("ASAN_OPTIONS");
  return std::string(current && *current ? std::string(current) + ":" : "") + "detect_leaks=0";
}

ChildOptions withFault(const std::string& kind) {
  ChildOptions o;
  o.env = {{"VK_LAYER_PATH", FENYX_FAULT_LAYER_DIR},
           {"VK_INSTANCE_LAYERS", "VK_LAYER_FENYX_fault_injection"},
           {"FENYX_FAULT", kind},
           {"ASAN_OPTIONS", asanWithoutLeakCheck()}};
  return o;
}

void expectOneLine(const ChildResult& r) {
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_EQ(r.signal, 0) << r.err;
}

TEST(Failure, NoVulkanDeviceIsOneLineAndExit3) {
  TempDir out;
  for (const char* via : {"glsl", "hlsl"}) {
    ChildOptions o = noVulkan();
    o.env.pop_back();  // no loader debug output: the diagnostic alone
    ChildResult r = run({kFenyx, "render", kScene, "--via", via, "-o", (out / "x.png").string()}, o);
    EXPECT_EQ(r.exitCode, 3) << r.err;
    expectOneLine(r);
    EXPECT_NE(r.err.find("fenyx: error: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("VK_ICD_FILENAMES"), std::string::npos) << r.err;
  }
  EXPECT_TRUE(readDir(out.path()).empty());
}

// stderr without the line the loader prints when it is loaded ("INFO: Vulkan Loader Version ..."):
// what remains is what a Vulkan call made it print (driver and layer searches, errors).
std::string withoutLoaderBanner(const std::string& err) {
  std::string out;
  for (const std::string& line : lines(err))
    if (line.find("Vulkan Loader Version") == std::string::npos) out += line + "\n";
  return out;
}

TEST(Failure, CompileNeedsNoVulkanAtAll) {
  // With the loader's debug output on, any Vulkan call would print; compile makes none.
  TempDir out;
  ChildResult r = run({kFenyx, "compile", kGraph, "-o", out.path().string()}, noVulkan());
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(withoutLoaderBanner(r.err), "");
  EXPECT_EQ(readDir(out.path()).size(), 9u);
  // check and the CPU renderer neither.
  ChildResult c = run({kFenyx, "check", kGraph}, noVulkan());
  EXPECT_EQ(c.exitCode, 0) << c.err;
  EXPECT_EQ(withoutLoaderBanner(c.err), "");
  ChildResult cpu =
      run({kFenyx, "render", kScene, "--via", "cpu", "-o", (out / "cpu.png").string()}, noVulkan());
  EXPECT_EQ(cpu.exitCode, 0) << cpu.err;
  EXPECT_EQ(withoutLoaderBanner(cpu.err), "");
  // The render path, by contrast, does call the loader, which then reports its search.
  ChildResult gpu = run({kFenyx, "render", kScene, "-o", (out / "gpu.png").string()}, noVulkan());
  EXPECT_EQ(gpu.exitCode, 3);
  EXPECT_NE(withoutLoaderBanner(gpu.err).find("vkCreateInstance"), std::string::npos) << gpu.err;
}

// No Vulkan installed at all: fenyx opens the loader only to render on the GPU path (loader.h),
// and does not link it, so a machine without libvulkan1 still compiles.
TEST(Failure, NoVulkanLoaderAtAll) {
  ChildOptions o;
  o.env = {{"FENYX_VULKAN_LOADER", "/nonexistent/libvulkan.so.1"}};
  TempDir out;
  ChildResult r = run({kFenyx, "compile", kGraph, "-o", out.path().string()}, o);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(readDir(out.path()).size(), 9u);
  ChildResult cpu = run({kFenyx, "render", kScene, "--via", "cpu", "-o", (out / "cpu.png").string()}, o);
  EXPECT_EQ(cpu.exitCode, 0) << cpu.err;
  for (const char* via : {"glsl", "hlsl"}) {
    ChildResult gpu = run({kFenyx, "render", kScene, "--via", via, "-o", (out / "gpu.png").string()}, o);
    EXPECT_EQ(gpu.exitCode, 3) << gpu.err;
    expectOneLine(gpu);
    EXPECT_NE(gpu.err.find("fenyx: error: the Vulkan loader /nonexistent/libvulkan.so.1 could not be opened"),
              std::string::npos)
        << gpu.err;
    EXPECT_FALSE(fs::exists(out / "gpu.png"));
  }
  // And the executable does not name the loader among the libraries it needs to start.
  ChildResult elf = run({"/usr/bin/readelf", "-d", kFenyx}, ChildOptions{});
  ASSERT_EQ(elf.exitCode, 0) << elf.err;
  EXPECT_NE(elf.out.find("(NEEDED)"), std::string::npos) << elf.out;
  EXPECT_EQ(elf.out.find("libvulkan"), std::string::npos) << elf.out;
}

TEST(Failure, AllocationFailureIsReported) {
  TempDir out;
  ChildResult r = run({kFenyx, "render", kScene, "-o", (out / "x.png").string()}, withFault("alloc"));
  EXPECT_EQ(r.exitCode, 3) << r.err;
  expectOneLine(r);
  EXPECT_NE(r.err.find("VK_ERROR_OUT_OF_DEVICE_MEMORY"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "x.png"));
}

TEST(Failure, DeviceLossIsReported) {
  TempDir out;
  ChildResult r = run({kFenyx, "render", kScene, "-o", (out / "x.png").string()}, withFault("device_lost"));
  EXPECT_EQ(r.exitCode, 3) << r.err;
  expectOneLine(r);
  EXPECT_NE(r.err.find("VK_ERROR_DEVICE_LOST"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "x.png"));
  // The layer itself passes everything through when no fault is asked for.
  ChildResult ok = run({kFenyx, "render", kScene, "-o", (out / "ok.png").string()}, withFault("none"));
  EXPECT_EQ(ok.exitCode, 0) << ok.err;
}

TEST(Failure, UnwritableOutputDirectory) {
  TempDir dir;
  // As root permission bits stop nothing: /proc is a directory no file can be created in.
  fs::path target = "/proc";
  if (!runningAsRoot()) {
    target = dir / "ro";
    fs::create_directory(target);
    fs::permissions(target, fs::perms::owner_read | fs::perms::owner_exec);
  }
  ChildResult r = run({kFenyx, "compile", kGraph, "-o", target.string()});
  EXPECT_EQ(r.exitCode, 3) << r.err;
  expectOneLine(r);
  EXPECT_NE(r.err.find("error: cannot create a file in '" + target.string() + "'"), std::string::npos)
      << r.err;
  // Not a directory at all (or a component of it): exit 1 before anything is compiled. A missing
  // one is created (Round2Cli.CompileCreatesTheOutputDirectory).
  writeFile(dir / "file", "x");
  ChildResult notDir = run({kFenyx, "compile", kGraph, "-o", (dir / "file").string()});
  EXPECT_EQ(notDir.exitCode, 1) << notDir.err;
  expectOneLine(notDir);
  EXPECT_NE(notDir.err.find("is not a directory"), std::string::npos) << notDir.err;
  // render's output likewise.
  ChildResult png = run({kFenyx, "render", kScene, "--via", "cpu", "-o", (target / "x.png").string()});
  EXPECT_NE(png.exitCode, 0);
  expectOneLine(png);
  EXPECT_NE(png.err.find("cannot create a temporary file in"), std::string::npos) << png.err;
}

TEST(Failure, FullDiskLeavesNothing) {
  // A file size limit stands in for a full disk: with SIGXFSZ ignored, a write past it fails
  // (EFBIG) as a write to a full disk does (ENOSPC).
  TempDir out;
  ChildOptions o;
  o.fileSizeLimit = 2000;  // below the size of the larger outputs
  o.ignoreSigxfsz = true;
  ChildResult r = run({kFenyx, "compile", kGraph, "-o", out.path().string()}, o);
  EXPECT_EQ(r.exitCode, 3) << r.err;
  expectOneLine(r);
  EXPECT_NE(r.err.find("File too large"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(out.path())) << "a failed write must leave no output and no temporary";
  // A batch: every graph fails the same way, each reported on its own line, nothing written.
  TempDir in;
  std::vector<std::string> graphs = writeGraphCopies(in.path(), 1);
  std::vector<std::string> argv = {kFenyx, "compile"};
  argv.insert(argv.end(), graphs.begin(), graphs.end());
  argv.insert(argv.end(), {"-o", out.path().string(), "-j", "2"});
  ChildResult batch = run(argv, o);
  EXPECT_EQ(batch.exitCode, 3) << batch.err;
  EXPECT_EQ(lines(batch.err).size(), graphs.size()) << batch.err;
  EXPECT_TRUE(fs::is_empty(out.path()));
  // render's PNG.
  ChildResult png = run({kFenyx, "render", kScene, "--via", "cpu", "-o", (out / "x.png").string()}, o);
  EXPECT_NE(png.exitCode, 0);
  expectOneLine(png);
  EXPECT_NE(png.err.find("file too large"), std::string::npos) << png.err;
  EXPECT_TRUE(fs::is_empty(out.path()));
}

TEST(Failure, ReadOnlyInputsCompile) {
  TempDir dir;
  const fs::path in = dir / "in", out = dir / "out";
  fs::create_directory(in);
  fs::create_directory(out);
  fs::copy_file(kGraph, in / "g.json");
  fs::permissions(in / "g.json", fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  fs::permissions(in, fs::perms::owner_read | fs::perms::owner_exec);
  ChildResult r = run({kFenyx, "compile", (in / "g.json").string(), "-o", out.string()});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(readDir(out).size(), 9u);
  ChildResult c = run({kFenyx, "check", (in / "g.json").string()});
  EXPECT_EQ(c.exitCode, 0) << c.err;
}

TEST(Failure, DirectoryAsInput) {
  TempDir dir;
  fs::create_directory(dir / "g.json");
  ChildResult d = run({kFenyx, "check", (dir / "g.json").string()});
  EXPECT_EQ(d.exitCode, 1) << d.err;
  expectOneLine(d);
  EXPECT_NE(d.err.find("not a regular file"), std::string::npos) << d.err;
  fs::create_directory(dir / "s.scene.json");
  ChildResult s = run(
      {kFenyx, "render", (dir / "s.scene.json").string(), "--via", "cpu", "-o", (dir / "x.png").string()});
  EXPECT_EQ(s.exitCode, 1) << s.err;
  expectOneLine(s);
  EXPECT_NE(s.err.find("is a directory"), std::string::npos) << s.err;
}

TEST(Failure, UnreadableInputs) {
  if (runningAsRoot()) GTEST_SKIP() << "as root, permission bits do not make a file unreadable";
  TempDir dir;
  writeFile(dir / "secret.json", readFile(kGraph));
  fs::permissions(dir / "secret.json", fs::perms::none);
  ChildResult r = run({kFenyx, "check", (dir / "secret.json").string()});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  expectOneLine(r);
  EXPECT_NE(r.err.find("cannot read the file"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace fenyx::reliability
