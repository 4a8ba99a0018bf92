#include "gl/context.h"

#include <cstdio>
#include <cstring>

namespace fenyx::gl {

namespace {

bool hasExtension(const char* list, const char* name) {
  if (!list) return false;
  const size_t n = std::strlen(name);
  for (const char* p = std::strstr(list, name); p; p = std::strstr(p + 1, name))
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

const char* versionText(Version v) {
  return v == Version::Gl410 ? "4.1" : "3.3";
}

// The display is one per process (EGL reference-counts nothing: eglTerminate would end it for every
// context), so it is initialized once and never terminated.
EGLDisplay surfacelessDisplay(std::string* error) {
  static EGLDisplay display = EGL_NO_DISPLAY;
  static std::string failure;
  static bool tried = false;
  if (!tried) {
    tried = true;
    if (!hasExtension(eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS), "EGL_MESA_platform_surfaceless")) {
      failure = "EGL has no surfaceless platform (EGL_MESA_platform_surfaceless): install libegl-mesa0";
    } else {
      EGLDisplay d = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
      EGLint major = 0, minor = 0;
      if (d == EGL_NO_DISPLAY || !eglInitialize(d, &major, &minor))
        failure = "EGL could not initialize the surfaceless display: " + eglErrorText();
      else
        display = d;
    }
  }
  if (display == EGL_NO_DISPLAY) *error = failure;
  return display;
}

}  // namespace

std::string eglErrorText() {
  char text[32];
  std::snprintf(text, sizeof text, "EGL error 0x%04x", unsigned(eglGetError()));
  return text;
}

EglContext::~EglContext() {
  if (display_ == EGL_NO_DISPLAY) return;
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (surface_ != EGL_NO_SURFACE) eglDestroySurface(display_, surface_);
  if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
}

bool EglContext::create(Version version, std::string* error) {
  if (!loadEgl(error)) return false;
  EGLDisplay display = surfacelessDisplay(error);
  if (display == EGL_NO_DISPLAY) return false;
  if (!eglBindAPI(EGL_OPENGL_API)) {
    *error = "EGL has no desktop OpenGL API: " + eglErrorText();
    return false;
  }
  const EGLint configAttributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                     EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  if (!eglChooseConfig(display, configAttributes, &config, 1, &configs) || configs == 0) {
    *error = "EGL has no OpenGL config on the surfaceless display: " + eglErrorText();
    return false;
  }
  const EGLint major = version == Version::Gl410 ? 4 : 3, minor = version == Version::Gl410 ? 1 : 3;
  const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                      major,
                                      EGL_CONTEXT_MINOR_VERSION,
                                      minor,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                      EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttributes);
  if (context == EGL_NO_CONTEXT) {
    *error = std::string("EGL could not create an OpenGL ") + versionText(version) +
             " core profile context: " + eglErrorText();
    return false;
  }
  display_ = display;
  context_ = context;
  if (!hasExtension(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context")) {
    const EGLint pbuffer[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
    surface_ = eglCreatePbufferSurface(display, config, pbuffer);
    if (surface_ == EGL_NO_SURFACE) {
      *error = "EGL could not create a pbuffer: " + eglErrorText();
      return false;
    }
  }
  if (!makeCurrent(error) || !loadGlFunctions(error)) return false;
  GLint gotMajor = 0, gotMinor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &gotMajor);
  glGetIntegerv(GL_MINOR_VERSION, &gotMinor);
  if (gotMajor * 10 + gotMinor < major * 10 + minor) {
    *error = std::string("EGL gave OpenGL ") + std::to_string(gotMajor) + "." + std::to_string(gotMinor) +
             " for a " + versionText(version) + " context";
    return false;
  }
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const char* versionString = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  name_ = std::string(renderer ? renderer : "?") + ", OpenGL " + (versionString ? versionString : "?");
  return true;
}

bool EglContext::makeCurrent(std::string* error) const {
  if (eglMakeCurrent(display_, surface_, surface_, context_)) return true;
  *error = "EGL could not make the OpenGL context current: " + eglErrorText();
  return false;
}

}  // namespace fenyx::gl
