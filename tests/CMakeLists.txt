find_package(GTest REQUIRED)
include(GoogleTest)

# Where tests find the example graphs and the tools they compare against.
set(FENYX_SOURCE_DIR ${PROJECT_SOURCE_DIR})

add_subdirectory(common)
add_subdirectory(compiler)
add_subdirectory(scene)
add_subdirectory(vulkan)
add_subdirectory(reference)
add_subdirectory(render)
add_subdirectory(gallery)

add_subdirectory(install)
add_subdirectory(schema)
add_subdirectory(reliability)
