// The IR as text: ir::dump writes it, parseIr reads it back, so a pass can be tested on a module
// written by hand (IR in, IR out), as Tint tests its transforms.
//
//   %0: float3 = world_position
//   %1: float = constant [2]
//   %2: float3 = multiply %0, %1
//   %3: float4 = light_sum %5
//     %4: float3 = light_field position      (a light_sum's block, indented under it)
//     %5: float4 = combine %4, %1
//   output %3
//
// Value numbers must be 0..N-1, each defined once, the arena order of the module (a light_sum
// comes after its block's values). Parameters are declared by use (`parameter NAME`, type from the
// line); light_uniform reads `lightK.FIELD`, swizzle its components, light_field its field, fbm its
// octave count and noise (`octaves 4 perlin`).
#pragma once

#include <optional>
#include <string>

#include "ir/ir.h"

namespace fenyx::ir {

// The module, or nullopt with `error` naming the line.
std::optional<Module> parseIr(const std::string& text, std::string& error);

}  // namespace fenyx::ir
