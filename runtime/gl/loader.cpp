#include "gl/loader.h"

#include <dlfcn.h>

namespace fenyx::gl {

#define FENYX_GL_DEFINE(name, type) type name = nullptr;
FENYX_EGL_FUNCTIONS(FENYX_GL_DEFINE)
FENYX_GL_FUNCTIONS(FENYX_GL_DEFINE)
#undef FENYX_GL_DEFINE

namespace {

std::string openEgl() {
  const char* library = "libEGL.so.1";
  // Never closed: the driver it loads keeps its state until exit, and the pointers must stay valid.
  void* handle = dlopen(library, RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    return std::string("EGL (") + library + ") could not be opened (" + (why ? why : "unknown reason") +
           "): install libegl1, libegl-mesa0 and libgl1-mesa-dri to render through OpenGL";
  }
  std::string missing;
#define FENYX_EGL_RESOLVE(name, type)                  \
  name = reinterpret_cast<type>(dlsym(handle, #name)); \
  if (!name && missing.empty()) missing = #name;
  FENYX_EGL_FUNCTIONS(FENYX_EGL_RESOLVE)
#undef FENYX_EGL_RESOLVE
  if (!missing.empty())
    return std::string(library) + " does not export " + missing + " (fenyx needs EGL 1.5)";
  return {};
}

std::string resolveGl() {
  std::string missing;
#define FENYX_GL_RESOLVE(name, type)                       \
  name = reinterpret_cast<type>(eglGetProcAddress(#name)); \
  if (!name && missing.empty()) missing = #name;
  FENYX_GL_FUNCTIONS(FENYX_GL_RESOLVE)
#undef FENYX_GL_RESOLVE
  if (!missing.empty()) return "the OpenGL driver has no " + missing;
  return {};
}

}  // namespace

bool loadEgl(std::string* error) {
  static const std::string failure = openEgl();  // once per process, thread-safe
  if (failure.empty()) return true;
  *error = failure;
  return false;
}

bool loadGlFunctions(std::string* error) {
  static const std::string failure = resolveGl();  // the pointers are the same for every context
  if (failure.empty()) return true;
  *error = failure;
  return false;
}

}  // namespace fenyx::gl
