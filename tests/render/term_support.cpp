#include "term_support.h"

#include <sstream>

namespace fenyx::rtest {

std::vector<Image> TermTest::renderAndCheck(const std::string& scenePath, uint32_t width, uint32_t height,
                                            const std::vector<PixelCheck>& checks,
                                            const std::vector<PathCase>& paths, double tolerance) {
  std::vector<Image> images;
  for (const PathCase& path : paths) {
    RenderResult r = renderOk(scenePath, path, width, height);
    const Image& image = *r.image;
    if (image.rgba.empty()) {
      images.push_back(Image{});
      continue;
    }
    for (const PixelCheck& c : checks) {
      const std::array<int, 4> actual = px(image, c.x, c.y);
      EXPECT_LE(channelError(actual, c.expected), tolerance)
          << path.name << ": pixel (" << c.x << ", " << c.y << ") " << c.what << ": got " << describe(actual)
          << ", expected " << describe(c.expected);
    }
    images.push_back(image);
  }
  return images;
}

void TermTest::checkEveryPixel(const Image& image, const std::string& pathName,
                               const std::function<V4(uint32_t, uint32_t)>& expected, double tolerance) {
  if (image.rgba.empty()) return;
  size_t failing = 0;
  double worst = 0;
  uint32_t worstX = 0, worstY = 0;
  std::ostringstream first;
  for (uint32_t y = 0; y < image.height; ++y)
    for (uint32_t x = 0; x < image.width; ++x) {
      const V4 e = expected(x, y);
      const std::array<int, 4> a = px(image, x, y);
      const double err = channelError(a, e);
      if (err > worst) {
        worst = err;
        worstX = x;
        worstY = y;
      }
      if (err > tolerance) {
        if (failing < 5)
          first << "\n  (" << x << ", " << y << "): got " << describe(a) << ", expected " << describe(e);
        ++failing;
      }
    }
  EXPECT_EQ(failing, 0u) << pathName << ": " << failing << " of " << image.width * image.height
                         << " pixels off the formula by more than " << tolerance << "/255; worst " << worst
                         << "/255 at (" << worstX << ", " << worstY << ")" << first.str();
}

}  // namespace fenyx::rtest
