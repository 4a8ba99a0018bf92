# fenyx_layout: the one model of NAME.layout.json, its one writer and its one reader. No glslang, no
# Vulkan: the compiler decides a Layout, the API, the renderers and fenyx-embed read one. Headers
# are included as "layout/NAME.h".
add_library(fenyx_layout STATIC
  model.cpp
  render_state.cpp
  read_json.cpp
  write_json.cpp
  uniform_bytes.cpp
)
target_include_directories(fenyx_layout PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(fenyx_layout PUBLIC fenyx_base PRIVATE nlohmann_json::nlohmann_json)
