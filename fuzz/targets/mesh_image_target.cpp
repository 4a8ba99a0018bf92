// OBJ meshes and PNG textures through their file loaders; a loaded mesh is rasterized.
#include <sys/mman.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <string>

#include "fuzz_targets.h"
#include "image/png.h"
#include "inputs/material_inputs.h"
#include "reference/cpu_renderer.h"
#include "scene/camera.h"
#include "scene/meshes.h"
#include "scene/scene.h"
#include "target_support.h"

namespace fenyx::fuzz {

namespace {

// The loaders read paths; the input goes to an in-memory file (memfd), rewritten per input.
class InputFile {
 public:
  InputFile() {
    fd_ = ::memfd_create("fenyx-fuzz-input", 0);
    if (fd_ < 0) {
      std::perror("memfd_create");
      std::abort();
    }
    path_ = "/proc/self/fd/" + std::to_string(fd_);
  }
  const std::string& write(const uint8_t* data, size_t size) {
    if (::ftruncate(fd_, 0) != 0 || ::lseek(fd_, 0, SEEK_SET) != 0) std::abort();
    size_t done = 0;
    while (done < size) {
      const ssize_t n = ::write(fd_, data + done, size - done);
      if (n <= 0) std::abort();
      done += size_t(n);
    }
    return path_;
  }

 private:
  int fd_ = -1;
  std::string path_;
};

// A loader's error is one printable line: it goes into a diagnostic and onto a terminal.
bool isLowerPhrase(const std::string& error) {
  if (error.empty()) return false;
  for (char c : error)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return false;
  return true;
}

std::string rasterize(const Mesh& mesh) {
  Scene scene;
  SceneObject& object = scene.objects.emplace_back();
  object.mesh = std::make_shared<const Mesh>(mesh);
  scene.width = scene.height = 32;
  scene.camera.eye = {0.5, 1.0, 4.0};
  scene.camera.perspective = true;
  scene.lights.push_back(Light{});
  scene.view = lookAt(scene.camera.eye, scene.camera.target, scene.camera.up);
  scene.projection = projectionMatrix(scene.camera, 1.0);
  scene.viewProjection = scene.projection * scene.view;
  const Material& material = fixedMaterial();
  DiagnosticList diags;
  std::optional<MaterialInputs> inputs = resolveMaterialInputs(material, scene, object, 16, diags);
  if (!inputs) return "the fixed material has no inputs:\n" + diags.format();
  Image image = reference::renderCpu(scene, material, *inputs);
  if (image.rgba.size() != 32 * 32 * 4) return "the CPU render has the wrong size";
  return {};
}

}  // namespace

std::string runMeshImage(const uint8_t* data, size_t size) {
  static InputFile file;
  const std::string& path = file.write(data, size);
  static const unsigned char kPng[4] = {0x89, 'P', 'N', 'G'};
  if (size >= 4 && std::memcmp(data, kPng, 4) == 0) {
    Image image;
    std::string error;
    // A smaller dimension limit than the default keeps the fuzzer's memory small; the limit check
    // itself is the same code.
    constexpr uint32_t kMaxDimension = 2048;
    if (!readPng(path, image, error, kMaxDimension))
      return isLowerPhrase(error) ? "" : "bad png error: " + error;
    if (image.width == 0 || image.height == 0 || image.width > kMaxDimension || image.height > kMaxDimension)
      return "an accepted png is outside the limits";
    if (image.rgba.size() != size_t(image.width) * image.height * 4)
      return "an accepted png has the wrong size";
    return {};
  }
  Mesh mesh;
  std::string error;
  if (!loadObj(path, mesh, error)) return isLowerPhrase(error) ? "" : "bad obj error: " + error;
  if (mesh.vertices.empty() || mesh.indices.size() % 3 != 0) return "an accepted mesh has no triangles";
  for (uint32_t i : mesh.indices)
    if (i >= mesh.vertices.size()) return "an accepted mesh has an index out of range";
  return rasterize(mesh);
}

}  // namespace fenyx::fuzz
