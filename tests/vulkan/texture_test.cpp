// Textures: uploaded unchanged (no sRGB), uv (0,0) at the first row, linear filtering with repeat.
#include <gtest/gtest.h>

#include "test_support.h"

namespace fenyx::vk::test {
namespace {

using Rgba = std::array<uint8_t, 4>;

// A pattern in which neighbouring texels, rows and channels all differ.
Image pattern(uint32_t width, uint32_t height) {
  Image image;
  image.width = width;
  image.height = height;
  image.rgba.resize(size_t(width) * height * 4);
  for (uint32_t y = 0; y < height; ++y)
    for (uint32_t x = 0; x < width; ++x) {
      uint8_t* p = image.pixel(x, y);
      p[0] = uint8_t(x * 4 + 1);
      p[1] = uint8_t(y * 5 + 2);
      p[2] = uint8_t((x * 7 + y * 13) & 0xff);
      p[3] = uint8_t(255 - x - y);
    }
  return image;
}

class Texture : public RenderTest {
 protected:
  Image drawTextured(const Image& texture, const Mesh& mesh, uint32_t width, uint32_t height) {
    Json layout = texturedLayout();
    DrawRequest request = makeRequest(texturedFrag(), layout, mesh, width, height);
    request.textures["albedo"] = &texture;
    Image image;
    std::string error;
    EXPECT_TRUE(context->draw(request, &image, &error)) << error;
    return image;
  }
};

TEST_F(Texture, OneToOneMappingIsTexelExact) {
  Image texture = pattern(64, 48);  // not square: catches swapped axes
  Image image = drawTextured(texture, fullScreenQuad(), 64, 48);
  ASSERT_EQ(image.rgba.size(), texture.rgba.size());
  for (uint32_t y = 0; y < 48; ++y)
    for (uint32_t x = 0; x < 64; ++x)
      ASSERT_EQ(pixelAt(image, x, y), pixelAt(texture, x, y)) << "pixel " << x << ", " << y;
}

TEST_F(Texture, RepeatWrapsUvBeyondOne) {
  Image texture = pattern(16, 12);
  Mesh mesh;
  addQuad(&mesh, -1, -1, 1, 1, 0.5f, {0, 0, 1}, {0, 0}, {2, 2});  // the texture twice each way
  Image image = drawTextured(texture, mesh, 32, 24);
  for (uint32_t y = 0; y < 24; ++y)
    for (uint32_t x = 0; x < 32; ++x)
      ASSERT_EQ(pixelAt(image, x, y), pixelAt(texture, x % 16, y % 12)) << "pixel " << x << ", " << y;
}

TEST_F(Texture, LinearFilteringBetweenTexelsAndAcrossTheWrap) {
  // Texels black, white; four pixels sample at texel coordinates -0.25, 0.25, 0.75, 1.25.
  // Linear + repeat gives 64, 64, 191, 191; nearest would give 0, 0, 255, 255 and clamp-to-edge
  // 0, 64, 191, 255.
  Image texture;
  texture.width = 2;
  texture.height = 1;
  texture.rgba = {0, 0, 0, 255, 255, 255, 255, 255};
  Image image = drawTextured(texture, fullScreenQuad(), 4, 1);
  const int expected[4] = {64, 64, 191, 191};
  for (uint32_t x = 0; x < 4; ++x) {
    EXPECT_NEAR(pixelAt(image, x, 0)[0], expected[x], 2) << "pixel " << x;
    EXPECT_EQ(pixelAt(image, x, 0)[3], 255);
  }
}

}  // namespace
}  // namespace fenyx::vk::test
