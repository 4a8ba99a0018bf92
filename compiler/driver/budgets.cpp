#include "driver/budgets.h"

#include <cmath>
#include <vector>

#include "ir/noise.h"

namespace fenyx::budgets {

uint64_t saturatingAdd(uint64_t a, uint64_t b) {
  return b > UINT64_MAX - a ? UINT64_MAX : a + b;
}

namespace {

uint64_t saturatingMultiply(uint64_t a, uint64_t b) {
  if (a != 0 && b > UINT64_MAX / a) return UINT64_MAX;
  return a * b;
}

}  // namespace

namespace {

// Sums weigh(instruction) over `m`, each light_sum block's once per light.
template <typename Weigh>
uint64_t unrolledSum(const ir::Module& m, uint64_t lightCount, Weigh weigh) {
  // A block's multiplier: one for the main block, the light count times its owner's block's for a
  // light_sum block. Owners come before the blocks they own only by convention, so the chain is
  // followed for each block (its depth is the nesting of light_sums, a handful at most).
  uint64_t total = 0;
  for (size_t b = 0; b < m.blocks.size(); ++b) {
    uint64_t times = 1;
    size_t block = b, steps = 0;
    while (m.blocks[block].owner != ir::kNone && steps++ < m.blocks.size()) {
      times = saturatingMultiply(times, lightCount);
      block = m.at(m.blocks[block].owner).block;
    }
    uint64_t weight = 0;
    for (ir::ValueId v : m.blocks[b].insts) weight = saturatingAdd(weight, weigh(m.at(v)));
    total = saturatingAdd(total, saturatingMultiply(times, weight));
  }
  return total;
}

}  // namespace

uint64_t unrolledInstructionCount(const ir::Module& m, uint64_t lightCount) {
  return unrolledSum(m, lightCount, [](const ir::Inst&) { return uint64_t(1); });
}

uint64_t unrolledCpuWork(const ir::Module& m, uint64_t lightCount) {
  return unrolledSum(m, lightCount, [&](const ir::Inst& inst) { return ir::interpretationCost(inst, m); });
}

std::optional<std::string> irOverBudget(const ir::Module& m) {
  if (m.insts.size() <= kMaxIrInstructions) return std::nullopt;
  return "the graph expands to " + std::to_string(m.insts.size()) +
         " IR instructions (its nodes with the standard library's ops expanded), over the budget of " +
         std::to_string(kMaxIrInstructions);
}

std::optional<std::string> unrolledOverBudget(const ir::Module& m, const LightConfig& lights) {
  if (lights.dynamic) return std::nullopt;  // one loop over the light array: nothing is repeated
  const uint64_t count = unrolledInstructionCount(m, lights.staticTypes.size());
  if (count <= kMaxIrInstructions) return std::nullopt;
  return "with " + std::to_string(lights.staticTypes.size()) +
         " static lights, unrolling the light_sum blocks would make " + std::to_string(count) +
         " IR instructions, over the budget of " + std::to_string(kMaxIrInstructions) +
         "; use dynamic lights (compile without --scene, render --via glsl|hlsl --lights dynamic) or "
         "fewer lights";
}

uint64_t tessellatedTriangles(const TessellationConfig& t, uint64_t meshTriangles) {
  if (!t.enabled) return meshTriangles;
  const uint64_t n = uint64_t(std::ceil(std::max(1.0, t.lod ? t.maxFactor : t.factor)));
  return saturatingMultiply(meshTriangles, n * n);
}

uint64_t cpuRenderWork(const CpuRenderWork& w) {
  const uint64_t perPixel = saturatingAdd(w.fragmentInstructions, w.postInstructions);
  return saturatingAdd(saturatingMultiply(w.pixels, perPixel),
                       saturatingMultiply(w.displacedVertices, w.displacementInstructions));
}

std::optional<std::string> cpuRenderOverBudget(const CpuRenderWork& w) {
  const uint64_t work = cpuRenderWork(w);
  if (work <= kMaxCpuRenderWork) return std::nullopt;
  std::string parts = std::to_string(w.pixels) + " pixels x " + std::to_string(w.fragmentInstructions) +
                      " fragment instructions";
  if (w.postInstructions)
    parts += " (+ " + std::to_string(w.postInstructions) + " of the post-process graph)";
  if (w.displacedVertices)
    parts += " + " + std::to_string(w.displacedVertices) + " tessellated vertices x " +
             std::to_string(w.displacementInstructions) + " displacement instructions";
  return "a CPU render of this scene would interpret " + std::to_string(work) + " IR instructions (" + parts +
         "; light_sum blocks once per light), over the budget of " + std::to_string(kMaxCpuRenderWork) +
         "; use a smaller image, a smaller graph or fewer lights, or render on the GPU (--via glsl)";
}

std::optional<std::string> tessellationOverBudget(const TessellationConfig& t, uint64_t meshTriangles) {
  if (!t.enabled) return std::nullopt;
  const uint64_t n = uint64_t(std::ceil(std::max(1.0, t.lod ? t.maxFactor : t.factor)));
  const uint64_t triangles = tessellatedTriangles(t, meshTriangles);
  if (triangles <= kMaxTessellatedTriangles) return std::nullopt;
  return "tessellating the mesh's " + std::to_string(meshTriangles) + " triangles with factor " +
         std::to_string(n) + " would make " + std::to_string(triangles) + " triangles, over the budget of " +
         std::to_string(kMaxTessellatedTriangles) + "; use a lower factor or a smaller mesh";
}

}  // namespace fenyx::budgets
