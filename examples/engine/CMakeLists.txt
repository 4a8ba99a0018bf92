# An example consumer of an installed fenyx: a separate project that finds the package, compiles
# three materials at build time into C++ (EMBED), one of them in four variants, and renders them
# with fenyx::runtime, checking pixels. Build it against an installed prefix only:
#   cmake --install <fenyx-build> --prefix /opt/fenyx
#   cmake -S examples/engine -B build-example -G Ninja -DCMAKE_PREFIX_PATH=/opt/fenyx
#   cmake --build build-example && ctest --test-dir build-example
cmake_minimum_required(VERSION 3.25)
project(fenyx_engine_example LANGUAGES CXX)

# The public headers need C++17 only; an engine may use any later standard.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
option(FENYX_WERROR "Treat compiler warnings as errors" OFF)
add_compile_options(-Wall -Wextra)
if(FENYX_WERROR)
  add_compile_options(-Werror)
endif()

find_package(fenyx 0.1 CONFIG REQUIRED)

add_executable(engine_example main.cpp)
target_link_libraries(engine_example PRIVATE fenyx::runtime)
target_compile_definitions(engine_example PRIVATE EXAMPLE_MATERIALS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/materials")

# Build-time compilation: one step per graph (reruns only when that graph, a node definition it
# imports, a texture it names or the fenyx tools change); EMBED adds lit.cpp, decal.cpp and
# badge.cpp to the target and their headers to its include path.
# FENYX_EXAMPLE_CACHE: a compile cache the steps share (a folder, or an http:// server).
set(FENYX_EXAMPLE_CACHE "" CACHE STRING "fenyx compile cache for the materials (folder or http:// URL)")
set(_cache)
if(FENYX_EXAMPLE_CACHE)
  list(APPEND _cache CACHE "${FENYX_EXAMPLE_CACHE}")
endif()
# badge.json has static parameters: its step compiles every variant, and badge.h holds each one's
# code and badge::findVariant to pick one at run time.
fenyx_add_materials(TARGET engine_example EMBED ${_cache}
  GRAPHS materials/lit.json materials/decal.json materials/badge.json)

enable_testing()
add_test(NAME engine_example COMMAND engine_example ${CMAKE_CURRENT_BINARY_DIR})
