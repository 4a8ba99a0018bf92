// Requests the renderer must refuse with a clear error, leaving the output image alone and the
// Context usable.
#include <gtest/gtest.h>

#include "test_support.h"

namespace fenyx::vk::test {
namespace {

class Errors : public RenderTest {
 protected:
  // Draws request, expects failure with an error containing `expected`, and that *out is untouched.
  void expectError(const DrawRequest& request, const std::string& expected) {
    Image image;
    image.width = 1;
    image.height = 1;
    image.rgba = {1, 2, 3, 4};
    std::string error;
    EXPECT_FALSE(context->draw(request, &image, &error));
    EXPECT_NE(error.find(expected), std::string::npos) << "error: " << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << "one line: " << error;
    EXPECT_EQ(image.rgba, (std::vector<uint8_t>{1, 2, 3, 4}));
  }

  Json layout = uniformColorLayout();
  Mesh mesh = fullScreenQuad();
};

TEST_F(Errors, AnObjectAfterTheFirstIsNamed) {
  DrawRequest request = makeRequest(uniformColorFrag(), layout, mesh);
  request.moreObjects.push_back(request);  // a copy of the first object, fine as it is
  request.moreObjects.push_back(request);
  request.moreObjects[1].mesh = nullptr;
  expectError(request, "object 2: draw request lacks vertex SPIR-V, fragment SPIR-V, layout or mesh");
  request.moreObjects[1] = request.moreObjects[0];
  request.moreObjects[1].uniforms["Material.colour"] = {1, 0, 0, 1};
  expectError(request, "object 2: uniform 'Material.colour' matches no member of the layout");
}

TEST_F(Errors, UniformKeyMatchingNothing) {
  DrawRequest request = makeRequest(uniformColorFrag(), layout, mesh);
  request.uniforms["Material.colour"] = {1, 0, 0, 1};
  expectError(request, "uniform 'Material.colour' matches no member of the layout");
}

TEST_F(Errors, TooManyUniformValues) {
  DrawRequest request = makeRequest(uniformColorFrag(), layout, mesh);
  request.uniforms["Material.color"] = {1, 0, 0, 1, 1};
  expectError(request, "uniform 'Material.color' has 5 values");
}

TEST_F(Errors, MissingTexture) {
  Json textured = texturedLayout();
  expectError(makeRequest(texturedFrag(), textured, mesh), "texture 'albedo' is not given");
}

TEST_F(Errors, TextureTheLayoutLacks) {
  Json textured = texturedLayout();
  Image texture;
  texture.width = texture.height = 1;
  texture.rgba = {0, 0, 0, 0};
  DrawRequest request = makeRequest(texturedFrag(), textured, mesh);
  request.textures["albedo"] = &texture;
  request.textures["normals"] = &texture;
  expectError(request, "texture 'normals' matches no texture of the layout");
}

TEST_F(Errors, TextureWithTheWrongByteCount) {
  Json textured = texturedLayout();
  Image texture;
  texture.width = texture.height = 2;
  texture.rgba = {0, 0, 0, 0};
  DrawRequest request = makeRequest(texturedFrag(), textured, mesh);
  request.textures["albedo"] = &texture;
  expectError(request, "texture 'albedo' holds 4 bytes");
}

TEST_F(Errors, ZeroWidthOrHeight) {
  expectError(makeRequest(uniformColorFrag(), layout, mesh, 0, 16), "image size 0x16 is out of range");
  expectError(makeRequest(uniformColorFrag(), layout, mesh, 16, 0), "image size 16x0 is out of range");
}

TEST_F(Errors, LargerThanTheDeviceLimit) {
  uint32_t huge = context->maxImageDimension2D() + 1;
  expectError(makeRequest(uniformColorFrag(), layout, mesh, huge, 16), "is out of range");
  expectError(makeRequest(uniformColorFrag(), layout, mesh, 16, huge), "is out of range");
}

// A malformed layout never reaches the renderer: the one reader refuses it (layout_test.cpp has the
// reader's cases). What the renderer asks beyond the format it refuses itself.
TEST_F(Errors, DescriptorSetOtherThanZero) {
  layout["uniform_blocks"][0]["set"] = 1;
  expectError(makeRequest(uniformColorFrag(), layout, mesh),
              "layout /uniform_blocks/0/set: only descriptor set 0 is supported, got 1");
}

TEST_F(Errors, PostProcessLayoutAsTheMaterial) {
  DrawRequest request = makeRequest(uniformColorFrag(), layout, mesh);
  request.layout = &readLayout(postProcessLayout());
  expectError(request, "layout /kind: a post-process layout, not a material's");
}

TEST_F(Errors, ComputeSpirvInADraw) {
  DrawRequest request = makeRequest(uniformColorFrag(), layout, mesh);
  request.spirv[Stage::Compute] = &quadVert();
  expectError(request, "a draw has no compute stage");
}

TEST_F(Errors, MissingInputs) {
  DrawRequest request = makeRequest(uniformColorFrag(), layout, mesh);
  request.mesh = nullptr;
  expectError(request, "lacks");
  request = makeRequest(uniformColorFrag(), layout, mesh);
  request.spirv[Stage::Fragment] = nullptr;
  expectError(request, "lacks");
  request = makeRequest(uniformColorFrag(), layout, mesh);
  request.layout = nullptr;
  expectError(request, "lacks");
  Image image;
  std::string error;
  EXPECT_FALSE(context->draw(makeRequest(uniformColorFrag(), layout, mesh), nullptr, &error));
}

TEST_F(Errors, VertexShaderReadsALocationTheLayoutLacks) {
  layout["vertex_inputs"][2]["location"] = 5;  // quad.vert reads position at 2
  expectError(makeRequest(uniformColorFrag(), layout, mesh),
              "the vertex shader reads input location 2, which no layout vertex input provides");
}

TEST_F(Errors, EntryPointTheShaderLacks) {
  layout["stages"][0]["entry_point"] = "vsMain";
  expectError(makeRequest(uniformColorFrag(), layout, mesh),
              "vertex shader has no vertex entry point named 'vsMain'");
  layout = uniformColorLayout();
  DrawRequest request = makeRequest(uniformColorFrag(), layout, mesh);
  request.spirv[Stage::Fragment] = &quadVert();  // a vertex module where the fragment one belongs
  expectError(request, "fragment shader has no fragment entry point named 'main'");
}

TEST_F(Errors, NotSpirv) {
  std::vector<uint32_t> garbage = {1, 2, 3, 4, 5, 6};
  expectError(makeRequest(garbage, layout, mesh), "fragment shader is not SPIR-V");
}

TEST_F(Errors, MeshIndexOutOfRange) {
  mesh.indices[4] = 4;
  expectError(makeRequest(uniformColorFrag(), layout, mesh), "mesh index 4 is 4, but there are 4 vertices");
  mesh.indices.pop_back();
  expectError(makeRequest(uniformColorFrag(), layout, mesh), "not a multiple of 3");
}

TEST_F(Errors, ContextStillDrawsAfterErrors) {
  DrawRequest bad = makeRequest(uniformColorFrag(), layout, mesh);
  bad.uniforms["Nope.nothing"] = {1};
  Image image;
  std::string error;
  ASSERT_FALSE(context->draw(bad, &image, &error));
  DrawRequest good = makeRequest(uniformColorFrag(), layout, mesh, 4, 4);
  good.uniforms["Material.color"] = {0, 0, 1, 1};
  ASSERT_TRUE(context->draw(good, &image, &error)) << error;
  EXPECT_EQ(pixelAt(image, 3, 3), (std::array<uint8_t, 4>{0, 0, 255, 255}));
}

}  // namespace
}  // namespace fenyx::vk::test
