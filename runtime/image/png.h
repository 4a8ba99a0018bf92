// PNG in and out as 8-bit RGBA (formats-v1 section 2: no sRGB or gamma conversion either way).
// Errors are lower-case phrases without the path; callers add the path or JSON pointer.
#pragma once

#include <cstdint>
#include <string>

#include "image/image.h"

namespace fenyx {

// Reads any PNG colour type (grey, grey+alpha, rgb, rgba, palette; 8 or 16 bits) as RGBA8; 16-bit
// channels keep their high byte. The header is checked before decoding, so an image wider or taller
// than maxDimension, or with more than maxTexels texels, is refused without allocating its pixels.
// `out` is only written on success. Running out of memory while decoding is a std::bad_alloc
// (a resource failure for the caller's boundary to report), never a "corrupt png".
bool readPng(const std::string& path, Image& out, std::string& error, uint32_t maxDimension = 16384,
             uint64_t maxTexels = UINT64_MAX);

// The width and height a PNG's IHDR declares, read without decoding (only its first 24 bytes),
// with readPng's checks and messages for everything up to the dimensions.
bool readPngSize(const std::string& path, uint32_t& width, uint32_t& height, std::string& error,
                 uint32_t maxDimension = 16384);

// readPngSize on a PNG's bytes held in memory (at least its first 24).
bool readPngSize(const unsigned char* bytes, size_t size, uint32_t& width, uint32_t& height,
                 std::string& error, uint32_t maxDimension = 16384);

// The PNG file's bytes of an RGBA image (for pages that embed their images).
bool encodePng(const Image& img, std::string& out, std::string& error);

// Writes an RGBA PNG atomically: a temporary file in the same directory, then a rename, so a
// failure leaves neither a partial file nor a stale one under a temporary name.
bool writePng(const std::string& path, const Image& img, std::string& error);

}  // namespace fenyx
