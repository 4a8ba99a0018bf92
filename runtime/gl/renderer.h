// fenyx::gl: a second headless renderer, on OpenGL through EGL with no window (Mesa's llvmpipe on
// the surfaceless platform). It draws the same frames as fenyx::vk (vulkan/renderer.h) with the
// compiler's OpenGL dialects of GLSL (glsl410, glsl330) and the layout's gl_binding and gl_unit
// (docs/formats.md, "OpenGL and OpenGL ES"), and reads the result back as an RGBA8 image, rows top
// to bottom. One Context per dialect per process; not thread-safe (draw from one thread).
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

namespace fenyx::gl {

// The core profile a Context asks for; the sources must be of the matching dialect.
enum class Version { Gl410, Gl330 };

struct Timings {
  double contextMs = 0;   // EGL display and context creation, measured once in Context::create
  double programMs = 0;   // compile and link of every program of the frame
  double frameMs = 0;     // uploads, clear and draws, to glFinish
  double readbackMs = 0;  // glReadPixels and the row flip
};

// One object of a frame, as vk::ObjectDraw, with GLSL sources instead of SPIR-V.
struct ObjectDraw {
  // Vertex and fragment always; geometry and tessellation exactly when the layout lists them.
  std::array<const std::string*, kStageCount> sources{};
  const Layout* layout = nullptr;                       // with the gl_ fields: compiled with an OpenGL target
  std::map<std::string, std::vector<double>> uniforms;  // "BlockName.memberName" -> values, in
                                                        // OpenGL's clip space (see render.cpp)
  std::map<std::string, const Image*> textures;         // layout "textures"[].name -> image
  const Mesh* mesh = nullptr;
};

// A frame: its first object, then `moreObjects`, drawn in the order given (the caller's: opaque
// first) into one colour and depth target, each with its layout's render state.
struct DrawRequest : ObjectDraw {
  std::vector<ObjectDraw> moreObjects;
  uint32_t width = 256, height = 256;
  std::array<float, 4> background{0, 0, 0, 1};
  // An SRGB8_ALPHA8 target with GL_FRAMEBUFFER_SRGB: shaded and clear values are encoded with the
  // sRGB OETF before they are quantized, as Vulkan's R8G8B8A8_SRGB attachment does.
  bool srgbTarget = false;
};

class Context {
 public:
  // nullptr and a one-line *error when EGL, the surfaceless platform or a core context of at
  // least `version` is missing.
  static std::unique_ptr<Context> create(Version version, std::string* error);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  Version version() const;
  std::string rendererName()
      const;  // GL_RENDERER and GL_VERSION, e.g. "llvmpipe (...), 4.5 (Core Profile) Mesa"
  uint32_t maxTextureSize() const;  // also the largest render target side

  // Renders request into *out (resized to width x height). On failure returns false with a one-line
  // *error and leaves *out untouched.
  bool draw(const DrawRequest& request, Image* out, std::string* error, Timings* timings = nullptr);

 private:
  struct Impl;
  explicit Context(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace fenyx::gl
