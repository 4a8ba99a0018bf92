# Installation and packaging (included at the end of the top-level CMakeLists.txt):
#   cmake --install build --prefix P
# installs bin/fenyx and bin/fenyx-embed, the headers (include/fenyx/...), the static libraries,
# the CMake package (lib/cmake/fenyx: fenyx::compiler, fenyx::runtime, fenyx::fenyx, fenyx::embed,
# fenyx::headers and fenyx_add_materials), a pkg-config file (fenyx.pc), the JSON Schemas
# (share/fenyx/schemas) and docs/embedding.md. docs/embedding.md describes all of it.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(FENYX_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/fenyx" CACHE STRING "Where the CMake package goes")
set(FENYX_INSTALL_SCHEMADIR "${CMAKE_INSTALL_DATADIR}/fenyx/schemas")
set(FENYX_RUNTIME_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}/fenyx/runtime")

# --- The public API's headers: include/fenyx/*.h and the generated fenyx/version.h.
configure_file(${CMAKE_CURRENT_LIST_DIR}/version.h.in ${PROJECT_BINARY_DIR}/include/fenyx/version.h @ONLY)

add_library(fenyx_headers INTERFACE)
target_include_directories(fenyx_headers INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(fenyx_headers INTERFACE cxx_std_17)
set_target_properties(fenyx_headers PROPERTIES EXPORT_NAME headers)
target_link_libraries(fenyx_compiler PUBLIC fenyx_headers)

# --- fenyx-embed, the generator behind fenyx_add_materials(... EMBED).
add_subdirectory(${PROJECT_SOURCE_DIR}/tools/embed ${PROJECT_BINARY_DIR}/tools/embed)

# --- Include directories: the libraries name their source folders; those only hold in the build
# tree. Wrap each in $<BUILD_INTERFACE:...> and add where the headers are installed.
function(_fenyx_export_includes target install_dir)
  get_target_property(dirs ${target} INTERFACE_INCLUDE_DIRECTORIES)
  set(wrapped)
  if(dirs)
    foreach(d IN LISTS dirs)
      if(d MATCHES "^\\$<")
        list(APPEND wrapped "${d}")
      else()
        list(APPEND wrapped "$<BUILD_INTERFACE:${d}>")
      endif()
    endforeach()
  endif()
  set_property(TARGET ${target} PROPERTY INTERFACE_INCLUDE_DIRECTORIES "${wrapped}")
  if(install_dir)
    target_include_directories(${target} PUBLIC $<INSTALL_INTERFACE:${install_dir}>)
  endif()
endfunction()
_fenyx_export_includes(fenyx_compiler "")
_fenyx_export_includes(fenyx_base "")
_fenyx_export_includes(fenyx_layout "")
foreach(t fenyx_scene fenyx_inputs fenyx_vulkan fenyx_gl fenyx_reference fenyx_runtime fenyx_texels)
  _fenyx_export_includes(${t} "${FENYX_RUNTIME_INCLUDEDIR}")
endforeach()

set_target_properties(fenyx_compiler PROPERTIES EXPORT_NAME compiler)
set_target_properties(fenyx_base PROPERTIES EXPORT_NAME base)
set_target_properties(fenyx_layout PROPERTIES EXPORT_NAME layout)
set_target_properties(fenyx_stdlib PROPERTIES EXPORT_NAME stdlib)
set_target_properties(fenyx_scene PROPERTIES EXPORT_NAME scene)
set_target_properties(fenyx_vulkan PROPERTIES EXPORT_NAME vulkan)
set_target_properties(fenyx_gl PROPERTIES EXPORT_NAME gl)
set_target_properties(fenyx_inputs PROPERTIES EXPORT_NAME inputs)
set_target_properties(fenyx_reference PROPERTIES EXPORT_NAME reference)
set_target_properties(fenyx_runtime PROPERTIES EXPORT_NAME runtime)
set_target_properties(fenyx PROPERTIES EXPORT_NAME fenyx)
set_target_properties(fenyx-embed PROPERTIES EXPORT_NAME embed)

# In fenyx's own tree the same names work (tests and sibling projects use them).
add_library(fenyx::compiler ALIAS fenyx_compiler)
add_library(fenyx::runtime ALIAS fenyx_runtime)
add_library(fenyx::headers ALIAS fenyx_headers)
add_executable(fenyx::fenyx ALIAS fenyx)
add_executable(fenyx::embed ALIAS fenyx-embed)

install(TARGETS fenyx fenyx-embed fenyx_headers fenyx_base fenyx_layout fenyx_compiler fenyx_stdlib fenyx_scene fenyx_vulkan
                fenyx_gl fenyx_inputs fenyx_reference fenyx_runtime fenyx_texels
  EXPORT fenyxTargets
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

# --- Headers.
install(FILES
  ${PROJECT_SOURCE_DIR}/include/fenyx/compiler.h
  ${PROJECT_SOURCE_DIR}/include/fenyx/embedded.h
  ${PROJECT_SOURCE_DIR}/include/fenyx/fenyx.h
  ${PROJECT_BINARY_DIR}/include/fenyx/version.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/fenyx)
# The runtime's public headers, with the relative paths they include each other by: the renderer's
# request names the layout model (layout/, base/), which an engine reads layout.json into.
foreach(h vulkan/renderer.h image/image.h image/png.h scene/mesh.h scene/meshes.h scene/camera.h math/linalg.h)
  get_filename_component(sub ${h} DIRECTORY)
  install(FILES ${PROJECT_SOURCE_DIR}/runtime/${h} DESTINATION ${FENYX_RUNTIME_INCLUDEDIR}/${sub})
endforeach()
foreach(h base/language.h base/lights.h base/stage.h base/texture_sampling.h base/types.h layout/model.h layout/read_json.h
    layout/render_state.h)
  get_filename_component(sub ${h} DIRECTORY)
  install(FILES ${PROJECT_SOURCE_DIR}/${h} DESTINATION ${FENYX_RUNTIME_INCLUDEDIR}/${sub})
endforeach()

# --- The CMake package.
install(EXPORT fenyxTargets NAMESPACE fenyx:: FILE fenyxTargets.cmake DESTINATION ${FENYX_INSTALL_CMAKEDIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/fenyxConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cmake/fenyxConfig.cmake
  INSTALL_DESTINATION ${FENYX_INSTALL_CMAKEDIR}
  PATH_VARS FENYX_INSTALL_SCHEMADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/fenyxConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES
  ${PROJECT_BINARY_DIR}/cmake/fenyxConfig.cmake
  ${PROJECT_BINARY_DIR}/cmake/fenyxConfigVersion.cmake
  ${CMAKE_CURRENT_LIST_DIR}/FenyxMaterials.cmake
  DESTINATION ${FENYX_INSTALL_CMAKEDIR})

# --- pkg-config (fenyx.pc): the static libraries in link order; glslang, SPIRV-Tools, SPIRV-Cross, Vulkan,
# tinyobjloader and tinygltf come from their own .pc files (Requires).
# The prefix is found relative to the .pc file, so the install stays relocatable
# (cmake --install --prefix P decides the prefix after configuring).
file(RELATIVE_PATH FENYX_PC_PREFIX_FROM_PCDIR "/fenyx-prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/fenyx-prefix")
string(REGEX REPLACE "/$" "" FENYX_PC_PREFIX_FROM_PCDIR "${FENYX_PC_PREFIX_FROM_PCDIR}")
set(FENYX_PC_LIBDIR "\${prefix}/${CMAKE_INSTALL_LIBDIR}")
set(FENYX_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
get_filename_component(FENYX_PC_STB_DIR "${FENYX_STB_LIBRARY}" DIRECTORY)
configure_file(${CMAKE_CURRENT_LIST_DIR}/fenyx.pc.in ${PROJECT_BINARY_DIR}/cmake/fenyx.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/cmake/fenyx.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# --- Schemas and the embedding guide.
install(FILES ${PROJECT_SOURCE_DIR}/schemas/graph.schema.json ${PROJECT_SOURCE_DIR}/schemas/scene.schema.json
  ${PROJECT_SOURCE_DIR}/schemas/node.schema.json ${PROJECT_SOURCE_DIR}/schemas/material_instance.schema.json
  ${PROJECT_SOURCE_DIR}/schemas/instance_values.schema.json ${PROJECT_SOURCE_DIR}/schemas/variants.schema.json
  DESTINATION ${FENYX_INSTALL_SCHEMADIR})
install(FILES ${PROJECT_SOURCE_DIR}/docs/embedding.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
