// Metal Shading Language from the GLSL path's optimized SPIR-V, through SPIRV-Cross's C API (Debian's
// libspirv-cross-c-shared, 0.54.0). Every resource gets the Metal index the layout records
// (decideLayout: msl_buffer, msl_texture, msl_sampler), passed explicitly, so nothing depends on
// SPIRV-Cross's automatic numbering. docs/formats.md, "Metal (MSL)", has the rule.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "base/stage.h"
#include "layout/model.h"

namespace fenyx {

// MSL 2.1 (macOS 10.14 and iOS 12 and later), fixed here rather than left to SPIRV-Cross's default
// (1.2), so that another SPIRV-Cross cannot change the output by changing its default; every example
// converts at it (docs/formats.md, "Metal (MSL)").
inline constexpr uint32_t kMslVersionMajor = 2, kMslVersionMinor = 1;

// SPIRV-Cross renames `main` (a reserved name in Metal's C++) to this; it is the function an engine
// asks the MTLLibrary for.
inline constexpr const char* kMslEntryPoint = "main0";

// Whether Metal takes the stage here: vertex, fragment and compute. Metal has no geometry stage,
// and its tessellation (a compute kernel writing factors, then a post-tessellation vertex
// function) is not what fenyx's hull and domain stages are.
inline bool hasMslStage(Stage stage) {
  return stageInfo(stage).mslSource != nullptr;
}

struct MslResult {
  bool ok = false;
  std::string source;
  std::string error;  // SPIRV-Cross's message when !ok
};

// The stage's Metal source; the module must be the GLSL path's SPIR-V of a stage hasMslStage takes.
MslResult spirvToMsl(const std::vector<uint32_t>& spirv, Stage stage, const Layout& layout);

// "0.54.0": the SPIRV-Cross C API this was built against.
std::string spirvCrossVersion();

}  // namespace fenyx
