#include "test_support.h"

#include <dlfcn.h>

#include <cstdlib>
#include <cstring>
#include <deque>
#include <memory>

#include "shaders/normal_color_frag.h"
#include "shaders/position_only_vert.h"
#include "shaders/probe_frag.h"
#include "shaders/quad_vert.h"
#include "shaders/textured_frag.h"
#include "shaders/uniform_color_frag.h"

namespace fenyx::vk::test {

namespace {

std::unique_ptr<Context>& contextSlot() {
  static std::unique_ptr<Context> context;
  return context;
}

template <size_t N>
std::vector<uint32_t> words(const uint32_t (&code)[N]) {
  return std::vector<uint32_t>(code, code + N);
}

}  // namespace

Context* sharedContext(std::string* error) {
  static std::string creationError;
  static bool tried = false;
  if (!tried) {
    tried = true;
    const char* validation = std::getenv("FENYX_VK_VALIDATION");
    ContextOptions options;
    options.validation = !(validation && std::strcmp(validation, "0") == 0);
    contextSlot() = Context::create(options, &creationError);
    // lavapipe keeps a few JIT allocations in its globals and never frees them; when the loader
    // unloads it at vkDestroyInstance they become "<unknown module>" leaks that no suppression can
    // name. Holding one more reference keeps it mapped, so LeakSanitizer sees them as reachable and
    // still reports anything our code leaks (a forgotten VkBuffer is a lavapipe allocation too, so a
    // suppression of libvulkan_lvp.so would have hidden it). Deliberately never dlclose()d.
    if (contextSlot()) dlopen("libvulkan_lvp.so", RTLD_NOW | RTLD_NOLOAD);
  }
  if (!contextSlot() && error) *error = creationError;
  return contextSlot().get();
}

void destroySharedContext() {
  contextSlot().reset();
}

void RenderTest::SetUp() {
  std::string error;
  context = sharedContext(&error);
  ASSERT_NE(context, nullptr) << "no Vulkan context: " << error;
  messagesBefore_ = context->validationMessages().size();
}

void RenderTest::TearDown() {
  if (!context) return;
  const std::vector<std::string>& messages = context->validationMessages();
  for (size_t i = messagesBefore_; i < messages.size(); ++i) ADD_FAILURE() << "validation: " << messages[i];
}

std::vector<std::string> RenderTest::takeValidationMessages() {
  const std::vector<std::string>& messages = context->validationMessages();
  std::vector<std::string> taken(messages.begin() + long(messagesBefore_), messages.end());
  messagesBefore_ = messages.size();
  return taken;
}

const std::vector<uint32_t>& quadVert() {
  static const std::vector<uint32_t> code = words(quad_vert);
  return code;
}
const std::vector<uint32_t>& positionOnlyVert() {
  static const std::vector<uint32_t> code = words(position_only_vert);
  return code;
}
const std::vector<uint32_t>& uniformColorFrag() {
  static const std::vector<uint32_t> code = words(uniform_color_frag);
  return code;
}
const std::vector<uint32_t>& probeFrag() {
  static const std::vector<uint32_t> code = words(probe_frag);
  return code;
}
const std::vector<uint32_t>& texturedFrag() {
  static const std::vector<uint32_t> code = words(textured_frag);
  return code;
}
const std::vector<uint32_t>& normalColorFrag() {
  static const std::vector<uint32_t> code = words(normal_color_frag);
  return code;
}

Json quadLayout() {
  return Json::parse(R"({
    "fenyx_layout": 1,
    "material": "test",
    "stages": [
      {"stage": "vertex", "entry_point": "main"},
      {"stage": "fragment", "entry_point": "main"}
    ],
    "vertex_inputs": [
      {"name": "uv", "location": 0, "type": "float2", "semantic": "TEXCOORD0"},
      {"name": "normal", "location": 1, "type": "float3", "semantic": "NORMAL"},
      {"name": "position", "location": 2, "type": "float3", "semantic": "POSITION"}
    ],
    "uniform_blocks": [],
    "textures": [],
    "samplers": []
  })");
}

Json uniformColorLayout() {
  Json layout = quadLayout();
  layout["uniform_blocks"] = Json::parse(R"([
    {"name": "Material", "set": 0, "binding": 1, "size": 64, "stages": ["fragment"],
     "members": [
       {"name": "unused0", "type": "float4", "offset": 0, "size": 16},
       {"name": "unused1", "type": "float3", "offset": 16, "size": 12},
       {"name": "unused2", "type": "float", "offset": 28, "size": 4},
       {"name": "unused3", "type": "float4", "offset": 32, "size": 16},
       {"name": "color", "type": "float4", "offset": 48, "size": 16}
     ]}
  ])");
  return layout;
}

Json probeLayout() {
  Json layout = quadLayout();
  layout["uniform_blocks"] = Json::parse(R"([
    {"name": "Probe", "set": 0, "binding": 0, "size": 272, "stages": ["vertex", "fragment"],
     "members": [
       {"name": "select", "type": "uint", "offset": 0, "size": 4},
       {"name": "rowMatrix", "type": "float4x4", "offset": 16, "size": 64, "matrix_layout": "row_major"},
       {"name": "colMatrix", "type": "float4x4", "offset": 80, "size": 64, "matrix_layout": "column_major"},
       {"name": "colors", "type": "float4", "offset": 144, "size": 48, "array_size": 3, "array_stride": 16},
       {"name": "weights", "type": "float", "offset": 192, "size": 64, "array_size": 4, "array_stride": 16},
       {"name": "pair", "type": "float2", "offset": 256, "size": 8}
     ]}
  ])");
  return layout;
}

Json texturedLayout() {
  Json layout = quadLayout();
  layout["textures"] = Json::parse(R"([
    {"name": "albedo", "symbol": "albedo", "set": 0, "binding": 3, "stages": ["fragment"]}
  ])");
  layout["samplers"] = Json::parse(R"([
    {"name": "albedo_sampler", "symbol": "albedoSampler", "texture": "albedo", "set": 0, "binding": 4,
     "stages": ["fragment"], "filter": "linear", "address_mode": "repeat"}
  ])");
  return layout;
}

Json postProcessLayout() {
  return Json::parse(R"({
    "fenyx_layout": 1,
    "kind": "post_process",
    "material": "tonemap",
    "stages": [ { "stage": "compute", "entry_point": "main", "local_size": [8, 8, 1],
                  "glsl": "tonemap.comp.glsl", "hlsl": "tonemap.cs.hlsl",
                  "spirv_glsl": "tonemap.glsl.comp.spv", "spirv_hlsl": "tonemap.hlsl.comp.spv" } ],
    "storage_images": [
      { "name": "source", "symbol": "sourceImage", "set": 0, "binding": 0, "hlsl_register": "u0",
        "format": "rgba8", "access": "read", "stages": ["compute"] },
      { "name": "target", "symbol": "targetImage", "set": 0, "binding": 1, "hlsl_register": "u1",
        "format": "rgba8", "access": "write", "stages": ["compute"] }
    ],
    "uniform_blocks": [
      { "name": "FenyxMaterial", "set": 0, "binding": 2, "hlsl_register": "b2", "size": 32,
        "stages": ["compute"],
        "members": [ { "name": "exposure", "symbol": "p_exposure", "type": "float", "offset": 0, "size": 4 },
                     { "name": "tint", "symbol": "p_tint", "type": "float4", "offset": 16, "size": 16 } ] }
    ],
    "textures": [],
    "samplers": []
  })");
}

void addQuad(Mesh* mesh, float x0, float y0, float x1, float y1, float z, std::array<float, 3> normal,
             std::array<float, 2> uv0, std::array<float, 2> uv1) {
  uint32_t base = static_cast<uint32_t>(mesh->vertices.size());
  const float corners[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (const auto& c : corners) {
    Vertex v{};
    v.position[0] = c[0] ? x1 : x0;
    v.position[1] = c[1] ? y1 : y0;
    v.position[2] = z;
    std::memcpy(v.normal, normal.data(), sizeof v.normal);
    v.uv[0] = c[0] ? uv1[0] : uv0[0];
    v.uv[1] = c[1] ? uv1[1] : uv0[1];
    mesh->vertices.push_back(v);
  }
  for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh->indices.push_back(base + i);
}

Mesh fullScreenQuad(float z) {
  Mesh mesh;
  addQuad(&mesh, -1, -1, 1, 1, z, {0, 0, 1});
  return mesh;
}

const Layout& readLayout(const Json& document) {
  static std::deque<Layout> kept;  // stable addresses
  LayoutReadResult read = readLayoutJson(document.dump());
  EXPECT_EQ(read.error, "") << document.dump(2);
  kept.push_back(read.layout ? std::move(*read.layout) : Layout{});
  return kept.back();
}

std::string layoutError(const Json& document) {
  return readLayoutJson(document.dump()).error;
}

DrawRequest makeRequest(const std::vector<uint32_t>& fragment, const Json& layout, const Mesh& mesh,
                        uint32_t width, uint32_t height) {
  DrawRequest request;
  request.spirv[Stage::Vertex] = &quadVert();
  request.spirv[Stage::Fragment] = &fragment;
  request.layout = &readLayout(layout);
  request.mesh = &mesh;
  request.width = width;
  request.height = height;
  return request;
}

std::array<uint8_t, 4> pixelAt(const Image& image, uint32_t x, uint32_t y) {
  const uint8_t* p = image.pixel(x, y);
  return {p[0], p[1], p[2], p[3]};
}

std::string describe(std::array<uint8_t, 4> rgba) {
  return "(" + std::to_string(rgba[0]) + ", " + std::to_string(rgba[1]) + ", " + std::to_string(rgba[2]) +
         ", " + std::to_string(rgba[3]) + ")";
}

}  // namespace fenyx::vk::test
