#include "path_parity.h"

#include <algorithm>
#include <cstdio>

namespace fenyx::rtest {
namespace {

// 1 for pixels on the silhouette: the CPU coverage differs from one of the 8 neighbours.
std::vector<uint8_t> silhouette(const std::vector<uint8_t>& coverage, uint32_t w, uint32_t h) {
  std::vector<uint8_t> edge(coverage.size(), 0);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = int(x) + dx, ny = int(y) + dy;
          if (nx < 0 || ny < 0 || nx >= int(w) || ny >= int(h)) continue;
          if (coverage[size_t(ny) * w + size_t(nx)] != coverage[size_t(y) * w + x])
            edge[size_t(y) * w + x] = 1;
        }
  return edge;
}

// One path's image against the reference, outside the silhouette.
void expectImageAgrees(const Image& reference, const Image& img, const std::vector<uint8_t>& edge,
                       size_t compared, const std::string& name, const std::string& ref, const char* path) {
  const uint32_t w = reference.width, h = reference.height;
  ASSERT_EQ(img.width, w) << path;
  ASSERT_EQ(img.height, h) << path;
  size_t failing = 0, differing = 0;
  int maxDiff = 0, maxDiffX = -1, maxDiffY = -1;
  std::string overTolerance;  // the first few pixels over the tolerance, for the log
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      if (edge[size_t(y) * w + x]) continue;
      int d = 0;
      for (int k = 0; k < 4; ++k)
        d = std::max(d, std::abs(int(reference.pixel(x, y)[k]) - int(img.pixel(x, y)[k])));
      if (d > 0) ++differing;
      if (d > kParityChannelTolerance && ++failing <= 5)
        overTolerance += " (" + std::to_string(x) + ", " + std::to_string(y) + "): " + ref + " " +
                         describe(px(reference, x, y)) + " " + path + " " + describe(px(img, x, y)) + ";";
      if (d > maxDiff) {
        maxDiff = d;
        maxDiffX = int(x);
        maxDiffY = int(y);
      }
    }
  std::printf(
      "[parity] %-24s %s vs %-13s max %3d/255 at (%d, %d); %zu differing, %zu over %d/255 of %zu "
      "compared (%zu silhouette pixels excluded)\n",
      name.c_str(), ref.c_str(), path, maxDiff, maxDiffX, maxDiffY, differing, failing,
      kParityChannelTolerance, compared, size_t(w) * h - compared);
  if (!overTolerance.empty())
    std::printf("[parity]   over %d/255:%s\n", kParityChannelTolerance, overTolerance.c_str());
  if (double(failing) > kParityFailingFraction * double(compared)) {
    const std::string diff = writeFailureImages(name + "_" + ref + "_vs_" + path, reference, img, edge);
    ADD_FAILURE() << name << ": " << ref << " vs " << path << ": " << failing << " of " << compared
                  << " pixels differ by more than " << kParityChannelTolerance << "/255 (allowed "
                  << size_t(kParityFailingFraction * double(compared)) << "); max " << maxDiff << "/255 at ("
                  << maxDiffX << ", " << maxDiffY << "): " << ref << " "
                  << describe(px(reference, uint32_t(maxDiffX), uint32_t(maxDiffY))) << ", " << path << " "
                  << describe(px(img, uint32_t(maxDiffX), uint32_t(maxDiffY))) << "; images: " << diff
                  << " (and _reference.png, _actual.png beside it)";
  }
}

}  // namespace

const RenderResult* cpuResult(const std::vector<RenderResult>& results, const std::vector<PathCase>& paths) {
  for (size_t i = 0; i < results.size() && i < paths.size(); ++i)
    if (paths[i].options.via == RenderPath::Cpu) return &results[i];
  return nullptr;
}

void expectPathsAgree(const std::vector<RenderResult>& results, const std::vector<PathCase>& paths,
                      const std::string& name) {
  const RenderResult* cpu = cpuResult(results, paths);
  ASSERT_NE(cpu, nullptr);
  ASSERT_TRUE(results[0].image.has_value()) << paths[0].name;
  const Image& reference = *results[0].image;  // GLSL (or whichever path comes first)
  const uint32_t w = reference.width, h = reference.height;
  ASSERT_GT(w, 0u);
  ASSERT_EQ(cpu->coverage.size(), size_t(w) * h) << "the CPU path gives no coverage mask";
  const std::vector<uint8_t> edge = silhouette(cpu->coverage, w, h);
  const size_t compared = size_t(std::count(edge.begin(), edge.end(), uint8_t(0)));
  for (size_t i = 1; i < results.size(); ++i) {
    ASSERT_TRUE(results[i].image.has_value()) << paths[i].name;
    expectImageAgrees(reference, *results[i].image, edge, compared, name, paths[0].name, paths[i].name);
  }
}

}  // namespace fenyx::rtest
