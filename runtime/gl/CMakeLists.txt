# fenyx_gl: the headless OpenGL renderer on Mesa llvmpipe through EGL's surfaceless platform
# (renderer.h is the public header; the rest is internal). Consumers include "gl/renderer.h".
# libEGL is opened at run time (loader.h) and every GL function asked of eglGetProcAddress, so only
# the headers are needed to build (libegl-dev, libgl-dev's GL/glcorearb.h) and nothing that links
# it needs EGL to start. It reuses the Vulkan renderer's CPU-side planning and std140 packing
# (vulkan/binding_plan.h, uniforms.h), which are one concept for both.
add_library(fenyx_gl STATIC
  context.cpp
  framebuffer.cpp
  loader.cpp
  program.cpp
  render_state.cpp
  renderer.cpp
  textures.cpp
)
target_include_directories(fenyx_gl PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
target_include_directories(fenyx_gl SYSTEM PRIVATE ${OPENGL_EGL_INCLUDE_DIRS} ${OPENGL_INCLUDE_DIR})
target_link_libraries(fenyx_gl PUBLIC fenyx_layout PRIVATE fenyx_vulkan fenyx_texels ${CMAKE_DL_LIBS})
