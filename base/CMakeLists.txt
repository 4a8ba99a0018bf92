# fenyx_base: what every part of fenyx shares and nothing else: diagnostics, the one reader of
# input files, the path policy for files that documents name, and the constants of lights. No
# glslang, no Vulkan, no JSON parser: the scene library and the compiler both build on it. Headers
# are included as "base/NAME.h".
add_library(fenyx_base STATIC
  diagnostics.cpp
  input_file.cpp
  path_policy.cpp
  stage.cpp
  types.cpp
)
target_include_directories(fenyx_base PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
