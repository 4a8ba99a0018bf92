// Tests of the reference rasterizer against the Vulkan rasterization rules it claims to follow.
#include "reference/raster.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iostream>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace fenyx::reference {
namespace {

using math::Mat4;
using math::Vec3;
using math::Vec4;

constexpr double kSub = 1.0 / 256.0;  // one sub-pixel step

// Deterministic uniform double in [lo, hi): only the mt19937 output sequence is standardized.
double uniform(std::mt19937& rng, double lo, double hi) {
  return lo + (hi - lo) * (rng() / 4294967296.0);
}
double snapToGrid(double v) {
  return std::round(v * 256.0) / 256.0;
}

// A vertex given in framebuffer coordinates (pixels, y down) and depth z_fb, lifted to clip space with w.
RasterVertex fbVertex(double x, double y, double z, uint32_t width, uint32_t height,
                      std::vector<double> varyings = {}, double w = 1.0) {
  return {{(2.0 * x / width - 1.0) * w, (2.0 * y / height - 1.0) * w, z * w, w}, std::move(varyings)};
}

Image blankImage(uint32_t width, uint32_t height, uint8_t fill = 7) {
  Image image;
  image.width = width;
  image.height = height;
  image.rgba.assign(size_t(width) * height * 4, fill);
  return image;
}

// Everything a draw produced, per pixel.
struct Result {
  RasterStats stats;
  Image image;
  std::vector<uint8_t> coverage;
  std::vector<int> shadeCalls;
  std::vector<double> depth;
  std::vector<std::vector<double>> varyings;
  size_t covered() const { return size_t(std::count(coverage.begin(), coverage.end(), 1)); }
};

using ShadeColor = std::function<std::array<double, 4>(const Fragment&)>;

Result draw(const std::vector<RasterVertex>& vertices, const std::vector<uint32_t>& indices, uint32_t width,
            uint32_t height, ShadeColor color = nullptr) {
  Result r;
  r.image = blankImage(width, height);
  r.shadeCalls.assign(size_t(width) * height, 0);
  r.depth.assign(size_t(width) * height, std::numeric_limits<double>::quiet_NaN());
  r.varyings.resize(size_t(width) * height);
  auto shade = [&](const Fragment& f) {
    const size_t i = size_t(f.y) * width + f.x;
    ++r.shadeCalls[i];
    r.depth[i] = f.depth;
    r.varyings[i].assign(f.varyings, f.varyings + f.varyingCount);
    return color ? color(f) : std::array<double, 4>{1.0, 1.0, 1.0, 1.0};
  };
  r.stats = rasterize(vertices, indices, {width, height}, shade, r.image, &r.coverage);
  return r;
}

// An axis-aligned rectangle as two triangles, split along either diagonal, in either winding.
void addRect(std::vector<RasterVertex>& v, std::vector<uint32_t>& idx, double x0, double y0, double x1,
             double y1, double z, uint32_t width, uint32_t height, bool otherDiagonal = false,
             bool clockwise = false, std::vector<double> varyings = {}) {
  const uint32_t base = uint32_t(v.size());
  v.push_back(fbVertex(x0, y0, z, width, height, varyings));
  v.push_back(fbVertex(x1, y0, z, width, height, varyings));
  v.push_back(fbVertex(x1, y1, z, width, height, varyings));
  v.push_back(fbVertex(x0, y1, z, width, height, varyings));
  std::vector<uint32_t> tris =
      otherDiagonal ? std::vector<uint32_t>{0, 1, 3, 1, 2, 3} : std::vector<uint32_t>{0, 1, 2, 0, 2, 3};
  if (clockwise)
    for (size_t i = 0; i < tris.size(); i += 3) std::swap(tris[i + 1], tris[i + 2]);
  for (uint32_t t : tris) idx.push_back(base + t);
}

// Pixels whose centre lies in [cx0, cx1) x [cy0, cy1) of pixel indices.
std::vector<uint8_t> expectedRect(uint32_t width, uint32_t height, uint32_t cx0, uint32_t cy0, uint32_t cx1,
                                  uint32_t cy1) {
  std::vector<uint8_t> mask(size_t(width) * height, 0);
  for (uint32_t y = cy0; y < cy1; ++y)
    for (uint32_t x = cx0; x < cx1; ++x) mask[size_t(y) * width + x] = 1;
  return mask;
}

// Vulkan-style perspective projection: right-handed view space looking down -z, NDC y down, depth [0, 1].
Mat4 perspective(double fovY, double aspect, double zNear, double zFar) {
  const double f = 1.0 / std::tan(fovY / 2.0);
  Mat4 m;
  m.at(0, 0) = f / aspect;
  m.at(1, 1) = -f;
  m.at(2, 2) = zFar / (zNear - zFar);
  m.at(2, 3) = zNear * zFar / (zNear - zFar);
  m.at(3, 2) = -1.0;
  return m;
}

Vec4 project(const Mat4& proj, const Vec3& p) {
  return proj * Vec4{p[0], p[1], p[2], 1.0};
}

// ---------------------------------------------------------------------------------------------------------
// Fill rule on axis-aligned rectangles.

struct RectCase {
  bool otherDiagonal;
  bool clockwise;
};

class RectFillRule : public ::testing::TestWithParam<RectCase> {};

TEST_P(RectFillRule, EdgesOnPixelCentresFollowTopLeftRule) {
  // Left edge x = 2.5 and top edge y = 3.5 pass through pixel centres and own them; the right edge 7.5 and
  // bottom edge 9.5 do not. So columns 2..6 and rows 3..8: 5 x 6 pixels.
  std::vector<RasterVertex> v;
  std::vector<uint32_t> idx;
  addRect(v, idx, 2.5, 3.5, 7.5, 9.5, 0.5, 16, 16, GetParam().otherDiagonal, GetParam().clockwise);
  const Result r = draw(v, idx, 16, 16);
  EXPECT_EQ(r.coverage, expectedRect(16, 16, 2, 3, 7, 9));
  EXPECT_EQ(r.stats.fragmentsShaded, 30u);
  EXPECT_EQ(r.stats.trianglesIn, 2u);
  EXPECT_EQ(r.stats.trianglesClipped, 0u);
}

TEST_P(RectFillRule, EdgesBetweenPixelCentres) {
  std::vector<RasterVertex> v;
  std::vector<uint32_t> idx;
  addRect(v, idx, 2.0, 3.0, 7.0, 9.0, 0.5, 16, 16, GetParam().otherDiagonal, GetParam().clockwise);
  const Result r = draw(v, idx, 16, 16);
  EXPECT_EQ(r.coverage, expectedRect(16, 16, 2, 3, 7, 9));
  EXPECT_EQ(r.stats.fragmentsShaded, 30u);
}

TEST_P(RectFillRule, VerticesSnapToEightSubPixelBits) {
  // 2.5 + 1/1024 snaps to 2.5 (on the left edge, covered); 9.5 - 1/1024 snaps to 9.5 (bottom, not covered).
  // A whole sub-pixel step off the centre is a different position: 2.5 + 1/256 leaves column 2 out and
  // 9.5 + 1/256 brings row 9 in.
  for (const bool wholeStep : {false, true}) {
    const double d = wholeStep ? kSub : kSub / 4.0;
    std::vector<RasterVertex> v;
    std::vector<uint32_t> idx;
    addRect(v, idx, 2.5 + d, 3.5, 7.5, 9.5 + (wholeStep ? d : -d), 0.5, 16, 16, GetParam().otherDiagonal,
            GetParam().clockwise);
    const Result r = draw(v, idx, 16, 16);
    EXPECT_EQ(r.coverage, wholeStep ? expectedRect(16, 16, 3, 3, 7, 10) : expectedRect(16, 16, 2, 3, 7, 9))
        << "whole step " << wholeStep;
  }
}

INSTANTIATE_TEST_SUITE_P(DiagonalsAndWindings, RectFillRule,
                         ::testing::Values(RectCase{false, false}, RectCase{false, true},
                                           RectCase{true, false}, RectCase{true, true}),
                         [](const ::testing::TestParamInfo<RectCase>& info) {
                           return std::string(info.param.otherDiagonal ? "Diagonal13" : "Diagonal02") +
                                  (info.param.clockwise ? "Clockwise" : "CounterClockwise");
                         });

TEST(RasterFillRule, TwoTrianglesSharingADiagonalThroughPixelCentres) {
  // The shared diagonal (0.5, 0.5)-(15.5, 15.5) passes exactly through the centres (i + 0.5, i + 0.5);
  // each of them must be owned by exactly one of the two triangles.
  std::vector<RasterVertex> v = {fbVertex(0.5, 0.5, 0.5, 16, 16), fbVertex(15.5, 0.5, 0.5, 16, 16),
                                 fbVertex(15.5, 15.5, 0.5, 16, 16), fbVertex(0.5, 15.5, 0.5, 16, 16)};
  std::vector<int> total(256, 0);
  for (const std::vector<uint32_t>& tri : {std::vector<uint32_t>{0, 1, 2}, std::vector<uint32_t>{0, 2, 3}}) {
    const Result r = draw(v, tri, 16, 16);
    for (size_t i = 0; i < total.size(); ++i) total[i] += r.coverage[i];
  }
  // Columns 0..14, rows 0..14 (left/top edges at 0.5 own the centres, right/bottom at 15.5 do not).
  for (uint32_t y = 0; y < 16; ++y)
    for (uint32_t x = 0; x < 16; ++x)
      EXPECT_EQ(total[y * 16 + x], (x < 15 && y < 15) ? 1 : 0) << x << "," << y;
}

// ---------------------------------------------------------------------------------------------------------
// Watertightness: triangles drawn one by one never cover a pixel twice and leave no gaps.

// Twice the signed area of (a, b, p), exact for coordinates on the sub-pixel grid of a small target.
double cross2(double ax, double ay, double bx, double by, double px, double py) {
  return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
}

TEST(RasterWatertight, RandomFansAroundAVertex) {
  constexpr uint32_t kSize = 32;
  std::mt19937 rng(1234);
  for (int fan = 0; fan < 24; ++fan) {
    // Even fans are centred on a pixel centre, so the shared vertex is itself a sample.
    const double cx = fan % 2 == 0 ? 15.5 : snapToGrid(uniform(rng, 14, 17));
    const double cy = fan % 2 == 0 ? 16.5 : snapToGrid(uniform(rng, 14, 17));
    // Spokes along the axes make horizontal and vertical shared edges through sample rows/columns; the
    // others are random, one per half-quadrant so that every sector is below 180 degrees.
    std::vector<double> angles;
    for (int q = 0; q < 4; ++q) {
      const double base = q * std::numbers::pi / 2;
      angles.push_back(base);
      angles.push_back(base + uniform(rng, 0.1, 0.7));
      angles.push_back(base + uniform(rng, 0.85, 1.45));
    }
    std::vector<double> px, py;  // ring vertices, on the sub-pixel grid
    for (double a : angles) {
      const double radius = uniform(rng, 5, 13);
      px.push_back(snapToGrid(cx + radius * std::cos(a)));
      py.push_back(snapToGrid(cy + radius * std::sin(a)));
    }
    const size_t n = angles.size();
    std::vector<RasterVertex> v = {fbVertex(cx, cy, 0.5, kSize, kSize)};
    for (size_t i = 0; i < n; ++i) v.push_back(fbVertex(px[i], py[i], 0.5, kSize, kSize));

    std::vector<int> total(kSize * kSize, 0);
    std::vector<uint32_t> all;
    for (size_t i = 0; i < n; ++i) {
      std::vector<uint32_t> tri = {0, uint32_t(1 + i), uint32_t(1 + (i + 1) % n)};
      if (rng() % 2) std::swap(tri[1], tri[2]);  // mixed windings
      all.insert(all.end(), tri.begin(), tri.end());
      const Result r = draw(v, tri, kSize, kSize);
      for (size_t k = 0; k < total.size(); ++k) total[k] += r.coverage[k];
    }

    size_t expectedCount = 0, unsure = 0;
    for (uint32_t y = 0; y < kSize; ++y)
      for (uint32_t x = 0; x < kSize; ++x) {
        const double sx = x + 0.5, sy = y + 0.5;
        const int count = total[y * kSize + x];
        ASSERT_LE(count, 1) << "fan " << fan << " pixel " << x << "," << y << " covered twice";
        // Exact point-in-polygon for the star-shaped fan; the outer boundary itself is left to the rule.
        int inside = sx == cx && sy == cy ? 1 : 0;
        bool onBoundary = false;
        for (size_t i = 0; i < n && !inside; ++i) {
          const size_t j = (i + 1) % n;
          if (cross2(cx, cy, px[i], py[i], sx, sy) >= 0 && cross2(cx, cy, sx, sy, px[j], py[j]) >= 0) {
            const double outer = cross2(px[i], py[i], px[j], py[j], sx, sy);
            if (outer == 0) onBoundary = true;
            if (outer > 0) inside = 1;
          }
        }
        if (onBoundary && !inside) {
          ++unsure;
          continue;
        }
        expectedCount += inside;
        EXPECT_EQ(count, inside) << "fan " << fan << " pixel " << x << "," << y;
      }
    if (fan % 2 == 0) {
      EXPECT_EQ(total[16 * kSize + 15], 1) << "the sample on the shared vertex, fan " << fan;
    }

    // One draw of the whole fan shades exactly the union, once per pixel, close to the polygon's area.
    const Result r = draw(v, all, kSize, kSize);
    size_t unionCount = 0;
    for (size_t k = 0; k < total.size(); ++k) {
      EXPECT_EQ(r.coverage[k], total[k]);
      EXPECT_EQ(r.shadeCalls[k], total[k]);
      unionCount += total[k];
    }
    EXPECT_EQ(r.stats.fragmentsShaded, unionCount);
    EXPECT_GE(unionCount, expectedCount);
    EXPECT_LE(unionCount, expectedCount + unsure);
    double area = 0;
    for (size_t i = 0; i < n; ++i)
      area += std::abs(cross2(cx, cy, px[i], py[i], px[(i + 1) % n], py[(i + 1) % n]));
    area /= 2;
    EXPECT_NEAR(double(unionCount), area, 0.1 * area) << "fan " << fan;
  }
}

TEST(RasterWatertight, JitteredMeshCoversItsRectangleExactlyOnce) {
  // A 7 x 6 grid over [2, 30] x [3, 29] with jittered interior vertices, random diagonals and windings.
  // The boundary lies between pixel centres, so exactly 28 x 26 pixels must be covered, each once.
  constexpr uint32_t kSize = 32, kNx = 7, kNy = 6;
  std::mt19937 rng(99);
  for (int mesh = 0; mesh < 8; ++mesh) {
    std::vector<RasterVertex> v;
    for (uint32_t j = 0; j <= kNy; ++j)
      for (uint32_t i = 0; i <= kNx; ++i) {
        double x = 2.0 + 28.0 * i / kNx, y = 3.0 + 26.0 * j / kNy;
        if (i > 0 && i < kNx) x = snapToGrid(x + uniform(rng, -1.2, 1.2));
        if (j > 0 && j < kNy) y = snapToGrid(y + uniform(rng, -1.2, 1.2));
        v.push_back(fbVertex(x, y, uniform(rng, 0.1, 0.9), kSize, kSize));
      }
    std::vector<uint32_t> all;
    std::vector<int> total(kSize * kSize, 0);
    for (uint32_t j = 0; j < kNy; ++j)
      for (uint32_t i = 0; i < kNx; ++i) {
        const uint32_t a = j * (kNx + 1) + i, b = a + 1, c = a + kNx + 1, d = c + 1;
        std::vector<uint32_t> tris =
            rng() % 2 ? std::vector<uint32_t>{a, b, d, a, d, c} : std::vector<uint32_t>{a, b, c, b, d, c};
        for (size_t t = 0; t < tris.size(); t += 3) {
          if (rng() % 2) std::swap(tris[t + 1], tris[t + 2]);
          const std::vector<uint32_t> tri(tris.begin() + t, tris.begin() + t + 3);
          const Result r = draw(v, tri, kSize, kSize);
          for (size_t k = 0; k < total.size(); ++k) total[k] += r.coverage[k];
        }
        all.insert(all.end(), tris.begin(), tris.end());
      }
    std::vector<uint8_t> expected = expectedRect(kSize, kSize, 2, 3, 30, 29);
    for (size_t k = 0; k < total.size(); ++k)
      ASSERT_EQ(total[k], expected[k]) << "mesh " << mesh << " pixel " << k;

    const Result r = draw(v, all, kSize, kSize);
    EXPECT_EQ(r.coverage, expected);
    EXPECT_EQ(r.stats.fragmentsShaded, 28u * 26u);  // = the rectangle's area
    EXPECT_EQ(*std::max_element(r.shadeCalls.begin(), r.shadeCalls.end()), 1);
  }
}

// ---------------------------------------------------------------------------------------------------------
// Output conversion.

TEST(RasterOutput, UnormRoundingAndClamping) {
  const std::vector<std::pair<double, uint8_t>> cases = {
      {0.5, 128},         {0.0, 0},
      {1.0, 255},         {-0.25, 0},
      {1.7, 255},         {0.25, 64},
      {100.0 / 255, 100}, {-1e300, 0},
      {1e300, 255},       {std::numeric_limits<double>::quiet_NaN(), 0},
      {1.49 / 255, 1},    {1.51 / 255, 2}};
  for (const auto& [value, expected] : cases) {
    std::vector<RasterVertex> v;
    std::vector<uint32_t> idx;
    addRect(v, idx, 1, 1, 3, 3, 0.5, 4, 4);
    const Result r = draw(v, idx, 4, 4, [&](const Fragment&) {
      return std::array<double, 4>{value, 0.5, 2.0, -1.0};
    });
    for (uint32_t y = 0; y < 4; ++y)
      for (uint32_t x = 0; x < 4; ++x) {
        const uint8_t* p = r.image.pixel(x, y);
        const bool inside = x >= 1 && x < 3 && y >= 1 && y < 3;
        if (inside) {
          EXPECT_EQ(p[0], expected) << value;
          EXPECT_EQ(p[1], 128);
          EXPECT_EQ(p[2], 255);
          EXPECT_EQ(p[3], 0);
        } else {
          for (int c = 0; c < 4; ++c) EXPECT_EQ(p[c], 7) << "background must be kept";
        }
      }
  }
}

// ---------------------------------------------------------------------------------------------------------
// Depth test.

TEST(RasterDepth, NearerWinsInEitherDrawOrderAndEqualDepthKeepsTheFirst) {
  const auto idColor = [](const Fragment& f) { return std::array<double, 4>{f.varyings[0], 0, 0, 1}; };
  for (const bool swapOrder : {false, true}) {
    for (const bool equalDepth : {false, true}) {
      // Rect A covers columns 2..9, rect B columns 6..13; they overlap in columns 6..9.
      std::vector<RasterVertex> v;
      std::vector<uint32_t> idx;
      const double zA = equalDepth ? 0.5 : 0.3, zB = equalDepth ? 0.5 : 0.6;
      auto addA = [&] { addRect(v, idx, 2, 2, 10, 10, zA, 16, 16, false, false, {1.0}); };
      auto addB = [&] { addRect(v, idx, 6, 4, 14, 12, zB, 16, 16, true, true, {0.0}); };
      if (swapOrder) {
        addB();
        addA();
      } else {
        addA();
        addB();
      }
      const Result r = draw(v, idx, 16, 16, idColor);
      const uint8_t expectedOverlap = equalDepth ? (swapOrder ? 0 : 255) : 255;
      for (uint32_t y = 4; y < 10; ++y)
        for (uint32_t x = 6; x < 10; ++x) {
          EXPECT_EQ(r.image.pixel(x, y)[0], expectedOverlap)
              << "swap " << swapOrder << " equal " << equalDepth;
          EXPECT_DOUBLE_EQ(r.depth[y * 16 + x], zA);
        }
      // Hidden fragments are never shaded: one call per pixel of the union (64 + 64 - 24).
      EXPECT_EQ(r.stats.fragmentsShaded, 104u);
      EXPECT_EQ(*std::max_element(r.shadeCalls.begin(), r.shadeCalls.end()), 1);
    }
  }
}

TEST(RasterDepth, RandomOverlapsResolveToTheFirstNearestFragment) {
  // Each triangle drawn alone gives its fragments' depths; together, every pixel must show the first of
  // the triangles with the smallest depth there.
  constexpr uint32_t kSize = 24;
  std::mt19937 rng(7);
  std::vector<RasterVertex> v;
  std::vector<uint32_t> all;
  for (uint32_t t = 0; t < 30; ++t) {
    for (int k = 0; k < 3; ++k)
      v.push_back(fbVertex(uniform(rng, -4, 28), uniform(rng, -4, 28), uniform(rng, 0, 1), kSize, kSize,
                           {double(t)}, uniform(rng, 0.5, 2.0)));
    all.insert(all.end(), {3 * t, 3 * t + 1, 3 * t + 2});
  }
  // Coplanar duplicates of a few triangles, drawn later, must lose every tie.
  for (uint32_t t : {3u, 11u, 20u}) {
    const uint32_t base = uint32_t(v.size());
    for (int k = 0; k < 3; ++k) {
      RasterVertex copy = v[3 * t + k];
      copy.varyings = {double(100 + t)};
      v.push_back(copy);
    }
    all.insert(all.end(), {base, base + 2, base + 1});  // and in the other winding
  }
  std::vector<double> bestDepth(kSize * kSize, 1.0);
  std::vector<double> bestId(kSize * kSize, -1);
  for (size_t t = 0; t < all.size() / 3; ++t) {
    const std::vector<uint32_t> tri(all.begin() + 3 * t, all.begin() + 3 * t + 3);
    const Result r = draw(v, tri, kSize, kSize);
    for (size_t k = 0; k < bestDepth.size(); ++k)
      if (r.coverage[k] && r.depth[k] < bestDepth[k]) {
        bestDepth[k] = r.depth[k];
        bestId[k] = r.varyings[k][0];
      }
  }
  const Result r = draw(v, all, kSize, kSize);
  for (size_t k = 0; k < bestDepth.size(); ++k) {
    EXPECT_EQ(r.coverage[k], bestId[k] >= 0 ? 1 : 0) << k;
    if (!r.coverage[k]) continue;
    EXPECT_EQ(r.depth[k], bestDepth[k]) << k;
    EXPECT_NEAR(r.varyings[k][0], bestId[k], 1e-9) << k;
    EXPECT_LT(r.varyings[k][0], 99.5) << "a later coplanar duplicate won a tie at " << k;
  }
  EXPECT_EQ(r.stats.fragmentsShaded, r.covered());
}

TEST(RasterDepth, FarPlaneFailsLessAgainstTheClearValue) {
  for (const double z : {0.0, 1.0}) {
    std::vector<RasterVertex> v;
    std::vector<uint32_t> idx;
    addRect(v, idx, 0, 0, 4, 4, z, 4, 4);
    const Result r = draw(v, idx, 4, 4);
    EXPECT_EQ(r.covered(), z < 1.0 ? 16u : 0u) << z;
    EXPECT_EQ(r.stats.trianglesClipped, 0u);
  }
}

// ---------------------------------------------------------------------------------------------------------
// Perspective-correct interpolation.

TEST(RasterInterpolation, PerspectiveCorrectOnAPlaneTiltedInDepth) {
  // The view-space trapezoid on the plane x + z = -3, from x = -1 (z = -2) to x = 3 (z = -6), projects with
  // a 90-degree frustum to exactly the square [16, 48]^2 of a 64 x 64 target (all vertices on the grid).
  constexpr uint32_t kSize = 64;
  constexpr double kNear = 0.5, kFar = 10.0;
  const Mat4 proj = perspective(std::numbers::pi / 2, 1.0, kNear, kFar);
  const std::vector<Vec3> corners = {{-1, -1, -2}, {-1, 1, -2}, {3, 3, -6}, {3, -3, -6}};
  std::vector<RasterVertex> v;
  for (const Vec3& c : corners) v.push_back({project(proj, c), {c[0], c[1], c[2]}});
  const Result r = draw(v, {0, 1, 2, 0, 2, 3}, kSize, kSize);
  EXPECT_EQ(r.coverage, expectedRect(kSize, kSize, 16, 16, 48, 48));

  double maxAffineGap = 0;
  for (uint32_t y = 16; y < 48; ++y)
    for (uint32_t x = 16; x < 48; ++x) {
      // The eye ray through the pixel centre is t * (ndcX, -ndcY, -1); it meets the plane at t.
      const double ndcX = 2.0 * (x + 0.5) / kSize - 1.0, ndcY = 2.0 * (y + 0.5) / kSize - 1.0;
      const double t = 3.0 / (1.0 - ndcX);
      const std::vector<double>& got = r.varyings[y * kSize + x];
      ASSERT_EQ(got.size(), 3u);
      EXPECT_NEAR(got[0], ndcX * t, 1e-12);
      EXPECT_NEAR(got[1], -ndcY * t, 1e-12);
      EXPECT_NEAR(got[2], -t, 1e-12);
      const double analyticDepth = (kFar / (kNear - kFar) * -t + kNear * kFar / (kNear - kFar)) / t;
      EXPECT_NEAR(r.depth[y * kSize + x], analyticDepth, 1e-12);
      // Screen-space (affine) interpolation of x would be linear in the pixel column.
      const double affine = -1.0 + 4.0 * (x + 0.5 - 16.0) / 32.0;
      maxAffineGap = std::max(maxAffineGap, std::abs(affine - ndcX * t));
    }
  EXPECT_GT(maxAffineGap, 0.5) << "the test must distinguish perspective from affine interpolation";
}

TEST(RasterInterpolation, WindingAndVertexOrderDoNotMatter) {
  constexpr uint32_t kSize = 24;
  std::mt19937 rng(3);
  for (int t = 0; t < 20; ++t) {
    std::vector<RasterVertex> v;
    for (int k = 0; k < 3; ++k)
      v.push_back(fbVertex(uniform(rng, -2, 26), uniform(rng, -2, 26), uniform(rng, 0, 1), kSize, kSize,
                           {uniform(rng, -1, 1), uniform(rng, 0, 5)}, uniform(rng, 0.2, 3)));
    const Result ref = draw(v, {0, 1, 2}, kSize, kSize);
    for (const std::vector<uint32_t>& order :
         {std::vector<uint32_t>{0, 2, 1}, std::vector<uint32_t>{1, 2, 0}, std::vector<uint32_t>{2, 1, 0}}) {
      const Result r = draw(v, order, kSize, kSize);
      ASSERT_EQ(r.coverage, ref.coverage);
      for (size_t k = 0; k < r.coverage.size(); ++k) {
        if (!r.coverage[k]) continue;
        EXPECT_NEAR(r.depth[k], ref.depth[k], 1e-12);
        for (size_t c = 0; c < 2; ++c) EXPECT_NEAR(r.varyings[k][c], ref.varyings[k][c], 1e-9);
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------------------
// Clipping.

TEST(RasterClipping, TriangleCrossingTheNearPlaneRendersOnlyItsVisiblePart) {
  // A floor triangle (y = -0.25) from 8 units in front of the camera to 2 units behind it: it crosses
  // z = 0 and w = 0 in clip space, and the near-plane cut (t = 0.5) is on screen, at row 48. All
  // vertices, also the two made by clipping, project onto the sub-pixel grid, so the interpolated
  // view-space distance t = -z (the varying) must match the analytic one.
  constexpr uint32_t kSize = 64;
  constexpr double kNear = 0.5, kFar = 20.0;
  const Mat4 proj = perspective(std::numbers::pi / 2, 1.0, kNear, kFar);
  constexpr double kFloor = -0.25;
  const std::vector<Vec3> tri = {{-4, kFloor, -8}, {4, kFloor, -8}, {0.5, kFloor, 2}};
  std::vector<RasterVertex> v;
  for (const Vec3& c : tri) v.push_back({project(proj, c), {-c[2]}});
  ASSERT_LT(v[2].clip[3], 0.0);
  const Result r = draw(v, {0, 1, 2}, kSize, kSize);
  EXPECT_EQ(r.stats.trianglesClipped, 1u);

  size_t expected = 0, mismatches = 0;
  double maxError = 0;
  for (uint32_t y = 0; y < kSize; ++y)
    for (uint32_t x = 0; x < kSize; ++x) {
      const size_t k = y * kSize + x;
      const double ndcX = 2.0 * (x + 0.5) / kSize - 1.0, ndcY = 2.0 * (y + 0.5) / kSize - 1.0;
      // The eye ray t * (ndcX, -ndcY, -1) meets the floor at t = -kFloor / ndcY (lower half of the image).
      bool visible = false;
      double t = 0;
      if (ndcY > 0) {
        t = -kFloor / ndcY;
        const double hx = ndcX * t, hz = -t;
        const auto side = [&](const Vec3& a, const Vec3& b) {
          return (b[0] - a[0]) * (hz - a[2]) - (b[2] - a[2]) * (hx - a[0]);
        };
        const double s0 = side(tri[0], tri[1]), s1 = side(tri[1], tri[2]), s2 = side(tri[2], tri[0]);
        visible = ((s0 > 0 && s1 > 0 && s2 > 0) || (s0 < 0 && s1 < 0 && s2 < 0)) && t >= kNear;
      }
      expected += visible;
      mismatches += (r.coverage[k] == 1) != visible;
      if (!r.coverage[k]) continue;
      ASSERT_TRUE(std::isfinite(r.depth[k]) && std::isfinite(r.varyings[k][0])) << x << "," << y;
      EXPECT_GE(r.depth[k], 0.0);
      EXPECT_LE(r.depth[k], 1.0);
      EXPECT_GE(r.varyings[k][0], kNear - 1e-9) << "a fragment in front of the near plane";
      if (visible) maxError = std::max(maxError, std::abs(r.varyings[k][0] - t) / t);
    }
  EXPECT_GT(expected, 500u);
  EXPECT_LE(mismatches, 3u) << "only samples within a sub-pixel of an edge may differ";
  EXPECT_LT(maxError, 1e-12);
}

TEST(RasterClipping, SharedEdgeCrossingTheNearPlaneStaysWatertight) {
  // A floor quad reaching behind the camera, split along a diagonal that crosses z = 0: the two clipped
  // halves, drawn separately, must still tile the visible part without overlap or gap.
  constexpr uint32_t kSize = 48;
  const Mat4 proj = perspective(std::numbers::pi / 2, 1.0, 0.5, 20.0);
  const std::vector<Vec3> quad = {{-4, -1, -8}, {3, -1, -7}, {2.7, -1, 3}, {-2.2, -1, 1.3}};
  std::vector<RasterVertex> v;
  for (const Vec3& c : quad) v.push_back({project(proj, c), {}});
  std::vector<int> total(kSize * kSize, 0);
  for (const std::vector<uint32_t>& tri : {std::vector<uint32_t>{0, 1, 2}, std::vector<uint32_t>{2, 0, 3}}) {
    const Result r = draw(v, tri, kSize, kSize);
    EXPECT_EQ(r.stats.trianglesClipped, 1u);
    for (size_t k = 0; k < total.size(); ++k) total[k] += r.coverage[k];
  }
  const Result both = draw(v, {0, 1, 2, 2, 0, 3}, kSize, kSize);
  for (size_t k = 0; k < total.size(); ++k) {
    ASSERT_LE(total[k], 1) << k;
    EXPECT_EQ(both.coverage[k], total[k]) << k;
  }
  // Below the horizon every row from the near-plane cut down to the bottom is a solid run of pixels.
  for (uint32_t y = kSize / 2; y < kSize; ++y) {
    uint32_t first = kSize, last = 0, count = 0;
    for (uint32_t x = 0; x < kSize; ++x)
      if (total[y * kSize + x]) {
        first = std::min(first, x);
        last = std::max(last, x);
        ++count;
      }
    if (count > 0) {
      EXPECT_EQ(count, last - first + 1) << "gap in row " << y;
    }
  }
  EXPECT_GT(both.covered(), 300u);
}

TEST(RasterClipping, BehindTheCameraOrBeyondFarRendersNothing) {
  for (const double z : {-0.5, 1.5}) {  // z < 0 or z > w everywhere
    std::vector<RasterVertex> v;
    std::vector<uint32_t> idx;
    addRect(v, idx, -4, -4, 20, 20, z, 16, 16);
    const Result r = draw(v, idx, 16, 16);
    EXPECT_EQ(r.covered(), 0u);
    EXPECT_EQ(r.stats.trianglesClipped, 2u);
  }
  const std::vector<RasterVertex> behind = {
      {{0, 0, 0.5, -1}, {}}, {{1, 0, 0.5, -1}, {}}, {{0, 1, 0.5, -1}, {}}};
  EXPECT_EQ(draw(behind, {0, 1, 2}, 16, 16).covered(), 0u);
}

TEST(RasterClipping, VertexAtWZeroAndHugeCoordinatesStayFinite) {
  // A vertex at infinity (w = 0, but 0 <= z <= w holds) and one far beyond the guard band: the triangle is
  // clipped to w >= epsilon and to the guard band instead of dividing by zero or overflowing.
  const std::vector<RasterVertex> v = {
      {{-0.5, -0.5, 0.5, 1}, {1.0}}, {{0.5, -0.5, 0.5, 1}, {2.0}}, {{0.3, 0.8, 0.0, 0.0}, {3.0}}};
  const Result r = draw(v, {0, 1, 2}, 16, 16);
  EXPECT_EQ(r.stats.trianglesClipped, 1u);
  EXPECT_GT(r.covered(), 40u);
  for (size_t k = 0; k < r.coverage.size(); ++k)
    if (r.coverage[k]) {
      EXPECT_TRUE(std::isfinite(r.depth[k]));
      EXPECT_TRUE(std::isfinite(r.varyings[k][0]));
    }

  // The clip-space origin passes 0 <= z <= w and the guard band (all distances 0) but has no projection;
  // the w >= epsilon plane cuts it off, and what is left projects to a line: nothing is drawn.
  const std::vector<RasterVertex> origin = {
      {{-0.5, -0.5, 0.5, 1}, {1.0}}, {{0.5, -0.5, 0.5, 1}, {2.0}}, {{0, 0, 0, 0}, {3.0}}};
  const Result o = draw(origin, {0, 1, 2}, 16, 16);
  EXPECT_EQ(o.stats.trianglesClipped, 1u);
  EXPECT_EQ(o.covered(), 0u);

  // x = +-1e12 w: the whole target is inside, so all 256 pixels once, with no overflow.
  const std::vector<RasterVertex> huge = {{{-1e12, -1e12, 0.5, 1}, {}},
                                          {{1e12, -1e12, 0.5, 1}, {}},
                                          {{-1e12, 1e12, 0.5, 1}, {}},
                                          {{1e12, 1e12, 0.5, 1}, {}}};
  const Result h = draw(huge, {0, 1, 2, 1, 3, 2}, 16, 16);
  EXPECT_EQ(h.covered(), 256u);
  EXPECT_EQ(h.stats.fragmentsShaded, 256u);
  EXPECT_EQ(h.stats.trianglesClipped, 2u);
}

TEST(RasterClipping, LargeTrianglesAreClampedToTheTarget) {
  // Inside the guard band (no clipping), far larger than the target, and fully off-screen.
  std::vector<RasterVertex> v;
  std::vector<uint32_t> idx;
  addRect(v, idx, -300, -200, 500, 400, 0.5, 16, 8);
  addRect(v, idx, 40, 40, 60, 60, 0.25, 16, 8);
  const Result r = draw(v, idx, 16, 8);
  EXPECT_EQ(r.covered(), 128u);
  EXPECT_EQ(r.stats.trianglesClipped, 0u);
  EXPECT_EQ(r.stats.trianglesIn, 4u);
}

// ---------------------------------------------------------------------------------------------------------
// Degenerate input and argument checks.

TEST(RasterDegenerate, ZeroAreaTrianglesProduceNothing) {
  const std::vector<RasterVertex> v = {fbVertex(1.5, 1.5, 0.5, 8, 8), fbVertex(6.5, 6.5, 0.5, 8, 8),
                                       fbVertex(4.0, 4.0, 0.5, 8, 8),              // collinear
                                       fbVertex(1.5 + kSub / 4, 6.5, 0.5, 8, 8)};  // snaps onto vertex 0's x
  EXPECT_EQ(draw(v, {0, 1, 2}, 8, 8).covered(), 0u);
  EXPECT_EQ(draw(v, {0, 0, 1}, 8, 8).covered(), 0u);
  EXPECT_EQ(draw(v, {0, 3, 3}, 8, 8).covered(), 0u);
  EXPECT_EQ(draw(v, {}, 8, 8).covered(), 0u);
}

TEST(RasterArguments, InvalidInputThrows) {
  const std::vector<RasterVertex> v = {fbVertex(0, 0, 0.5, 8, 8), fbVertex(8, 0, 0.5, 8, 8),
                                       fbVertex(0, 8, 0.5, 8, 8)};
  auto shade = [](const Fragment&) { return std::array<double, 4>{}; };
  Image image = blankImage(8, 8);
  EXPECT_THROW(rasterize(v, {0, 1, 3}, {8, 8}, shade, image), std::out_of_range);
  EXPECT_THROW(rasterize(v, {0, 1}, {8, 8}, shade, image), std::invalid_argument);
  EXPECT_THROW(rasterize(v, {0, 1, 2}, {8, 4}, shade, image), std::invalid_argument);
  std::vector<RasterVertex> mixed = v;
  mixed[1].varyings = {1.0};
  EXPECT_THROW(rasterize(mixed, {0, 1, 2}, {8, 8}, shade, image), std::invalid_argument);
  Image empty = blankImage(0, 0);
  EXPECT_EQ(rasterize(v, {0, 1, 2}, {0, 0}, shade, empty).fragmentsShaded, 0u);
}

// ---------------------------------------------------------------------------------------------------------
// A lit sphere at 512 x 512: silhouette, single shading per pixel, determinism and speed.

TEST(RasterSphere, SilhouetteShadingOnceAndSpeed) {
  constexpr uint32_t kSize = 512, kSegments = 64, kRings = 32;
  constexpr double kFov = std::numbers::pi / 3, kDistance = 3.0;
  const Mat4 proj = perspective(kFov, 1.0, 0.1, 100.0);
  std::vector<RasterVertex> v;
  for (uint32_t j = 0; j <= kRings; ++j)
    for (uint32_t i = 0; i <= kSegments; ++i) {
      const double theta = std::numbers::pi * j / kRings, phi = 2 * std::numbers::pi * i / kSegments;
      const Vec3 n = {std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
      v.push_back({project(proj, {n[0], n[1], n[2] - kDistance}), {n[0], n[1], n[2]}});
    }
  std::vector<uint32_t> idx;
  for (uint32_t j = 0; j < kRings; ++j)
    for (uint32_t i = 0; i < kSegments; ++i) {
      const uint32_t a = j * (kSegments + 1) + i, b = a + 1, c = a + kSegments + 1, d = c + 1;
      idx.insert(idx.end(), {a, c, b, b, c, d});
    }
  ASSERT_EQ(idx.size() / 3, 4096u);

  std::vector<uint8_t> shadeCalls(size_t(kSize) * kSize, 0);
  const Vec3 light = math::normalize({0.3, 0.6, 0.75});
  auto shade = [&](const Fragment& f) {
    ++shadeCalls[size_t(f.y) * kSize + f.x];
    const double lambert =
        std::max(0.0, math::dot(math::normalize({f.varyings[0], f.varyings[1], f.varyings[2]}), light));
    return std::array<double, 4>{lambert, lambert * 0.8, lambert * 0.6, 1.0};
  };
  Image image = blankImage(kSize, kSize, 0);
  std::vector<uint8_t> coverage;
  const auto start = std::chrono::steady_clock::now();
  const RasterStats stats = rasterize(v, idx, {kSize, kSize}, shade, image, &coverage);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "[ timing   ] 512x512 sphere, 4096 triangles: " << seconds * 1000.0 << " ms, "
            << stats.fragmentsShaded << " fragments shaded\n";
  RecordProperty("sphere_ms", std::to_string(seconds * 1000.0));

  // The silhouette of a sphere of radius 1 at distance 3 is a circle of angular radius asin(1/3).
  const double radius = std::tan(std::asin(1.0 / kDistance)) / std::tan(kFov / 2) * kSize / 2;
  size_t covered = 0;
  for (uint32_t y = 0; y < kSize; ++y)
    for (uint32_t x = 0; x < kSize; ++x) {
      const size_t k = size_t(y) * kSize + x;
      ASSERT_EQ(shadeCalls[k], coverage[k]) << "pixel " << x << "," << y;
      covered += coverage[k];
      const double r = std::hypot(x + 0.5 - kSize / 2.0, y + 0.5 - kSize / 2.0);
      if (r < radius * 0.995) {
        ASSERT_EQ(coverage[k], 1) << "hole at " << x << "," << y;
      }
      if (r > radius * 1.005) {
        ASSERT_EQ(coverage[k], 0) << "outside the silhouette at " << x << "," << y;
      }
    }
  EXPECT_EQ(stats.fragmentsShaded, covered);
  EXPECT_EQ(stats.trianglesIn, 4096u);
  EXPECT_EQ(stats.trianglesClipped, 0u);
  EXPECT_NEAR(double(covered), std::numbers::pi * radius * radius, 0.01 * std::numbers::pi * radius * radius);

  // Deterministic: a second run gives the same bytes.
  Image again = blankImage(kSize, kSize, 0);
  std::fill(shadeCalls.begin(), shadeCalls.end(), 0);
  rasterize(v, idx, {kSize, kSize}, shade, again);
  EXPECT_EQ(again.rgba, image.rgba);

#if !defined(__SANITIZE_ADDRESS__)
  EXPECT_LT(seconds, 1.0);
#endif
}

}  // namespace
}  // namespace fenyx::reference
