// What both renderers do to a texture's texels before sampling, in one place so that the Vulkan
// path and the CPU reference read identical values (docs/formats.md, "Texture sampling"): the
// sRGB transfer functions and the mip chain generated at upload.
#pragma once

#include <vector>

#include "image/image.h"

namespace fenyx {

// The exact sRGB EOTF (IEC 61966-2-1, as Vulkan's _SRGB formats decode): c in [0, 1] -> linear.
double srgbToLinear(double c);
// Its inverse, the OETF (as an _SRGB attachment encodes): linear in [0, 1] -> encoded; clamped.
double linearToSrgb(double l);

// An rgba8 image's r, g and b bytes replaced by round(linearToSrgb(byte / 255) * 255) (alpha as it
// is): the sRGB encoding of an image that already is 8-bit (a post-process's output).
void encodeSrgbBytes(Image& image);

// The mip chain of `level0`, level 0 first, down to 1x1. Level n+1 is max(1, floor(w/2)) x
// max(1, floor(h/2)) of level n; its texel (i, j) is the mean of level n's texels (2i + a, 2j + b)
// for a, b in {0, 1}, an index past the last texel taken as the last (only where a side is
// already 1), so an odd side drops level n's last column or row. The mean is taken on linear
// values: with `srgb`, r, g and b are decoded (srgbToLinear), averaged and re-encoded (alpha is
// always linear); the result is rounded to the nearest byte, halves up (a linear channel is
// averaged in integers: (sum of the four bytes + 2) / 4).
std::vector<Image> buildMipChain(const Image& level0, bool srgb);

}  // namespace fenyx
