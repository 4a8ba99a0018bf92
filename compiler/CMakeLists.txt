# fenyx_compiler, in the order a graph flows through it:
#   frontend/  the graph document, the node library, type checking, and the IR built from them
#   ir/        the IR, its op table (one row per op), its constant evaluator and its text form
#   passes/    the named optimization pipeline over the IR
#   backend/   the binding layout decided from the IR, and the GLSL and HLSL printers
#   spirv/     glslang and SPIRV-Tools, the cache of their output, and SPIRV-Cross for Metal
#   driver/    one compile of a material (compile.h), the budgets it is held to, and the public API
# Headers are included by their folder: "ir/ir.h", "driver/compile.h".
add_library(fenyx_compiler STATIC
  frontend/build_ir.cpp
  frontend/graph_document.cpp
  frontend/render_state_doc.cpp
  frontend/sampler_fields.cpp
  frontend/fbm_fields.cpp
  frontend/static_fields.cpp
  frontend/static_variants.cpp
  frontend/matrix_fields.cpp
  frontend/transform_fields.cpp
  frontend/matrix_rules.cpp
  frontend/node_definitions.cpp
  frontend/node_library.cpp
  frontend/type_check.cpp
  frontend/generic_type.cpp
  ir/ir.cpp
  ir/ir_eval.cpp
  ir/integer_math.cpp
  ir/ir_text.cpp
  ir/op_table.cpp
  ir/noise.cpp
  ir/matrix_ops.cpp
  passes/cse.cpp
  passes/dce.cpp
  passes/fold_constants.cpp
  passes/pipeline.cpp
  passes/rewrite.cpp
  passes/unroll_lights.cpp
  backend/compute_stage.cpp
  backend/decide_layout.cpp
  backend/dialect.cpp
  backend/expression_printer.cpp
  backend/fragment_stage.cpp
  backend/geometry_stage.cpp
  backend/glsl_dialect.cpp
  backend/hlsl_dialect.cpp
  backend/tess_control_stage.cpp
  backend/tess_evaluation_stage.cpp
  backend/vertex_stage.cpp
  backend/noise_helpers.cpp
  backend/integer_helpers.cpp
  backend/matrix_helpers.cpp
  spirv/cache.cpp
  spirv/spirv.cpp
  spirv/stage_memo.cpp
  spirv/msl.cpp
  driver/api.cpp
  driver/budgets.cpp
  driver/compile.cpp
  driver/instance.cpp
  driver/variants.cpp
)
target_include_directories(fenyx_compiler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(fenyx_compiler PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(fenyx_compiler
  PUBLIC fenyx_base fenyx_layout nlohmann_json::nlohmann_json
  PRIVATE fenyx_stdlib glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
          SPIRV-Tools-opt SPIRV-Tools-static spirv-cross-c-shared Threads::Threads)
