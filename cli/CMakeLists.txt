add_executable(fenyx main.cpp compile_command.cpp render_command.cpp export_web_command.cpp import_command.cpp
  gallery_command.cpp compile_instances.cpp output_files.cpp http_cache_store.cpp curl_library.cpp)
target_compile_definitions(fenyx PRIVATE FENYX_VERSION="${PROJECT_VERSION}")
target_include_directories(fenyx PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/runtime)
# libcurl only here: the remote compile cache is the CLI's (http_cache_store.h). Its header at build
# time; the library itself is loaded when a run uses a remote cache (curl_library.h says why).
find_package(CURL REQUIRED)
target_include_directories(fenyx PRIVATE ${CURL_INCLUDE_DIRS})
target_link_libraries(fenyx PRIVATE fenyx_compiler fenyx_runtime fenyx_import fenyx_gallery CLI11::CLI11 ${CMAKE_DL_LIBS})
# The CLI lives at build/fenyx (formats-v1 section 3).
set_target_properties(fenyx PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
fenyx_link_allocator(fenyx)
