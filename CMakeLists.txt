cmake_minimum_required(VERSION 3.25)
project(fenyx VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(FENYX_WERROR "Treat compiler warnings as errors" OFF)
option(FENYX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FENYX_BUILD_TESTS "Build the test suite" ON)
option(FENYX_TCMALLOC "Link the fenyx CLI and the compile benchmark with tcmalloc (cmake/FenyxAllocator.cmake)" ON)

add_compile_options(-Wall -Wextra)
if(FENYX_WERROR)
  add_compile_options(-Werror)
endif()
if(FENYX_SANITIZE)
  # vptr checks need the RTTI of every polymorphic class they see, and Debian's glslang is built
  # with -fno-rtti (its TShader and TProgram have no typeinfo to link against): vptr is left out.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()

# glslang's CMake config needs Threads to be found first.
find_package(Threads REQUIRED)
find_package(glslang CONFIG REQUIRED)
find_package(SPIRV-Tools CONFIG REQUIRED)
find_package(SPIRV-Tools-opt CONFIG REQUIRED)
# SPIRV-Cross's C API (Debian libspirv-cross-c-shared-dev): the msl target (compiler/spirv/msl.h).
find_package(spirv_cross_c_shared CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Vulkan REQUIRED)
# The OpenGL renderer (runtime/gl) needs EGL's and OpenGL's headers only: it opens libEGL at run time.
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(tinyobjloader CONFIG REQUIRED)
# Debian ships tinygltf as a shared library with a CMake package (README.Debian).
find_package(TinyGLTF CONFIG REQUIRED)
include(cmake/FenyxAllocator.cmake)

add_subdirectory(base)
add_subdirectory(layout)
add_subdirectory(stdlib)
add_subdirectory(compiler)
add_subdirectory(runtime)
add_subdirectory(tools/import)
add_subdirectory(tools/gallery)
add_subdirectory(cli)

if(FENYX_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Installation, the CMake package and the build-time material compiler (cmake/).
include(cmake/FenyxInstall.cmake OPTIONAL)

if(FENYX_FUZZ)
  add_subdirectory(fuzz)
endif()
if(FENYX_BUILD_BENCH)
  add_subdirectory(bench)
endif()
