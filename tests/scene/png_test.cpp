#include "image/png.h"

#include <gtest/gtest.h>
#include <stb/stb_image_write.h>

#include <filesystem>

#include "test_support.h"

namespace fenyx {
namespace {

using test::TempDir;

// Hand-made PNGs for what stb_image_write cannot produce (generated with Python's zlib).
// 2x1 palette image with a tRNS chunk: opaque red, then blue with alpha 128.
const std::vector<uint8_t> kPalettePng = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52, 0x00,
    0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x01, 0x08, 0x03, 0x00, 0x00, 0x00, 0xc3, 0xfc, 0x8f, 0xb8, 0x00,
    0x00, 0x00, 0x06, 0x50, 0x4c, 0x54, 0x45, 0xff, 0x00, 0x00, 0x00, 0x00, 0xff, 0x6c, 0xa1, 0xfd, 0x8e,
    0x00, 0x00, 0x00, 0x02, 0x74, 0x52, 0x4e, 0x53, 0xff, 0x80, 0x08, 0x0f, 0xb3, 0x6a, 0x00, 0x00, 0x00,
    0x0b, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0x60, 0x60, 0x04, 0x00, 0x00, 0x04, 0x00, 0x02, 0xbf,
    0x7a, 0x3f, 0x4a, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82,
};
// 2x1 palette image whose PLTE has one entry (0x10, 0x20, 0x30) and whose pixels are indices 0 and 5.
const std::vector<uint8_t> kIndexPastPalettePng = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52, 0x00,
    0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x01, 0x08, 0x03, 0x00, 0x00, 0x00, 0xc3, 0xfc, 0x8f, 0xb8, 0x00,
    0x00, 0x00, 0x03, 0x50, 0x4c, 0x54, 0x45, 0x10, 0x20, 0x30, 0x08, 0x01, 0x8a, 0xa4, 0x00, 0x00, 0x00,
    0x0b, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0x60, 0x60, 0x05, 0x00, 0x00, 0x08, 0x00, 0x06, 0x7a,
    0x51, 0xd1, 0x92, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82,
};
// 1x1 16-bit RGBA (0x1234, 0xabcd, 0xff00, 0x8000) with a gAMA chunk that must not change values.
const std::vector<uint8_t> kRgba16Png = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44,
    0x52, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x10, 0x06, 0x00, 0x00, 0x00, 0x4f,
    0x85, 0x18, 0xca, 0x00, 0x00, 0x00, 0x04, 0x67, 0x41, 0x4d, 0x41, 0x00, 0x00, 0xb1, 0x8f,
    0x0b, 0xfc, 0x61, 0x05, 0x00, 0x00, 0x00, 0x11, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63,
    0x10, 0x32, 0x59, 0x7d, 0xf6, 0x3f, 0x43, 0x03, 0x03, 0x00, 0x0f, 0x04, 0x03, 0x3e, 0x61,
    0xca, 0xc3, 0x65, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82,
};
// An IHDR declaring width 0.
const std::vector<uint8_t> kZeroWidthPng = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x01, 0x08, 0x06, 0x00, 0x00, 0x00, 0xf0, 0xd7, 0xaf, 0xb7, 0x00,
    0x00, 0x00, 0x09, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0x00, 0x00, 0x00, 0x01, 0x00, 0x01, 0x5e,
    0xff, 0x7d, 0xf9, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82,
};

Image testImage(uint32_t w, uint32_t h) {
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.resize(size_t(w) * h * 4);
  for (size_t i = 0; i < img.rgba.size(); ++i) img.rgba[i] = uint8_t(i * 37 + 11);
  img.pixel(0, 0)[3] = 0;  // a transparent pixel keeps its colour: nothing is premultiplied
  return img;
}

// A sentinel to check that a failed read leaves the output alone.
Image sentinel() {
  Image img;
  img.width = 1;
  img.height = 1;
  img.rgba = {1, 2, 3, 4};
  return img;
}

void expectUntouched(const Image& img) {
  EXPECT_EQ(img.width, 1u);
  EXPECT_EQ(img.height, 1u);
  EXPECT_EQ(img.rgba, (std::vector<uint8_t>{1, 2, 3, 4}));
}

TEST(Png, RoundTripIsExact) {
  TempDir dir;
  const Image img = testImage(5, 3);
  std::string error;
  ASSERT_TRUE(writePng(dir.file("out.png"), img, error)) << error;
  Image back;
  ASSERT_TRUE(readPng(dir.file("out.png"), back, error)) << error;
  EXPECT_EQ(back.width, 5u);
  EXPECT_EQ(back.height, 3u);
  EXPECT_EQ(back.rgba, img.rgba);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.png"}) << "no temporary file may remain";
}

TEST(Png, OverwritesAnExistingFile) {
  TempDir dir;
  const std::string path = dir.write("out.png", "old contents");
  std::string error;
  ASSERT_TRUE(writePng(path, testImage(2, 2), error)) << error;
  Image back;
  ASSERT_TRUE(readPng(path, back, error)) << error;
  EXPECT_EQ(back.rgba, testImage(2, 2).rgba);
  EXPECT_EQ(std::filesystem::status(path).permissions() & std::filesystem::perms::others_read,
            std::filesystem::perms::others_read);
}

TEST(Png, ReadsGreyAndGreyAlphaAsRgba) {
  TempDir dir;
  const uint8_t grey[2] = {10, 200};
  const uint8_t greyAlpha[4] = {10, 50, 200, 250};
  ASSERT_TRUE(stbi_write_png(dir.file("g.png").c_str(), 2, 1, 1, grey, 2));
  ASSERT_TRUE(stbi_write_png(dir.file("ga.png").c_str(), 2, 1, 2, greyAlpha, 4));
  Image img;
  std::string error;
  ASSERT_TRUE(readPng(dir.file("g.png"), img, error)) << error;
  EXPECT_EQ(img.rgba, (std::vector<uint8_t>{10, 10, 10, 255, 200, 200, 200, 255}));
  ASSERT_TRUE(readPng(dir.file("ga.png"), img, error)) << error;
  EXPECT_EQ(img.rgba, (std::vector<uint8_t>{10, 10, 10, 50, 200, 200, 200, 250}));
}

TEST(Png, ReadsRgbAsOpaqueRgba) {
  TempDir dir;
  const uint8_t rgb[3] = {1, 128, 254};
  ASSERT_TRUE(stbi_write_png(dir.file("rgb.png").c_str(), 1, 1, 3, rgb, 3));
  Image img;
  std::string error;
  ASSERT_TRUE(readPng(dir.file("rgb.png"), img, error)) << error;
  EXPECT_EQ(img.rgba, (std::vector<uint8_t>{1, 128, 254, 255}));
}

TEST(Png, ReadsPaletteWithTransparency) {
  TempDir dir;
  Image img;
  std::string error;
  ASSERT_TRUE(readPng(dir.write("p.png", kPalettePng), img, error)) << error;
  EXPECT_EQ(img.width, 2u);
  EXPECT_EQ(img.rgba, (std::vector<uint8_t>{255, 0, 0, 255, 0, 0, 255, 128}));
}

// stb_image would look index 5 up in the uninitialized rest of its palette table: a different
// colour on each run. The file is refused instead, at the texel, and the palette's own entry still
// reads as it is (index 0 alone is a valid file).
TEST(Png, IndexPastThePaletteIsRefused) {
  TempDir dir;
  Image img = sentinel();
  std::string error;
  EXPECT_FALSE(readPng(dir.write("past.png", kIndexPastPalettePng), img, error));
  EXPECT_EQ(error, "corrupt png (the texel at 1, 0 indexes past the palette's 1 entry)");
  expectUntouched(img);

  // The same file with both pixels index 0: its IDAT data (at byte 56, the same length) replaced.
  // stb_image does not check chunk CRCs, so the old CRC may stay.
  std::vector<uint8_t> firstOnly = kIndexPastPalettePng;
  const std::vector<uint8_t> idatZeroes = {0x78, 0x9c, 0x63, 0x60, 0x60, 0x00, 0x00, 0x00, 0x03, 0x00, 0x01};
  std::copy(idatZeroes.begin(), idatZeroes.end(), firstOnly.begin() + 56);
  ASSERT_TRUE(readPng(dir.write("first.png", firstOnly), img, error)) << error;
  EXPECT_EQ(img.rgba, (std::vector<uint8_t>{0x10, 0x20, 0x30, 255, 0x10, 0x20, 0x30, 255}));
}

TEST(Png, Reads16BitKeepingHighBytesAndIgnoringGamma) {
  TempDir dir;
  Image img;
  std::string error;
  ASSERT_TRUE(readPng(dir.write("p16.png", kRgba16Png), img, error)) << error;
  EXPECT_EQ(img.rgba, (std::vector<uint8_t>{0x12, 0xab, 0xff, 0x80}));
}

TEST(Png, MissingFile) {
  TempDir dir;
  Image img = sentinel();
  std::string error;
  EXPECT_FALSE(readPng(dir.file("nope.png"), img, error));
  EXPECT_EQ(error, "file not found");
  expectUntouched(img);
}

TEST(Png, DirectoryIsNotAFile) {
  TempDir dir;
  Image img = sentinel();
  std::string error;
  EXPECT_FALSE(readPng(dir.path().string(), img, error));
  EXPECT_EQ(error, "not a regular file");
  expectUntouched(img);
}

TEST(Png, NotAPng) {
  TempDir dir;
  Image img = sentinel();
  std::string error;
  EXPECT_FALSE(readPng(dir.write("a.png", "hello, this is text"), img, error));
  EXPECT_EQ(error, "not a png file");
  EXPECT_FALSE(readPng(dir.write("empty.png", ""), img, error));
  EXPECT_EQ(error, "not a png file");
  // A JPEG is refused even though stb_image could decode it.
  EXPECT_FALSE(readPng(dir.write("j.png", std::string("\xff\xd8\xff\xe0\x00\x10JFIF\x00", 11)), img, error));
  EXPECT_EQ(error, "not a png file");
  expectUntouched(img);
}

TEST(Png, TruncatedOrCorrupt) {
  TempDir dir;
  std::string error;
  ASSERT_TRUE(writePng(dir.file("ok.png"), testImage(16, 16), error)) << error;
  const std::string full = test::readAll(dir.file("ok.png"));
  Image img = sentinel();

  EXPECT_FALSE(readPng(dir.write("short.png", full.substr(0, 12)), img, error));
  EXPECT_EQ(error, "corrupt png (the file ends inside its header)");

  EXPECT_FALSE(readPng(dir.write("half.png", full.substr(0, full.size() / 2)), img, error));
  EXPECT_EQ(error.rfind("corrupt png", 0), 0u) << error;

  std::string flipped = full;
  for (size_t i = 40; i < flipped.size() - 12; ++i)
    flipped[i] = char(flipped[i] ^ 0x5a);  // scramble the data
  EXPECT_FALSE(readPng(dir.write("bad.png", flipped), img, error));
  EXPECT_EQ(error.rfind("corrupt png", 0), 0u) << error;
  expectUntouched(img);
}

TEST(Png, ZeroSize) {
  TempDir dir;
  Image img = sentinel();
  std::string error;
  EXPECT_FALSE(readPng(dir.write("z.png", kZeroWidthPng), img, error));
  EXPECT_EQ(error, "png has zero size (0x1)");
  expectUntouched(img);
}

TEST(Png, OversizedIsRefusedFromTheHeader) {
  TempDir dir;
  std::string error;
  ASSERT_TRUE(writePng(dir.file("wide.png"), testImage(40, 10), error)) << error;
  Image img = sentinel();
  EXPECT_FALSE(readPng(dir.file("wide.png"), img, error, 32));
  EXPECT_EQ(error, "png is 40x10, larger than the maximum dimension 32");
  expectUntouched(img);
  // A header claiming 100000 x 100000 is refused without decoding (or allocating) anything.
  std::vector<uint8_t> huge = kZeroWidthPng;
  huge[16] = 0x00, huge[17] = 0x01, huge[18] = 0x86, huge[19] = 0xa0;  // width 100000
  huge[20] = 0x00, huge[21] = 0x01, huge[22] = 0x86, huge[23] = 0xa0;  // height 100000
  EXPECT_FALSE(readPng(dir.write("huge.png", huge), img, error));
  EXPECT_EQ(error, "png is 100000x100000, larger than the maximum dimension 16384");
}

TEST(Png, WriteFailureLeavesNoFile) {
  TempDir dir;
  std::string error;
  EXPECT_FALSE(writePng(dir.file("missing-dir/out.png"), testImage(2, 2), error));
  EXPECT_NE(error.find("cannot create a temporary file"), std::string::npos) << error;

  // The target is a directory: the rename fails, and the temporary file is removed again.
  std::filesystem::create_directory(dir.file("taken"));
  EXPECT_FALSE(writePng(dir.file("taken"), testImage(2, 2), error));
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"taken"});
}

TEST(Png, InvalidImageIsNotWrittenAndOldFileSurvives) {
  TempDir dir;
  const std::string path = dir.write("out.png", "previous");
  Image bad = testImage(2, 2);
  bad.rgba.pop_back();
  std::string error;
  EXPECT_FALSE(writePng(path, bad, error));
  EXPECT_EQ(error, "image data has 15 bytes, expected 16");
  EXPECT_FALSE(writePng(path, Image{}, error));
  EXPECT_EQ(error, "cannot write an image of zero size");
  EXPECT_EQ(test::readAll(path), "previous");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.png"});
}

}  // namespace
}  // namespace fenyx
