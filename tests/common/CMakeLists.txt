# fenyx_test_support: what several test suites need and no product code does: temporary folders,
# whole-file reads and writes, and child processes with captured output, a controlled environment
# and resource limits. Header: "test_common.h".
add_library(fenyx_test_support STATIC test_common.cpp)
target_include_directories(fenyx_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
