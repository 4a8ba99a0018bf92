// fenyx_bench_graphs DIR [--batch N] [--scale NODES]...: writes DIR/batch/batch_NNN.json (N
// materials, default 200) and DIR/scale/scale_NODES.json for each NODES given, for bench/cli_bench.py.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "bench_graphs.h"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: fenyx_bench_graphs DIR [--batch N] [--textures DIR] [--scale NODES]...\n");
    return 2;
  }
  const fs::path dir = argv[1];
  int batch = 200;
  std::string textures = fs::absolute(FENYX_GRAPHS_TEXTURES).string();
  std::vector<int> scales;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--batch")
      batch = std::atoi(argv[i + 1]);
    else if (flag == "--textures")
      textures = fs::absolute(argv[i + 1]).string();
    else if (flag == "--scale")
      scales.push_back(std::atoi(argv[i + 1]));
  }
  auto write = [](const fs::path& path, const std::string& text) {
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
  };
  for (int i = 0; i < batch; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "batch_%03d.json", i);
    write(dir / "batch" / name, fenyx::bench::batchMaterial(i, textures));
  }
  for (int n : scales)
    write(dir / "scale" / ("scale_" + std::to_string(n) + ".json"), fenyx::bench::scaleGraph(n));
  return 0;
}
