// The EGL side: a display on Mesa's surfaceless platform (EGL_MESA_platform_surfaceless: no window
// system, no window) and a core-profile context of at least the asked version, current on this
// thread without a surface (EGL_KHR_surfaceless_context) or, where that is missing, with a 1x1
// pbuffer. Everything is drawn into framebuffer objects (framebuffer.h).
#pragma once

#include <string>

#include "gl/loader.h"
#include "gl/renderer.h"

namespace fenyx::gl {

class EglContext {
 public:
  EglContext() = default;
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  bool create(Version version, std::string* error);
  // Makes it the thread's current context (each draw does: a process may hold one per version).
  bool makeCurrent(std::string* error) const;
  const std::string& name() const { return name_; }

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  EGLSurface surface_ = EGL_NO_SURFACE;
  std::string name_;
};

// "0x3003 (EGL_BAD_ALLOC)"-style text of eglGetError() for messages.
std::string eglErrorText();

}  // namespace fenyx::gl
