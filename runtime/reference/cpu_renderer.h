// The CPU reference renderer: the scene's vertex stage in double precision, the Vulkan-rules
// rasterizer, and the IR interpreter per fragment. Independent of the GLSL and HLSL printers.
#pragma once

#include <vector>

#include "driver/compile.h"
#include "image/image.h"
#include "inputs/material_inputs.h"
#include "scene/scene.h"

namespace fenyx::reference {

// Renders `scene` with `material`; `coverage` (optional) gets 1 where the mesh covers a pixel.
Image renderCpu(const Scene& scene, const Material& material, const MaterialInputs& inputs,
                std::vector<uint8_t>* coverage = nullptr);

}  // namespace fenyx::reference
