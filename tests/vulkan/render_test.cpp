// Pixels that only come out right when the renderer binds the layout as written: uniform offsets,
// matrix layouts, array strides, depth state, clear colour, readback orientation.
#include <gtest/gtest.h>

#include <cstdio>

#include "test_support.h"
#include "vulkan/uniforms.h"

namespace fenyx::vk::test {
namespace {

using Rgba = std::array<uint8_t, 4>;

// Values that are exact in 8-bit unorm: k/255 stores as k.
double unorm(int k) {
  return k / 255.0;
}

class Render : public RenderTest {
 protected:
  Image draw(const DrawRequest& request) {
    Image image;
    std::string error;
    EXPECT_TRUE(context->draw(request, &image, &error)) << error;
    EXPECT_EQ(image.width, request.width);
    EXPECT_EQ(image.height, request.height);
    EXPECT_EQ(image.rgba.size(), size_t(request.width) * request.height * 4);
    return image;
  }

  // Every pixel of image equals rgba; reports the first that does not.
  static void expectUniform(const Image& image, Rgba rgba) {
    for (uint32_t y = 0; y < image.height; ++y)
      for (uint32_t x = 0; x < image.width; ++x)
        if (pixelAt(image, x, y) != rgba) {
          ADD_FAILURE() << "pixel (" << x << ", " << y << ") is " << describe(pixelAt(image, x, y))
                        << ", expected " << describe(rgba);
          return;
        }
  }

  Image probe(uint32_t select, const UniformValues& values) {
    Json layout = probeLayout();
    Mesh mesh = fullScreenQuad();
    DrawRequest request = makeRequest(probeFrag(), layout, mesh, 8, 8);
    request.uniforms = values;
    request.uniforms["Probe.select"] = {double(select)};
    return draw(request);
  }
};

TEST_F(Render, DeviceIsLavapipe) {
  EXPECT_NE(context->deviceName().find("llvmpipe"), std::string::npos) << context->deviceName();
  EXPECT_GE(context->maxImageDimension2D(), 4096u);
}

TEST_F(Render, UniformColourAtOffset48FillsTheQuad) {
  Json layout = uniformColorLayout();
  Mesh mesh = fullScreenQuad();
  DrawRequest request = makeRequest(uniformColorFrag(), layout, mesh, 40, 24);
  request.uniforms["Material.color"] = {unorm(10), unorm(200), unorm(77), unorm(128)};
  request.uniforms["Material.unused0"] = {1, 1, 1, 1};  // weight zero in the shader
  expectUniform(draw(request), {10, 200, 77, 128});
}

TEST_F(Render, BackgroundWhereNothingIsDrawnAndRowsTopToBottom) {
  Json layout = uniformColorLayout();
  Mesh mesh;
  addQuad(&mesh, -1, -1, 0, 0, 0.5f, {0, 0, 1});  // Vulkan clip space: y = -1 is the top row
  DrawRequest request = makeRequest(uniformColorFrag(), layout, mesh, 16, 12);
  request.uniforms["Material.color"] = {1, 0, 0, 1};
  request.background = {0.2f, 0.4f, 0.6f, 1.0f};
  Image image = draw(request);
  const Rgba red{255, 0, 0, 255}, background{51, 102, 153, 255};
  for (uint32_t y = 0; y < 12; ++y)
    for (uint32_t x = 0; x < 16; ++x)
      ASSERT_EQ(pixelAt(image, x, y), (x < 8 && y < 6) ? red : background) << "pixel " << x << ", " << y;
}

TEST_F(Render, EmptyMeshGivesBackgroundOnly) {
  Json layout = uniformColorLayout();
  Mesh mesh;
  DrawRequest request = makeRequest(uniformColorFrag(), layout, mesh, 8, 8);
  request.background = {0, 1, 0, 0};
  expectUniform(draw(request), {0, 255, 0, 0});
}

// Values 16*k/255 in row-major order: element (row r, column c) stores as 16*(4r + c).
UniformValues matrixValues(const char* key) {
  std::vector<double> values;
  for (int k = 0; k < 16; ++k) values.push_back(unorm(16 * k));
  return {{key, values}};
}

TEST_F(Render, RowMajorMatrixElements) {
  // m[0][1] is row 1 column 0 (k = 4), m[1][0] row 0 column 1 (k = 1), m[2][3] k = 14, m[3][2] k = 11.
  expectUniform(probe(0, matrixValues("Probe.rowMatrix")), {64, 16, 224, 176});
}

TEST_F(Render, ColumnMajorMatrixElements) {
  expectUniform(probe(1, matrixValues("Probe.colMatrix")), {64, 16, 224, 176});
}

TEST_F(Render, ArrayElementAtStride) {
  expectUniform(
      probe(2, {{"Probe.colors", {0, 0, 0, 0, 0, 0, 0, 0, unorm(1), unorm(2), unorm(3), unorm(4)}}}),
      {1, 2, 3, 4});
}

TEST_F(Render, FloatArrayWithSixteenByteStrideAndTrailingMember) {
  expectUniform(probe(3, {{"Probe.weights", {0, unorm(90), 0, unorm(180)}}, {"Probe.pair", {unorm(7), 1}}}),
                {90, 180, 7, 255});
}

TEST_F(Render, UintSelectsTheBranch) {
  expectUniform(probe(9, {}), {255, 0, 255, 255});
}

// normal_color.frag paints each quad with its normal.
TEST_F(Render, NearerTriangleWinsInEitherOrder) {
  Json layout = quadLayout();
  const Rgba red{255, 0, 0, 255}, green{0, 255, 0, 255};
  for (bool nearFirst : {false, true}) {
    Mesh mesh;
    if (nearFirst) addQuad(&mesh, -1, -1, 0, 1, 0.25f, {0, 1, 0});  // left half, near, green
    addQuad(&mesh, -1, -1, 1, 1, 0.75f, {1, 0, 0});                 // everything, far, red
    if (!nearFirst) addQuad(&mesh, -1, -1, 0, 1, 0.25f, {0, 1, 0});
    Image image = draw(makeRequest(normalColorFrag(), layout, mesh, 16, 16));
    for (uint32_t y = 0; y < 16; ++y)
      for (uint32_t x = 0; x < 16; ++x)
        ASSERT_EQ(pixelAt(image, x, y), x < 8 ? green : red)
            << "pixel " << x << ", " << y << (nearFirst ? " (near first)" : " (far first)");
  }
}

TEST_F(Render, DepthClearsToOneAndTestsLess) {
  Json layout = quadLayout();
  Mesh mesh;
  addQuad(&mesh, -1, -1, 0, 1, 1.0f, {1, 0, 0});   // left: at the clear depth, fails LESS
  addQuad(&mesh, 0, -1, 1, 1, 0.999f, {0, 0, 1});  // right: just in front, passes
  addQuad(&mesh, 0, -1, 1, 1, 0.999f, {0, 1, 0});  // right again at equal depth: fails LESS
  DrawRequest request = makeRequest(normalColorFrag(), layout, mesh, 8, 8);
  request.background = {0, 0, 0, 1};
  Image image = draw(request);
  EXPECT_EQ(pixelAt(image, 1, 4), (Rgba{0, 0, 0, 255}));
  EXPECT_EQ(pixelAt(image, 6, 4), (Rgba{0, 0, 255, 255}));
}

TEST_F(Render, EntriesWithoutStagesAreNotBound) {
  // Were they bound, the block would collide with Material's binding 1 and the texture would be
  // required; validation would report the first and draw() the second.
  Json layout = uniformColorLayout();
  layout["uniform_blocks"].push_back(
      Json::parse(R"({"name": "Unused", "set": 0, "binding": 1, "size": 16, "stages": [], "members": []})"));
  layout["textures"].push_back(
      Json::parse(R"({"name": "unusedTexture", "set": 0, "binding": 2, "stages": []})"));
  layout["samplers"].push_back(Json::parse(
      R"({"name": "unusedTexture_sampler", "texture": "unusedTexture", "set": 0, "binding": 1, "stages": []})"));
  Mesh mesh = fullScreenQuad();
  DrawRequest request = makeRequest(uniformColorFrag(), layout, mesh, 4, 4);
  request.uniforms["Material.color"] = {0, 1, 0, 1};
  expectUniform(draw(request), {0, 255, 0, 255});
}

TEST_F(Render, InputsTheShaderIgnoresAreLeftOut) {
  // With validation, binding normal and uv to a shader that does not read them draws a warning.
  Json layout = quadLayout();
  Mesh mesh = fullScreenQuad();
  DrawRequest request = makeRequest(normalColorFrag(), layout, mesh, 4, 4);
  request.spirv[Stage::Vertex] = &positionOnlyVert();
  expectUniform(draw(request), {64, 128, 255, 255});
}

TEST_F(Render, ValidationReportsALayoutThatContradictsTheShader) {
  if (!context->validationEnabled()) GTEST_SKIP() << "VK_LAYER_KHRONOS_validation is not installed";
  // The fragment shader reads Material, which this layout makes visible to the vertex stage only.
  Json layout = uniformColorLayout();
  layout["uniform_blocks"][0]["stages"] = {"vertex"};
  Mesh mesh = fullScreenQuad();
  Image image;
  std::string error;
  context->draw(makeRequest(uniformColorFrag(), layout, mesh, 4, 4), &image, &error);
  std::vector<std::string> messages = takeValidationMessages();
  ASSERT_FALSE(messages.empty()) << "the debug messenger recorded nothing";
  EXPECT_EQ(messages[0].rfind("error: ", 0), 0u) << messages[0];
  EXPECT_NE(messages[0].find("VK_SHADER_STAGE_FRAGMENT_BIT"), std::string::npos) << messages[0];
}

TEST_F(Render, ManyDrawsReuseTheContext) {
  Json layout = uniformColorLayout();
  Mesh mesh = fullScreenQuad();
  for (int i = 0; i < 5; ++i) {
    DrawRequest request = makeRequest(uniformColorFrag(), layout, mesh, 8 + i, 8);
    request.uniforms["Material.color"] = {unorm(i * 50), 0, 0, 1};
    expectUniform(draw(request), {uint8_t(i * 50), 0, 0, 255});
  }
}

TEST_F(Render, TimingsOfA256Draw) {
  Json layout = uniformColorLayout();
  Mesh mesh = fullScreenQuad();
  DrawRequest request = makeRequest(uniformColorFrag(), layout, mesh, 256, 256);
  request.uniforms["Material.color"] = {1, 1, 1, 1};
  Image image;
  std::string error;
  Timings timings;
  ASSERT_TRUE(context->draw(request, &image, &error, &timings)) << error;
  EXPECT_GT(timings.instanceMs, 0);
  EXPECT_GT(timings.pipelineMs, 0);
  EXPECT_GT(timings.frameMs, 0);
  EXPECT_GT(timings.readbackMs, 0);
  std::printf(
      "256x256 (validation %s): instance %.2f ms, pipeline %.2f ms, frame %.2f ms, readback %.2f ms\n",
      context->validationEnabled() ? "on" : "off", timings.instanceMs, timings.pipelineMs, timings.frameMs,
      timings.readbackMs);
}

}  // namespace
}  // namespace fenyx::vk::test
