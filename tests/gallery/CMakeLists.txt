# gallery_tests: `fenyx gallery` end to end. The CLI writes the gallery of graphs/ (and of a graph
# with errors); Debian's Chromium opens each page from file:// (tests/web/driver.js gallery) and
# reports what it shows and does. The tests check it against the graphs themselves and the
# generated code's own comments. A screenshot per page is left in the build folder (gallery/).
# Without Chromium, puppeteer-core or Graphviz's dot they skip, saying which is missing.
find_program(FENYX_NODE node)
if(NOT FENYX_NODE)
  set(FENYX_NODE node)
endif()
add_executable(gallery_tests gallery_test.cpp preview_budget_test.cpp)
target_link_libraries(gallery_tests PRIVATE fenyx_gallery fenyx_test_support nlohmann_json::nlohmann_json
  GTest::gtest_main)
target_compile_definitions(gallery_tests PRIVATE
  FENYX_NODE="${FENYX_NODE}"
  FENYX_SOURCE_DIR="${FENYX_SOURCE_DIR}"
  FENYX_GALLERY_SHOTS="${CMAKE_CURRENT_BINARY_DIR}/gallery"
  FENYX_CLI="$<TARGET_FILE:fenyx>")
add_dependencies(gallery_tests fenyx)
# One ctest test: every case reads the one browser run over the gallery (the driver opens all pages
# in one Chromium), which a process per case would repeat 18 times (174 s summed in CI).
add_test(NAME gallery_tests COMMAND gallery_tests)
set_tests_properties(gallery_tests PROPERTIES TIMEOUT 300)
