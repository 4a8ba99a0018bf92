// Helpers of the per-term tests: render one scene on every path and compare pixels with values
// computed from the seed's formulas (render_support.h: phongRef), never with an earlier render.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "render_support.h"

namespace fenyx::rtest {

// Per-term tolerance: 2/255 per channel.
inline constexpr double kTermTolerance = 2.0;

struct PixelCheck {
  uint32_t x, y;
  V4 expected;       // 0..1 per channel
  std::string what;  // what the pixel shows, for the failure message
};

class TermTest : public RenderFixture {
 protected:
  // Renders scenePath on each path, checks each of `checks`, and returns the images (in paths' order;
  // an empty image for a path that failed).
  std::vector<Image> renderAndCheck(const std::string& scenePath, uint32_t width, uint32_t height,
                                    const std::vector<PixelCheck>& checks,
                                    const std::vector<PathCase>& paths = allPathsDynamic(),
                                    double tolerance = kTermTolerance);

  // Checks every pixel of image against expected(x, y) (the sweep behind the point checks); reports
  // the count, the worst pixel and the first few failures.
  void checkEveryPixel(const Image& image, const std::string& pathName,
                       const std::function<V4(uint32_t, uint32_t)>& expected,
                       double tolerance = kTermTolerance);
};

}  // namespace fenyx::rtest
