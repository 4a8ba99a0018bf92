#include "image/png.h"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <climits>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>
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
  std::unique_ptr<unsigned char, StbiFree> pixels(stbi_load_from_memory(bytes, length, &w, &h, &channels, 4));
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
