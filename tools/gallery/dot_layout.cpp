#include "dot_layout.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <thread>

extern char** environ;

namespace fenyx::gallery {

namespace {

constexpr double kPointsPerInch = 72;

// Runs argv (found on PATH) with `input` on its stdin; its stdout, or nullopt with `error`.
std::optional<std::string> runFilter(const std::vector<std::string>& argv, const std::string& input,
                                     std::string& error) {
  int in[2], out[2];
  if (pipe2(in, O_CLOEXEC) != 0) {
    error = std::strerror(errno);
    return std::nullopt;
  }
  if (pipe2(out, O_CLOEXEC) != 0) {
    error = std::strerror(errno);
    close(in[0]);
    close(in[1]);
    return std::nullopt;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in[0], 0);
  posix_spawn_file_actions_adddup2(&actions, out[1], 1);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(in[0]);
  close(out[1]);
  if (spawned != 0) {
    close(in[1]);
    close(out[0]);
    error = std::string("cannot run ") + argv[0] + ": " + std::strerror(spawned);
    return std::nullopt;
  }
  // The input is written from another thread, so that a child which answers before it has read
  // everything cannot block both of us on full pipes.
  std::thread writer([fd = in[1], &input] {
    size_t done = 0;
    while (done < input.size()) {
      const ssize_t n = write(fd, input.data() + done, input.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      done += size_t(n);
    }
    close(fd);
  });
  std::string output;
  char buffer[65536];
  for (;;) {
    const ssize_t n = read(out[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    output.append(buffer, size_t(n));
  }
  close(out[0]);
  writer.join();
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    error = argv[0] + " failed (exit status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
            ")";
    return std::nullopt;
  }
  return output;
}

}  // namespace

bool haveDot() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && access((std::filesystem::path(dir) / "dot").c_str(), X_OK) == 0) return true;
  return false;
}

std::optional<LaidOutGraph> layOutGraph(double width, const std::vector<double>& heights,
                                        const std::vector<DotEdge>& edges, std::string& error) {
  const size_t nodeCount = heights.size();
  // Nodes are named n0, n1... so that no id needs quoting; fixed-size boxes, since the page draws
  // the nodes itself.
  std::ostringstream dot;
  dot << "digraph g {\n  rankdir=LR; nodesep=0.25; ranksep=0.9;\n"
      << "  node [shape=box, fixedsize=true, label=\"\", width=" << width / kPointsPerInch << "];\n";
  for (size_t i = 0; i < nodeCount; ++i)
    dot << "  n" << i << " [height=" << heights[i] / kPointsPerInch << "];\n";
  for (const DotEdge& e : edges) dot << "  n" << e.from << " -> n" << e.to << ";\n";
  dot << "}\n";
  const std::optional<std::string> plain = runFilter({"dot", "-Tplain"}, dot.str(), error);
  if (!plain) return std::nullopt;
  // -Tplain: "graph SCALE W H", "node NAME X Y W H ...", "edge TAIL HEAD N X1 Y1 ... XN YN ...",
  // "stop"; inches, y up.
  LaidOutGraph g;
  g.centres.resize(nodeCount);
  std::istringstream lines(*plain);
  bool sawGraph = false;
  auto flip = [&](double x, double y) {
    return Point{x * kPointsPerInch, (g.height / kPointsPerInch - y) * kPointsPerInch};
  };
  for (std::string line; std::getline(lines, line);) {
    std::istringstream f(line);
    std::string kind;
    f >> kind;
    if (kind == "graph") {
      double scale = 1;
      f >> scale >> g.width >> g.height;
      g.width *= kPointsPerInch;
      g.height *= kPointsPerInch;
      sawGraph = true;
    } else if (kind == "node") {
      std::string name;
      double x = 0, y = 0;
      f >> name >> x >> y;
      const size_t i = std::strtoul(name.c_str() + 1, nullptr, 10);
      if (i < nodeCount) g.centres[i] = flip(x, y);
    } else if (kind == "edge") {
      std::string tail, head;
      size_t n = 0;
      f >> tail >> head >> n;
      LaidOutGraph::Edge e;
      e.from = int(std::strtoul(tail.c_str() + 1, nullptr, 10));
      e.to = int(std::strtoul(head.c_str() + 1, nullptr, 10));
      for (size_t k = 0; k < n; ++k) {
        double x = 0, y = 0;
        f >> x >> y;
        e.spline.push_back(flip(x, y));
      }
      g.edges.push_back(std::move(e));
    }
  }
  if (!sawGraph) {
    error = "dot gave no layout";
    return std::nullopt;
  }
  return g;
}

}  // namespace fenyx::gallery
