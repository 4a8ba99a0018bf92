# The embedding surface: the library API (api_tests) and fenyx_add_materials(... EMBED) used inside
# this build (embed_tests). scripts/test-install.sh checks the installed package from outside.
add_executable(api_tests api_test.cpp sampler_api_test.cpp)
target_link_libraries(api_tests PRIVATE fenyx_compiler nlohmann_json::nlohmann_json GTest::gtest_main Threads::Threads)
target_compile_definitions(api_tests PRIVATE FENYX_SOURCE_DIR="${FENYX_SOURCE_DIR}" FENYX_BINARY="$<TARGET_FILE:fenyx>")
add_dependencies(api_tests fenyx)
gtest_discover_tests(api_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)

# The build-time compiler, in-tree: the same function the package ships, with the tools built here
# (fenyx::fenyx and fenyx::embed are aliases in this tree).
include(${PROJECT_SOURCE_DIR}/cmake/FenyxMaterials.cmake)
add_executable(embed_tests embed_test.cpp sampler_embed_test.cpp)
target_link_libraries(embed_tests PRIVATE fenyx_compiler GTest::gtest_main)
target_compile_definitions(embed_tests PRIVATE FENYX_SOURCE_DIR="${FENYX_SOURCE_DIR}")
fenyx_add_materials(TARGET embed_tests EMBED NAMESPACE fenyx_test_materials
  GRAPHS ${FENYX_SOURCE_DIR}/graphs/seed_phong.json ${FENYX_SOURCE_DIR}/graphs/textured.json
         ${FENYX_SOURCE_DIR}/graphs/toon.json ${FENYX_SOURCE_DIR}/graphs/procedural.json
         ${FENYX_SOURCE_DIR}/graphs/leaf.json ${CMAKE_CURRENT_SOURCE_DIR}/graphs/sampled.json
         ${CMAKE_CURRENT_SOURCE_DIR}/graphs/matrices.json)
# A material instance of seed_phong (listed above): its block bytes as constants (embed_test.cpp).
fenyx_add_materials(TARGET embed_tests EMBED NAMESPACE fenyx_test_materials
  GRAPHS ${CMAKE_CURRENT_SOURCE_DIR}/graphs/shiny_seed.json ALLOW_PATHS ${FENYX_SOURCE_DIR}/graphs)
# A material with static parameters: every variant's code and the table to pick one (embed_test.cpp).
set(FENYX_VARIANTS_DIR ${CMAKE_CURRENT_BINARY_DIR}/fenyx/embed_tests/variants)
fenyx_add_materials(TARGET embed_tests EMBED NAMESPACE fenyx_test_variants
  GRAPHS ${FENYX_SOURCE_DIR}/graphs/variants/brick_variants.json ALLOW_PATHS ${FENYX_SOURCE_DIR}/graphs
  OUTPUT_DIRECTORY ${FENYX_VARIANTS_DIR})
target_compile_definitions(embed_tests PRIVATE FENYX_VARIANTS_DIR="${FENYX_VARIANTS_DIR}")
target_link_libraries(embed_tests PRIVATE nlohmann_json::nlohmann_json)
fenyx_add_materials(TARGET embed_tests EMBED NAMESPACE fenyx_static
  GRAPHS ${FENYX_SOURCE_DIR}/graphs/toon.json SCENE ${FENYX_SOURCE_DIR}/graphs/toon.scene.json
  OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fenyx/embed_tests/static_toon)
gtest_discover_tests(embed_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)

# --target / SHADER_TARGETS (compile_targets_test.cpp): the CLI and the API, and one
# fenyx_add_materials call that compiles for HLSL only.
add_executable(compile_targets_tests compile_targets_test.cpp)
target_link_libraries(compile_targets_tests PRIVATE fenyx_compiler fenyx_test_support nlohmann_json::nlohmann_json
                                                    GTest::gtest_main)
set(FENYX_HLSL_ONLY_DIR ${CMAKE_CURRENT_BINARY_DIR}/fenyx/compile_targets_tests/hlsl_only)
target_compile_definitions(compile_targets_tests PRIVATE FENYX_SOURCE_DIR="${FENYX_SOURCE_DIR}"
  FENYX_BINARY="$<TARGET_FILE:fenyx>" FENYX_HLSL_ONLY_DIR="${FENYX_HLSL_ONLY_DIR}")
add_dependencies(compile_targets_tests fenyx)
fenyx_add_materials(TARGET compile_targets_tests SHADER_TARGETS hlsl
  GRAPHS ${FENYX_SOURCE_DIR}/graphs/seed_phong.json OUTPUT_DIRECTORY ${FENYX_HLSL_ONLY_DIR})
# And one for Metal alone: the .metal files and the layout.
set(FENYX_MSL_ONLY_DIR ${CMAKE_CURRENT_BINARY_DIR}/fenyx/compile_targets_tests/msl_only)
target_compile_definitions(compile_targets_tests PRIVATE FENYX_MSL_ONLY_DIR="${FENYX_MSL_ONLY_DIR}")
fenyx_add_materials(TARGET compile_targets_tests SHADER_TARGETS msl
  GRAPHS ${FENYX_SOURCE_DIR}/graphs/seed_phong.json ${FENYX_SOURCE_DIR}/graphs/tonemap.json
  OUTPUT_DIRECTORY ${FENYX_MSL_ONLY_DIR})
# And the generated C++ of a GLSL-only material (EMBED): the GLSL arrays only.
set(FENYX_GLSL_EMBED_DIR ${CMAKE_CURRENT_BINARY_DIR}/fenyx/compile_targets_tests/glsl_embed)
target_compile_definitions(compile_targets_tests PRIVATE FENYX_GLSL_EMBED_DIR="${FENYX_GLSL_EMBED_DIR}")
fenyx_add_materials(TARGET compile_targets_tests EMBED SHADER_TARGETS glsl NAMESPACE fenyx_glsl_only
  GRAPHS ${FENYX_SOURCE_DIR}/graphs/seed_phong.json OUTPUT_DIRECTORY ${FENYX_GLSL_EMBED_DIR})
# And the OpenGL dialects alone (sources, no SPIR-V), of a textured material.
set(FENYX_GL_ONLY_DIR ${CMAKE_CURRENT_BINARY_DIR}/fenyx/compile_targets_tests/gl_only)
target_compile_definitions(compile_targets_tests PRIVATE FENYX_GL_ONLY_DIR="${FENYX_GL_ONLY_DIR}")
fenyx_add_materials(TARGET compile_targets_tests SHADER_TARGETS glsl410 glsl330 essl300
  GRAPHS ${FENYX_SOURCE_DIR}/graphs/textured.json OUTPUT_DIRECTORY ${FENYX_GL_ONLY_DIR})
gtest_discover_tests(compile_targets_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)
