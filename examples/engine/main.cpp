// An engine's view of fenyx: three materials compiled at build time (fenyx_add_materials ... EMBED in
// CMakeLists.txt), their SPIR-V, entry points and layout linked into this program, their uniform
// blocks filled through the generated structs with plain assignments, and drawn with fenyx::runtime's
// Vulkan renderer (Mesa lavapipe). One of them, badge, has static parameters: two of its four
// variants are picked at run time by key. The pixels are checked; the exit code says whether they match.
//
//   engine_example [OUT_DIR]   writes lit.png, decal.png and badge.png into OUT_DIR when given
#include <fenyx/compiler.h>  // fenyx::compiler: compile graphs at run time (here: a cross-check)

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "badge.h"      // generated from materials/badge.json: every variant
#include "decal.h"      // generated from materials/decal.json
#include "image/png.h"  // fenyx::runtime
#include "layout/read_json.h"
#include "lit.h"  // generated from materials/lit.json
#include "scene/camera.h"
#include "scene/meshes.h"
#include "vulkan/renderer.h"

namespace lit = fenyx::materials::lit;
namespace decal = fenyx::materials::decal;
namespace badge = fenyx::materials::badge;

namespace {

int failures = 0;

void check(bool ok, const std::string& what) {
  std::printf("%s: %s\n", ok ? "ok" : "FAIL", what.c_str());
  if (!ok) ++failures;
}

std::array<float, 16> toFloats(const fenyx::math::Mat4& m) {
  std::array<float, 16> out{};
  for (int i = 0; i < 16; ++i) out[size_t(i)] = float(m.m[size_t(i)]);  // both row-major
  return out;
}

// What every material's FenyxFrame gets: the same struct layout in every generated header.
template <class Frame>
Frame makeFrame(double halfHeight, std::array<float, 4> ambient) {
  using namespace fenyx;
  const math::Mat4 world = math::Mat4::identity();
  const math::Mat4 view = lookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0});
  const math::Mat4 projection = orthographicProjection(halfHeight, 1.0, 0.1, 100.0);
  Frame frame;
  frame.world = toFloats(world);
  frame.worldViewProjection = toFloats(projection * view * world);
  frame.normalMatrix = toFloats(math::normalMatrix(world));
  frame.eyePosition = {0.0f, 0.0f, 5.0f};
  frame.ambientLight = ambient;
  return frame;
}

// fenyx::vk takes uniform values by name; embed::uniformValues reads them back out of the struct's
// bytes at the layout's offsets, which is what a GPU would see if the struct were memcpy'd into a
// mapped buffer (the static_asserts in lit.h guarantee the offsets).
template <class... Blocks>
std::map<std::string, std::vector<double>> uniforms(const Blocks&... blocks) {
  std::map<std::string, std::vector<double>> all;
  (all.merge(fenyx::embed::uniformValues(blocks)), ...);
  return all;
}

bool near(const uint8_t* px, int r, int g, int b, int tolerance) {
  return std::abs(px[0] - r) <= tolerance && std::abs(px[1] - g) <= tolerance &&
         std::abs(px[2] - b) <= tolerance;
}

std::string rgb(const uint8_t* px) {
  return "(" + std::to_string(px[0]) + ", " + std::to_string(px[1]) + ", " + std::to_string(px[2]) + ")";
}

// The centres of a 64x64 image's quadrants (top left, top right, bottom left, bottom right), each
// within 10 of its colour: the 2x2 texture's texels, filtered, times what the material applies.
void checkQuadrants(const fenyx::Image& image, const std::string& what, const int (&rgbs)[4][3]) {
  const uint32_t centres[4][2] = {{16, 16}, {48, 16}, {16, 48}, {48, 48}};
  for (size_t q = 0; q < 4; ++q) {
    const uint8_t* px = image.pixel(centres[q][0], centres[q][1]);
    const int* c = rgbs[q];
    check(near(px, c[0], c[1], c[2], 10), what + ": pixel (" + std::to_string(centres[q][0]) + ", " +
                                              std::to_string(centres[q][1]) + ") " + rgb(px) + " is ~(" +
                                              std::to_string(c[0]) + ", " + std::to_string(c[1]) + ", " +
                                              std::to_string(c[2]) + ")");
  }
}

bool draw(fenyx::vk::Context& context, const fenyx::embed::Material& m, fenyx::vk::DrawRequest request,
          const fenyx::Mesh& mesh, fenyx::Image& image) {
  const std::vector<uint32_t> vertex(m.glslVertex.words, m.glslVertex.words + m.glslVertex.wordCount);
  const std::vector<uint32_t> fragment(m.glslFragment.words, m.glslFragment.words + m.glslFragment.wordCount);
  // The embedded layout.json, read as a file from disk would be: by the one reader.
  const fenyx::LayoutReadResult layout = fenyx::readLayoutJson(m.layoutJson);
  if (!layout.layout) {
    check(false, std::string("layout of ") + m.name + ": " + layout.error);
    return false;
  }
  request.spirv[fenyx::Stage::Vertex] = &vertex;
  request.spirv[fenyx::Stage::Fragment] = &fragment;
  request.layout = &*layout.layout;
  request.mesh = &mesh;
  std::string error;
  if (!context.draw(request, &image, &error)) {
    check(false, std::string("draw ") + m.name + ": " + error);
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string outDir = argc > 1 ? argv[1] : "";
  std::printf("fenyx %s (glslang %s)\n", fenyx::api::version(), fenyx::api::glslangVersion().c_str());

  // The library compiles the same graph at run time to the same SPIR-V the build embedded.
  fenyx::api::CompileResult runtime = fenyx::api::compileFile(EXAMPLE_MATERIALS_DIR "/lit.json");
  check(runtime.ok(), "fenyx::api::compileFile(lit.json) " + runtime.formattedDiagnostics());
  if (runtime.ok()) {
    const auto& words = runtime.material->glsl.fragment.spirv;
    check(words.size() == std::size(lit::glslFragmentSpirv) &&
              std::memcmp(words.data(), lit::glslFragmentSpirv, sizeof lit::glslFragmentSpirv) == 0,
          "run-time SPIR-V equals the build-time SPIR-V");
    check(runtime.material->layout.block("FenyxMaterial")->member("specularPower")->offset ==
              offsetof(lit::FenyxMaterial, specularPower),
          "run-time layout offset equals the generated struct's");
  }
  // Errors are values, never exceptions.
  fenyx::api::CompileResult bad =
      fenyx::api::compileString(R"({"fenyx": 1, "nodes": {}, "output": "nowhere"})");
  check(bad.status == fenyx::api::Status::InputError && !bad.diagnostics.empty(),
        "a broken graph gives diagnostics: " + (bad.diagnostics.empty() ? "" : bad.diagnostics[0].message));

  std::string error;
  std::unique_ptr<fenyx::vk::Context> context = fenyx::vk::Context::create({}, &error);
  if (!context) {
    std::printf("FAIL: no Vulkan device: %s\n", error.c_str());
    return 1;
  }
  std::printf("device: %s\n", context->deviceName().c_str());
  const fenyx::Mesh plane = fenyx::makePlane();

  // --- lit: every block filled by assignment.
  {
    lit::FenyxFrame frame =
        makeFrame<lit::FenyxFrame>(2.0, {0.2f, 0.2f, 0.2f, 1.0f});  // plane covers the middle
    lit::FenyxLights lights;
    lights.lightCount = 1;
    lights.lightDirection[0] = {0.0f, 0.0f, -1.0f, 0.0f};  // a directional light shining down -z
    lights.lightDiffuse[0] = {1.0f, 1.0f, 1.0f, 1.0f};
    lights.lightSpecular[0] = {1.0f, 1.0f, 1.0f, 1.0f};
    lights.lightAttenuation[0] = {1.0f, 0.0f, 0.0f, 0.0f};
    lights.lightParams[0] = {0.0f, 0.0f, 0.0f, 0.0f};  // type 0: directional
    lit::FenyxMaterial material;
    material.ambientColor = {0.0f, 0.0f, 0.5f, 1.0f};
    material.diffuseColor = {0.6f, 0.3f, 0.1f, 1.0f};
    material.specularColor = {0.2f, 0.2f, 0.2f, 1.0f};
    material.specularPower = 32.0f;

    fenyx::vk::DrawRequest request;
    request.uniforms = uniforms(frame, lights, material);
    request.width = request.height = 64;
    request.background = {0.1f, 0.2f, 0.3f, 1.0f};
    fenyx::Image image;
    if (draw(*context, lit::material, request, plane, image)) {
      // n = l = v = +z at the centre: diffuse 1, specular ~1; ambient 0.5 * 0.2 in blue.
      const uint8_t* centre = image.pixel(32, 32);
      check(near(centre, 204, 128, 102, 3), "lit: centre pixel " + rgb(centre) + " is ~(204, 128, 102)");
      const uint8_t* corner = image.pixel(2, 2);
      check(near(corner, 26, 51, 77, 1), "lit: corner pixel " + rgb(corner) + " is the background");
      if (!outDir.empty()) fenyx::writePng(outDir + "/lit.png", image, error);
    }
  }

  // --- decal: no lights block; a texture bound by the name the generated code gives.
  {
    decal::FenyxFrame frame = makeFrame<decal::FenyxFrame>(1.0, {0, 0, 0, 1});  // plane fills the image
    decal::FenyxMaterial material;
    material.tint = {1.0f, 1.0f, 0.5f, 1.0f};
    fenyx::Image texture;
    check(fenyx::readPng(decal::textures::albedo.defaultPath, texture, error),
          std::string("decal: read ") + decal::textures::albedo.defaultPath + " " + error);
    fenyx::vk::DrawRequest request;
    request.uniforms = uniforms(frame, material);
    request.textures[decal::textures::albedo.name] = &texture;
    request.width = request.height = 64;
    fenyx::Image image;
    if (texture.width == 2 && draw(*context, decal::material, request, plane, image)) {
      // The 2x2 texture's quadrants (red, green / blue, white), times the tint (blue halved).
      checkQuadrants(image, "decal", {{255, 0, 0}, {0, 255, 0}, {0, 0, 128}, {255, 255, 128}});
      if (!outDir.empty()) fenyx::writePng(outDir + "/decal.png", image, error);
    }
  }

  // --- badge: a variant picked by its key, the material its table gives drawn as any other.
  {
    check(badge::variantCount == 4, "badge: 4 variants (textured x tone)");
    // Untextured and warm: the tint times the warm filter (1, 0.75, 0.5).
    const fenyx::embed::Material* warm = badge::findVariant("textured=false,tone=warm");
    check(warm == &badge::textured_false_tone_warm::material,
          "badge: findVariant(\"textured=false,tone=warm\")");
    check(warm && warm->textureCount == 0, "badge: the untextured variant binds no texture");
    badge::textured_false_tone_warm::FenyxMaterial flat;
    flat.tint = {0.4f, 0.8f, 1.0f, 1.0f};
    fenyx::vk::DrawRequest request;
    request.uniforms =
        uniforms(makeFrame<badge::textured_false_tone_warm::FenyxFrame>(1.0, {0, 0, 0, 1}), flat);
    request.width = request.height = 64;
    fenyx::Image image;
    if (warm && draw(*context, *warm, request, plane, image)) {
      const uint8_t* px = image.pixel(32, 32);
      check(near(px, 102, 153, 128, 1), "badge warm: pixel " + rgb(px) + " is ~(102, 153, 128)");
    }
    // Textured and cool (the default variant): the quadrants times the cool filter (0.5, 0.75, 1).
    const fenyx::embed::Material* cool = badge::findVariant(badge::defaultVariantKey);
    check(cool == &badge::textured_true_tone_cool::material, "badge: the default variant is textured, cool");
    check(badge::findVariant("tone=cool,textured=true") == nullptr,
          "badge: a key lists the parameters in order");
    badge::textured_true_tone_cool::FenyxMaterial tinted;
    tinted.tint = {1.0f, 1.0f, 1.0f, 1.0f};
    fenyx::Image texture;
    check(fenyx::readPng(badge::textured_true_tone_cool::textures::albedo.defaultPath, texture, error),
          "badge: read the albedo texture " + error);
    request.uniforms =
        uniforms(makeFrame<badge::textured_true_tone_cool::FenyxFrame>(1.0, {0, 0, 0, 1}), tinted);
    request.textures[badge::textured_true_tone_cool::textures::albedo.name] = &texture;
    if (cool && texture.width == 2 && draw(*context, *cool, request, plane, image)) {
      checkQuadrants(image, "badge cool", {{128, 0, 0}, {0, 191, 0}, {0, 0, 255}, {128, 191, 255}});
      if (!outDir.empty()) fenyx::writePng(outDir + "/badge.png", image, error);
    }
  }

  std::printf("%s: %d failed\n", failures ? "FAILED" : "PASSED", failures);
  return failures ? 1 : 0;
}
