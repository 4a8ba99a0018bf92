# render_tests: fenyx_runtime's Renderer end to end. Parity of the GLSL path, the HLSL path (both on
# Vulkan/lavapipe) and the CPU reference over graphs/*.scene.json; per-term tests of the seed's
# lighting model against values computed from its formulas; normals under shear and non-uniform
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
)
target_link_libraries(render_tests PRIVATE fenyx_runtime GTest::gtest_main)
target_compile_definitions(render_tests PRIVATE
  FENYX_SOURCE_DIR="${FENYX_SOURCE_DIR}"
  FENYX_RENDER_FAILURE_DIR="${CMAKE_CURRENT_BINARY_DIR}/failures"
  FENYX_CLI="$<TARGET_FILE:fenyx>")
# The CLI tests run the built fenyx.
add_dependencies(render_tests fenyx)

# lavapipe's LLVM JIT code and the driver, unloaded at exit, keep allocations that LeakSanitizer
# can only show as <unknown module>, so leak detection is off for this binary under ASan (ASan's
# memory errors and UBSan stay fatal). The runtime's own leak checking is vulkan_tests', which keeps
# lavapipe loaded so that a leak in fenyx code is still reported there.
set(render_test_env "")
if(FENYX_SANITIZE)
  set(render_test_env "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()
gtest_discover_tests(render_tests
  DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 120 ENVIRONMENT "${render_test_env}")
