// Uniform block bytes from the layout alone, checked byte by byte without a device.
#include "vulkan/uniforms.h"

#include <gtest/gtest.h>

#include <cstring>

#include "test_support.h"
#include "vulkan/binding_plan.h"

namespace fenyx::vk {
namespace {

using test::Json;

MaterialPlan parse(const Json& document) {
  MaterialPlan layout;
  std::string error;
  EXPECT_TRUE(planMaterial(test::readLayout(document), &layout, &error)) << error;
  return layout;
}

float floatAt(const std::vector<uint8_t>& bytes, size_t offset) {
  float f = 0;
  if (offset + 4 <= bytes.size())
    std::memcpy(&f, bytes.data() + offset, 4);
  else
    ADD_FAILURE() << "offset " << offset << " is past the block's " << bytes.size() << " bytes";
  return f;
}

uint32_t uintAt(const std::vector<uint8_t>& bytes, size_t offset) {
  uint32_t u = 0;
  if (offset + 4 <= bytes.size())
    std::memcpy(&u, bytes.data() + offset, 4);
  else
    ADD_FAILURE() << "offset " << offset << " is past the block's " << bytes.size() << " bytes";
  return u;
}

std::vector<double> iota(size_t n) {
  std::vector<double> v(n);
  for (size_t i = 0; i < n; ++i) v[i] = double(i + 1);
  return v;
}

bool fill(const Json& document, const UniformValues& values, std::vector<std::vector<uint8_t>>* blocks,
          std::string* error) {
  return fillUniformBlocks(parse(document), values, blocks, error);
}

TEST(Uniforms, BlockIsSizedAndZeroedWithoutValues) {
  std::vector<std::vector<uint8_t>> blocks;
  std::string error;
  ASSERT_TRUE(fill(test::probeLayout(), {}, &blocks, &error)) << error;
  ASSERT_EQ(blocks.size(), 1u);
  EXPECT_EQ(blocks[0], std::vector<uint8_t>(272, 0));
}

TEST(Uniforms, RowMajorMatrixRowsAreSixteenBytesApart) {
  std::vector<std::vector<uint8_t>> blocks;
  std::string error;
  ASSERT_TRUE(fill(test::probeLayout(), {{"Probe.rowMatrix", iota(16)}}, &blocks, &error)) << error;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_EQ(floatAt(blocks[0], 16 + 16 * r + 4 * c), float(4 * r + c + 1));
  EXPECT_EQ(floatAt(blocks[0], 80), 0.0f);  // the next member is untouched
}

TEST(Uniforms, ColumnMajorMatrixIsTransposedInMemory) {
  std::vector<std::vector<uint8_t>> blocks;
  std::string error;
  ASSERT_TRUE(fill(test::probeLayout(), {{"Probe.colMatrix", iota(16)}}, &blocks, &error)) << error;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_EQ(floatAt(blocks[0], 80 + 16 * c + 4 * r), float(4 * r + c + 1));
}

TEST(Uniforms, MatrixWithoutLayoutDefaultsToColumnMajor) {
  Json document = test::probeLayout();
  document["uniform_blocks"][0]["members"][2].erase("matrix_layout");
  std::vector<std::vector<uint8_t>> blocks;
  std::string error;
  ASSERT_TRUE(fill(document, {{"Probe.colMatrix", iota(16)}}, &blocks, &error)) << error;
  EXPECT_EQ(floatAt(blocks[0], 80 + 4), 5.0f);  // column 0, row 1
}

TEST(Uniforms, ArrayElementsFollowTheStride) {
  std::vector<std::vector<uint8_t>> blocks;
  std::string error;
  ASSERT_TRUE(fill(test::probeLayout(), {{"Probe.colors", iota(12)}, {"Probe.weights", {0.5, 1.5, 2.5}}},
                   &blocks, &error))
      << error;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 4; ++k) EXPECT_EQ(floatAt(blocks[0], 144 + 16 * i + 4 * k), float(4 * i + k + 1));
  EXPECT_EQ(floatAt(blocks[0], 192), 0.5f);
  EXPECT_EQ(floatAt(blocks[0], 196), 0.0f);  // padding between float elements stays zero
  EXPECT_EQ(floatAt(blocks[0], 208), 1.5f);
  EXPECT_EQ(floatAt(blocks[0], 224), 2.5f);
  EXPECT_EQ(floatAt(blocks[0], 240), 0.0f);  // the fourth weight was not given
}

TEST(Uniforms, UintIsWrittenAsAnInteger) {
  std::vector<std::vector<uint8_t>> blocks;
  std::string error;
  ASSERT_TRUE(fill(test::probeLayout(), {{"Probe.select", {4000000000.0}}}, &blocks, &error)) << error;
  EXPECT_EQ(uintAt(blocks[0], 0), 4000000000u);
}

TEST(Uniforms, FewerValuesLeaveTheRestZero) {
  std::vector<std::vector<uint8_t>> blocks;
  std::string error;
  ASSERT_TRUE(fill(test::uniformColorLayout(), {{"Material.color", {0.25, 0.5}}}, &blocks, &error)) << error;
  EXPECT_EQ(floatAt(blocks[0], 48), 0.25f);
  EXPECT_EQ(floatAt(blocks[0], 52), 0.5f);
  EXPECT_EQ(floatAt(blocks[0], 56), 0.0f);
  EXPECT_EQ(floatAt(blocks[0], 60), 0.0f);
}

TEST(Uniforms, MoreValuesThanTheMemberTakesIsAnError) {
  std::vector<std::vector<uint8_t>> blocks;
  std::string error;
  EXPECT_FALSE(fill(test::probeLayout(), {{"Probe.colors", iota(13)}}, &blocks, &error));
  EXPECT_NE(error.find("Probe.colors"), std::string::npos) << error;
  EXPECT_NE(error.find("12"), std::string::npos) << error;
  EXPECT_TRUE(blocks.empty());
}

TEST(Uniforms, UnknownKeyIsAnError) {
  std::vector<std::vector<uint8_t>> blocks;
  std::string error;
  EXPECT_FALSE(fill(test::uniformColorLayout(), {{"Material.colour", {1}}}, &blocks, &error));
  EXPECT_NE(error.find("'Material.colour' matches no member"), std::string::npos) << error;
  EXPECT_FALSE(fill(test::uniformColorLayout(), {{"color", {1}}}, &blocks, &error));
  EXPECT_FALSE(fill(test::uniformColorLayout(), {{"Other.color", {1}}}, &blocks, &error));
}

TEST(Uniforms, UintRejectsFractionsAndNegatives) {
  std::vector<std::vector<uint8_t>> blocks;
  std::string error;
  EXPECT_FALSE(fill(test::probeLayout(), {{"Probe.select", {1.5}}}, &blocks, &error));
  EXPECT_NE(error.find("Probe.select"), std::string::npos) << error;
  EXPECT_FALSE(fill(test::probeLayout(), {{"Probe.select", {-1}}}, &blocks, &error));
  EXPECT_FALSE(fill(test::probeLayout(), {{"Probe.select", {4294967296.0}}}, &blocks, &error));
}

TEST(Uniforms, FloatOutOfRangeIsAnError) {
  std::vector<std::vector<uint8_t>> blocks;
  std::string error;
  EXPECT_FALSE(fill(test::uniformColorLayout(), {{"Material.color", {1e39}}}, &blocks, &error));
  EXPECT_NE(error.find("float range"), std::string::npos) << error;
}

}  // namespace
}  // namespace fenyx::vk
