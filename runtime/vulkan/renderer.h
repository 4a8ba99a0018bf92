// fenyx::vk: a small headless Vulkan renderer on Mesa lavapipe. It draws meshes with the SPIR-V
// and the NAME.layout.json the compiler wrote, filling every buffer from the layout alone, and
// reads the result back as an RGBA8 image, optionally after a compute post-process over it. Create
// one Context per process and reuse it; a Context
// is not thread-safe (draw from one thread at a time).
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "base/stage.h"
#include "image/image.h"
#include "layout/model.h"
#include "scene/mesh.h"

namespace fenyx::vk {

struct ContextOptions {
  bool validation = false;  // enable VK_LAYER_KHRONOS_validation when it is installed
};

// Wall-clock milliseconds. instanceMs is measured once in Context::create and repeated in every draw.
struct Timings {
  double instanceMs = 0;  // instance + device creation
  double pipelineMs = 0;  // shader modules, descriptor set layout, pipeline layout, graphics pipeline
                          // (and the post-process's compute pipeline)
  double frameMs = 0;     // record + submit + wait of the render pass
  double postMs = 0;      // record + submit + wait of the post-process dispatch; 0 without one
  double readbackMs = 0;  // copy of the colour target (or post-process target) to a buffer + wait +
                          // copy into the Image
};

// A compute post-process run on the rendered image before readback: the compute SPIR-V of a
// post-process graph and its layout (a post-process's: Layout::postProcess).
struct PostProcessRequest {
  const std::vector<uint32_t>* computeSpirv = nullptr;
  const Layout* layout = nullptr;
  std::map<std::string, std::vector<double>>
      uniforms;  // "BlockName.memberName" -> values, as DrawRequest::uniforms
};

// The SPIR-V of each stage of a draw, by stage: spirv[Stage::Vertex] = &words.
struct StageSpirv {
  const std::vector<uint32_t>*& operator[](Stage s) { return code[size_t(s)]; }
  const std::vector<uint32_t>* operator[](Stage s) const { return code[size_t(s)]; }
  std::array<const std::vector<uint32_t>*, kStageCount> code{};
};

// One object of a frame: a material's stages, layout and inputs, and the mesh it is drawn on.
struct ObjectDraw {
  // Vertex and fragment always; geometry and tessellation exactly when the layout lists them.
  StageSpirv spirv;
  // A material's layout: what the compiler decided (CompiledMaterial::layout), or a NAME.layout.json
  // read with readLayoutJson (layout/read_json.h).
  const Layout* layout = nullptr;
  std::map<std::string, std::vector<double>> uniforms;  // "BlockName.memberName" -> values
  std::map<std::string, const Image*> textures;         // layout "textures"[].name -> image
  const Mesh* mesh = nullptr;
};

// A frame: its first object (the ObjectDraw members, as a one-object frame has always had them),
// then `moreObjects`, each drawn in the order given into the same colour and depth attachments with
// its own layout's render state. The caller decides the order (render.h: opaque objects first).
struct DrawRequest : ObjectDraw {
  std::vector<ObjectDraw> moreObjects;
  uint32_t width = 256, height = 256;
  std::array<float, 4> background{0, 0, 0, 1};
  // The shader reads the rendered image ("source") and writes every pixel of a new image of the
  // same size ("target"), which is what *out receives.
  const PostProcessRequest* post = nullptr;  // null: no post-process
  // Draw into an R8G8B8A8_SRGB colour attachment: the shaded (and the clear) values are encoded
  // with the sRGB OETF before they are quantized, as a swapchain image is. Not with a post-process,
  // whose source and target are unorm storage images (render.h says what the runtime does then).
  bool srgbTarget = false;
};

class Context {
 public:
  // nullptr and a one-line *error when there is no Vulkan or no lavapipe device.
  static std::unique_ptr<Context> create(const ContextOptions& options, std::string* error);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  uint32_t maxImageDimension2D() const;
  std::string deviceName() const;
  bool validationEnabled() const;

  // Renders request into *out (resized to width x height). On failure returns false with a one-line
  // *error and leaves *out untouched; the Context stays usable unless the device was lost.
  bool draw(const DrawRequest& request, Image* out, std::string* error, Timings* timings = nullptr);

  // Every warning and error the validation layer reported since create (empty without validation).
  const std::vector<std::string>& validationMessages() const;

 private:
  struct Impl;
  explicit Context(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace fenyx::vk
