// `fenyx render` as a library: a scene file to an image through the GLSL path, the HLSL path
// (both on Vulkan/lavapipe with the compiler's SPIR-V and layout), the OpenGL paths (OpenGL 4.1 or
// 3.3 core on llvmpipe through EGL, with the glsl410 or glsl330 sources) or the CPU reference. A scene's
// objects are drawn in one frame in the order of render/draw_order.h, each distinct material
// loaded and compiled once.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "base/path_policy.h"
#include "base/status.h"
#include "image/image.h"
#include "vulkan/renderer.h"

namespace fenyx {

enum class RenderPath { Glsl, Hlsl, Cpu, Gl410, Gl330 };

namespace gl {
class Context;
}

struct RenderOptions {
  RenderPath via = RenderPath::Glsl;
  bool staticLights = true;  // shaders specialized to the scene's lights; false: the dynamic array
  bool validation = false;   // Vulkan validation layer, when installed
  PathPolicy paths;          // folders the scene and its graphs may name files in besides their own
};

struct RenderResult {
  Status status = Status::Ok;
  DiagnosticList diags;     // input errors (and compiler bugs, as internal errors)
  std::string deviceError;  // one line, for device failures
  std::optional<Image> image;
  std::vector<uint8_t> coverage;  // CPU path: 1 where any object covers a pixel
  vk::Timings timings;
  size_t compiledMaterials = 0;  // GPU paths: materials compiled, one per distinct material of the scene
};

// Keeps one Vulkan context and one OpenGL context per version for all the scenes it renders (each
// created on its first use).
class Renderer {
 public:
  Renderer();
  ~Renderer();
  RenderResult render(const std::string& scenePath, const RenderOptions& options);
  // Why an OpenGL path (Gl410, Gl330) cannot render here (EGL's reason), or "" when it can; creates
  // that path's context if it was not yet.
  std::string glUnavailable(RenderPath via);
  // The context's validation messages so far (empty without validation).
  std::vector<std::string> validationMessages() const;
  bool validationEnabled() const;

 private:
  vk::Context* context(bool validation, std::string& error);
  gl::Context* glContext(RenderPath via, std::string& error);
  std::unique_ptr<vk::Context> context_;
  std::string contextError_;
  bool contextTried_ = false;
  struct GlSlot {
    std::unique_ptr<gl::Context> context;
    std::string error;
    bool tried = false;
  };
  GlSlot gl410_, gl330_;
};

}  // namespace fenyx
