# The runtime side: scene documents, meshes and PNG I/O (scene/), the Vulkan renderer (vulkan/),
# and the independent CPU reference renderer (reference/).
add_subdirectory(scene)
add_subdirectory(vulkan)
add_subdirectory(reference)

add_library(fenyx_runtime INTERFACE)
target_link_libraries(fenyx_runtime INTERFACE fenyx_scene)
