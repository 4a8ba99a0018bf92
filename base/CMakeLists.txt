# fenyx_base: what every part of fenyx shares and nothing else: diagnostics, the one JSON layer
# (json.h: the document model and its parser), the one reader of input files, the one atomic
# writer of output files (atomic_file.h), the path policy for files that documents name, the
# naming rules (names.h: identifiers, material names; variant_names.h: a variant's key and stem),
# the one value type (types.h) and stage type (stage.h), and the constants of lights. No glslang,
# no Vulkan: the scene library and the compiler both build on it. nlohmann_json (header-only) is
# used privately, for its SAX lexer. Headers are included as "base/NAME.h".
add_library(fenyx_base STATIC
  atomic_file.cpp
  depfile.cpp
  diagnostics.cpp
  input_file.cpp
  json.cpp
  language.cpp
  names.cpp
  path_policy.cpp
  stage.cpp
  texture_sampling.cpp
  types.cpp
  variant_names.cpp
)
target_include_directories(fenyx_base PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(fenyx_base PRIVATE nlohmann_json::nlohmann_json)
