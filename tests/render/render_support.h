// Shared pieces of render_tests: the one Renderer of the test process (validation on when the layer
// is installed), a fixture that fails a test on any validation message it caused, temporary scene
// directories, an analytic Phong evaluator written from the seed's formulas, and image helpers.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "image/image.h"
#include "render/render.h"
#include "test_common.h"

namespace fenyx::rtest {

using Json = nlohmann::ordered_json;
using V3 = std::array<double, 3>;
using V4 = std::array<double, 4>;

// ---- The process-wide Renderer -------------------------------------------------------------------

// Created on first use; destroyed by a global test environment before static destructors run (and
// before LeakSanitizer looks).
Renderer& renderer();
void destroyRenderer();

// Whether VK_LAYER_KHRONOS_validation is installed (asked of the Vulkan loader directly).
bool validationLayerInstalled();
// False when FENYX_VK_VALIDATION=0 is set (then the tests render without the layer).
bool validationRequested();

// The paths a test renders with: GLSL, HLSL and the CPU reference, all with static lights.
struct PathCase {
  const char* name;
  RenderOptions options;
};
const std::vector<PathCase>& allPaths();         // glsl, hlsl, cpu (static lights)
const std::vector<PathCase>& allPathsDynamic();  // the above plus glsl and hlsl with dynamic lights

// Every render test derives from this. TearDown fails the test on every validation message its
// renders caused (validation is on for every Vulkan render of this binary when the layer exists).
class RenderFixture : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
  // Renders and checks status Ok and an image of the scene's size; failures are ADD_FAILUREs and the
  // result is returned anyway (an empty image when there is none).
  RenderResult renderOk(const std::string& scenePath, const PathCase& path, uint32_t width, uint32_t height);

 private:
  size_t messagesBefore_ = 0;
};

// ---- Temporary files -------------------------------------------------------------------------------

// tests/common's temporary directory, with the file helpers these tests use.
class TempDir : public testcommon::TempDir {
 public:
  std::string file(const std::string& name) const { return (path() / name).string(); }
  // Writes text (or a JSON document) to name and returns the full path.
  std::string write(const std::string& name, const std::string& text) const {
    testcommon::writeFile(path() / name, text);
    return file(name);
  }
  std::string write(const std::string& name, const char* text) const {
    return write(name, std::string(text));
  }
  std::string write(const std::string& name, const Json& doc) const { return write(name, doc.dump(2)); }
};

std::string sourceDir();  // the repository root
// graphs/*.scene.json, sorted (testcommon::exampleFiles), as the suites' parameters; a scene's
// name for a test or a file is testcommon::exampleName.
std::vector<std::string> exampleScenes();
std::string failureDir();  // where parity failures leave their images
std::string fenyxCli();    // the built `fenyx` executable

// ---- Documents -------------------------------------------------------------------------------------

// A phong material whose four inputs are parameters ambientColor, diffuseColor, specularColor,
// specularPower (the seed material, graphs/seed_phong.json, with the given defaults).
struct PhongMaterial {
  V4 ambient{0, 0, 0, 1};
  V4 diffuse{1, 1, 1, 1};
  V4 specular{0, 0, 0, 1};
  double power = 1;
};
Json phongGraph(const PhongMaterial& m);

struct LightDesc {
  enum Type { Directional, Point, Spot } type = Directional;
  V3 position{0, 0, 0};
  V3 direction{0, 0, -1};  // as written; the renderer normalizes it (so does the analytic model)
  V4 diffuse{1, 1, 1, 1};
  V4 specular{1, 1, 1, 1};
  V3 attenuation{1, 0, 0};
  double cosInner = 1, cosOuter = 0;
};
Json lightJson(const LightDesc& l);

// A scene of the plane under an orthographic camera looking straight down -z from (0, 0, eyeZ), up
// +y, half height h, width x height pixels. `world` (optional) is a row-major 4x4 matrix.
struct PlaneScene {
  std::string material = "material.json";
  double eyeZ = 5;
  double halfHeight = 1;
  uint32_t width = 64, height = 64;
  V4 ambientLight{0, 0, 0, 1};
  std::vector<LightDesc> lights;
  std::optional<std::array<double, 16>> world;
  V4 background{0, 0, 0, 1};
};
Json planeSceneJson(const PlaneScene& s);

// ---- Geometry and the analytic model (formats-v1 section 1 / seed-digest sections 4 and 6) -------

V3 add(const V3& a, const V3& b);
V3 sub(const V3& a, const V3& b);
V3 scale(const V3& a, double s);
double dot3(const V3& a, const V3& b);
double len3(const V3& a);
V3 norm3(const V3& a);
V3 reflect3(const V3& i, const V3& n);  // i - 2 dot(n, i) n
double saturate(double x);
double smoothstepRef(double lo, double hi, double x);  // cubic Hermite 3t^2 - 2t^3

// The world-space point that the centre of pixel (px, py) sees on the plane z = 0 with no world
// transform, for PlaneScene's camera: x = ((px + 0.5) / W * 2 - 1) * h * aspect, y = (1 - (py + 0.5) / H * 2)
// * h.
V3 planePoint(const PlaneScene& s, uint32_t px, uint32_t py);

// What a light gives a surface point: the unit vector towards it and light_factor (the spot cone times
// the distance attenuation; 1 for a directional light), as formats-v1 section 1 defines them.
struct LightAtPoint {
  V3 toLight;
  double factor;
};
LightAtPoint lightAt(const LightDesc& l, const V3& worldPos);

// The seed's Phong model, evaluated in double precision for one surface point: ambientColor *
// ambientLight plus, per light, light_factor * (diffuseIntensity * kd * Ld + specularIntensity * ks * Ls)
// with the diffuseIntensity <= 0 rule; alpha = kd.a. `ignoreUnlitSideRule` drops that rule (for
// showing that a test would catch its absence).
V4 phongRef(const PhongMaterial& m, const V4& ambientLight, const std::vector<LightDesc>& lights,
            const V3& worldPos, const V3& normal, const V3& eye, bool ignoreUnlitSideRule = false);

// ---- Images ----------------------------------------------------------------------------------------

std::array<int, 4> px(const Image& image, uint32_t x, uint32_t y);
// "(r, g, b, a)" of a pixel, and of an expectation in 0..255 units.
std::string describe(const std::array<int, 4>& p);
std::string describe(const V4& expected01);
// Max over channels of |pixel - expected * 255| (expected clamped to [0, 1] as the renderer clamps).
double channelError(const std::array<int, 4>& actual, const V4& expected01);
size_t distinctColors(const Image& image);

// Writes a diff image (per channel |a - b| * 16, alpha 255; excluded pixels blue) next to copies of
// both images under failureDir(); returns the diff image's path.
std::string writeFailureImages(const std::string& name, const Image& reference, const Image& other,
                               const std::vector<uint8_t>& excluded);

}  // namespace fenyx::rtest
