// The SPIR-V reading the pipeline relies on, against glslang's output for the test shaders.
#include "vulkan/spirv_reflect.h"

#include <gtest/gtest.h>

#include "test_support.h"

namespace fenyx::vk {
namespace {

TEST(SpirvReflect, VertexInputLocations) {
  SpirvEntryPoint entry;
  std::string error;
  ASSERT_TRUE(reflectEntryPoint(test::quadVert(), Stage::Vertex, "main", &entry, &error)) << error;
  EXPECT_EQ(entry.inputLocations, (std::set<uint32_t>{0, 1, 2}));
  ASSERT_TRUE(reflectEntryPoint(test::positionOnlyVert(), Stage::Vertex, "main", &entry, &error)) << error;
  EXPECT_EQ(entry.inputLocations, (std::set<uint32_t>{2}));
}

TEST(SpirvReflect, FragmentEntryPoint) {
  SpirvEntryPoint entry;
  std::string error;
  ASSERT_TRUE(reflectEntryPoint(test::probeFrag(), Stage::Fragment, "main", &entry, &error)) << error;
  EXPECT_EQ(entry.inputLocations, (std::set<uint32_t>{0, 1}));
}

TEST(SpirvReflect, WrongStageOrName) {
  SpirvEntryPoint entry;
  std::string error;
  EXPECT_FALSE(reflectEntryPoint(test::quadVert(), Stage::Fragment, "main", &entry, &error));
  EXPECT_EQ(error, "fragment shader has no fragment entry point named 'main'");
  EXPECT_FALSE(reflectEntryPoint(test::quadVert(), Stage::Vertex, "mai", &entry, &error));
  EXPECT_EQ(error, "vertex shader has no vertex entry point named 'mai'");
}

TEST(SpirvReflect, MalformedModules) {
  SpirvEntryPoint entry;
  std::string error;
  EXPECT_FALSE(reflectEntryPoint({}, Stage::Vertex, "main", &entry, &error));
  EXPECT_EQ(error, "vertex shader is not SPIR-V (no magic number)");
  std::vector<uint32_t> truncated(test::quadVert().begin(), test::quadVert().begin() + 7);
  truncated.push_back(0xffff0000u | 15u);  // an OpEntryPoint claiming 65535 words
  EXPECT_FALSE(reflectEntryPoint(truncated, Stage::Vertex, "main", &entry, &error));
  EXPECT_NE(error.find("truncated or malformed"), std::string::npos) << error;
  std::vector<uint32_t> zeroLength(test::quadVert().begin(), test::quadVert().begin() + 5);
  zeroLength.push_back(0);
  EXPECT_FALSE(reflectEntryPoint(zeroLength, Stage::Vertex, "main", &entry, &error));
}

}  // namespace
}  // namespace fenyx::vk
