// Shared pieces of the Vulkan tests: the one Context of the test process, the compiled test
// shaders, layout documents that match them, meshes in clip space, and pixel helpers.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "layout/read_json.h"
#include "vulkan/renderer.h"

namespace fenyx::vk::test {

using Json = nlohmann::ordered_json;

// The process-wide Context, created on first use with validation when the layer is installed
// (unless FENYX_VK_VALIDATION=0). Null with *error set when it cannot be created.
Context* sharedContext(std::string* error);
void destroySharedContext();

// Rendering tests derive from this: SetUp fetches the shared Context, TearDown fails the test on any
// validation message the test caused.
class RenderTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
  // For a test that provokes validation messages on purpose: returns those since SetUp (or the last
  // call) and stops TearDown from failing on them.
  std::vector<std::string> takeValidationMessages();
  Context* context = nullptr;

 private:
  size_t messagesBefore_ = 0;
};

// The compiled test shaders (tests/vulkan/shaders).
const std::vector<uint32_t>& quadVert();
const std::vector<uint32_t>& positionOnlyVert();
const std::vector<uint32_t>& uniformColorFrag();
const std::vector<uint32_t>& probeFrag();
const std::vector<uint32_t>& texturedFrag();
const std::vector<uint32_t>& normalColorFrag();

// Layout documents matching quad.vert with each fragment shader.
Json quadLayout();  // stages + vertex inputs, no resources
Json uniformColorLayout();
Json probeLayout();
Json texturedLayout();
// A post-process layout as the compiler writes it (8x8 work groups; storage images source at 0 and
// target at 1; FenyxMaterial at 2 with exposure at 0 and tint at 16).
Json postProcessLayout();

// An axis-aligned rectangle in clip space at depth z, uv from uv0 (at x0,y0) to uv1, one normal.
void addQuad(Mesh* mesh, float x0, float y0, float x1, float y1, float z, std::array<float, 3> normal,
             std::array<float, 2> uv0 = {0, 0}, std::array<float, 2> uv1 = {1, 1});
Mesh fullScreenQuad(float z = 0.5f);

// The document read as the one reader reads it (readLayoutJson), kept for the rest of the test
// program so that requests may point at it. A document the reader refuses fails the test.
const Layout& readLayout(const Json& document);
// What readLayoutJson says of the document ("" when it reads).
std::string layoutError(const Json& document);

// A request for the given shaders and layout over a full-screen quad.
DrawRequest makeRequest(const std::vector<uint32_t>& fragment, const Json& layout, const Mesh& mesh,
                        uint32_t width = 32, uint32_t height = 32);

std::array<uint8_t, 4> pixelAt(const Image& image, uint32_t x, uint32_t y);
std::string describe(std::array<uint8_t, 4> rgba);

}  // namespace fenyx::vk::test
