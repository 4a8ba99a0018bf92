// The optimization pipeline over the IR. Each pass is a free function that returns the rewritten
// module; names match --passes / dump flags.
#pragma once

#include <string>
#include <vector>

#include "../ir.h"

namespace fenyx::passes {

// Light type codes as the light_field 'type' reads them.
enum LightTypeCode { kDirectional = 0, kPoint = 1, kSpot = 2 };

// unroll-lights: replaces each light_sum by the sum over a fixed list of lights, reading
// light #i's values from the light block and its type as a constant.
ir::Module unrollLights(const ir::Module& m, const std::vector<int>& lightTypes);
// fold-constants: evaluates pure ops on constants, picks constant selects, and drops identities.
ir::Module foldConstants(const ir::Module& m);
// cse: one value per distinct (op, type, operands); a light block may reuse values of main.
ir::Module eliminateCommonSubexpressions(const ir::Module& m);
// dce: keeps only what the output needs.
ir::Module eliminateDeadCode(const ir::Module& m);

struct PipelineOptions {
  bool optimize = true;
  bool staticLights = false;
  std::vector<int> lightTypes;  // with staticLights
};

// The whole pipeline. Order: unroll first (it exposes constant light types to folding), fold
// before CSE (folding makes more values equal), DCE last (folding and CSE leave dead values).
ir::Module runPipeline(const ir::Module& m, const PipelineOptions& options);

}  // namespace fenyx::passes
