add_library(fenyx_compiler STATIC
  diagnostics.cpp
)
target_include_directories(fenyx_compiler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fenyx_compiler PUBLIC nlohmann_json::nlohmann_json)
