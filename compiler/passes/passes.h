// The optimization pipeline over the IR. Each pass is a free function that returns the rewritten
// module, registered under the name that `fenyx compile --passes` and `--dump-ir` use.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "base/lights.h"
#include "ir/ir.h"

namespace fenyx::passes {

// unroll-lights: replaces each light_sum by the sum over a fixed list of lights, reading
// light #i's values from the light block and its type as a constant.
ir::Module unrollLights(const ir::Module& m, const std::vector<LightType>& lightTypes);
// fold-constants: evaluates pure ops on constants, picks constant selects, and drops identities.
ir::Module foldConstants(const ir::Module& m);
// cse: one value per distinct (op, type, operands); a light block may reuse values of main.
ir::Module eliminateCommonSubexpressions(const ir::Module& m);
// dce: keeps only what the output needs.
ir::Module eliminateDeadCode(const ir::Module& m);

struct PipelineOptions {
  bool optimize = true;
  bool staticLights = false;
  std::vector<LightType> lightTypes;  // with staticLights: light #i's type
};

// A named pass, as `fenyx compile --passes` and --dump-ir name it.
struct Pass {
  std::string_view name;
  std::string_view summary;
  ir::Module (*run)(const ir::Module& m, const PipelineOptions& options);
};
const std::vector<Pass>& allPasses();
const Pass* findPass(std::string_view name);

// The passes compile runs: unroll-lights first when lights are static (it exposes constant light
// types to folding), fold before CSE (folding makes more values equal) and again after it (CSE
// makes more operands constant-equal), DCE last (folding and CSE leave dead values).
std::vector<std::string> defaultPassNames(const PipelineOptions& options);

// Why `names` cannot be run with these options ("" when it can): a static-light module must be
// unrolled exactly once, before anything else, and a dynamic-light one never.
std::string checkPassList(const std::vector<std::string>& names, const PipelineOptions& options);

// Runs the named passes in order; `afterEach`, when set, sees the module after each one.
using PassObserver = std::function<void(std::string_view pass, const ir::Module& m)>;
ir::Module runPasses(const ir::Module& m, const std::vector<std::string>& names,
                     const PipelineOptions& options, const PassObserver& afterEach = nullptr);

// runPasses with defaultPassNames(options).
ir::Module runPipeline(const ir::Module& m, const PipelineOptions& options);

}  // namespace fenyx::passes
