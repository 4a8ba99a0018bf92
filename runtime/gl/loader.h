// The EGL and OpenGL functions the GL renderer calls, as pointers resolved at run time: libEGL.so.1
// is opened the first time a context is created, and every GL function is asked of
// eglGetProcAddress (EGL_KHR_client_get_all_proc_addresses: core functions too). So nothing that
// links fenyx_gl, the CLI included, needs EGL or OpenGL installed to start; only `--via gl410|gl330`
// does, as the Vulkan paths need libvulkan.so.1 (vulkan/loader.h).
//
// The pointers live in fenyx::gl, so the renderer's unqualified glX(...) calls name them
// (glcorearb.h is included without GL_GLEXT_PROTOTYPES: it declares no functions of its own).
#pragma once

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/glcorearb.h>

#include <string>

// libEGL's own entry points (EGL 1.5), resolved with dlsym.
#define FENYX_EGL_FUNCTIONS(X)                               \
  X(eglGetProcAddress, PFNEGLGETPROCADDRESSPROC)             \
  X(eglGetError, PFNEGLGETERRORPROC)                         \
  X(eglQueryString, PFNEGLQUERYSTRINGPROC)                   \
  X(eglGetPlatformDisplay, PFNEGLGETPLATFORMDISPLAYPROC)     \
  X(eglInitialize, PFNEGLINITIALIZEPROC)                     \
  X(eglTerminate, PFNEGLTERMINATEPROC)                       \
  X(eglBindAPI, PFNEGLBINDAPIPROC)                           \
  X(eglChooseConfig, PFNEGLCHOOSECONFIGPROC)                 \
  X(eglCreateContext, PFNEGLCREATECONTEXTPROC)               \
  X(eglDestroyContext, PFNEGLDESTROYCONTEXTPROC)             \
  X(eglCreatePbufferSurface, PFNEGLCREATEPBUFFERSURFACEPROC) \
  X(eglDestroySurface, PFNEGLDESTROYSURFACEPROC)             \
  X(eglMakeCurrent, PFNEGLMAKECURRENTPROC)

// Every OpenGL function fenyx calls (OpenGL 3.3 core, and glPatchParameteri of 4.0, which is
// asked for only when a material is tessellated).
#define FENYX_GL_FUNCTIONS(X)                                    \
  X(glGetString, PFNGLGETSTRINGPROC)                             \
  X(glGetIntegerv, PFNGLGETINTEGERVPROC)                         \
  X(glGetError, PFNGLGETERRORPROC)                               \
  X(glCreateShader, PFNGLCREATESHADERPROC)                       \
  X(glShaderSource, PFNGLSHADERSOURCEPROC)                       \
  X(glCompileShader, PFNGLCOMPILESHADERPROC)                     \
  X(glGetShaderiv, PFNGLGETSHADERIVPROC)                         \
  X(glGetShaderInfoLog, PFNGLGETSHADERINFOLOGPROC)               \
  X(glDeleteShader, PFNGLDELETESHADERPROC)                       \
  X(glCreateProgram, PFNGLCREATEPROGRAMPROC)                     \
  X(glAttachShader, PFNGLATTACHSHADERPROC)                       \
  X(glLinkProgram, PFNGLLINKPROGRAMPROC)                         \
  X(glGetProgramiv, PFNGLGETPROGRAMIVPROC)                       \
  X(glGetProgramInfoLog, PFNGLGETPROGRAMINFOLOGPROC)             \
  X(glDeleteProgram, PFNGLDELETEPROGRAMPROC)                     \
  X(glUseProgram, PFNGLUSEPROGRAMPROC)                           \
  X(glGetUniformBlockIndex, PFNGLGETUNIFORMBLOCKINDEXPROC)       \
  X(glUniformBlockBinding, PFNGLUNIFORMBLOCKBINDINGPROC)         \
  X(glGetActiveUniformBlockiv, PFNGLGETACTIVEUNIFORMBLOCKIVPROC) \
  X(glGetUniformLocation, PFNGLGETUNIFORMLOCATIONPROC)           \
  X(glUniform1i, PFNGLUNIFORM1IPROC)                             \
  X(glGenBuffers, PFNGLGENBUFFERSPROC)                           \
  X(glDeleteBuffers, PFNGLDELETEBUFFERSPROC)                     \
  X(glBindBuffer, PFNGLBINDBUFFERPROC)                           \
  X(glBufferData, PFNGLBUFFERDATAPROC)                           \
  X(glBindBufferBase, PFNGLBINDBUFFERBASEPROC)                   \
  X(glGenVertexArrays, PFNGLGENVERTEXARRAYSPROC)                 \
  X(glDeleteVertexArrays, PFNGLDELETEVERTEXARRAYSPROC)           \
  X(glBindVertexArray, PFNGLBINDVERTEXARRAYPROC)                 \
  X(glEnableVertexAttribArray, PFNGLENABLEVERTEXATTRIBARRAYPROC) \
  X(glVertexAttribPointer, PFNGLVERTEXATTRIBPOINTERPROC)         \
  X(glGenTextures, PFNGLGENTEXTURESPROC)                         \
  X(glDeleteTextures, PFNGLDELETETEXTURESPROC)                   \
  X(glBindTexture, PFNGLBINDTEXTUREPROC)                         \
  X(glTexImage2D, PFNGLTEXIMAGE2DPROC)                           \
  X(glTexParameteri, PFNGLTEXPARAMETERIPROC)                     \
  X(glActiveTexture, PFNGLACTIVETEXTUREPROC)                     \
  X(glPixelStorei, PFNGLPIXELSTOREIPROC)                         \
  X(glGenSamplers, PFNGLGENSAMPLERSPROC)                         \
  X(glDeleteSamplers, PFNGLDELETESAMPLERSPROC)                   \
  X(glBindSampler, PFNGLBINDSAMPLERPROC)                         \
  X(glSamplerParameteri, PFNGLSAMPLERPARAMETERIPROC)             \
  X(glSamplerParameterf, PFNGLSAMPLERPARAMETERFPROC)             \
  X(glGenFramebuffers, PFNGLGENFRAMEBUFFERSPROC)                 \
  X(glDeleteFramebuffers, PFNGLDELETEFRAMEBUFFERSPROC)           \
  X(glBindFramebuffer, PFNGLBINDFRAMEBUFFERPROC)                 \
  X(glFramebufferRenderbuffer, PFNGLFRAMEBUFFERRENDERBUFFERPROC) \
  X(glCheckFramebufferStatus, PFNGLCHECKFRAMEBUFFERSTATUSPROC)   \
  X(glGenRenderbuffers, PFNGLGENRENDERBUFFERSPROC)               \
  X(glDeleteRenderbuffers, PFNGLDELETERENDERBUFFERSPROC)         \
  X(glBindRenderbuffer, PFNGLBINDRENDERBUFFERPROC)               \
  X(glRenderbufferStorage, PFNGLRENDERBUFFERSTORAGEPROC)         \
  X(glViewport, PFNGLVIEWPORTPROC)                               \
  X(glClearColor, PFNGLCLEARCOLORPROC)                           \
  X(glClearDepth, PFNGLCLEARDEPTHPROC)                           \
  X(glClear, PFNGLCLEARPROC)                                     \
  X(glEnable, PFNGLENABLEPROC)                                   \
  X(glDisable, PFNGLDISABLEPROC)                                 \
  X(glCullFace, PFNGLCULLFACEPROC)                               \
  X(glFrontFace, PFNGLFRONTFACEPROC)                             \
  X(glDepthFunc, PFNGLDEPTHFUNCPROC)                             \
  X(glDepthMask, PFNGLDEPTHMASKPROC)                             \
  X(glColorMask, PFNGLCOLORMASKPROC)                             \
  X(glBlendFuncSeparate, PFNGLBLENDFUNCSEPARATEPROC)             \
  X(glBlendEquation, PFNGLBLENDEQUATIONPROC)                     \
  X(glDrawElements, PFNGLDRAWELEMENTSPROC)                       \
  X(glPatchParameteri, PFNGLPATCHPARAMETERIPROC)                 \
  X(glReadPixels, PFNGLREADPIXELSPROC)                           \
  X(glFinish, PFNGLFINISHPROC)

namespace fenyx::gl {

#define FENYX_GL_DECLARE(name, type) extern type name;
FENYX_EGL_FUNCTIONS(FENYX_GL_DECLARE)
FENYX_GL_FUNCTIONS(FENYX_GL_DECLARE)
#undef FENYX_GL_DECLARE

// Opens libEGL.so.1 and resolves the EGL functions, once per process; false with a one-line
// *error (what to install) when it cannot.
bool loadEgl(std::string* error);
// Resolves the GL functions through eglGetProcAddress; false naming the first one missing.
bool loadGlFunctions(std::string* error);

}  // namespace fenyx::gl
