// The compiler's half of the binding layout: decideLayout chooses every resource the shaders
// declare, once, and both printers and the layout.json writer (layout/model.h) read that one
// choice, so the GLSL and HLSL paths cannot disagree.
#pragma once

#include <cstdint>
#include <string>

#include "ir/ir.h"
#include "layout/model.h"

namespace fenyx {

// The model numbers varyings by location without the IR; they must be the IR's.
static_assert(kWorldPositionVarying == int(ir::Varying::WorldPosition) &&
              kWorldNormalVarying == int(ir::Varying::WorldNormal) && kUvVarying == int(ir::Varying::Uv) &&
              kFaceNormalVarying == int(ir::Varying::FaceNormal) &&
              kBarycentricVarying == int(ir::Varying::Barycentric) &&
              kWorldTangentVarying == int(ir::Varying::WorldTangent) &&
              kColorVarying == int(ir::Varying::Color) && kUv1Varying == int(ir::Varying::Uv1) &&
              kVaryingCount == int(ir::Varying::Count));

// The symbol of a parameter in generated code: a prefix keeps it clear of every keyword and
// built-in of both languages.
std::string parameterSymbol(const std::string& name);

// `displacement`: a displaced material's displacement module (optimized), else null.
Layout decideLayout(const ir::Module& optimized, const LightConfig& lights,
                    const ir::Module* displacement = nullptr, const TessellationConfig& tessellation = {},
                    double spriteSize = 0);

// The light block member and component that hold a light field (for the printers).
struct LightFieldSlot {
  const char* member;
  const char* swizzle;  // "" for a whole float4
};
LightFieldSlot lightFieldSlot(uint32_t field);

}  // namespace fenyx
