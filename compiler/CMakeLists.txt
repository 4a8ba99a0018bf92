add_library(fenyx_compiler STATIC
  api.cpp
  budgets.cpp
  build_ir.cpp
  cache.cpp
  compile.cpp
  graph_document.cpp
  ir.cpp
  ir_eval.cpp
  ir_text.cpp
  op_table.cpp
  layout.cpp
  node_library.cpp
  spirv.cpp
  type_check.cpp
  backend/compute_stage.cpp
  backend/dialect.cpp
  backend/expression_printer.cpp
  backend/fragment_stage.cpp
  backend/geometry_stage.cpp
  backend/glsl_dialect.cpp
  backend/hlsl_dialect.cpp
  backend/tess_control_stage.cpp
  backend/tess_evaluation_stage.cpp
  backend/vertex_stage.cpp
  passes/cse.cpp
  passes/dce.cpp
  passes/fold_constants.cpp
  passes/pipeline.cpp
  passes/rewrite.cpp
  passes/unroll_lights.cpp
)
target_include_directories(fenyx_compiler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(fenyx_compiler PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(fenyx_compiler
  PUBLIC fenyx_base fenyx_layout nlohmann_json::nlohmann_json
  PRIVATE fenyx_stdlib glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
          SPIRV-Tools-opt SPIRV-Tools-static Threads::Threads)
