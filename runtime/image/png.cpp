#include "image/png.h"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>
#include <optional>
#include <vector>

#include "base/input_file.h"
#include "scene/file_io.h"

namespace fenyx {
namespace {

// A PNG of the largest texture (16384 x 16384, 8-bit RGBA) compresses to far less than this; the
// bound keeps a stray huge file from being read whole (and stb_image takes an int length).
constexpr uint64_t kMaxPngFileBytes = uint64_t(1) << 30;

constexpr unsigned char kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

struct StbiFree {
  void operator()(unsigned char* p) const { stbi_image_free(p); }
};

uint32_t bigEndian32(const unsigned char* p) {
  return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | uint32_t(p[3]);
}

// stb_image's reason, made one printable line: some reasons embed bytes of the file (an unknown
// chunk's type: "XXXX PNG chunk not known"), which can be newlines or terminal controls.
std::string stbReason() {
  const char* reason = stbi_failure_reason();
  if (!reason || !*reason) return {};
  std::string text = reason;
  for (char& c : text)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) c = '?';
  return " (" + text + ")";
}

// Why a PNG that stb_image refused is corrupt, in words: first what the chunk structure shows (the
// file ends inside a chunk, or has no IEND: a truncated file, for which stb_image's own reason is
// often empty), else stb_image's reason, else a general phrase. Never empty, never "()".
std::string failureReason(const unsigned char* bytes, size_t size) {
  size_t at = sizeof kPngSignature;
  bool sawEnd = false;
  while (at + 8 <= size && !sawEnd) {
    const uint64_t length = bigEndian32(bytes + at);
    std::string type(reinterpret_cast<const char*>(bytes + at + 4), 4);
    for (char& c : type)  // chunk types are ASCII letters; anything else is shown as '?'
      if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'))) c = '?';
    if (at + 12 + length > size)
      return " (the file ends inside its " + type + " chunk: " + std::to_string(at + 12 + length - size) +
             " bytes are missing; a truncated file?)";
    sawEnd = type == "IEND";
    at += 12 + length;
  }
  if (!sawEnd) return " (the file ends without an IEND chunk; a truncated file?)";
  const std::string stb = stbReason();
  return stb.empty() ? " (the image data cannot be decoded)" : stb;
}

// A palette image's pixels are indices into its PLTE chunk, which may hold fewer entries than the
// bit depth can index. stb_image looks an index past the last entry up in the uninitialized rest of
// its 256-entry table, so such a file decodes to different colours from run to run. The file is
// therefore decoded twice, its PLTE padded to the full table once with black and once with white:
// an index past the palette shows as a texel that differs between the two, and the file is refused
// (the PNG specification calls such an index an error). A file whose palette is full, or any other
// colour type, is decoded once, as it is.
struct PaletteShortfall {
  uint32_t entries = 0;      // in its (first) PLTE chunk
  uint32_t addressable = 0;  // 2^bit depth: what an index can name
};

// The palette's entries against what its indices can name, when it is a palette image with fewer
// entries than that; nullopt otherwise, and when the chunks are not what stb_image accepts (no
// PLTE, a tRNS longer than the palette, a truncated chunk), which it then refuses on its own.
std::optional<PaletteShortfall> paletteShortfall(const unsigned char* bytes, size_t size) {
  if (size < 33 || bytes[25] != 3) return std::nullopt;  // IHDR's colour type: 3 is a palette
  const uint32_t bitDepth = bytes[24];
  if (bitDepth != 1 && bitDepth != 2 && bitDepth != 4 && bitDepth != 8) return std::nullopt;
  std::optional<uint32_t> entries;
  uint64_t transparency = 0;  // tRNS's length: one alpha per palette entry, at most
  for (size_t at = sizeof kPngSignature; at + 12 <= size;) {
    const uint64_t length = bigEndian32(bytes + at);
    if (at + 12 + length > size) return std::nullopt;
    if (std::memcmp(bytes + at + 4, "PLTE", 4) == 0 && !entries) entries = uint32_t(length / 3);
    if (std::memcmp(bytes + at + 4, "tRNS", 4) == 0) transparency = std::max(transparency, length);
    at += 12 + length;
  }
  const uint32_t addressable = uint32_t(1) << bitDepth;
  if (!entries || *entries >= addressable || transparency > *entries) return std::nullopt;
  return PaletteShortfall{*entries, addressable};
}

// The file with every PLTE chunk padded to `entries` entries of the grey `fill`. stb_image does not
// check chunk CRCs, so the padded chunks keep the old ones; the copy is never given to anything else.
std::string padPalette(const unsigned char* bytes, size_t size, uint32_t entries, unsigned char fill) {
  std::string out(reinterpret_cast<const char*>(bytes), sizeof kPngSignature);
  for (size_t at = sizeof kPngSignature; at + 12 <= size;) {
    const uint64_t length = bigEndian32(bytes + at);
    if (at + 12 + length > size) break;
    const char* chunk = reinterpret_cast<const char*>(bytes + at);
    if (std::memcmp(chunk + 4, "PLTE", 4) == 0 && length < uint64_t(entries) * 3 && length % 3 == 0) {
      const uint32_t padded = entries * 3;
      const unsigned char lengthBytes[4] = {0, 0, uint8_t(padded >> 8), uint8_t(padded)};
      out.append(reinterpret_cast<const char*>(lengthBytes), 4);
      out.append(chunk + 4, 4 + length);
      out.append(padded - length, char(fill));
      out.append(chunk + 8 + length, 4);  // the CRC
    } else {
      out.append(chunk, 12 + length);
    }
    at += 12 + length;
  }
  return out;
}

void appendBytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<unsigned char>*>(context);
  const auto* bytes = static_cast<const unsigned char*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

namespace {

constexpr size_t kPngHeaderBytes = 24;  // the signature, IHDR's length and type, width and height

std::string readError(const InputFileResult& read) {
  // A folder was "not a regular file" here before the common reader; keep the words.
  return read.error == InputFileError::Directory ? "not a regular file" : read.message;
}

// The signature and the IHDR chunk's size fields come first in every PNG. Reading them first
// rejects other formats (stb_image would decode JPEG or BMP too) and gives zero or oversized
// dimensions a clear message before anything is decoded.
bool checkHeader(const unsigned char* bytes, size_t size, uint32_t maxDimension, uint32_t& width,
                 uint32_t& height, std::string& error) {
  if (size < sizeof kPngSignature || std::memcmp(bytes, kPngSignature, sizeof kPngSignature) != 0) {
    error = "not a png file";
    return false;
  }
  if (size < kPngHeaderBytes) {
    error = "corrupt png (the file ends inside its header)";
    return false;
  }
  if (std::memcmp(bytes + 12, "IHDR", 4) != 0) {
    error = "corrupt png header (the first chunk is not IHDR)";
    return false;
  }
  width = bigEndian32(bytes + 16);
  height = bigEndian32(bytes + 20);
  if (width == 0 || height == 0) {
    error = "png has zero size (" + std::to_string(width) + "x" + std::to_string(height) + ")";
    return false;
  }
  if (width > maxDimension || height > maxDimension) {
    error = "png is " + std::to_string(width) + "x" + std::to_string(height) +
            ", larger than the maximum dimension " + std::to_string(maxDimension);
    return false;
  }
  return true;
}

}  // namespace

bool readPngSize(const std::string& path, uint32_t& width, uint32_t& height, std::string& error,
                 uint32_t maxDimension) {
  std::string head;
  const InputFileResult read = readInputFileHead(path, kMaxPngFileBytes, kPngHeaderBytes, head);
  if (!read) {
    error = readError(read);
    return false;
  }
  return checkHeader(reinterpret_cast<const unsigned char*>(head.data()), head.size(), maxDimension, width,
                     height, error);
}

bool readPngSize(const unsigned char* bytes, size_t size, uint32_t& width, uint32_t& height,
                 std::string& error, uint32_t maxDimension) {
  return checkHeader(bytes, size, maxDimension, width, height, error);
}

bool readPng(const std::string& path, Image& out, std::string& error, uint32_t maxDimension,
             uint64_t maxTexels) {
  std::string file;
  const InputFileResult read = readInputFile(path, kMaxPngFileBytes, file);
  if (!read) {
    error = readError(read);
    return false;
  }
  const auto* bytes = reinterpret_cast<const unsigned char*>(file.data());
  uint32_t headerW = 0, headerH = 0;
  if (!checkHeader(bytes, file.size(), maxDimension, headerW, headerH, error)) return false;
  if (uint64_t(headerW) * headerH > maxTexels) {
    error = "png is " + std::to_string(headerW) + "x" + std::to_string(headerH) + " (" +
            std::to_string(uint64_t(headerW) * headerH) + " texels), more than the " +
            std::to_string(maxTexels) + " texels left of the scene's texture budget";
    return false;
  }
  const int length = int(file.size());  // kMaxPngFileBytes keeps it within int, as stb_image needs
  int w = 0, h = 0, channels = 0;
  if (!stbi_info_from_memory(bytes, length, &w, &h, &channels) || uint32_t(w) != headerW ||
      uint32_t(h) != headerH) {
    error = "corrupt png header" + failureReason(bytes, file.size());
    return false;
  }
  const std::optional<PaletteShortfall> shortPalette = paletteShortfall(bytes, file.size());
  std::string padded;  // the file as decoded: with its palette padded to the full table
  const unsigned char* decoded = bytes;
  int decodedLength = length;
  if (shortPalette) {
    padded = padPalette(bytes, file.size(), shortPalette->addressable, 0x00);
    decoded = reinterpret_cast<const unsigned char*>(padded.data());
    decodedLength = int(padded.size());
  }
  std::unique_ptr<unsigned char, StbiFree> pixels(
      stbi_load_from_memory(decoded, decodedLength, &w, &h, &channels, 4));
  if (pixels && shortPalette) {
    const std::string white = padPalette(bytes, file.size(), shortPalette->addressable, 0xff);
    int w2 = 0, h2 = 0, channels2 = 0;
    std::unique_ptr<unsigned char, StbiFree> check(stbi_load_from_memory(
        reinterpret_cast<const unsigned char*>(white.data()), int(white.size()), &w2, &h2, &channels2, 4));
    if (!check) throw std::bad_alloc();  // the same file decoded a moment ago: only memory can fail
    const size_t texels = size_t(w) * size_t(h);
    for (size_t i = 0; i < texels; ++i)
      if (std::memcmp(pixels.get() + 4 * i, check.get() + 4 * i, 3) != 0) {
        error = "corrupt png (the texel at " + std::to_string(i % size_t(w)) + ", " +
                std::to_string(i / size_t(w)) + " indexes past the palette's " +
                std::to_string(shortPalette->entries) +
                (shortPalette->entries == 1 ? " entry)" : " entries)");
        return false;
      }
  }
  if (!pixels) {
    // Out of memory is not the file's fault. stb_image says so for most of its allocations, but
    // not for the first (the inflated data's guessed size, which returns without a reason): when
    // even the decoded image's bytes cannot be had now, the failure is taken for that too.
    const char* reason = stbi_failure_reason();
    if (reason && std::strcmp(reason, "outofmem") == 0) throw std::bad_alloc();
    if (void* probe = std::malloc(size_t(headerW) * headerH * 4 + headerH))
      std::free(probe);
    else
      throw std::bad_alloc();
    error = "corrupt png" + failureReason(bytes, file.size());
    return false;
  }
  out.width = uint32_t(w);
  out.height = uint32_t(h);
  out.rgba.assign(pixels.get(), pixels.get() + size_t(w) * size_t(h) * 4);
  return true;
}

bool encodePng(const Image& img, std::string& out, std::string& error) {
  if (img.width == 0 || img.height == 0) {
    error = "cannot write an image of zero size";
    return false;
  }
  // stb_image_write takes int sizes and an int row stride.
  if (img.width > uint32_t(INT_MAX / 4) || img.height > uint32_t(INT_MAX)) {
    error = "image is too large to write";
    return false;
  }
  if (img.rgba.size() != size_t(img.width) * img.height * 4) {
    error = "image data has " + std::to_string(img.rgba.size()) + " bytes, expected " +
            std::to_string(size_t(img.width) * img.height * 4);
    return false;
  }
  std::vector<unsigned char> encoded;
  if (!stbi_write_png_to_func(appendBytes, &encoded, int(img.width), int(img.height), 4, img.rgba.data(),
                              int(img.width) * 4)) {
    error = "png encoding failed";
    return false;
  }
  out.assign(encoded.begin(), encoded.end());
  return true;
}

bool writePng(const std::string& path, const Image& img, std::string& error) {
  std::string encoded;
  return encodePng(img, encoded, error) && writeFileAtomic(path, encoded.data(), encoded.size(), error);
}

}  // namespace fenyx
