// An 8-bit RGBA image, rows top to bottom, as stored in a PNG and as read back from Vulkan.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fenyx {

struct Image {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> rgba;  // width * height * 4 bytes, row-major, (0,0) top-left

  uint8_t* pixel(uint32_t x, uint32_t y) { return &rgba[(size_t(y) * width + x) * 4]; }
  const uint8_t* pixel(uint32_t x, uint32_t y) const { return &rgba[(size_t(y) * width + x) * 4]; }
};

}  // namespace fenyx
