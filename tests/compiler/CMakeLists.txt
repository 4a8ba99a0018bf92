# compiler_tests: the compiler's contract (formats-v1 sections 1, 3, 4, 5): diagnostics, golden
# sources, standalone compilation, layout parity, determinism, scale and the CLI. See README.md.
find_program(FENYX_GLSLANG_VALIDATOR glslangValidator PATHS /usr/bin REQUIRED)
find_program(FENYX_SPIRV_VAL spirv-val PATHS /usr/bin REQUIRED)
find_program(FENYX_SPIRV_CROSS spirv-cross PATHS /usr/bin REQUIRED)

add_executable(compiler_tests
  test_support.cpp
  diagnostics_test.cpp
  golden_test.cpp
  standalone_test.cpp
  layout_parity_test.cpp
  layout_read_test.cpp
  determinism_test.cpp
  scale_test.cpp
  cli_test.cpp
  geometry_stage_test.cpp
  mesh_attributes_test.cpp
  render_state_test.cpp
  post_process_test.cpp
  tessellation_test.cpp
  cache_test.cpp
  remote_cache_test.cpp
  op_table_test.cpp
  passes_test.cpp
  dead_code_test.cpp
  math_library_ops_test.cpp
  integer_types_ops_test.cpp
  transform_ops_test.cpp
  matrix_ops_test.cpp
  lighting_models_ops_test.cpp
  noise_ops_test.cpp
  hlsl_portability_test.cpp
  msl_target_test.cpp
  node_definitions_test.cpp
  opengl_dialects_test.cpp
  material_instance_test.cpp
  static_variants_test.cpp
  stage_memo_test.cpp
  compile_all_test.cpp
)
# msl_target_test.cpp reflects the modules with SPIRV-Cross's C API itself.
target_link_libraries(compiler_tests PRIVATE fenyx_compiler fenyx_test_support spirv-cross-c-shared GTest::gtest_main)
target_compile_definitions(compiler_tests PRIVATE
  FENYX_SOURCE_DIR="${FENYX_SOURCE_DIR}"
  FENYX_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  FENYX_BINARY="$<TARGET_FILE:fenyx>"
  FENYX_GLSLANG_VALIDATOR="${FENYX_GLSLANG_VALIDATOR}"
  FENYX_SPIRV_VAL="${FENYX_SPIRV_VAL}"
  FENYX_SPIRV_CROSS="${FENYX_SPIRV_CROSS}")
# The CLI tests run the fenyx binary: build it whenever the tests are built.
add_dependencies(compiler_tests fenyx)
# PRE_TEST: the example graphs are listed when the tests run, so a new graph needs no rebuild.
# Names are prefixed "compiler/" (ctest -R ^compiler/) and parameterized ones end in the example's
# name, not in the value of the parameter.
gtest_discover_tests(compiler_tests
  TEST_PREFIX "compiler/"
  NO_PRETTY_VALUES
  DISCOVERY_MODE PRE_TEST
  DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 120)
