# The runtime side: scene documents, meshes and PNG I/O (scene/), the Vulkan renderer (vulkan/),
# the independent CPU reference renderer (reference/), and render/, which joins them to the
# compiler: fenyx_runtime renders a scene file through any of the three paths.
add_subdirectory(scene)
add_subdirectory(vulkan)
add_subdirectory(reference)

add_library(fenyx_runtime STATIC
  reference/cpu_renderer.cpp
  reference/post_process.cpp
  reference/tessellate.cpp
  reference/interpreter.cpp
  render/material_inputs.cpp
  render/render.cpp
  render/scene_uniforms.cpp
)
target_include_directories(fenyx_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fenyx_runtime PUBLIC fenyx_compiler fenyx_scene fenyx_vulkan fenyx_reference)
