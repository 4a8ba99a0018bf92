#include <algorithm>

#include "passes.h"

namespace fenyx::passes {

const std::vector<Pass>& allPasses() {
  static const std::vector<Pass> passes = {
      {"unroll-lights", "static lights: each light_sum becomes the sum over the scene's lights",
       [](const ir::Module& m, const PipelineOptions& o) { return unrollLights(m, o.lightTypes); }},
      {"fold-constants", "evaluates pure ops on constants, picks constant selects, drops identities",
       [](const ir::Module& m, const PipelineOptions&) { return foldConstants(m); }},
      {"cse", "one value per distinct (op, type, operands)",
       [](const ir::Module& m, const PipelineOptions&) { return eliminateCommonSubexpressions(m); }},
      {"dce", "keeps only what the output needs",
       [](const ir::Module& m, const PipelineOptions&) { return eliminateDeadCode(m); }},
  };
  return passes;
}

const Pass* findPass(std::string_view name) {
  for (const Pass& p : allPasses())
    if (p.name == name) return &p;
  return nullptr;
}

std::vector<std::string> defaultPassNames(const PipelineOptions& options) {
  std::vector<std::string> names;
  if (options.staticLights) names.push_back("unroll-lights");
  if (options.optimize) names.insert(names.end(), {"fold-constants", "cse", "fold-constants"});
  names.push_back("dce");
  return names;
}

std::string checkPassList(const std::vector<std::string>& names, const PipelineOptions& options) {
  for (const std::string& n : names)
    if (!findPass(n)) {
      std::string known;
      for (const Pass& p : allPasses()) known += (known.empty() ? "" : ", ") + std::string(p.name);
      return "unknown pass '" + n + "' (passes: " + known + ")";
    }
  const auto unrolls = std::count(names.begin(), names.end(), "unroll-lights");
  if (options.staticLights && (unrolls != 1 || names.front() != "unroll-lights"))
    return "with static lights the pass list must start with unroll-lights, once";
  if (!options.staticLights && unrolls)
    return "unroll-lights needs static lights (--scene, or render --lights static)";
  return "";
}

ir::Module runPasses(const ir::Module& m, const std::vector<std::string>& names,
                     const PipelineOptions& options, const PassObserver& afterEach) {
  ir::Module current = m;
  for (const std::string& name : names) {
    current = findPass(name)->run(current, options);
    if (afterEach) afterEach(name, current);
  }
  return current;
}

ir::Module runPipeline(const ir::Module& m, const PipelineOptions& options) {
  return runPasses(m, defaultPassNames(options), options);
}

}  // namespace fenyx::passes
