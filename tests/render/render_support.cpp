#include "render_support.h"

#include <dlfcn.h>
#include <unistd.h>
#include <vulkan/vulkan.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <random>
#include <set>
#include <sstream>

#include "image/png.h"

namespace fenyx::rtest {

namespace fs = std::filesystem;

// ---- The process-wide Renderer -------------------------------------------------------------------

namespace {

std::unique_ptr<Renderer>& rendererSlot() {
  static std::unique_ptr<Renderer> r;
  return r;
}

bool validationWanted() {
  const char* v = std::getenv("FENYX_VK_VALIDATION");
  return !(v && std::strcmp(v, "0") == 0);
}

RenderOptions options(RenderPath via, bool staticLights) {
  RenderOptions o;
  o.via = via;
  o.staticLights = staticLights;
  o.validation = validationWanted();
  // The tests write scenes into temporary folders that name the graphs and textures of the source
  // tree: allow that tree (scenes are otherwise confined to their own folder, path_policy.h).
  o.paths.allowedDirs = {sourceDir()};
  return o;
}

// Destroys the Renderer (and its Vulkan context) before static destructors and LeakSanitizer run.
class RendererEnvironment : public ::testing::Environment {
 public:
  void TearDown() override { destroyRenderer(); }
};

[[maybe_unused]] ::testing::Environment* const kEnvironment =
    ::testing::AddGlobalTestEnvironment(new RendererEnvironment);

}  // namespace

Renderer& renderer() {
  if (!rendererSlot()) rendererSlot() = std::make_unique<Renderer>();
  return *rendererSlot();
}

void destroyRenderer() {
  rendererSlot().reset();
}

bool validationRequested() {
  return validationWanted();
}

bool validationLayerInstalled() {
  uint32_t count = 0;
  if (vkEnumerateInstanceLayerProperties(&count, nullptr) != VK_SUCCESS) return false;
  std::vector<VkLayerProperties> layers(count);
  if (vkEnumerateInstanceLayerProperties(&count, layers.data()) < 0) return false;
  for (const VkLayerProperties& l : layers)
    if (std::strcmp(l.layerName, "VK_LAYER_KHRONOS_validation") == 0) return true;
  return false;
}

const std::vector<PathCase>& allPaths() {
  static const std::vector<PathCase> paths = {
      {"glsl", options(RenderPath::Glsl, true)},
      {"hlsl", options(RenderPath::Hlsl, true)},
      {"cpu", options(RenderPath::Cpu, true)},
  };
  return paths;
}

const std::vector<PathCase>& allPathsDynamic() {
  static const std::vector<PathCase> paths = {
      {"glsl", options(RenderPath::Glsl, true)},
      {"hlsl", options(RenderPath::Hlsl, true)},
      {"cpu", options(RenderPath::Cpu, true)},
      {"glsl_dynamic", options(RenderPath::Glsl, false)},
      {"hlsl_dynamic", options(RenderPath::Hlsl, false)},
  };
  return paths;
}

namespace {

// Under AddressSanitizer: keeps the Vulkan driver (and the libraries it loads) mapped until the
// process exits. The loader unloads the ICD in vkDestroyInstance, before LeakSanitizer runs, and
// then the driver's own leaks show only as "<unknown module>" frames that no suppression can name;
// pinned, they are attributed to libvulkan_lvp.so and lsan.supp can suppress exactly those. fenyx's
// own code is linked into the test binary and is never suppressed.
void pinVulkanDriver() {
#if defined(__SANITIZE_ADDRESS__)
  for (const char* lib : {"libvulkan_lvp.so", "libLLVM-15.so.1", "libVkLayer_khronos_validation.so"})
    dlopen(lib, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);  // no-op when the library is not loaded
#endif
}

}  // namespace

void RenderFixture::SetUp() {
  messagesBefore_ = renderer().validationMessages().size();
}

void RenderFixture::TearDown() {
  pinVulkanDriver();
  const std::vector<std::string> messages = renderer().validationMessages();
  for (size_t i = messagesBefore_; i < messages.size(); ++i) ADD_FAILURE() << "validation: " << messages[i];
}

RenderResult RenderFixture::renderOk(const std::string& scenePath, const PathCase& path, uint32_t width,
                                     uint32_t height) {
  RenderResult r = renderer().render(scenePath, path.options);
  EXPECT_EQ(r.status, Status::Ok) << path.name << ": " << r.diags.format() << r.deviceError;
  if (!r.image) {
    ADD_FAILURE() << path.name << ": no image";
    r.image = Image{};
    return r;
  }
  EXPECT_EQ(r.image->width, width) << path.name;
  EXPECT_EQ(r.image->height, height) << path.name;
  EXPECT_EQ(r.image->rgba.size(), size_t(width) * height * 4) << path.name;
  if (r.image->width != width || r.image->height != height ||
      r.image->rgba.size() != size_t(width) * height * 4)
    r.image = Image{};
  return r;
}

std::string sourceDir() {
  return FENYX_SOURCE_DIR;
}
std::vector<std::string> exampleScenes() {
  std::vector<std::string> scenes;
  for (const fs::path& p : testcommon::exampleFiles(sourceDir(), testcommon::Examples::Scenes))
    scenes.push_back(p.string());
  return scenes;
}
std::string failureDir() {
  return FENYX_RENDER_FAILURE_DIR;
}
std::string fenyxCli() {
  return FENYX_CLI;
}

// ---- Documents -------------------------------------------------------------------------------------

namespace {

Json arr(const V3& v) {
  return Json::array({v[0], v[1], v[2]});
}
Json arr(const V4& v) {
  return Json::array({v[0], v[1], v[2], v[3]});
}

}  // namespace

Json phongGraph(const PhongMaterial& m) {
  Json nodes = Json::object();
  nodes["ambientColor"] = {{"op", "parameter"}, {"type", "float4"}, {"default", arr(m.ambient)}};
  nodes["diffuseColor"] = {{"op", "parameter"}, {"type", "float4"}, {"default", arr(m.diffuse)}};
  nodes["specularColor"] = {{"op", "parameter"}, {"type", "float4"}, {"default", arr(m.specular)}};
  nodes["specularPower"] = {{"op", "parameter"}, {"type", "float"}, {"default", m.power}};
  nodes["surface"] = {{"op", "phong"},
                      {"inputs",
                       {{"ambientColor", "ambientColor"},
                        {"diffuseColor", "diffuseColor"},
                        {"specularColor", "specularColor"},
                        {"specularPower", "specularPower"}}}};
  return Json{{"fenyx", 1}, {"name", "test_phong"}, {"nodes", nodes}, {"output", "surface"}};
}

Json lightJson(const LightDesc& l) {
  Json j = Json::object();
  j["type"] = l.type == LightDesc::Directional ? "directional"
              : l.type == LightDesc::Point     ? "point"
                                               : "spot";
  if (l.type != LightDesc::Directional) j["position"] = arr(l.position);
  if (l.type != LightDesc::Point) j["direction"] = arr(l.direction);
  j["diffuse"] = arr(l.diffuse);
  j["specular"] = arr(l.specular);
  if (l.type != LightDesc::Directional) j["attenuation"] = arr(l.attenuation);
  if (l.type == LightDesc::Spot) {
    j["cos_inner"] = l.cosInner;
    j["cos_outer"] = l.cosOuter;
  }
  return j;
}

Json planeSceneJson(const PlaneScene& s) {
  Json j = Json::object();
  j["fenyx"] = 1;
  j["material"] = s.material;
  j["mesh"] = "plane";
  if (s.world) {
    Json m = Json::array();
    for (double x : *s.world) m.push_back(x);
    j["world"] = {{"matrix", m}};
  }
  j["camera"] = {{"eye", {0, 0, s.eyeZ}},
                 {"target", {0, 0, 0}},
                 {"up", {0, 1, 0}},
                 {"orthographic", {{"half_height", s.halfHeight}}}};
  j["ambient"] = arr(s.ambientLight);
  Json lights = Json::array();
  for (const LightDesc& l : s.lights) lights.push_back(lightJson(l));
  j["lights"] = lights;
  j["width"] = s.width;
  j["height"] = s.height;
  j["background"] = arr(s.background);
  return j;
}

// ---- Geometry and the analytic model ---------------------------------------------------------------

V3 add(const V3& a, const V3& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
V3 sub(const V3& a, const V3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
V3 scale(const V3& a, double s) {
  return {a[0] * s, a[1] * s, a[2] * s};
}
double dot3(const V3& a, const V3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
double len3(const V3& a) {
  return std::sqrt(dot3(a, a));
}
V3 norm3(const V3& a) {
  return scale(a, 1.0 / len3(a));
}
V3 reflect3(const V3& i, const V3& n) {
  return sub(i, scale(n, 2.0 * dot3(n, i)));
}
double saturate(double x) {
  return std::min(1.0, std::max(0.0, x));
}
double smoothstepRef(double lo, double hi, double x) {
  const double t = saturate((x - lo) / (hi - lo));
  return t * t * (3.0 - 2.0 * t);
}

V3 planePoint(const PlaneScene& s, uint32_t px, uint32_t py) {
  const double aspect = double(s.width) / double(s.height);
  const double x = ((px + 0.5) / s.width * 2.0 - 1.0) * s.halfHeight * aspect;
  const double y = (1.0 - (py + 0.5) / s.height * 2.0) * s.halfHeight;
  return {x, y, 0.0};
}

LightAtPoint lightAt(const LightDesc& l, const V3& worldPos) {
  const V3 dir = norm3(l.direction);
  LightAtPoint at{l.type == LightDesc::Directional ? scale(dir, -1.0) : norm3(sub(l.position, worldPos)),
                  1.0};
  if (l.type != LightDesc::Directional) {
    const double d = len3(sub(l.position, worldPos));
    at.factor = 1.0 / (l.attenuation[0] + l.attenuation[1] * d + l.attenuation[2] * d * d);
    if (l.type == LightDesc::Spot)
      at.factor *= smoothstepRef(l.cosOuter, l.cosInner, dot3(dir, scale(at.toLight, -1.0)));
  }
  return at;
}

V4 phongRef(const PhongMaterial& m, const V4& ambientLight, const std::vector<LightDesc>& lights,
            const V3& worldPos, const V3& normal, const V3& eye, bool ignoreUnlitSideRule) {
  const V3 n = norm3(normal);
  const V3 v = norm3(sub(eye, worldPos));
  V4 c{};
  for (int k = 0; k < 4; ++k) c[k] = m.ambient[k] * ambientLight[k];
  for (const LightDesc& l : lights) {
    const auto [toLight, factor] = lightAt(l, worldPos);
    const double diffuseIntensity = saturate(dot3(n, toLight));
    double specularIntensity = std::pow(saturate(dot3(reflect3(scale(toLight, -1.0), n), v)), m.power);
    if (diffuseIntensity <= 0 && !ignoreUnlitSideRule) specularIntensity = 0;
    for (int k = 0; k < 4; ++k)
      c[k] += factor * (diffuseIntensity * m.diffuse[k] * l.diffuse[k] +
                        specularIntensity * m.specular[k] * l.specular[k]);
  }
  c[3] = m.diffuse[3];
  return c;
}

// ---- Images ----------------------------------------------------------------------------------------

std::array<int, 4> px(const Image& image, uint32_t x, uint32_t y) {
  const uint8_t* p = image.pixel(x, y);
  return {p[0], p[1], p[2], p[3]};
}

std::string describe(const std::array<int, 4>& p) {
  std::ostringstream s;
  s << "(" << p[0] << ", " << p[1] << ", " << p[2] << ", " << p[3] << ")";
  return s.str();
}

std::string describe(const V4& e) {
  std::ostringstream s;
  s.precision(4);
  s << std::fixed << "(" << saturate(e[0]) * 255 << ", " << saturate(e[1]) * 255 << ", "
    << saturate(e[2]) * 255 << ", " << saturate(e[3]) * 255 << ")";
  return s.str();
}

double channelError(const std::array<int, 4>& actual, const V4& expected01) {
  double worst = 0;
  for (int k = 0; k < 4; ++k) worst = std::max(worst, std::abs(actual[k] - saturate(expected01[k]) * 255.0));
  return worst;
}

size_t distinctColors(const Image& image) {
  std::set<uint32_t> colours;
  for (size_t i = 0; i + 3 < image.rgba.size(); i += 4) {
    uint32_t c = 0;
    std::memcpy(&c, &image.rgba[i], 4);
    colours.insert(c);
  }
  return colours.size();
}

std::string writeFailureImages(const std::string& name, const Image& reference, const Image& other,
                               const std::vector<uint8_t>& excluded) {
  std::error_code ec;
  fs::create_directories(failureDir(), ec);
  const std::string base = (fs::path(failureDir()) / name).string();
  std::string error;
  writePng(base + "_reference.png", reference, error);
  writePng(base + "_actual.png", other, error);
  Image diff;
  diff.width = reference.width;
  diff.height = reference.height;
  diff.rgba.assign(reference.rgba.size(), 0);
  for (size_t i = 0; i < size_t(diff.width) * diff.height; ++i) {
    if (!excluded.empty() && excluded[i]) {
      diff.rgba[i * 4 + 2] = 255;
    } else {
      for (int k = 0; k < 3; ++k) {
        const int d = std::abs(int(reference.rgba[i * 4 + k]) - int(other.rgba[i * 4 + k])) * 16;
        diff.rgba[i * 4 + k] = uint8_t(std::min(255, d));
      }
      // An alpha difference shows as white.
      if (reference.rgba[i * 4 + 3] != other.rgba[i * 4 + 3])
        for (int k = 0; k < 3; ++k) diff.rgba[i * 4 + k] = 255;
    }
    diff.rgba[i * 4 + 3] = 255;
  }
  const std::string path = base + "_diff.png";
  if (!writePng(path, diff, error)) return path + " (not written: " + error + ")";
  return path;
}

}  // namespace fenyx::rtest
