# Benchmarks (bench/README.md): Google Benchmark binaries for the compiler's in-process stages and
# for the renderer, plus scripts that time the CLI against glslangValidator. Never part of ctest:
# timings are reported, not asserted. Configure with -DFENYX_BUILD_BENCH=ON.
option(FENYX_BUILD_BENCH "Build the benchmarks in bench/ (needs libbenchmark-dev)" OFF)

find_package(benchmark REQUIRED)

# The compiler: load, passes, layout, printers, glslang, spirv-opt, spirv-val, whole materials,
# the built-in symbol tables' first-use cost, and the node-count curve.
add_executable(fenyx_compile_bench compile_bench.cpp bench_graphs.cpp)
target_include_directories(fenyx_compile_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fenyx_compile_bench PRIVATE fenyx_compiler benchmark::benchmark)
fenyx_link_allocator(fenyx_compile_bench)
target_compile_definitions(fenyx_compile_bench PRIVATE FENYX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The renderer: instance, pipeline, frame and readback of fenyx's runtime, against a minimal
# hand-written Vulkan draw of the same mesh with the same SPIR-V and uniform bytes.
add_executable(fenyx_render_bench render_bench.cpp minimal_draw.cpp)
target_include_directories(fenyx_render_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(fenyx_render_bench PRIVATE fenyx_runtime benchmark::benchmark Vulkan::Vulkan)
target_compile_definitions(fenyx_render_bench PRIVATE FENYX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# bench/generate_graphs: writes the batch and scale graphs the CLI script times.
add_executable(fenyx_bench_graphs generate_graphs.cpp bench_graphs.cpp)
target_include_directories(fenyx_bench_graphs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(fenyx_bench_graphs PRIVATE FENYX_GRAPHS_TEXTURES="${PROJECT_SOURCE_DIR}/graphs/textures")
