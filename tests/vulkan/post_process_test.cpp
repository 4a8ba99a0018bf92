// Compute post-processes (DrawRequest::post): pixels that only come out right when the dispatch reads
// the rendered image, covers every pixel, binds the uniform block as the layout says and reads back
// the target; and requests the renderer must refuse before it allocates anything. The shaders are
// the shape the compiler generates, compiled here with fenyx's own SPIR-V path.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "spirv/spirv.h"
#include "test_support.h"

namespace fenyx::vk::test {
namespace {

using Rgba = std::array<uint8_t, 4>;

std::vector<uint32_t> compileCompute(const std::string& source, Language language) {
  SpirvResult result = compileToSpirv(source, Stage::Compute, language, /*optimize=*/true);
  EXPECT_TRUE(result.ok) << result.log;
  return result.words;
}

// The declarations the compiler emits, with a work group of localX x localY.
std::string glslHeader(int localX = 8, int localY = 8) {
  return "#version 440\n"
         "layout(local_size_x = " +
         std::to_string(localX) + ", local_size_y = " + std::to_string(localY) +
         ", local_size_z = 1) in;\n"
         "layout(set = 0, binding = 0, rgba8) uniform readonly image2D sourceImage;\n"
         "layout(set = 0, binding = 1, rgba8) uniform writeonly image2D targetImage;\n";
}

// The neighbour shift of the task: target(x, y) = source(min(x + 1, w - 1), y) * exposure * tint.
const std::vector<uint32_t>& shiftScaleGlsl() {
  static const std::vector<uint32_t> code = compileCompute(glslHeader() + R"(
layout(std140, set = 0, binding = 2) uniform FenyxMaterial { layout(offset = 0) float p_exposure; layout(offset = 16) vec4 p_tint; };
void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = imageSize(sourceImage);
  if (pixel.x >= size.x || pixel.y >= size.y) return;
  vec4 c = imageLoad(sourceImage, clamp(pixel + ivec2(1, 0), ivec2(0), size - 1));
  imageStore(targetImage, pixel, c * p_exposure * p_tint);
}
)",
                                                           Language::Glsl);
  return code;
}

// A graph without parameters: no uniform block.
std::string invertSource(int localX, int localY) {
  return glslHeader(localX, localY) + R"(
void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = imageSize(sourceImage);
  if (pixel.x >= size.x || pixel.y >= size.y) return;
  imageStore(targetImage, pixel, vec4(1.0) - imageLoad(sourceImage, pixel));
}
)";
}

const std::vector<uint32_t>& invertGlsl() {
  static const std::vector<uint32_t> code = compileCompute(invertSource(8, 8), Language::Glsl);
  return code;
}

const std::vector<uint32_t>& invertHlsl() {
  static const std::vector<uint32_t> code = compileCompute(R"(
[[vk::binding(0, 0)]] [[spv::format_rgba8]] RWTexture2D<float4> sourceImage : register(u0);
[[vk::binding(1, 0)]] [[spv::format_rgba8]] RWTexture2D<float4> targetImage : register(u1);
[numthreads(8, 8, 1)]
void main(uint3 dispatchThread : SV_DispatchThreadID) {
  int2 pixel = int2(dispatchThread.xy);
  uint width, height;
  sourceImage.GetDimensions(width, height);
  int2 size = int2(width, height);
  if (pixel.x >= size.x || pixel.y >= size.y) return;
  targetImage[pixel] = float4(1.0, 1.0, 1.0, 2.0) - sourceImage[pixel];
}
)",
                                                           Language::Hlsl);
  return code;
}

Json noBlockLayout() {
  Json layout = postProcessLayout();
  layout["uniform_blocks"] = Json::array();
  return layout;
}

// A texture in which neighbouring texels, rows and channels all differ; drawn 1:1 it is the plain
// draw's image (texture_test.cpp checks that the mapping is texel-exact).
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

class PostProcess : public RenderTest {
 protected:
  // The textured pattern drawn at width x height, with post (null: a plain draw).
  Image draw(uint32_t width, uint32_t height, const PostProcessRequest* post, Timings* timings = nullptr) {
    Image texture = pattern(width, height);
    DrawRequest request = makeRequest(texturedFrag(), material_, mesh_, width, height);
    request.textures["albedo"] = &texture;
    request.post = post;
    Image image;
    std::string error;
    EXPECT_TRUE(context->draw(request, &image, &error, timings)) << error;
    EXPECT_EQ(image.width, width);
    EXPECT_EQ(image.height, height);
    EXPECT_EQ(image.rgba.size(), size_t(width) * height * 4);
    return image;
  }

  // Every pixel of result is expected(plain pixel (x, y), x, y); reports the first that is not.
  template <typename F>
  static void expectPixels(const Image& plain, const Image& result, F expected) {
    ASSERT_EQ(result.rgba.size(), plain.rgba.size());
    for (uint32_t y = 0; y < plain.height; ++y)
      for (uint32_t x = 0; x < plain.width; ++x) {
        Rgba want = expected(x, y);
        ASSERT_EQ(pixelAt(result, x, y), want)
            << "pixel (" << x << ", " << y << ") is " << describe(pixelAt(result, x, y)) << ", expected "
            << describe(want) << " (" << plain.width << "x" << plain.height << ")";
      }
  }

  static void expectInverted(const Image& plain, const Image& result) {
    expectPixels(plain, result, [&](uint32_t x, uint32_t y) {
      Rgba p = pixelAt(plain, x, y);
      return Rgba{uint8_t(255 - p[0]), uint8_t(255 - p[1]), uint8_t(255 - p[2]), uint8_t(255 - p[3])};
    });
  }

  Json material_ = texturedLayout();
  Mesh mesh_ = fullScreenQuad();
};

TEST_F(PostProcess, InvertGivesTheComplementOfThePlainDraw) {
  Json layout = noBlockLayout();
  PostProcessRequest post;
  post.computeSpirv = &invertGlsl();
  post.layout = &readLayout(layout);
  Image plain = draw(32, 32, nullptr);
  expectInverted(plain, draw(32, 32, &post));
}

TEST_F(PostProcess, SizesThatAreNotAMultipleOfTheWorkGroupCoverEveryPixel) {
  Json layout = noBlockLayout();
  PostProcessRequest post;
  post.computeSpirv = &invertGlsl();
  post.layout = &readLayout(layout);
  for (auto [width, height] : {std::pair<uint32_t, uint32_t>{37, 21}, {1, 1}, {9, 8}, {8, 17}}) {
    Image plain = draw(width, height, nullptr);
    expectInverted(plain, draw(width, height, &post));
  }
}

TEST_F(PostProcess, DispatchUsesTheLayoutsWorkGroupSize) {
  // 16 x 4 groups over 37 x 21: 3 x 6 groups, the last column and row of them partly outside.
  std::vector<uint32_t> code = compileCompute(invertSource(16, 4), Language::Glsl);
  Json layout = noBlockLayout();
  layout["stages"][0]["local_size"] = {16, 4, 1};
  PostProcessRequest post;
  post.computeSpirv = &code;
  post.layout = &readLayout(layout);
  Image plain = draw(37, 21, nullptr);
  expectInverted(plain, draw(37, 21, &post));
}

TEST_F(PostProcess, NeighbourShiftReadsTheRenderedImageWithAClampedEdge) {
  Json layout = postProcessLayout();
  PostProcessRequest post;
  post.computeSpirv = &shiftScaleGlsl();
  post.layout = &readLayout(layout);
  post.uniforms["FenyxMaterial.exposure"] = {1};
  post.uniforms["FenyxMaterial.tint"] = {1, 1, 1, 1};
  Image plain = draw(37, 21, nullptr);
  expectPixels(plain, draw(37, 21, &post),
               [&](uint32_t x, uint32_t y) { return pixelAt(plain, std::min(x + 1, 36u), y); });
}

TEST_F(PostProcess, UniformValuesReachTheShader) {
  Json layout = postProcessLayout();
  PostProcessRequest post;
  post.computeSpirv = &shiftScaleGlsl();
  post.layout = &readLayout(layout);
  const double exposure = 0.5, tint[4] = {1.0, 0.5, 0.25, 2.0};
  post.uniforms["FenyxMaterial.exposure"] = {exposure};
  post.uniforms["FenyxMaterial.tint"] = {tint[0], tint[1], tint[2], tint[3]};
  Image plain = draw(20, 12, nullptr);
  Image result = draw(20, 12, &post);
  ASSERT_EQ(result.rgba.size(), plain.rgba.size());
  for (uint32_t y = 0; y < 12; ++y)
    for (uint32_t x = 0; x < 20; ++x) {
      Rgba source = pixelAt(plain, std::min(x + 1, 19u), y), got = pixelAt(result, x, y);
      for (int c = 0; c < 4; ++c) {
        double want = std::min(255.0, source[c] * exposure * tint[c]);
        ASSERT_NEAR(got[c], want, 1.0) << "pixel (" << x << ", " << y << ") channel " << c;
      }
    }
}

TEST_F(PostProcess, UniformsNotGivenAreZero) {
  Json layout = postProcessLayout();
  PostProcessRequest post;
  post.computeSpirv = &shiftScaleGlsl();
  post.layout = &readLayout(layout);
  Image plain = draw(9, 9, nullptr);
  expectPixels(plain, draw(9, 9, &post), [](uint32_t, uint32_t) { return Rgba{0, 0, 0, 0}; });
}

TEST_F(PostProcess, HlslInvert) {
  Json layout = noBlockLayout();
  layout["stages"][0].erase("glsl");
  PostProcessRequest post;
  post.computeSpirv = &invertHlsl();
  post.layout = &readLayout(layout);
  Image plain = draw(37, 21, nullptr);
  // Alpha is 2 - a, at least 1: stored as 255.
  expectPixels(plain, draw(37, 21, &post), [&](uint32_t x, uint32_t y) {
    Rgba p = pixelAt(plain, x, y);
    return Rgba{uint8_t(255 - p[0]), uint8_t(255 - p[1]), uint8_t(255 - p[2]), 255};
  });
}

TEST_F(PostProcess, BlockWithoutStagesIsNotBound) {
  // Were it bound it would collide with the target's binding 1 (validation would say so).
  Json layout = postProcessLayout();
  layout["uniform_blocks"].push_back(Json::parse(
      R"({"name": "Unused", "set": 0, "binding": 1, "size": 16, "stages": [],
          "members": [{"name": "x", "type": "float", "offset": 0, "size": 4}]})"));
  PostProcessRequest post;
  post.computeSpirv = &shiftScaleGlsl();
  post.layout = &readLayout(layout);
  post.uniforms["FenyxMaterial.exposure"] = {1};
  post.uniforms["FenyxMaterial.tint"] = {1, 1, 1, 1};
  post.uniforms["Unused.x"] = {3};
  Image plain = draw(8, 8, nullptr);
  expectPixels(plain, draw(8, 8, &post),
               [&](uint32_t x, uint32_t y) { return pixelAt(plain, std::min(x + 1, 7u), y); });
}

TEST_F(PostProcess, PlainDrawsBeforeAndAfterAreUnchanged) {
  Json layout = noBlockLayout();
  PostProcessRequest post;
  post.computeSpirv = &invertGlsl();
  post.layout = &readLayout(layout);
  Image before = draw(16, 16, nullptr);
  Image inverted = draw(16, 16, &post);
  Image after = draw(16, 16, nullptr);
  EXPECT_EQ(before.rgba, after.rgba);
  expectInverted(before, inverted);
  Image texture = pattern(16, 16);
  EXPECT_EQ(before.rgba, texture.rgba);
}

TEST_F(PostProcess, TimingsIncludeThePostProcess) {
  Json layout = noBlockLayout();
  PostProcessRequest post;
  post.computeSpirv = &invertGlsl();
  post.layout = &readLayout(layout);
  Timings with, without;
  draw(64, 64, &post, &with);
  draw(64, 64, nullptr, &without);
  EXPECT_GT(with.postMs, 0);
  EXPECT_GT(with.frameMs, 0);
  EXPECT_GT(with.readbackMs, 0);
  EXPECT_EQ(without.postMs, 0);
}

class PostProcessErrors : public RenderTest {
 protected:
  // Draws with post, expects failure with an error containing `expected`, and that *out is untouched.
  void expectError(const PostProcessRequest& post, const std::string& expected, uint32_t width = 16,
                   uint32_t height = 16) {
    DrawRequest request = makeRequest(uniformColorFrag(), material_, mesh_, width, height);
    request.post = &post;
    Image image;
    image.width = 1;
    image.height = 1;
    image.rgba = {1, 2, 3, 4};
    std::string error;
    EXPECT_FALSE(context->draw(request, &image, &error));
    EXPECT_NE(error.find(expected), std::string::npos) << "error: " << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << "one line: " << error;
    EXPECT_EQ(image.width, 1u);
    EXPECT_EQ(image.rgba, (std::vector<uint8_t>{1, 2, 3, 4}));
  }

  // The shift shader with layout_, for a test to spoil one part of.
  PostProcessRequest request() {
    PostProcessRequest post;
    post.computeSpirv = &shiftScaleGlsl();
    post.layout = &readLayout(layout_);
    return post;
  }

  Json material_ = uniformColorLayout();
  Mesh mesh_ = fullScreenQuad();
  Json layout_ = postProcessLayout();
};

TEST_F(PostProcessErrors, MissingSpirvOrLayout) {
  PostProcessRequest post = request();
  post.computeSpirv = nullptr;
  expectError(post, "post-process request lacks compute SPIR-V or layout");
  post = request();
  post.layout = nullptr;
  expectError(post, "post-process request lacks compute SPIR-V or layout");
}

TEST_F(PostProcessErrors, NotSpirvOrNotACompute) {
  std::vector<uint32_t> garbage = {1, 2, 3, 4, 5, 6};
  PostProcessRequest post = request();
  post.computeSpirv = &garbage;
  expectError(post, "compute shader is not SPIR-V");
  post.computeSpirv = &uniformColorFrag();
  expectError(post, "compute shader has no compute entry point named 'main'");
  layout_["stages"][0]["entry_point"] = "csMain";
  expectError(request(), "compute shader has no compute entry point named 'csMain'");
}

TEST_F(PostProcessErrors, UniformTheLayoutDoesNotDeclare) {
  PostProcessRequest post = request();
  post.uniforms["FenyxMaterial.gain"] = {2};
  expectError(post, "uniform 'FenyxMaterial.gain' matches no member of the layout");
  post = request();
  post.uniforms["FenyxMaterial.tint"] = {1, 1, 1, 1, 1};
  expectError(post, "uniform 'FenyxMaterial.tint' has 5 values");
}

TEST_F(PostProcessErrors, WorkGroupSizeDiffersFromTheShader) {
  layout_["stages"][0]["local_size"] = {16, 16, 1};
  expectError(request(), "the compute shader's work group is 8x8x1 but the layout's local_size is 16x16x1");
}

TEST_F(PostProcessErrors, WorkGroupOverTheDeviceLimit) {
  layout_["stages"][0]["local_size"] = {100000, 1, 1};
  expectError(request(), "exceeds the device limits");
}

// A malformed post-process layout is the one reader's to refuse (layout/read_json.h); these are the
// ways a post-process's can be malformed, and the renderer never sees one.
TEST(PostProcessLayouts, MalformedOnesAreRefusedByTheReader) {
  Json layout = postProcessLayout();
  layout["kind"] = "material";
  EXPECT_EQ(layoutError(layout), "layout /stages: a compute stage in a material's layout");
  layout = postProcessLayout();
  layout["stages"][0]["local_size"] = {8, 0, 1};
  EXPECT_EQ(layoutError(layout), "layout /stages/0/local_size/1: expected a positive integer");
  layout = postProcessLayout();
  layout["storage_images"][1]["format"] = "rgba16f";
  EXPECT_EQ(layoutError(layout), "layout /storage_images/1/format: expected \"rgba8\"");
  layout = postProcessLayout();
  layout["uniform_blocks"][0]["stages"] = {"fragment"};
  EXPECT_EQ(layoutError(layout), "layout /uniform_blocks/0/stages/0: expected one of \"compute\"");
  layout = postProcessLayout();
  layout["uniform_blocks"][0]["binding"] = 1;
  EXPECT_EQ(layoutError(layout),
            "layout /storage_images/1/binding: binding 1 is already used by /uniform_blocks/0");
  layout = postProcessLayout();
  layout["storage_images"][0]["access"] = "write";
  EXPECT_EQ(layoutError(layout),
            "layout /storage_images/0/access: storage image 'source' must be \"read\", got \"write\"");
}

TEST_F(PostProcessErrors, TargetUsedByNoStage) {
  layout_["storage_images"][1]["stages"] = Json::array();
  expectError(request(),
              "layout /storage_images: the 'target' storage image is used by no stage; it is the result");
}

TEST_F(PostProcessErrors, MaterialAndPostProcessLayoutsAreNotInterchangeable) {
  PostProcessRequest post = request();
  Json material = uniformColorLayout();
  post.layout = &readLayout(material);
  expectError(post, "layout /kind: expected \"post_process\"");
  material_ = postProcessLayout();
  expectError(request(), "layout /kind: a post-process layout, not a material's");
}

TEST_F(PostProcessErrors, ContextStillDrawsAfterErrors) {
  PostProcessRequest bad = request();
  bad.uniforms["Nope.nothing"] = {1};
  expectError(bad, "uniform 'Nope.nothing'");
  Json layout = noBlockLayout();
  PostProcessRequest good;
  good.computeSpirv = &invertGlsl();
  good.layout = &readLayout(layout);
  DrawRequest draw = makeRequest(uniformColorFrag(), material_, mesh_, 4, 4);
  draw.uniforms["Material.color"] = {0, 0, 1, 1};
  draw.post = &good;
  Image image;
  std::string error;
  ASSERT_TRUE(context->draw(draw, &image, &error)) << error;
  EXPECT_EQ(pixelAt(image, 3, 3), (Rgba{255, 255, 0, 0}));
}

}  // namespace
}  // namespace fenyx::vk::test
