#include "image/mip_chain.h"

#include <algorithm>
#include <cmath>

namespace fenyx {

double srgbToLinear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

double linearToSrgb(double l) {
  if (!(l > 0.0)) return 0.0;  // NaN too
  if (l >= 1.0) return 1.0;
  return l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
}

namespace {

uint8_t roundByte(double v) {
  return uint8_t(std::clamp(std::floor(v * 255.0 + 0.5), 0.0, 255.0));
}

Image halve(const Image& src, bool srgb, const std::vector<double>& decode) {
  Image dst;
  dst.width = std::max(1u, src.width / 2);
  dst.height = std::max(1u, src.height / 2);
  dst.rgba.resize(size_t(dst.width) * dst.height * 4);
  for (uint32_t j = 0; j < dst.height; ++j)
    for (uint32_t i = 0; i < dst.width; ++i)
      for (int c = 0; c < 4; ++c) {
        const bool encoded = srgb && c < 3;
        double sum = 0;
        unsigned bytes = 0;
        for (uint32_t b = 0; b < 2; ++b)
          for (uint32_t a = 0; a < 2; ++a) {
            const uint8_t t =
                src.pixel(std::min(2 * i + a, src.width - 1), std::min(2 * j + b, src.height - 1))[c];
            sum += decode[t];
            bytes += t;
          }
        // A linear channel in integers, so that a mean halfway between two bytes (x.5) rounds up
        // exactly rather than by the luck of floating point.
        dst.pixel(i, j)[c] = encoded ? roundByte(linearToSrgb(sum / 4.0)) : uint8_t((bytes + 2) / 4);
      }
  return dst;
}

}  // namespace

void encodeSrgbBytes(Image& image) {
  uint8_t table[256];
  for (int t = 0; t < 256; ++t) table[t] = roundByte(linearToSrgb(t / 255.0));
  for (size_t i = 0; i < image.rgba.size(); ++i)
    if (i % 4 != 3) image.rgba[i] = table[image.rgba[i]];
}

std::vector<Image> buildMipChain(const Image& level0, bool srgb) {
  std::vector<double> decode(256);
  for (int t = 0; t < 256; ++t) decode[size_t(t)] = srgbToLinear(t / 255.0);
  std::vector<Image> chain{level0};
  while (chain.back().width > 1 || chain.back().height > 1)
    chain.push_back(halve(chain.back(), srgb, decode));
  return chain;
}

}  // namespace fenyx
