// SPIR-V from the generated sources: glslang's C++ API in-process for both front ends, then
// SPIRV-Tools validation and optimization, for a Vulkan 1.1 target (lavapipe and every current
// driver accept it; HLSL cbuffer offsets are explicit and 16-byte aligned, valid under any rules).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "layout.h"
#include "printer.h"

namespace fenyx {

struct SpirvResult {
  bool ok = false;
  std::vector<uint32_t> words;
  std::string log;  // glslang's or SPIRV-Tools' messages when !ok
  int errorLine = -1;  // 1-based line of the source that glslang rejected, when it says
};

// Calls glslang::InitializeProcess once per process (thread-safe) and finalizes at exit.
void initializeGlslang();

SpirvResult compileToSpirv(const std::string& source, Stage stage, Language language, bool optimize);

// spirv-val on a module (Vulkan 1.1 rules).
bool validateSpirv(const std::vector<uint32_t>& words, std::string& log);

std::string glslangVersion();

}  // namespace fenyx
