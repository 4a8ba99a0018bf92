# libFuzzer targets (docs/reliability.md). Configure a separate build directory with clang:
#   CC=clang CXX=clang++ cmake -B build-fuzz -G Ninja -DFENYX_FUZZ=ON -DFENYX_BUILD_TESTS=OFF
# scripts/fuzz.sh builds and runs them. The project's own libraries are instrumented too (coverage
# feedback, AddressSanitizer and UndefinedBehaviorSanitizer), so this build is for fuzzing only.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FENYX_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++")
endif()

set(FENYX_FUZZ_SANITIZERS "address,undefined" CACHE STRING "Sanitizers for the fuzz build")
set(_fuzz_compile -fsanitize=fuzzer-no-link,${FENYX_FUZZ_SANITIZERS} -fno-sanitize-recover=undefined
                  -fno-omit-frame-pointer -gline-tables-only)
set(_fuzz_link -fsanitize=${FENYX_FUZZ_SANITIZERS})

# Every target the project defined before this directory: instrument it, and link the sanitizer
# runtimes into the executables among them (the fenyx CLI, tools).
function(_fenyx_collect_targets dir out)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    _fenyx_collect_targets(${sub} more)
    list(APPEND targets ${more})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()
_fenyx_collect_targets(${PROJECT_SOURCE_DIR} _fenyx_targets)
foreach(t IN LISTS _fenyx_targets)
  get_target_property(type ${t} TYPE)
  if(type STREQUAL "STATIC_LIBRARY" OR type STREQUAL "OBJECT_LIBRARY" OR type STREQUAL "SHARED_LIBRARY"
     OR type STREQUAL "EXECUTABLE")
    target_compile_options(${t} PRIVATE ${_fuzz_compile})
  endif()
  if(type STREQUAL "EXECUTABLE" OR type STREQUAL "SHARED_LIBRARY")
    target_link_options(${t} PRIVATE ${_fuzz_link})
  endif()
endforeach()

# glslang is built without RTTI: the vptr check cannot see its classes' typeinfo.
set_source_files_properties(${PROJECT_SOURCE_DIR}/compiler/spirv/spirv.cpp DIRECTORY ${PROJECT_SOURCE_DIR}/compiler
                            PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)

# The targets' bodies, shared with tests/reliability (which builds the same files without libFuzzer).
# They use the CPU reference (fenyx_reference), not fenyx_runtime, so that this build needs no Vulkan
# renderer (fenyx_vulkan) at all.
add_library(fenyx_fuzz_targets STATIC
  targets/graph_target.cpp
  targets/scene_target.cpp
  targets/mesh_image_target.cpp
  targets/target_support.cpp
)
target_include_directories(fenyx_fuzz_targets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/targets
                           ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(fenyx_fuzz_targets PUBLIC fenyx_reference fenyx_scene fenyx_compiler)
target_compile_options(fenyx_fuzz_targets PRIVATE ${_fuzz_compile})

foreach(name graph scene mesh_image)
  if(name STREQUAL "graph")
    set(fn runGraph)
  elseif(name STREQUAL "scene")
    set(fn runScene)
  else()
    set(fn runMeshImage)
  endif()
  add_executable(fuzz_${name} entry.cpp)
  if(name STREQUAL "graph")
    target_sources(fuzz_graph PRIVATE graph_mutator.cpp)  # structure-aware mutations
  endif()
  target_compile_definitions(fuzz_${name} PRIVATE FENYX_FUZZ_TARGET=${fn})
  target_link_libraries(fuzz_${name} PRIVATE fenyx_fuzz_targets)
  target_compile_options(fuzz_${name} PRIVATE ${_fuzz_compile})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,${FENYX_FUZZ_SANITIZERS})
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()
add_custom_target(fuzzers DEPENDS fuzz_graph fuzz_scene fuzz_mesh_image)
