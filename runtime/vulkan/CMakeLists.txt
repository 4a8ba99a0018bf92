# fenyx_vulkan: the headless renderer on Mesa lavapipe (renderer.h is the public header; the rest
# is internal). Consumers include "vulkan/renderer.h".
add_library(fenyx_vulkan STATIC
  bindings.cpp
  device.cpp
  frame.cpp
  layout.cpp
  pipeline.cpp
  renderer.cpp
  spirv_reflect.cpp
  resources.cpp
  uniforms.cpp
  vk_check.cpp
)
target_include_directories(fenyx_vulkan PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(fenyx_vulkan PUBLIC Vulkan::Vulkan nlohmann_json::nlohmann_json)
