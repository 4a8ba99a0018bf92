// `fenyx compile` of material instances: the graphs a batch compiles (each instance's base once,
// however many instances and graph arguments name it) and each instance's NAME.instance.json.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "driver/instance.h"

namespace fenyx::cli {

struct InstanceJob {
  std::string file;  // the command-line argument
  DiagnosticList diags;
  std::optional<MaterialInstance> instance;  // nullopt after errors
  size_t unit = 0;                           // the index of its base in CompileUnits::graphs
};

struct CompileUnits {
  // What is compiled: every graph argument in order, then each base not among them (by canonical
  // path), once.
  std::vector<std::string> graphs;
  std::vector<InstanceJob> instances;  // in command-line order
};

// Loads every instance argument (and its base, to check the instance against it).
CompileUnits planCompileUnits(const std::vector<std::string>& arguments, const PathPolicy& paths);

}  // namespace fenyx::cli
