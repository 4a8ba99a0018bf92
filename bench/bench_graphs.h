// Graph documents the benchmarks compile: a batch of distinct, realistic materials and large
// graphs of a given node count. Shared by the Google Benchmark binary and fenyx_bench_graphs,
// which writes them to files for the CLI script.
#pragma once

#include <string>

namespace fenyx::bench {

// Material #index of a batch (any index >= 0): one of four shapes taken from graphs/ (phong with
// parameters, a procedural checker into phong, toon custom lighting with light_sum, textured phong)
// with index-dependent constants, so no two indices give the same shader. textureDir holds
// checker.png and specular_mask.png (graphs/textures).
std::string batchMaterial(int index, const std::string& textureDir);

// A graph of exactly `nodes` nodes (>= 8) that nothing folds away: a chain in which every link
// mixes the previous value with the interpolated inputs through multiply, add, sin and lerp, fed
// into phong's diffuse colour. Every node is live, so the shader has about one statement per node.
std::string scaleGraph(int nodes);

}  // namespace fenyx::bench
