# fenyx_gallery: `fenyx gallery`, a static web site of materials (gallery.h). The page's script and
# style and runtime/web/fenyx_webgl.js are embedded as strings (assets.cpp.in), so each page carries
# them inline and the binary needs no files beside it.
set(gallery_assets
  ${CMAKE_CURRENT_SOURCE_DIR}/gallery.js
  ${CMAKE_CURRENT_SOURCE_DIR}/gallery.css
  ${PROJECT_SOURCE_DIR}/runtime/web/fenyx_webgl.js)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${gallery_assets})
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/gallery.js FENYX_GALLERY_JS)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/gallery.css FENYX_GALLERY_CSS)
file(READ ${PROJECT_SOURCE_DIR}/runtime/web/fenyx_webgl.js FENYX_WEBGL_JS)
configure_file(assets.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/assets.cpp @ONLY)

add_library(fenyx_gallery STATIC
  gallery.cpp
  graph_sketch.cpp
  dot_layout.cpp
  node_preview.cpp
  graph_svg.cpp
  code_view.cpp
  live_view.cpp
  page.cpp
  html.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/assets.cpp)
target_include_directories(fenyx_gallery PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fenyx_gallery PUBLIC fenyx_runtime PRIVATE nlohmann_json::nlohmann_json)
