add_library(fenyx_compiler STATIC
  api.cpp
  build_ir.cpp
  cache.cpp
  compile.cpp
  diagnostics.cpp
  graph_document.cpp
  input_file.cpp
  ir.cpp
  ir_eval.cpp
  json_dom.cpp
  layout.cpp
  node_library.cpp
  path_policy.cpp
  printer.cpp
  spirv.cpp
  syntax.cpp
  type_check.cpp
  types.cpp
  passes/cse.cpp
  passes/dce.cpp
  passes/fold_constants.cpp
  passes/rewrite.cpp
  passes/unroll_lights.cpp
)
target_include_directories(fenyx_compiler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(fenyx_compiler PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(fenyx_compiler
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE fenyx_stdlib glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
          SPIRV-Tools-opt SPIRV-Tools-static Threads::Threads)
