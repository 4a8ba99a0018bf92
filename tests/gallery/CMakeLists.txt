# gallery_tests: `fenyx gallery` end to end. The CLI writes the gallery of graphs/ (and of a graph
# with errors); Debian's Chromium opens each page from file:// (tests/web/driver.js gallery) and
# reports what it shows and does. The tests check it against the graphs themselves and the
# generated code's own comments. A screenshot per page is left in the build folder (gallery/).
# Without Chromium, puppeteer-core or Graphviz's dot they skip, saying which is missing.
find_program(FENYX_NODE node)
if(NOT FENYX_NODE)
  set(FENYX_NODE node)
endif()
add_executable(gallery_tests gallery_test.cpp)
target_link_libraries(gallery_tests PRIVATE fenyx_test_support nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(gallery_tests PRIVATE
  FENYX_NODE="${FENYX_NODE}"
  FENYX_SOURCE_DIR="${FENYX_SOURCE_DIR}"
  FENYX_GALLERY_SHOTS="${CMAKE_CURRENT_BINARY_DIR}/gallery"
  FENYX_CLI="$<TARGET_FILE:fenyx>")
add_dependencies(gallery_tests fenyx)
gtest_discover_tests(gallery_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
