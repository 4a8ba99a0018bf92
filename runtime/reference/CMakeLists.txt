# fenyx_reference: the independent CPU reference renderer. A software rasterizer that follows
# Vulkan's rasterization rules (raster.h), an interpreter of the compiled IR (interpreter.h), the
# tessellation and displacement of a patch (tessellate.h), and the renderer of a scene and of a
# post-process over an image (cpu_renderer.h, post_process.h). No Vulkan. Consumers include
# "reference/NAME.h" (the include root is runtime/, which also provides "math/linalg.h" and
# "image/image.h").
add_library(fenyx_reference STATIC
  cpu_renderer.cpp
  interpreter.cpp
  post_process.cpp
  raster.cpp
  tessellate.cpp
  texture_sampler.cpp
)
target_include_directories(fenyx_reference PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(fenyx_reference PUBLIC fenyx_compiler fenyx_inputs fenyx_scene fenyx_texels)
