// The generated C++ (fenyx-embed) carries each texture's sampler and colour space, so an engine
// creates the same sampler fenyx's renderers use (include/fenyx/embedded.h: Texture).
#include <gtest/gtest.h>

#include "sampled.h"
#include "textured.h"

namespace m = fenyx_test_materials;
using fenyx::embed::Filter;
using fenyx::embed::Wrap;

namespace {

TEST(SamplerEmbed, TexturesCarryTheirSamplers) {
  const fenyx::embed::Texture& albedo = m::sampled::textures::albedo;
  EXPECT_EQ(albedo.filter, Filter::Linear);
  EXPECT_EQ(albedo.wrapU, Wrap::Repeat);
  EXPECT_EQ(albedo.wrapV, Wrap::Repeat);
  EXPECT_TRUE(albedo.mipmaps);
  EXPECT_TRUE(albedo.srgb);
  const fenyx::embed::Texture& mask = m::sampled::textures::mask;
  EXPECT_EQ(mask.filter, Filter::Nearest);
  EXPECT_EQ(mask.wrapU, Wrap::Clamp);
  EXPECT_EQ(mask.wrapV, Wrap::Mirror);
  EXPECT_FALSE(mask.mipmaps);
  EXPECT_FALSE(mask.srgb);
  // A graph that declares none: formats-v1's linear, repeat, level 0, linear colour space.
  const fenyx::embed::Texture& plain = m::textured::textures::albedoMap;
  EXPECT_EQ(plain.filter, Filter::Linear);
  EXPECT_EQ(plain.wrapU, Wrap::Repeat);
  EXPECT_EQ(plain.wrapV, Wrap::Repeat);
  EXPECT_FALSE(plain.mipmaps);
  EXPECT_FALSE(plain.srgb);
}

}  // namespace
