// Budgets: one per kind of work whose cost is not bounded by its input's size alone, each checked
// before that work starts and refused with a diagnostic naming the budget (exit 1). Documented in
// docs/reliability.md (section 3, Limits, and section 8); tests/reliability/budget_test.cpp.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "backend/decide_layout.h"
#include "ir/ir.h"

namespace fenyx::budgets {

// IR instructions of one module: after the standard library's ops are expanded (build_ir), and
// after static lights are unrolled (each light_sum block once per light). Two per node at the node
// limit (200,000), so that a 100,000-node graph of ops that expand to two instructions compiles
// (issue 17 target 4: bench/README.md, "Scale"); the passes, the printers, glslang and spirv-opt
// take time and memory in proportion (docs/reliability.md section 3 measures both).
inline constexpr uint64_t kMaxIrInstructions = 400000;

// Triangles the tessellation stages make: the mesh's triangles x N^2, N the largest factor the
// graph allows (its factor, or its LOD max), rounded up. 2^22 is the built-in sphere (4,096
// triangles) at factor 32; the CPU reference takes about 105 bytes and 7 microseconds per one.
inline constexpr uint64_t kMaxTessellatedTriangles = uint64_t(1) << 22;

// Decoded texels of all of a scene's textures together (RGBA8, 4 bytes each: 256 MiB), checked
// from each PNG's IHDR before it is decoded. One 8192 x 8192 texture, or many smaller ones.
inline constexpr uint64_t kMaxSceneTexels = uint64_t(1) << 26;

// Peak memory of a CPU render per pixel of the image, as measured by
// tests/reliability/budget_test.cpp (to within a quarter): the depth pre-pass's depth (8 bytes)
// and front triangle (4), the image (4) and the coverage mask (1). The scene limits bound the
// image (16384 x 16384 at most: 4.25 GiB), so this bounds a render's memory with the mesh's.
inline constexpr uint64_t kCpuRenderBytesPerPixel = 17;

// Work of a CPU render (`render --via cpu`), in IR instructions interpreted: the material's
// fragment instructions (each light_sum block once per light) for every pixel of the image (the
// depth pre-pass shades each pixel's front fragment once, at most), the post-process graph's for
// every pixel, and the displacement's for every vertex tessellation makes (3 per triangle at
// most). 2^36 is a 16384 x 16384 image with 256 instructions a pixel; the interpreter does about
// 40 million a second on the development machine, so that is some 30 minutes (the example scenes
// need at most a few tens of millions, the largest test scene, 16384 x 16384 with
// the seed material and one light, about 24 billion).
inline constexpr uint64_t kMaxCpuRenderWork = uint64_t(1) << 36;

// Variants of one material (docs/formats.md, "Static switches and variants"): the combinations of
// its static parameters' values that one compile builds, each a full compile of the material. The
// count is a product, so a few enums go far: checked from the declarations before any is built.
inline constexpr uint64_t kMaxVariants = 256;

// a + b, or UINT64_MAX where that overflows: how work figures add up.
uint64_t saturatingAdd(uint64_t a, uint64_t b);

struct CpuRenderWork {
  uint64_t pixels = 0;
  uint64_t fragmentInstructions = 0;  // after unrolling the light_sum blocks for the scene's lights
  uint64_t postInstructions = 0;      // 0 without a post-process graph
  uint64_t displacedVertices = 0;     // 0 without displacement
  uint64_t displacementInstructions = 0;
};
// The figure kMaxCpuRenderWork bounds (saturating).
uint64_t cpuRenderWork(const CpuRenderWork& w);
// A diagnostic message when a CPU render of `w` is over kMaxCpuRenderWork.
std::optional<std::string> cpuRenderOverBudget(const CpuRenderWork& w);
// Triangles after tessellating `meshTriangles` by `t` (the mesh's own without tessellation).
uint64_t tessellatedTriangles(const TessellationConfig& t, uint64_t meshTriangles);

// The instructions `m` has after static-light unrolling with `lightCount` lights: each light_sum
// block's instructions once per light (nested blocks multiply), the others once. Saturates.
uint64_t unrolledInstructionCount(const ir::Module& m, uint64_t lightCount);
// The same count with each instruction weighed by what the CPU interpreter spends on it
// (ir::interpretationCost: 1 but for the noise ops, which run a lattice loop): the figure
// CpuRenderWork's instruction counts take.
uint64_t unrolledCpuWork(const ir::Module& m, uint64_t lightCount);

// A diagnostic message when `m` (straight from build_ir) is over kMaxIrInstructions.
std::optional<std::string> irOverBudget(const ir::Module& m);
// A diagnostic message when compiling `m` for `lights` would unroll it past kMaxIrInstructions.
std::optional<std::string> unrolledOverBudget(const ir::Module& m, const LightConfig& lights);
// A diagnostic message when `meshTriangles` tessellated by `t` are over kMaxTessellatedTriangles.
std::optional<std::string> tessellationOverBudget(const TessellationConfig& t, uint64_t meshTriangles);

}  // namespace fenyx::budgets
