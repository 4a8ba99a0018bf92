#include "test_support.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace fenyx::test {

namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::vector<fs::path> listGraphs(bool scenes) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(graphsDir())) {
    if (!e.is_regular_file()) continue;
    const std::string name = e.path().filename().string();
    if (!endsWith(name, ".json")) continue;
    if (endsWith(name, ".scene.json") == scenes) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

std::vector<fs::path> exampleMaterials() { return listGraphs(false); }
std::vector<fs::path> exampleScenes() { return listGraphs(true); }

std::string exampleStem(const fs::path& p) {
  std::string name = p.filename().string();
  for (const char* suffix : {".scene.json", ".json"})
    if (endsWith(name, suffix)) return name.substr(0, name.size() - std::string(suffix).size());
  return name;
}

SceneLights readSceneLights(const fs::path& scene) {
  const nlohmann::json j = nlohmann::json::parse(readFile(scene));
  SceneLights out;
  out.material = (scene.parent_path() / j.at("material").get<std::string>()).lexically_normal();
  if (j.contains("lights"))
    for (const auto& l : j.at("lights")) {
      const std::string type = l.at("type").get<std::string>();
      if (type == "directional") out.types.push_back(0);
      else if (type == "point") out.types.push_back(1);
      else if (type == "spot") out.types.push_back(2);
      else throw std::runtime_error("unknown light type '" + type + "' in " + scene.string());
    }
  return out;
}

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
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = readFile(e.path());
  return out;
}

TempDir::TempDir() {
  std::string tmpl = (fs::temp_directory_path() / "fenyx-compiler-test-XXXXXX").string();
  if (!::mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
  path_ = tmpl;
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

ProcessResult run(const std::vector<std::string>& argv, const fs::path& cwd) {
  ProcessResult result;
  int outPipe[2], errPipe[2];
  if (::pipe(outPipe) != 0 || ::pipe(errPipe) != 0) throw std::runtime_error("pipe failed");
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    ::dup2(outPipe[1], 1);
    ::dup2(errPipe[1], 2);
    ::close(outPipe[0]);
    ::close(errPipe[0]);
    ::close(outPipe[1]);
    ::close(errPipe[1]);
    const int devnull = ::open("/dev/null", O_RDONLY);
    if (devnull >= 0) ::dup2(devnull, 0);
    if (!cwd.empty() && ::chdir(cwd.c_str()) != 0) ::_exit(126);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  ::close(outPipe[1]);
  ::close(errPipe[1]);
  pollfd fds[2] = {{outPipe[0], POLLIN, 0}, {errPipe[0], POLLIN, 0}};
  std::string* sinks[2] = {&result.out, &result.err};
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
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status)) result.exitCode = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  return result;
}

ProcessResult fenyx(const std::vector<std::string>& args, const fs::path& cwd) {
  std::vector<std::string> argv{kFenyx};
  argv.insert(argv.end(), args.begin(), args.end());
  return run(argv, cwd);
}

std::string checkText(const std::string& text, const std::string& file, bool* ok) {
  DiagnosticList diags;
  bool loaded = false;
  if (std::optional<GraphDoc> graph = parseGraph(text, file, diags)) loaded = typeCheck(*graph, diags).has_value();
  if (ok) *ok = loaded;
  return diags.format();
}

std::map<std::string, std::string> sourcesOf(const CompiledMaterial& m) {
  return {{"vert.glsl", m.vertexGlsl}, {"frag.glsl", m.fragmentGlsl}, {"vs.hlsl", m.vertexHlsl}, {"ps.hlsl", m.fragmentHlsl}};
}

LightConfig dynamicLights(uint32_t maxLights) {
  LightConfig c;
  c.dynamic = true;
  c.maxLights = maxLights;
  return c;
}

LightConfig staticLights(const std::vector<int>& types) {
  LightConfig c;
  c.dynamic = false;
  c.staticTypes = types;
  return c;
}

}  // namespace fenyx::test
