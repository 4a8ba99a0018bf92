// PNG in and out as 8-bit RGBA (formats-v1 section 2: no sRGB or gamma conversion either way).
// Errors are lower-case phrases without the path; callers add the path or JSON pointer.
#pragma once

#include <cstdint>
#include <string>

#include "image/image.h"

namespace fenyx {

// Reads any PNG colour type (grey, grey+alpha, rgb, rgba, palette; 8 or 16 bits) as RGBA8; 16-bit
// channels keep their high byte. The header is checked before decoding, so an image wider or taller
// than maxDimension is refused without allocating its pixels. `out` is only written on success.
bool readPng(const std::string& path, Image& out, std::string& error, uint32_t maxDimension = 16384);

// Writes an RGBA PNG atomically: a temporary file in the same directory, then a rename, so a
// failure leaves neither a partial file nor a stale one under a temporary name.
bool writePng(const std::string& path, const Image& img, std::string& error);

}  // namespace fenyx
