# The runtime side: scene documents, meshes and PNG I/O (scene/), the Vulkan renderer (vulkan/),
# and the independent CPU reference renderer (reference/).
add_subdirectory(scene)
add_subdirectory(vulkan)
add_subdirectory(reference)
