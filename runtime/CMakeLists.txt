# The runtime side, in the order data flows:
#   scene/      fenyx_scene: scene documents, meshes and PNG I/O
#   inputs/     fenyx_inputs: what a scene gives a material (parameter values, textures, uniforms)
#   reference/  fenyx_reference: the independent CPU reference renderer (no Vulkan)
#   vulkan/     fenyx_vulkan: the headless Vulkan renderer (no compiler)
#   gl/         fenyx_gl: the headless OpenGL renderer through EGL (no compiler), on the Vulkan
#               renderer's CPU-side planning
#   render/     fenyx_runtime: renders a scene file through any of the paths, compiling its
#               material on the way
# Each depends only on those above it (render/ on all of them), so no include goes back up.
# fenyx_texels: what both renderers do to a texture's texels (image/mip_chain.h: the sRGB transfer
# functions and the mip chain), one library so the two paths sample identical values.
add_library(fenyx_texels STATIC image/mip_chain.cpp)
target_include_directories(fenyx_texels PUBLIC ${PROJECT_SOURCE_DIR}/runtime)

add_subdirectory(scene)
add_subdirectory(inputs)
add_subdirectory(reference)
add_subdirectory(vulkan)
add_subdirectory(gl)

add_library(fenyx_runtime STATIC
  render/render.cpp
  render/draw_order.cpp
  render/scene_materials.cpp
  web/webgl_scene.cpp
  web/base64.cpp
)
target_include_directories(fenyx_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fenyx_runtime PUBLIC fenyx_compiler fenyx_scene fenyx_inputs fenyx_vulkan fenyx_reference
  PRIVATE fenyx_gl nlohmann_json::nlohmann_json)
