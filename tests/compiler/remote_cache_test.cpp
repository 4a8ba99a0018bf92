// `fenyx compile --cache http://...` against Debian's nginx, started here on a free localhost port
// with WebDAV PUT (as a build farm would run it, or bazel-remote): the first run stores every stage,
// the second compiles none and writes the same bytes; an entry corrupted on the server is a miss that
// is compiled and stored again; a server that is down, never answers, or refuses writes costs one
// warning and the run's outputs are those of a run without a cache (exit 0).
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "spirv/cache.h"
#include "test_support.h"

namespace fenyx::test {
namespace {

const fs::path kNginx = "/usr/sbin/nginx";

// A localhost port nobody listens on now (the kernel's pick for an ephemeral bind).
int freePort() {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t n = sizeof a;
  ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &n);
  ::close(s);
  return ntohs(a.sin_port);
}

bool accepts(int port) {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(uint16_t(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool ok = ::connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  ::close(s);
  return ok;
}

// nginx serving dir/root with PUT at / and GET only under /readonly/.
class Nginx {
 public:
  explicit Nginx(const fs::path& dir) : dir_(dir), port_(freePort()) {
    fs::create_directories(dir / "root" / "readonly");
    const std::string d = dir.string();
    writeFile(dir / "nginx.conf",
              std::string("daemon off;\n") + (::geteuid() == 0 ? "user root;\n" : "") +
                  "worker_processes 1;\npid " + d + "/nginx.pid;\nerror_log " + d +
                  "/error.log;\nevents {}\nhttp {\n  access_log off;\n  client_body_temp_path " + d +
                  "/body;\n  proxy_temp_path " + d + "/proxy;\n  fastcgi_temp_path " + d +
                  "/fastcgi;\n  uwsgi_temp_path " + d + "/uwsgi;\n  scgi_temp_path " + d +
                  "/scgi;\n  server {\n    listen 127.0.0.1:" + std::to_string(port_) + ";\n    root " + d +
                  "/root;\n    location / { dav_methods PUT; create_full_put_path on; client_max_body_size "
                  "256m; }\n    location /readonly/ { limit_except GET { deny all; } }\n  }\n}\n");
    pid_ = testcommon::start({kNginx.string(), "-c", (dir / "nginx.conf").string(), "-p", d});
    for (int i = 0; i < 100 && !accepts(port_); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ~Nginx() {
    ::kill(pid_, SIGQUIT);
    testcommon::waitFor(pid_);
  }
  bool up() const { return accepts(port_); }
  std::string url(const std::string& prefix) const {
    return "http://127.0.0.1:" + std::to_string(port_) + "/" + prefix;
  }
  fs::path root() const { return dir_ / "root"; }

 private:
  fs::path dir_;
  int port_;
  pid_t pid_ = -1;
};

struct CompileRun {
  ProcessResult result;
  std::map<std::string, std::string> outputs;  // file name -> bytes
};

CompileRun compileWith(const fs::path& out, const std::vector<std::string>& extra, long timeoutMs = 5000) {
  std::vector<std::string> argv{kFenyx,
                                "compile",
                                (kSourceDir / "graphs/seed_phong.json").string(),
                                (kSourceDir / "graphs/textured.json").string(),
                                "-o",
                                out.string()};
  argv.insert(argv.end(), extra.begin(), extra.end());
  testcommon::ProcessOptions options;
  options.env = {{"FENYX_STATS", "1"}, {"FENYX_REMOTE_CACHE_TIMEOUT_MS", std::to_string(timeoutMs)}};
  CompileRun r;
  r.result = testcommon::run(argv, options);
  r.outputs = readTree(out);
  return r;
}

std::string statsLine(const std::string& err, const std::string& prefix) {
  const size_t at = err.find(prefix);
  return at == std::string::npos ? "" : err.substr(at, err.find('\n', at) - at);
}

size_t lines(const std::string& s, const std::string& containing) {
  size_t n = 0;
  for (size_t at = s.find(containing); at != std::string::npos; at = s.find(containing, at + 1)) ++n;
  return n;
}

class RemoteCache : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kNginx)) GTEST_SKIP() << "nginx is absent (scripts/install-deps.sh installs nginx-light)";
    reference_ = compileWith(dir_.path() / "reference", {});
    ASSERT_EQ(reference_.result.exitCode, 0) << reference_.result.err;
  }
  TempDir dir_;
  CompileRun reference_;
};

TEST_F(RemoteCache, TheSecondRunCompilesNothingAndWritesTheSameBytes) {
  Nginx server(dir_.path() / "server");
  ASSERT_TRUE(server.up()) << readFile(dir_.path() / "server/error.log");
  const CompileRun first = compileWith(dir_.path() / "first", {"--cache", server.url("farm")});
  ASSERT_EQ(first.result.exitCode, 0) << first.result.err;
  EXPECT_EQ(statsLine(first.result.err, "fenyx: cache:"),
            "fenyx: cache: 0 hits, 8 misses, 0 corrupt, 8 stored, 0 not stored");
  EXPECT_EQ(std::distance(fs::directory_iterator(server.root() / "farm/ac"), fs::directory_iterator()), 8);
  const CompileRun second = compileWith(dir_.path() / "second", {"--cache", server.url("farm")});
  ASSERT_EQ(second.result.exitCode, 0) << second.result.err;
  // Whether HLSL runs in a helper process depends on the threads alive when the pool starts (curl's
  // may be): the line may end in " (HLSL in a helper process)", which says nothing about the cache.
  const std::string stages = statsLine(second.result.err, "fenyx: stages:");
  EXPECT_TRUE(stages == "fenyx: stages: 8 requested, 0 compiled" ||
              stages == "fenyx: stages: 8 requested, 0 compiled (HLSL in a helper process)")
      << stages;
  EXPECT_EQ(statsLine(second.result.err, "fenyx: cache:"),
            "fenyx: cache: 8 hits, 0 misses, 0 corrupt, 0 stored, 0 not stored");
  EXPECT_EQ(first.outputs, reference_.outputs);
  EXPECT_EQ(second.outputs, reference_.outputs);
}

// Entries are checked when read, as the folder's are: one edited on the server is a miss, compiled
// again and stored over.
TEST_F(RemoteCache, AnEntryCorruptedOnTheServerIsCompiledAgainAndReplaced) {
  Nginx server(dir_.path() / "server");
  ASSERT_TRUE(server.up());
  ASSERT_EQ(compileWith(dir_.path() / "first", {"--cache", server.url("farm")}).result.exitCode, 0);
  const fs::path victim = fs::directory_iterator(server.root() / "farm/ac")->path();
  std::string bytes = readFile(victim);
  bytes[bytes.size() / 2] ^= 0x5a;
  writeFile(victim, bytes);
  const CompileRun second = compileWith(dir_.path() / "second", {"--cache", server.url("farm")});
  ASSERT_EQ(second.result.exitCode, 0) << second.result.err;
  EXPECT_EQ(statsLine(second.result.err, "fenyx: cache:"),
            "fenyx: cache: 7 hits, 0 misses, 1 corrupt, 1 stored, 0 not stored");
  EXPECT_EQ(second.outputs, reference_.outputs);
  EXPECT_NE(readFile(victim), bytes) << "replaced by a good entry";
}

// An answer longer than any entry (kMaxCacheEntryBytes) is a broken server, not a miss: one warning,
// the cache off for the rest of the run, the outputs of a run without it. It used to be a silent
// miss after holding up to 256 MiB per request in flight (3.2 GB at -j 16 from a server that
// streams without end).
TEST_F(RemoteCache, AnAnswerLongerThanAnyEntryTurnsTheCacheOffWithAWarning) {
  Nginx server(dir_.path() / "server");
  ASSERT_TRUE(server.up());
  ASSERT_EQ(compileWith(dir_.path() / "first", {"--cache", server.url("farm")}).result.exitCode, 0);
  writeFile(fs::directory_iterator(server.root() / "farm/ac")->path(),
            std::string(size_t(kMaxCacheEntryBytes) + 1, 'x'));
  const CompileRun second = compileWith(dir_.path() / "second", {"--cache", server.url("farm")});
  ASSERT_EQ(second.result.exitCode, 0) << second.result.err;
  EXPECT_EQ(lines(second.result.err, "warning: remote cache"), 1u) << second.result.err;
  EXPECT_NE(second.result.err.find("GET answered with more than 64 MiB, more than a stage's SPIR-V can be; "
                                   "compiling without it"),
            std::string::npos)
      << second.result.err;
  EXPECT_EQ(second.outputs, reference_.outputs);
}

// Down (nothing listens), silent (accepts but never answers), refusing writes (HTTP 403): one warning
// each, the outputs of a run without a cache, exit 0.
TEST_F(RemoteCache, AServerThatIsDownSilentOrRefusingCostsOneWarning) {
  const CompileRun down =
      compileWith(dir_.path() / "down", {"--cache", "http://127.0.0.1:" + std::to_string(freePort())});
  EXPECT_EQ(down.result.exitCode, 0) << down.result.err;
  EXPECT_EQ(lines(down.result.err, "warning: remote cache"), 1u) << down.result.err;
  EXPECT_NE(down.result.err.find("GET failed: Couldn't connect to server; compiling without it"),
            std::string::npos)
      << down.result.err;
  EXPECT_EQ(down.outputs, reference_.outputs);

  // A socket that is listened on and never accepted: connects (the backlog), then no answer.
  const int silent = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::bind(silent, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  ASSERT_EQ(::listen(silent, 64), 0);
  socklen_t n = sizeof a;
  ::getsockname(silent, reinterpret_cast<sockaddr*>(&a), &n);
  const CompileRun slow = compileWith(
      dir_.path() / "slow", {"--cache", "http://127.0.0.1:" + std::to_string(ntohs(a.sin_port))}, 300);
  ::close(silent);
  EXPECT_EQ(slow.result.exitCode, 0) << slow.result.err;
  EXPECT_EQ(lines(slow.result.err, "warning: remote cache"), 1u) << slow.result.err;
  EXPECT_NE(slow.result.err.find("GET failed: Timeout was reached"), std::string::npos) << slow.result.err;
  EXPECT_EQ(slow.outputs, reference_.outputs);

  Nginx server(dir_.path() / "server");
  ASSERT_TRUE(server.up());
  const CompileRun refused = compileWith(dir_.path() / "refused", {"--cache", server.url("readonly")});
  EXPECT_EQ(refused.result.exitCode, 0) << refused.result.err;
  EXPECT_EQ(lines(refused.result.err, "warning: remote cache"), 1u) << refused.result.err;
  EXPECT_NE(refused.result.err.find("PUT answered HTTP 403"), std::string::npos) << refused.result.err;
  EXPECT_EQ(refused.outputs, reference_.outputs);
}

// The warning names the server as the user gave it: trailing slashes are dropped only from the
// entries' URLs, so `--cache http://` is named `http://`, not `http:`. No server is needed.
TEST(RemoteCacheWarning, NamesTheUrlAsGiven) {
  TempDir dir;
  const std::string port = std::to_string(freePort());
  for (const std::string& url :
       {std::string("http://"), "http://127.0.0.1:" + port + "/", "http://127.0.0.1:" + port + "//"}) {
    const CompileRun run = compileWith(dir.path() / std::to_string(url.size()), {"--cache", url});
    EXPECT_EQ(run.result.exitCode, 0) << url << ": " << run.result.err;
    EXPECT_EQ(lines(run.result.err, "warning: remote cache"), 1u) << run.result.err;
    EXPECT_NE(run.result.err.find("fenyx: warning: remote cache " + url + ": GET failed: "),
              std::string::npos)
        << run.result.err;
  }
}

// libcurl is loaded by a run that names a server, not by every start of fenyx (cli/curl_library.h:
// linked, it and the libraries it needs cost each run about 10 ms of CPU and 6.7 MB). The dynamic
// loader's own log (LD_DEBUG=files) says which shared libraries a run maps.
TEST(RemoteCacheLibrary, OnlyARunWithAServerLoadsLibcurl) {
  TempDir dir;
  auto run = [&](const std::string& name, const std::vector<std::string>& extra) {
    std::vector<std::string> argv{kFenyx, "compile", (kSourceDir / "graphs/seed_phong.json").string(), "-o",
                                  (dir.path() / name).string()};
    argv.insert(argv.end(), extra.begin(), extra.end());
    testcommon::ProcessOptions options;
    options.env = {{"LD_DEBUG", "files"}, {"FENYX_REMOTE_CACHE_TIMEOUT_MS", "2000"}};
    return testcommon::run(argv, options);
  };
  const ProcessResult local = run("local", {"--cache", (dir.path() / "cache").string()});
  EXPECT_EQ(local.exitCode, 0) << local.err;
  EXPECT_NE(local.err.find("file=libc.so.6"), std::string::npos) << "LD_DEBUG gave no log: " << local.err;
  EXPECT_EQ(local.err.find("file=libcurl"), std::string::npos) << local.err;
  const ProcessResult remote = run("remote", {"--cache", "http://127.0.0.1:" + std::to_string(freePort())});
  EXPECT_EQ(remote.exitCode, 0) << remote.err;
  EXPECT_NE(remote.err.find("file=libcurl.so.4"), std::string::npos) << remote.err;
  EXPECT_EQ(lines(remote.err, "warning: remote cache"), 1u) << remote.err;
}

}  // namespace
}  // namespace fenyx::test
