// The smallest use of the fenyx library: compile a graph file, print its diagnostics or what an
// engine must bind. Built by scripts/test-install.sh with pkg-config alone:
//   c++ -std=c++17 compile_graph.cpp $(pkg-config --cflags --libs fenyx) -o compile_graph
// or with CMake: find_package(fenyx CONFIG REQUIRED) + target_link_libraries(t fenyx::compiler).
//   compile_graph GRAPH.json [OUT_DIR]   exit code 0, 1 (bad input) or 3, as `fenyx compile`
#include <fenyx/compiler.h>

#include <cstdio>
#include <fstream>
#include <string>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: compile_graph GRAPH.json [OUT_DIR]\n");
    return 2;
  }
  fenyx::api::CompileOptions options;                     // both targets, optimized,
  options.lights = fenyx::api::LightOptions::Dynamic(4);  // a loop over up to 4 lights of any type

  fenyx::api::CompileResult result = fenyx::api::compileFile(argv[1], options);
  std::fputs(result.formattedDiagnostics().c_str(), stderr);  // "FILE: /pointer: error: message"
  if (!result.ok()) return static_cast<int>(result.status);

  const fenyx::api::CompiledMaterial& m = *result.material;
  std::printf("%s: %zu + %zu SPIR-V words (GLSL path), entry points %s / %s\n", m.name.c_str(),
              m.glsl.vertex.spirv.size(), m.glsl.fragment.spirv.size(), m.layout.vertexEntryPoint.c_str(),
              m.layout.fragmentEntryPoint.c_str());
  for (const fenyx::api::UniformBlock& block : m.layout.uniformBlocks) {
    std::printf("  uniform block %s: set %u, binding %u, %u bytes\n", block.name.c_str(), block.set,
                block.binding, block.size);
    for (const fenyx::api::BlockMember& member : block.members)
      std::printf("    %-20s %-8s offset %3u\n", member.name.c_str(), member.typeName.c_str(), member.offset);
  }
  for (const fenyx::api::TextureBinding& t : m.layout.textures)
    std::printf("  texture %s: binding %u, sampler binding %u\n", t.name.c_str(), t.binding,
                t.samplerBinding);

  if (argc > 2) {  // the same files `fenyx compile GRAPH -o OUT_DIR --max-lights 4` writes
    for (const fenyx::api::OutputFile& f : m.files()) {
      std::ofstream out(std::string(argv[2]) + "/" + f.name, std::ios::binary);
      out << f.contents;
      if (!out) return 3;
    }
  }
  return 0;
}
