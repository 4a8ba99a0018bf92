#include "test_common.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace fenyx::testcommon {

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeFile(const fs::path& p, const std::string& contents) {
  if (p.has_parent_path()) fs::create_directories(p.parent_path());
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << contents;
  if (!out) throw std::runtime_error("cannot write " + p.string());
}

std::map<std::string, std::string> readTree(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = readFile(e.path());
  return files;
}

std::vector<fs::path> exampleFiles(const fs::path& sourceDir, Examples which) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(sourceDir / "graphs")) {
    const std::string name = e.path().filename().string();
    if (!e.is_regular_file() || !name.ends_with(".json")) continue;
    if (name.ends_with(".scene.json") == (which == Examples::Scenes)) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string exampleName(const fs::path& file) {
  std::string name = file.filename().string();
  for (const std::string suffix : {".scene.json", ".json"})
    if (name.ends_with(suffix)) {
      name.resize(name.size() - suffix.size());
      break;
    }
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::map<std::string, std::string> readDir(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file()) files[e.path().filename().string()] = readFile(e.path());
  return files;
}

TempDir::TempDir() {
  std::string tmpl = (fs::temp_directory_path() / "fenyx-test-XXXXXX").string();
  if (!::mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
  path_ = tmpl;
}

TempDir::~TempDir() {
  std::error_code ec;
  // Make everything removable again (tests take permissions away).
  for (auto it = fs::recursive_directory_iterator(path_, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec))
    if (std::error_code entry; it->is_directory(entry))  // not throwing on a symlink loop the test made
      fs::permissions(it->path(), fs::perms::owner_all, fs::perm_options::add, ec);
  fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ec);
  fs::remove_all(path_, ec);
}

namespace {

// Everything the child needs, built before fork (the child may only make async-signal-safe calls).
struct Prepared {
  std::vector<std::string> argvStorage, envStorage;
  std::vector<char*> argv, envp;
  std::string cwd;
  int devNull = -1;
  ~Prepared() {
    if (devNull >= 0) ::close(devNull);
  }
};

void prepare(const std::vector<std::string>& args, const ProcessOptions& options, Prepared& p) {
  p.argvStorage = args;
  p.cwd = options.cwd.string();
  p.devNull = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  for (char** e = environ; *e; ++e) {
    const std::string entry = *e;
    const std::string name = entry.substr(0, entry.find('='));
    bool overridden = false;
    for (const auto& [k, v] : options.env) overridden |= k == name;
    if (!overridden) p.envStorage.push_back(entry);
  }
  for (const auto& [k, v] : options.env)
    if (v) p.envStorage.push_back(k + "=" + *v);
  for (std::string& a : p.argvStorage) p.argv.push_back(a.data());
  p.argv.push_back(nullptr);
  for (std::string& e : p.envStorage) p.envp.push_back(e.data());
  p.envp.push_back(nullptr);
}

// In the child, between fork and exec: only async-signal-safe calls.
[[noreturn]] void execChild(const Prepared& p, const ProcessOptions& options, int outFd, int errFd) {
  if (outFd >= 0) ::dup2(outFd, STDOUT_FILENO);
  if (errFd >= 0) ::dup2(errFd, STDERR_FILENO);
  if (p.devNull >= 0) ::dup2(p.devNull, STDIN_FILENO);  // no child waits on the test's terminal
  if (!p.cwd.empty() && ::chdir(p.cwd.c_str()) != 0) ::_exit(126);
  if (options.fileSizeLimit) {
    struct rlimit r {
      rlim_t(*options.fileSizeLimit), rlim_t(*options.fileSizeLimit)
    };
    ::setrlimit(RLIMIT_FSIZE, &r);
  }
  if (options.addressSpaceLimit) {
    struct rlimit r {
      rlim_t(*options.addressSpaceLimit), rlim_t(*options.addressSpaceLimit)
    };
    ::setrlimit(RLIMIT_AS, &r);
  }
  // An ignored disposition survives exec: the child's writes past the limit then fail with EFBIG.
  ::signal(SIGXFSZ, options.ignoreSigxfsz ? SIG_IGN : SIG_DFL);
  ::execve(p.argv[0], p.argv.data(), p.envp.data());
  ::_exit(127);
}

}  // namespace

ProcessResult run(const std::vector<std::string>& argv, const ProcessOptions& options) {
  Prepared p;
  prepare(argv, options, p);
  int out[2], err[2];
  if (::pipe2(out, O_CLOEXEC) != 0 || ::pipe2(err, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) execChild(p, options, out[1], err[1]);
  ::close(out[1]);
  ::close(err[1]);
  ProcessResult r;
  struct pollfd fds[2] = {{out[0], POLLIN, 0}, {err[0], POLLIN, 0}};
  std::string* sinks[2] = {&r.out, &r.err};
  int open = 2;
  while (open > 0) {
    if (::poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      char buf[65536];
      const ssize_t n = ::read(fds[i].fd, buf, sizeof buf);
      if (n > 0) {
        sinks[i]->append(buf, size_t(n));
      } else if (n == 0 || errno != EINTR) {
        ::close(fds[i].fd);
        fds[i].fd = -1;
        --open;
      }
    }
  }
  const int status = waitFor(pid);
  if (WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  return r;
}

pid_t start(const std::vector<std::string>& argv, const ProcessOptions& options) {
  Prepared p;
  prepare(argv, options, p);
  const int devnull = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) execChild(p, options, devnull, devnull);
  ::close(devnull);
  return pid;
}

int waitFor(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

std::vector<std::string> compileOutputSuffixes(const std::string& graph) {
  const nlohmann::json doc = nlohmann::json::parse(readFile(graph));
  std::vector<std::string> stages;  // file-name parts: vert gives .vert.glsl, .glsl.vert.spv...
  if (doc.value("kind", "material") == "post_process") {
    stages = {"comp"};
  } else {
    stages = {"vert", "frag"};
    if (doc.contains("tessellation")) stages.insert(stages.end(), {"tesc", "tese"});
    bool geometry = doc.contains("sprites");  // sprites: a geometry stage makes the squares
    for (const auto& [id, node] : doc.at("nodes").items()) {
      const std::string op = node.value("op", "");
      geometry |= op == "face_normal" || op == "barycentric";
    }
    if (geometry) stages.push_back("geom");
  }
  // The HLSL source names of each stage.
  const std::map<std::string, std::string> hlsl = {{"vert", "vs"}, {"frag", "ps"}, {"tesc", "hs"},
                                                   {"tese", "ds"}, {"geom", "gs"}, {"comp", "cs"}};
  std::vector<std::string> out;
  for (const std::string& s : stages)
    out.insert(out.end(),
               {"." + s + ".glsl", "." + hlsl.at(s) + ".hlsl", ".glsl." + s + ".spv", ".hlsl." + s + ".spv"});
  out.push_back(".layout.json");
  return out;
}

size_t compileOutputCount(const std::vector<std::string>& graphs) {
  size_t files = 0;
  for (const std::string& g : graphs) files += compileOutputSuffixes(g).size();
  return files;
}

}  // namespace fenyx::testcommon
