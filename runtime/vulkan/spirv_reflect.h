// Just enough SPIR-V reading to check a module against the layout before Vulkan sees it: that the
// entry point the layout names exists for the stage, and which input locations a vertex shader
// reads, and a compute shader's work group size. A missing entry point would otherwise crash some
// drivers, an attribute the shader ignores draws a validation performance warning, and a work group
// size other than the one the dispatch was sized for would leave pixels unwritten.
#pragma once

#include <array>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "base/stage.h"

namespace fenyx::vk {

struct SpirvEntryPoint {
  std::set<uint32_t> inputLocations;  // Location decorations of the entry point's Input variables
  // The entry point's LocalSize execution mode; all 0 when it has none (not compute, or LocalSizeId).
  std::array<uint32_t, 3> localSize{0, 0, 0};
};

// Finds entry point `name` of the given stage; false with a one-line *error when the module is
// malformed or lacks it.
bool reflectEntryPoint(const std::vector<uint32_t>& code, Stage stage, const std::string& name,
                       SpirvEntryPoint* out, std::string* error);

}  // namespace fenyx::vk
