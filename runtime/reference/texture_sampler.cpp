#include "reference/texture_sampler.h"

#include <algorithm>
#include <cmath>

#include "image/mip_chain.h"

namespace fenyx::reference {

namespace {

// "Wrapping Operation" on an integer texel coordinate i (a double holding an integer) of a side of
// n texels. Done in doubles before the conversion: a far coordinate must not overflow it.
uint32_t wrapTexel(double i, uint32_t n, TextureWrap mode) {
  const double size = double(n);
  switch (mode) {
    case TextureWrap::Clamp:
      return uint32_t(std::clamp(i, 0.0, size - 1));
    case TextureWrap::Mirror: {
      // (size - 1) - mirror((i mod 2 size) - size), mirror(a) = a >= 0 ? a : -(1 + a)
      double m = std::fmod(i, 2 * size);
      if (m < 0) m += 2 * size;
      const double a = m - size;
      const double t = (size - 1) - (a >= 0 ? a : -(1 + a));
      return uint32_t(std::clamp(t, 0.0, size - 1));
    }
    default: {
      // As formats-v1's sampler always computed it (bit for bit: existing renders stay).
      const long long m = (long long)(std::fmod(i, size));
      return uint32_t(m < 0 ? m + n : m) % n;
    }
  }
}

}  // namespace

double levelOfDetail(const UvDerivatives& d, uint32_t width, uint32_t height) {
  const double rx = std::hypot(d.dudx * width, d.dvdx * height);
  const double ry = std::hypot(d.dudy * width, d.dvdy * height);
  return std::log2(std::max(rx, ry));
}

TextureSampler::TextureSampler(const Image& level0, const TextureSampling& sampling)
    : level0_(level0), s_(sampling) {
  if (s_.mipmaps && level0.width > 0 && level0.height > 0) {
    chain_ = buildMipChain(level0, s_.colorSpace == ColorSpace::Srgb);
    chain_.erase(chain_.begin());
  }
}

std::array<double, 4> TextureSampler::sampleLevel(const Image& image, double u, double v) const {
  // Texel values in byte units (0..255): a linear texture's bytes as they are, an srgb one's r, g, b
  // decoded first ("sRGB to linear conversion" happens before filtering); divided by 255 at the end.
  const bool srgb = s_.colorSpace == ColorSpace::Srgb;
  auto texel = [&](uint32_t x, uint32_t y, int c) {
    const double byte = image.pixel(x, y)[c];
    return srgb && c < 3 ? srgbToLinear(byte / 255.0) * 255.0 : byte;
  };
  std::array<double, 4> out{};
  if (s_.filter == TextureFilter::Nearest) {
    // "Texel Selection": i = floor(u * w). A non-finite coordinate has no texel; GPUs return an
    // unspecified one, the reference takes the texture's origin (casting NaN to an integer is UB).
    double x = std::floor(u * image.width), y = std::floor(v * image.height);
    if (!std::isfinite(x)) x = 0;
    if (!std::isfinite(y)) y = 0;
    const uint32_t i = wrapTexel(x, image.width, s_.wrapU), j = wrapTexel(y, image.height, s_.wrapV);
    for (int c = 0; c < 4; ++c) out[size_t(c)] = texel(i, j, c) / 255.0;
    return out;
  }
  // Linear: texel centres at (i + 0.5) / size; weights from the fraction of u * w - 0.5.
  double x = u * image.width - 0.5, y = v * image.height - 0.5;
  if (!std::isfinite(x)) x = -0.5;
  if (!std::isfinite(y)) y = -0.5;
  const double fx = std::floor(x), fy = std::floor(y);
  const double ax = x - fx, ay = y - fy;
  const uint32_t x0 = wrapTexel(fx, image.width, s_.wrapU), x1 = wrapTexel(fx + 1, image.width, s_.wrapU);
  const uint32_t y0 = wrapTexel(fy, image.height, s_.wrapV), y1 = wrapTexel(fy + 1, image.height, s_.wrapV);
  for (int c = 0; c < 4; ++c) {
    const double t00 = texel(x0, y0, c), t10 = texel(x1, y0, c);
    const double t01 = texel(x0, y1, c), t11 = texel(x1, y1, c);
    const double top = t00 + (t10 - t00) * ax, bottom = t01 + (t11 - t01) * ax;
    out[size_t(c)] = (top + (bottom - top) * ay) / 255.0;
  }
  return out;
}

std::array<double, 4> TextureSampler::sample(double u, double v, const UvDerivatives& d) const {
  if (chain_.empty()) return sampleLevel(level0_, u, v);
  // "Level-of-Detail Operation" and "Mipmap mode linear": lambda clamped to [0, q] (minLod 0, maxLod
  // at least q = the last level), then the mean of floor(lambda) and the next level weighted by
  // its fraction. A NaN lambda (a degenerate quad) takes level 0.
  const double q = double(chain_.size());
  double lambda = levelOfDetail(d, level0_.width, level0_.height);
  lambda = std::isnan(lambda) ? 0.0 : std::clamp(lambda, 0.0, q);
  const size_t hi = size_t(std::floor(lambda));
  const double delta = lambda - double(hi);
  auto level = [&](size_t n) -> const Image& {
    return n == 0 ? level0_ : chain_[std::min(n, chain_.size()) - 1];
  };
  const std::array<double, 4> a = sampleLevel(level(hi), u, v);
  if (delta == 0) return a;
  const std::array<double, 4> b = sampleLevel(level(hi + 1), u, v);
  std::array<double, 4> out{};
  for (size_t c = 0; c < 4; ++c) out[c] = a[c] + (b[c] - a[c]) * delta;
  return out;
}

}  // namespace fenyx::reference
