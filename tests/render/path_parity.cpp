#include "path_parity.h"

#include <algorithm>
#include <cstdio>

namespace fenyx::rtest {
namespace {

// 1 for pixels where the CPU coverage differs from one of the 8 neighbours (as parity_test.cpp).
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

}  // namespace

void expectPathsAgree(const std::vector<RenderResult>& results, const std::vector<PathCase>& paths,
                      const std::string& name) {
  const RenderResult* cpu = nullptr;
  for (size_t i = 0; i < results.size(); ++i)
    if (paths[i].options.via == RenderPath::Cpu) cpu = &results[i];
  ASSERT_NE(cpu, nullptr);
  ASSERT_TRUE(results[0].image.has_value());
  const Image& reference = *results[0].image;  // GLSL
  const uint32_t w = reference.width, h = reference.height;
  ASSERT_EQ(cpu->coverage.size(), size_t(w) * h);
  const std::vector<uint8_t> edge = silhouette(cpu->coverage, w, h);
  const size_t compared = size_t(std::count(edge.begin(), edge.end(), uint8_t(0)));
  for (size_t i = 1; i < results.size(); ++i) {
    ASSERT_TRUE(results[i].image.has_value()) << paths[i].name;
    const Image& img = *results[i].image;
    size_t failing = 0;
    int maxDiff = 0;
    for (uint32_t y = 0; y < h; ++y)
      for (uint32_t x = 0; x < w; ++x) {
        if (edge[size_t(y) * w + x]) continue;
        int d = 0;
        for (int k = 0; k < 4; ++k)
          d = std::max(d, std::abs(int(reference.pixel(x, y)[k]) - int(img.pixel(x, y)[k])));
        maxDiff = std::max(maxDiff, d);
        if (d > kParityChannelTolerance) ++failing;
      }
    std::printf("[parity] %-24s glsl vs %-4s max %3d/255, %zu of %zu compared pixels over %d/255\n",
                name.c_str(), paths[i].name, maxDiff, failing, compared, kParityChannelTolerance);
    if (double(failing) > kParityFailingFraction * double(compared))
      ADD_FAILURE() << name << ": glsl vs " << paths[i].name << ": " << failing << " of " << compared
                    << " pixels differ by more than " << kParityChannelTolerance << "/255 (max " << maxDiff
                    << "); images: " << writeFailureImages(name, reference, img, edge);
  }
}

}  // namespace fenyx::rtest
