# The node library is data (nodes.json); it is embedded into the compiler as a string.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/nodes.json)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/nodes.json FENYX_STDLIB_NODES_JSON)
configure_file(stdlib_embed.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/stdlib_embed.cpp @ONLY)
add_library(fenyx_stdlib STATIC ${CMAKE_CURRENT_BINARY_DIR}/stdlib_embed.cpp)
