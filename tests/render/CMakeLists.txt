# render_tests: fenyx_runtime's Renderer end to end. Parity of the GLSL path, the HLSL path (both on
# Vulkan/lavapipe) and the CPU reference over graphs/*.scene.json; per-term tests of the seed's
# lighting model against values computed from its formulas; the OpenGL paths (gl410, gl330 through
# EGL) against the CPU reference and formulas (opengl_render_test.cpp); normals under shear and non-uniform
# scale; static versus dynamic lights; bad scenes through the library and the CLI. Every Vulkan
# render runs under VK_LAYER_KHRONOS_validation when it is installed, and a test fails on any
# validation message it caused.
if(NOT DEFINED FENYX_SOURCE_DIR)
  set(FENYX_SOURCE_DIR ${PROJECT_SOURCE_DIR})
endif()

add_executable(render_tests
  render_support.cpp
  term_support.cpp
  parity_test.cpp
  terms_test.cpp
  normals_test.cpp
  lights_test.cpp
  bad_scene_test.cpp
  geometry_stage_test.cpp
  post_process_test.cpp
  tessellation_test.cpp
  sprite_test.cpp
  math_ops_test.cpp
  mesh_attributes_test.cpp
  screen_inputs_test.cpp
  render_state_test.cpp
  gltf_render_test.cpp
  sampler_test.cpp
  output_encoding_test.cpp
  derivatives_test.cpp
  scene_objects_test.cpp
  op_cells.cpp
  math_library_test.cpp
  integer_types_test.cpp
  transform_test.cpp
  node_definitions_test.cpp
  separate_test.cpp
  matrix_ops_test.cpp
  color_ops_test.cpp
  noise_test.cpp
  lighting_models_test.cpp
  path_parity.cpp
  gltf_import_test.cpp
  opengl_render_test.cpp
  webgl_render_test.cpp
  studio_examples_test.cpp
  three_example_test.cpp
  static_switch_test.cpp
)
target_link_libraries(render_tests PRIVATE fenyx_runtime fenyx_test_support GTest::gtest_main Vulkan::Vulkan ${CMAKE_DL_LIBS})
# The browser tests' driver runs on Node.js (tests/web/driver.js); without it they skip.
find_program(FENYX_NODE node)
if(NOT FENYX_NODE)
  set(FENYX_NODE node)
endif()
target_compile_definitions(render_tests PRIVATE
  FENYX_NODE="${FENYX_NODE}"
  FENYX_SOURCE_DIR="${FENYX_SOURCE_DIR}"
  FENYX_RENDER_FAILURE_DIR="${CMAKE_CURRENT_BINARY_DIR}/failures"
  FENYX_CLI="$<TARGET_FILE:fenyx>")
# The CLI tests run the built fenyx.
add_dependencies(render_tests fenyx)

# Under ASan, LeakSanitizer stays on. render_support.cpp keeps lavapipe loaded until exit (as
# tests/vulkan does), so memory its globals hold stays reachable and its frames keep their module
# name. What lavapipe (Mesa 22.3) still leaks on its own, 0.4-0.7 MB per draw of a dynamic-light
# pipeline whose light count is not 1 (apparently its shader variants specialized on inlined uniform
# values), is suppressed by module in lsan.supp: the driver only, never fenyx code.
set(render_test_env "")
if(FENYX_SANITIZE)
  set(render_test_env "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
endif()
# Every case is its own ctest test, except the WebGL 2 scenes: they share one Chromium (one run of
# tests/web/driver.js draws every scene), which a process per case would start 19 times over (163 s
# summed in CI). They are one ctest test, whose log still names each case.
gtest_discover_tests(render_tests
  TEST_FILTER "-Examples/WebGlRender.*:*OpenGl*"
  DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 120 ENVIRONMENT "${render_test_env}")
# The OpenGL tests (opengl_render_test.cpp) load EGL and llvmpipe into the test process. Under
# ASan, LeakSanitizer's exit scan then crashes in its own tracer on a dynamic-TLS entry of those
# libraries ("Tracer caught signal 11 ... DTLS 10 at 0x2061-0x1800003163", run under ctest, every
# time for vertex_colors: CI 2026-12-24), before it checks anything. So these tests run without
# leak detection; ASan and UBSan still check them, and the Vulkan and CPU paths keep LSan.
set(gl_test_env "${render_test_env}")
if(FENYX_SANITIZE)
  set(gl_test_env "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()
gtest_discover_tests(render_tests
  TEST_FILTER "*OpenGl*"
  DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 120 ENVIRONMENT "${gl_test_env}")
add_test(NAME Examples/WebGlRender COMMAND render_tests --gtest_filter=Examples/WebGlRender.*)
set_tests_properties(Examples/WebGlRender PROPERTIES TIMEOUT 300 ENVIRONMENT "${render_test_env}")
