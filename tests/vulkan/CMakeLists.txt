# vulkan_tests: the fenyx_vulkan renderer on lavapipe, with hand-written GLSL test shaders compiled to
# SPIR-V headers at build time.
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

set(FENYX_VK_TEST_SHADERS quad.vert position_only.vert uniform_color.frag probe.frag textured.frag normal_color.frag)
set(shader_headers)
foreach(shader IN LISTS FENYX_VK_TEST_SHADERS)
  string(REPLACE "." "_" name ${shader})  # quad.vert -> quad_vert, the array's name too
  set(header ${CMAKE_CURRENT_BINARY_DIR}/shaders/${name}.h)
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/shaders
    COMMAND ${GLSLANG_VALIDATOR} -V --vn ${name} -o ${header} ${CMAKE_CURRENT_SOURCE_DIR}/shaders/${shader}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/${shader}
    COMMENT "glslangValidator ${shader}"
    VERBATIM)
  list(APPEND shader_headers ${header})
endforeach()

add_executable(vulkan_tests
  main.cpp
  test_support.cpp
  hand_written_layout_test.cpp
  uniforms_test.cpp
  render_test.cpp
  spirv_reflect_test.cpp
  texture_test.cpp
  errors_test.cpp
  no_device_test.cpp
  post_process_test.cpp
  ${shader_headers}
)
# The generated headers lack <cstdint>; test_support.cpp includes it through its own header first.
target_include_directories(vulkan_tests PRIVATE ${CMAKE_CURRENT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
# fenyx_compiler: post_process_test.cpp compiles its GLSL and HLSL compute shaders in-process.
target_link_libraries(vulkan_tests PRIVATE fenyx_vulkan fenyx_compiler GTest::gtest ${CMAKE_DL_LIBS})

# No LeakSanitizer suppressions: test_support.cpp keeps lavapipe loaded instead (see there).
gtest_discover_tests(vulkan_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
