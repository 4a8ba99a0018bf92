# fenyx_vulkan: the headless renderer on Mesa lavapipe (renderer.h is the public header; the rest
# is internal). Consumers include "vulkan/renderer.h".
add_library(fenyx_vulkan STATIC
  bindings.cpp
  device.cpp
  frame.cpp
  binding_plan.cpp
  loader.cpp
  pipeline.cpp
  post_process.cpp
  renderer.cpp
  spirv_reflect.cpp
  resources.cpp
  uniforms.cpp
  vk_check.cpp
)
target_include_directories(fenyx_vulkan PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
# The Vulkan loader is opened at run time (loader.h), not linked: what links fenyx_vulkan, the CLI
# included, starts without any Vulkan installed. VK_NO_PROTOTYPES keeps every call on loader.h's
# pointers; code that calls Vulkan itself (tests, benchmarks) links Vulkan::Vulkan as well.
target_compile_definitions(fenyx_vulkan PRIVATE VK_NO_PROTOTYPES)
target_link_libraries(fenyx_vulkan PUBLIC Vulkan::Headers fenyx_layout PRIVATE fenyx_texels ${CMAKE_DL_LIBS})
