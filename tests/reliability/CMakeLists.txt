# reliability_tests: limits, failure handling, batch concurrency and determinism, injection and
# locale independence, and the fuzzers' regression inputs replayed without libFuzzer (the target
# bodies in fuzz/targets are compiled in). See docs/reliability.md.

# A Vulkan layer that injects allocation failure and device loss (failure_test.cpp).
add_library(fenyx_fault_layer MODULE fault_layer.cpp)
target_link_libraries(fenyx_fault_layer PRIVATE Vulkan::Headers)
set_target_properties(fenyx_fault_layer PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/fault_layer.json.in _fenyx_fault_manifest)
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/fault_layer/fenyx_fault_layer.json CONTENT "${_fenyx_fault_manifest}")

set(_fuzz_dir ${PROJECT_SOURCE_DIR}/fuzz/targets)
add_executable(reliability_tests
  support.cpp
  base_library_test.cpp
  fuzz_regression_test.cpp
  limits_test.cpp
  failure_test.cpp
  batch_test.cpp
  injection_test.cpp
  memory_test.cpp
  atomic_output_test.cpp
  budget_test.cpp
  noise_budget_test.cpp
  cli_output_test.cpp
  hostile_files_test.cpp
  hostile_input_test.cpp
  hostile_paths_test.cpp
  round3_exhaustion_test.cpp
  round3_inputs_test.cpp
  sampler_input_test.cpp
  derivative_input_test.cpp
  special_targets_test.cpp
  ${_fuzz_dir}/graph_target.cpp
  ${_fuzz_dir}/scene_target.cpp
  ${_fuzz_dir}/mesh_image_target.cpp
  ${_fuzz_dir}/target_support.cpp
)
target_include_directories(reliability_tests PRIVATE ${_fuzz_dir} ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(reliability_tests PRIVATE fenyx_runtime fenyx_compiler fenyx_scene fenyx_test_support GTest::gtest_main
                      Threads::Threads)
target_compile_definitions(reliability_tests PRIVATE
  FENYX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FENYX_BINARY="$<TARGET_FILE:fenyx>"
  FENYX_EMBED_BINARY="$<TARGET_FILE:fenyx-embed>"
  FENYX_FAULT_LAYER_DIR="${CMAKE_CURRENT_BINARY_DIR}/fault_layer")
add_dependencies(reliability_tests fenyx fenyx-embed fenyx_fault_layer)
# Under ASan, leak detection stays on with lsan.supp (one glibc setlocale leak, nothing of fenyx's).
set(reliability_test_env "")
if(FENYX_SANITIZE)
  set(reliability_test_env "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
endif()
gtest_discover_tests(reliability_tests
  DISCOVERY_MODE PRE_TEST
  DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 120 LABELS reliability ENVIRONMENT "${reliability_test_env}")
# The resource-exhaustion fuzzer's smoke run (fuzz/exhaustion.py, docs/reliability.md section 1):
# 12 inputs under RLIMIT_AS caps; skipped (77) in a sanitizer build, where RLIMIT_AS does not work.
# Caps of 300 and 600 MB only, to keep it short: under 150 MB and less compiles are 5 to 15 times
# slower. Those caps are covered by Round3Exhaustion.* (round3_exhaustion_test.cpp), which replays
# campaign E2's findings there (docs/reliability.md sections 1 and 9).
add_test(NAME exhaustion_smoke
  COMMAND python3 ${PROJECT_SOURCE_DIR}/fuzz/exhaustion.py --fenyx $<TARGET_FILE:fenyx> --max-inputs 12 --seed 1
          --seconds 40 --caps 300,600 --skip-if-asan $<BOOL:${FENYX_SANITIZE}>)
set_tests_properties(exhaustion_smoke PROPERTIES LABELS reliability TIMEOUT 120 SKIP_RETURN_CODE 77)
