// Vulkan-rules triangle rasterizer; see raster.h. Section names below refer to the Vulkan specification.
#include "reference/raster.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "image/mip_chain.h"

namespace fenyx::reference {
namespace {

// "Rasterization": vertex positions are converted to fixed point with subPixelPrecisionBits bits of
// fraction before coverage is evaluated; lavapipe (llvmpipe) uses 8 bits and rounds to nearest, ties away
// from zero (util_iround on x86-64), which is what std::llround does.
constexpr int kSubPixelBits = 8;
constexpr int64_t kOne = int64_t{1} << kSubPixelBits;
constexpr int64_t kHalf = kOne / 2;  // pixel centre offset

// x and y are not clipped against the viewport ("Primitive Clipping": implementations may use a guard
// band), but far-off vertices would overflow the fixed-point edge functions, so the polygon is clipped to
// a band this many pixels wide around the target. That only adds vertices on the original edges, so
// coverage can change only for samples within a sub-pixel step of an edge. With targets up to
// kMaxTargetSize, fixed-point coordinates stay below 2^29 and edge function values below 2^60.
constexpr double kGuardBandPixels = double(1 << 20);

// Clip-space w below this is treated as outside: 1/w would overflow or divide by zero. A proper
// perspective projection never gets here once z >= 0 holds, but arbitrary clip positions can.
constexpr double kMinW = 1e-12;

constexpr uint32_t kNoTriangle = std::numeric_limits<uint32_t>::max();

// A clip plane: a point p is inside where dot(n, p) + offset >= 0.
struct Plane {
  math::Vec4 n;
  double offset = 0.0;
  double distance(const math::Vec4& p) const {
    return n[0] * p[0] + n[1] * p[1] + n[2] * p[2] + n[3] * p[3] + offset;
  }
};

constexpr size_t kPlaneCount = 7;

// "Primitive Clipping": the view volume is -w <= x,y <= w, zm <= z <= w with zm = 0 (depthClamp off);
// x and y use the guard band instead of w.
std::array<Plane, kPlaneCount> clipPlanes(const RasterTarget& target) {
  const double gx = 1.0 + 2.0 * kGuardBandPixels / target.width;  // x_fb >= -B  <=>  x/w >= -gx
  const double gy = 1.0 + 2.0 * kGuardBandPixels / target.height;
  return {{
      {{0, 0, 0, 1}, -kMinW},  // w >= kMinW, first so that later planes see w > 0
      {{0, 0, 1, 0}, 0.0},     // z >= 0
      {{0, 0, -1, 1}, 0.0},    // z <= w
      {{1, 0, 0, gx}, 0.0},    // guard band, x
      {{-1, 0, 0, gx}, 0.0},
      {{0, 1, 0, gy}, 0.0},  // guard band, y
      {{0, -1, 0, gy}, 0.0},
  }};
}

// A polygon vertex during clipping; its varyings live at `var` in a scratch buffer.
struct ClipVertex {
  math::Vec4 p;
  size_t var;
};

// A triangle after clipping, viewport transform and snapping, counter-clockwise in y-down terms
// (positive area as computed by edgeFunction).
struct SetupTriangle {
  double z[3];         // framebuffer depth z/w
  double invW[3];      // 1/w of the clip position, for perspective correction
  size_t var;          // offset of 3 * varyingCount values varying_i / w_i in the varying store
  int64_t x[3], y[3];  // the snapped vertices, for the barycentrics of the pixel that keeps it
  double invArea;      // 1 / |twice its area| in fixed point
  bool frontFacing;    // see Fragment
};

// "Basic Polygon Rasterization": a = -1/2 sum(x_i y_(i+1) - x_(i+1) y_i) in framebuffer coordinates is
// positive for a counter-clockwise polygon, the front face under VK_FRONT_FACE_COUNTER_CLOCKWISE. The
// sum is edgeFunction(v0, v1, v2), so a > 0 where it is negative (the render suite's front_facing test
// checks this against lavapipe).
bool frontFacingArea(int64_t area) {
  return area < 0;
}

int64_t floorDiv(int64_t a, int64_t b) {
  return a / b - ((a % b != 0) && ((a < 0) != (b < 0)));
}
int64_t ceilDiv(int64_t a, int64_t b) {
  return -floorDiv(-a, b);
}

// Twice the signed area of (a, b, p) in y-down fixed point; positive when p is to the right of a->b as
// seen on screen. Exact: see kGuardBandPixels for the range.
int64_t edgeFunction(int64_t ax, int64_t ay, int64_t bx, int64_t by, int64_t px, int64_t py) {
  return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
}

}  // namespace

uint8_t toUnorm8(double c) {
  // "Conversion from Floating-Point to Normalized Fixed-Point": clamp to [0,1], scale by 255, round to
  // nearest. Written so that NaN maps to 0.
  const double clamped = c > 0.0 ? (c < 1.0 ? c : 1.0) : 0.0;
  return static_cast<uint8_t>(std::floor(clamped * 255.0 + 0.5));
}

void writePixel(const RenderState& state, const std::array<double, 4>& rgba, uint8_t* pixel,
                bool srgbTarget) {
  auto encode = [&](int c, double v) { return srgbTarget && c < 3 ? linearToSrgb(v) : v; };
  auto decode = [&](int c, double v) { return srgbTarget && c < 3 ? srgbToLinear(v) : v; };
  if (!state.blends()) {
    for (int c = 0; c < 4; ++c) pixel[c] = toUnorm8(encode(c, rgba[c]));
    return;
  }
  auto clamp01 = [](double c) { return c > 0.0 ? (c < 1.0 ? c : 1.0) : 0.0; };  // NaN as 0
  const double srcAlpha = clamp01(rgba[3]);
  auto factor = [&](BlendFactor f) {
    switch (f) {
      case BlendFactor::Zero:
        return 0.0;
      case BlendFactor::One:
        return 1.0;
      case BlendFactor::SrcAlpha:
        return srcAlpha;
      case BlendFactor::OneMinusSrcAlpha:
        return 1.0 - srcAlpha;
    }
    return 1.0;
  };
  const BlendEquation color = state.color(), alpha = state.alpha();
  for (int c = 0; c < 4; ++c) {
    const BlendEquation& e = c < 3 ? color : alpha;
    const double blended = clamp01(rgba[c]) * factor(e.src) + decode(c, pixel[c] / 255.0) * factor(e.dst);
    pixel[c] = toUnorm8(encode(c, clamp01(blended)));
  }
}

namespace {

class Rasterizer {
 public:
  // `ordered`: shade in primitive order with `state` (rasterizeQuads in raster.h); else a depth
  // pre-pass that resolve() or resolveQuads() shades.
  // `depth`: the depth buffer, width * height values (RasterTarget::depth, or the draw's own).
  Rasterizer(const RasterTarget& target, size_t varyingCount, std::vector<double>& depth,
             const RenderState& state, const QuadShader* ordered, bool srgbTarget, Image& color,
             std::vector<uint8_t>* coverage)
      : target_(target),
        nv_(varyingCount),
        planes_(clipPlanes(target)),
        depth_(depth),
        front_(depth_.size(), kNoTriangle),
        state_(state),
        ordered_(ordered),
        srgbTarget_(srgbTarget),
        color_(color),
        coverage_(coverage) {}

  bool ordered() const { return ordered_ != nullptr; }
  size_t orderedShaded() const { return orderedShaded_; }

  // Clips one input triangle and depth-tests its pieces. Returns true if clipping changed or dropped it.
  bool drawTriangle(const RasterVertex* v[3]) {
    for (int i = 0; i < 3; ++i)
      for (double c : v[i]->clip)
        if (!std::isfinite(c)) return false;  // undefined in Vulkan; dropped here, not counted as clipped

    // Outcodes: the common, fully inside case skips clipping so its vertices are used bit-exactly.
    unsigned outside[3] = {0, 0, 0};
    for (int i = 0; i < 3; ++i)
      for (size_t k = 0; k < kPlaneCount; ++k)
        if (planes_[k].distance(v[i]->clip) < 0.0) outside[i] |= 1u << k;
    if ((outside[0] | outside[1] | outside[2]) == 0) {
      const math::Vec4* p[3] = {&v[0]->clip, &v[1]->clip, &v[2]->clip};
      const double* var[3] = {v[0]->varyings.data(), v[1]->varyings.data(), v[2]->varyings.data()};
      setupAndRasterize(p, var);
      return false;
    }
    if ((outside[0] & outside[1] & outside[2]) != 0) return true;  // all beyond one plane

    // Sutherland-Hodgman against each plane; the result stays convex.
    clipVaryings_.clear();
    poly_.clear();
    for (int i = 0; i < 3; ++i) {
      poly_.push_back({v[i]->clip, clipVaryings_.size()});
      clipVaryings_.insert(clipVaryings_.end(), v[i]->varyings.begin(), v[i]->varyings.end());
    }
    for (const Plane& plane : planes_) {
      next_.clear();
      for (size_t i = 0; i < poly_.size(); ++i) {
        const ClipVertex a = poly_[i];
        const ClipVertex b = poly_[(i + 1) % poly_.size()];
        const double da = plane.distance(a.p), db = plane.distance(b.p);
        if (da >= 0.0) next_.push_back(a);
        // The intersection is always computed from the inside vertex, so that an edge shared by two
        // triangles is cut at bit-identical points whichever way each triangle walks it.
        if (da >= 0.0 && db < 0.0) next_.push_back(intersect(a, b, da, db));
        if (da < 0.0 && db >= 0.0) next_.push_back(intersect(b, a, db, da));
      }
      poly_.swap(next_);
      if (poly_.size() < 3) return true;
    }

    // "Polygons": a convex polygon rasterizes like a fan of triangles; the fill rule keeps the internal
    // diagonals watertight. Slivers from clipping have zero area after snapping and are skipped.
    for (size_t i = 1; i + 1 < poly_.size(); ++i) {
      const ClipVertex* c[3] = {&poly_[0], &poly_[i], &poly_[i + 1]};
      const math::Vec4* p[3] = {&c[0]->p, &c[1]->p, &c[2]->p};
      const double* var[3] = {clipVaryings_.data() + c[0]->var, clipVaryings_.data() + c[1]->var,
                              clipVaryings_.data() + c[2]->var};
      setupAndRasterize(p, var);
    }
    return true;
  }

  // Shades each pixel's surviving fragment once, in row-major order.
  size_t resolve(const std::function<std::array<double, 4>(const Fragment&)>& shade, Image& color,
                 std::vector<uint8_t>* coverage) {
    if (coverage) coverage->assign(front_.size(), 0);
    std::vector<double> varyings(nv_);
    size_t shaded = 0;
    for (uint32_t y = 0; y < target_.height; ++y)
      for (uint32_t x = 0; x < target_.width; ++x) {
        const size_t index = size_t(y) * target_.width + x;
        if (front_[index] == kNoTriangle) continue;
        const SetupTriangle& t = triangles_[front_[index]];
        interpolate(t, x, y, varyings.data());
        const std::array<double, 4> rgba =
            shade(Fragment{x, y, depth_[index], varyings.data(), nv_, t.frontFacing});
        uint8_t* out = color.pixel(x, y);
        for (int c = 0; c < 4; ++c) out[c] = toUnorm8(rgba[c]);
        if (coverage) (*coverage)[index] = 1;
        ++shaded;
      }
    return shaded;
  }

  // As resolve(), by quads (rasterizeQuads in raster.h).
  size_t resolveQuads(const QuadShader& shade, Image& color, std::vector<uint8_t>* coverage) {
    if (coverage) coverage->assign(front_.size(), 0);
    std::vector<double> varyings(4 * nv_);
    size_t shaded = 0;
    for (uint32_t qy = 0; qy < target_.height; qy += 2)
      for (uint32_t qx = 0; qx < target_.width; qx += 2) {
        // The triangle owning each lane's pixel (kNoTriangle for none or off the target).
        uint32_t owner[4];
        for (uint32_t l = 0; l < 4; ++l) {
          const uint32_t x = qx + (l & 1), y = qy + (l >> 1);
          owner[l] =
              x < target_.width && y < target_.height ? front_[size_t(y) * target_.width + x] : kNoTriangle;
        }
        for (uint32_t l = 0; l < 4; ++l) {
          const uint32_t id = owner[l];
          bool first = id != kNoTriangle;
          for (uint32_t k = 0; k < l && first; ++k) first = owner[k] != id;
          if (!first) continue;
          const SetupTriangle& t = triangles_[id];
          FragmentQuad quad{qx, qy, 0, {}, {}, nv_, t.frontFacing};
          for (uint32_t k = 0; k < 4; ++k) {
            const uint32_t x = qx + (k & 1), y = qy + (k >> 1);
            quad.depth[k] = interpolate(t, x, y, varyings.data() + k * nv_);
            quad.varyings[k] = varyings.data() + k * nv_;
            if (owner[k] == id) {
              quad.mask |= 1u << k;
              quad.depth[k] = depth_[size_t(y) * target_.width + x];
            }
          }
          const std::array<std::array<double, 4>, 4> rgba = shade(quad);
          for (uint32_t k = 0; k < 4; ++k) {
            if (!(quad.mask & (1u << k))) continue;
            const uint32_t x = qx + (k & 1), y = qy + (k >> 1);
            uint8_t* out = color.pixel(x, y);
            for (int c = 0; c < 4; ++c) out[c] = toUnorm8(rgba[k][c]);
            if (coverage) (*coverage)[size_t(y) * target_.width + x] = 1;
            ++shaded;
          }
        }
      }
    return shaded;
  }

 private:
  // Ordered mode: the triangle's quads, shaded now. A lane is written where the triangle covers its
  // pixel (the same edge functions and top-left rule as the pre-pass) and it passes the depth test;
  // a masked material's lane below the cutoff is discarded (no colour, no depth).
  void shadeInOrder(const SetupTriangle& t, const int64_t bias[3], int64_t x0, int64_t x1, int64_t y0,
                    int64_t y1) {
    orderedVaryings_.resize(4 * nv_);
    auto covers = [&](int64_t x, int64_t y) {
      const int64_t px = x * kOne + kHalf, py = y * kOne + kHalf;
      for (int i = 0; i < 3; ++i) {
        const int a = (i + 1) % 3, b = (i + 2) % 3;
        if (edgeFunction(t.x[a], t.y[a], t.x[b], t.y[b], px, py) - bias[i] < 0) return false;
      }
      return true;
    };
    for (int64_t qy = y0 & ~int64_t(1); qy <= y1; qy += 2)
      for (int64_t qx = x0 & ~int64_t(1); qx <= x1; qx += 2) {
        FragmentQuad quad{uint32_t(qx), uint32_t(qy), 0, {}, {}, nv_, t.frontFacing};
        for (uint32_t k = 0; k < 4; ++k) {
          const int64_t x = qx + (k & 1), y = qy + (k >> 1);
          quad.varyings[k] = orderedVaryings_.data() + k * nv_;
          quad.depth[k] = interpolate(t, uint32_t(x), uint32_t(y), orderedVaryings_.data() + k * nv_);
          if (x < x0 || x > x1 || y < y0 || y > y1 || !covers(x, y)) continue;
          // "Depth Test": clamped to [0,1] as for a unorm depth attachment.
          const double depth = std::clamp(quad.depth[k], 0.0, 1.0);
          if (state_.depthTest && !(depth < depth_[size_t(y) * target_.width + size_t(x)])) continue;
          quad.depth[k] = depth;
          quad.mask |= 1u << k;
        }
        if (!quad.mask) continue;
        const std::array<std::array<double, 4>, 4> rgba = (*ordered_)(quad);
        for (uint32_t k = 0; k < 4; ++k) {
          if (!(quad.mask & (1u << k))) continue;
          ++orderedShaded_;
          // NaN alpha is below every cutoff.
          if (state_.blend == BlendMode::Masked && !(rgba[k][3] >= state_.alphaCutoff)) continue;
          const uint32_t x = uint32_t(qx) + (k & 1), y = uint32_t(qy) + (k >> 1);
          const size_t index = size_t(y) * target_.width + x;
          if (state_.depthWrite) depth_[index] = quad.depth[k];
          writePixel(state_, rgba[k], color_.pixel(x, y), srgbTarget_);
          if (coverage_) (*coverage_)[index] = 1;
        }
      }
  }

  // The perspective-correct varyings of triangle t at pixel (x, y)'s centre into out (nv_ values);
  // returns its screen-space depth (unclamped). Outside the triangle the barycentrics are negative:
  // the same plane equations, extrapolated, as a GPU's helper lanes get.
  double interpolate(const SetupTriangle& t, uint32_t x, uint32_t y, double* out) const {
    // The screen-space barycentrics of vertices 1 and 2 as the depth test computed them (the
    // same integer edge functions; vertex 0 gets 1 - b1 - b2).
    const int64_t px = int64_t(x) * kOne + kHalf, py = int64_t(y) * kOne + kHalf;
    const double b1 = double(edgeFunction(t.x[2], t.y[2], t.x[0], t.y[0], px, py)) * t.invArea;
    const double b2 = double(edgeFunction(t.x[0], t.y[0], t.x[1], t.y[1], px, py)) * t.invArea;
    // "Barycentric Interpolation": f = sum(b_i f_i / w_i) / sum(b_i / w_i).
    const double b[3] = {1.0 - b1 - b2, b1, b2};
    const double invW = b[0] * t.invW[0] + b[1] * t.invW[1] + b[2] * t.invW[2];
    const double* vw = varyingStore_.data() + t.var;
    for (size_t k = 0; k < nv_; ++k)
      out[k] = (b[0] * vw[k] + b[1] * vw[nv_ + k] + b[2] * vw[2 * nv_ + k]) / invW;
    return b[0] * t.z[0] + b[1] * t.z[1] + b[2] * t.z[2];
  }

  ClipVertex intersect(const ClipVertex& in, const ClipVertex& out, double dIn, double dOut) {
    // "Primitive Clipping": positions and varyings are interpolated linearly in clip space.
    const double t = dIn / (dIn - dOut);
    ClipVertex r;
    for (int i = 0; i < 4; ++i) r.p[i] = in.p[i] + t * (out.p[i] - in.p[i]);
    r.var = clipVaryings_.size();
    for (size_t k = 0; k < nv_; ++k) {
      // Index every time: push_back may reallocate the buffer.
      const double a = clipVaryings_[in.var + k], b = clipVaryings_[out.var + k];
      clipVaryings_.push_back(a + t * (b - a));
    }
    return r;
  }

  void setupAndRasterize(const math::Vec4* p[3], const double* var[3]) {
    // "Coordinate Transformations" with viewport (0, 0, W, H, 0, 1): x_fb = (x/w + 1) W/2, z_fb = z/w;
    // then snap x, y to the sub-pixel grid.
    int64_t X[3], Y[3];
    SetupTriangle t;
    for (int i = 0; i < 3; ++i) {
      const math::Vec4& c = *p[i];
      t.invW[i] = 1.0 / c[3];
      t.z[i] = c[2] * t.invW[i];
      X[i] = std::llround((c[0] * t.invW[i] + 1.0) * 0.5 * target_.width * kOne);
      Y[i] = std::llround((c[1] * t.invW[i] + 1.0) * 0.5 * target_.height * kOne);
    }
    int order[3] = {0, 1, 2};
    const int64_t area = edgeFunction(X[0], Y[0], X[1], Y[1], X[2], Y[2]);
    if (area == 0) return;  // "Basic Polygon Rasterization": zero-area polygons produce no fragments
    const bool frontFacing = frontFacingArea(area);
    if ((state_.cull == CullMode::Back && !frontFacing) || (state_.cull == CullMode::Front && frontFacing))
      return;
    if (area < 0) std::swap(order[1], order[2]);  // normalize the winding

    // Bounding box of the pixels whose centre kOne*px + kHalf can be covered, clamped to the target.
    const int64_t minX = std::min({X[0], X[1], X[2]}), maxX = std::max({X[0], X[1], X[2]});
    const int64_t minY = std::min({Y[0], Y[1], Y[2]}), maxY = std::max({Y[0], Y[1], Y[2]});
    const int64_t x0 = std::max<int64_t>(ceilDiv(minX - kHalf, kOne), 0);
    const int64_t x1 = std::min<int64_t>(floorDiv(maxX - kHalf, kOne), target_.width - 1);
    const int64_t y0 = std::max<int64_t>(ceilDiv(minY - kHalf, kOne), 0);
    const int64_t y1 = std::min<int64_t>(floorDiv(maxY - kHalf, kOne), target_.height - 1);
    if (x0 > x1 || y0 > y1) return;

    const uint32_t id = static_cast<uint32_t>(triangles_.size());
    SetupTriangle s;
    s.var = varyingStore_.size();
    const double invArea = 1.0 / double(std::abs(area));
    for (int i = 0; i < 3; ++i) {
      s.z[i] = t.z[order[i]];
      s.invW[i] = t.invW[order[i]];
      s.x[i] = X[order[i]];
      s.y[i] = Y[order[i]];
      for (size_t k = 0; k < nv_; ++k) varyingStore_.push_back(var[order[i]][k] * s.invW[i]);
    }
    s.invArea = invArea;
    s.frontFacing = frontFacing;
    triangles_.push_back(s);

    // Edge i is opposite vertex i and runs from vertex i+1 to i+2; it is >= 0 inside. "Basic Polygon
    // Rasterization" requires a sample on an edge shared by two polygons to be covered by exactly one of
    // them; like lavapipe we use the top-left rule: a sample exactly on an edge is covered only if the edge
    // is a top edge (horizontal, interior below: dy == 0 && dx > 0 in y-down coordinates) or a left edge
    // (interior to its right: dy < 0). A shared edge is walked in opposite directions by its two
    // triangles, so exactly one of them owns it. The bias turns "> 0, or == 0 on a top-left edge" into
    // "e - bias >= 0".
    const int64_t sx0 = x0 * kOne + kHalf, sy0 = y0 * kOne + kHalf;
    int64_t rowE[3], stepX[3], stepY[3], bias[3];
    for (int i = 0; i < 3; ++i) {
      const int a = order[(i + 1) % 3], b = order[(i + 2) % 3];
      const int64_t dx = X[b] - X[a], dy = Y[b] - Y[a];
      bias[i] = (dy < 0 || (dy == 0 && dx > 0)) ? 0 : 1;
      rowE[i] = edgeFunction(X[a], Y[a], X[b], Y[b], sx0, sy0);
      stepX[i] = -dy * kOne;  // the edge function is linear, so walking the box is exact integer steps
      stepY[i] = dx * kOne;
    }
    if (ordered_) {
      shadeInOrder(s, bias, x0, x1, y0, y1);
      return;
    }
    for (int64_t py = y0; py <= y1; ++py) {
      int64_t e[3] = {rowE[0], rowE[1], rowE[2]};
      double* depthRow = &depth_[size_t(py) * target_.width];
      uint32_t* frontRow = &front_[size_t(py) * target_.width];
      for (int64_t px = x0; px <= x1; ++px) {
        if (((e[0] - bias[0]) | (e[1] - bias[1]) | (e[2] - bias[2])) >= 0) {
          // "Depth Test": z is interpolated linearly in screen space with the barycentrics edge / area;
          // clamped to [0,1] as for a unorm depth attachment (only rounding can leave that range).
          const double b0 = double(e[0]) * invArea, b1 = double(e[1]) * invArea, b2 = double(e[2]) * invArea;
          const double depth = std::clamp(b0 * s.z[0] + b1 * s.z[1] + b2 * s.z[2], 0.0, 1.0);
          if (depth < depthRow[px]) {  // LESS: ties keep the earlier one
            depthRow[px] = depth;
            frontRow[px] = id;
          }
        }
        for (int i = 0; i < 3; ++i) e[i] += stepX[i];
      }
      for (int i = 0; i < 3; ++i) rowE[i] += stepY[i];
    }
  }

  RasterTarget target_;
  size_t nv_;
  std::array<Plane, kPlaneCount> planes_;
  // The depth pre-pass, per pixel: the front-most depth so far and its triangle (12 bytes; the
  // barycentrics are recomputed for the one fragment shaded, not stored for every pixel).
  std::vector<double>& depth_;
  std::vector<uint32_t> front_;
  std::vector<SetupTriangle> triangles_;
  std::vector<double> varyingStore_;
  std::vector<ClipVertex> poly_, next_;
  std::vector<double> clipVaryings_;
  const RenderState& state_;
  const QuadShader* ordered_;
  const bool srgbTarget_;
  Image& color_;
  std::vector<uint8_t>* coverage_;
  std::vector<double> orderedVaryings_;
  size_t orderedShaded_ = 0;
};

}  // namespace

namespace {

// Checks the arguments, runs the depth pre-pass over every triangle and hands the rasterizer to
// `resolve` for the shading.
template <typename Resolve>
RasterStats rasterizeWith(const std::vector<RasterVertex>& vertices, const std::vector<uint32_t>& indices,
                          const RasterTarget& target, Image& color, std::vector<uint8_t>* coverage,
                          const RenderState& state, const QuadShader* ordered, bool srgbTarget,
                          const Resolve& resolve) {
  if (target.width > kMaxTargetSize || target.height > kMaxTargetSize)
    throw std::invalid_argument("rasterize: target larger than kMaxTargetSize");
  if (color.width != target.width || color.height != target.height ||
      color.rgba.size() != size_t(target.width) * target.height * 4)
    throw std::invalid_argument("rasterize: color image does not match the target");
  if (indices.size() % 3 != 0) throw std::invalid_argument("rasterize: index count is not a multiple of 3");
  if (target.depth && target.depth->size() != size_t(target.width) * target.height)
    throw std::invalid_argument("rasterize: depth buffer does not match the target");
  const size_t varyingCount = vertices.empty() ? 0 : vertices[0].varyings.size();
  for (const RasterVertex& v : vertices)
    if (v.varyings.size() != varyingCount)
      throw std::invalid_argument("rasterize: vertices have different varying counts");
  for (uint32_t i : indices)
    if (i >= vertices.size()) throw std::out_of_range("rasterize: index past the vertex list");

  RasterStats stats;
  stats.trianglesIn = indices.size() / 3;
  if (target.width == 0 || target.height == 0) {
    if (coverage) coverage->clear();
    return stats;
  }
  if (coverage) coverage->assign(size_t(target.width) * target.height, 0);
  // The depth buffer: the frame's so far, or the draw's own cleared to 1.0.
  std::vector<double> ownDepth;
  if (!target.depth) ownDepth.assign(size_t(target.width) * target.height, 1.0);
  Rasterizer rasterizer(target, varyingCount, target.depth ? *target.depth : ownDepth, state, ordered,
                        srgbTarget, color, coverage);
  for (size_t i = 0; i < indices.size(); i += 3) {
    const RasterVertex* v[3] = {&vertices[indices[i]], &vertices[indices[i + 1]], &vertices[indices[i + 2]]};
    if (rasterizer.drawTriangle(v)) ++stats.trianglesClipped;
  }
  stats.fragmentsShaded = rasterizer.ordered() ? rasterizer.orderedShaded() : resolve(rasterizer);
  return stats;
}

}  // namespace

RasterStats rasterize(const std::vector<RasterVertex>& vertices, const std::vector<uint32_t>& indices,
                      const RasterTarget& target,
                      const std::function<std::array<double, 4>(const Fragment&)>& shade, Image& color,
                      std::vector<uint8_t>* coverage) {
  return rasterizeWith(vertices, indices, target, color, coverage, RenderState{}, nullptr, false,
                       [&](Rasterizer& r) { return r.resolve(shade, color, coverage); });
}

RasterStats rasterizeQuads(const std::vector<RasterVertex>& vertices, const std::vector<uint32_t>& indices,
                           const RasterTarget& target, const QuadShader& shade, Image& color,
                           std::vector<uint8_t>* coverage, const RenderState& state, bool srgbTarget) {
  // Only plain opaque drawing with depth test and write may resolve visibility first.
  const bool ordered = state.blend != BlendMode::Opaque || !state.depthTest || !state.depthWrite;
  return rasterizeWith(vertices, indices, target, color, coverage, state, ordered ? &shade : nullptr,
                       srgbTarget, [&](Rasterizer& r) { return r.resolveQuads(shade, color, coverage); });
}

}  // namespace fenyx::reference
