// The CPU reference renderer: the scene's vertex stage in double precision, the Vulkan-rules
// rasterizer, and the IR interpreter per fragment. Independent of the GLSL and HLSL printers.
#pragma once

#include <vector>

#include "driver/compile.h"
#include "image/image.h"
#include "inputs/material_inputs.h"
#include "scene/scene.h"

namespace fenyx::reference {

// One object as the CPU reference draws it: the scene's object, its material and that material's
// inputs in this object.
struct CpuObject {
  const SceneObject* object = nullptr;
  const Material* material = nullptr;
  const MaterialInputs* inputs = nullptr;
};

// Renders `objects` in the order given (render.h orders a scene's: opaque ones first) into one
// image over one depth buffer, as one render pass of the GPU paths; `coverage` (optional) gets 1
// where any object covers a pixel.
Image renderCpu(const Scene& scene, const std::vector<CpuObject>& objects,
                std::vector<uint8_t>* coverage = nullptr);

// A scene's first object alone (a scene of the single-object form).
Image renderCpu(const Scene& scene, const Material& material, const MaterialInputs& inputs,
                std::vector<uint8_t>* coverage = nullptr);

}  // namespace fenyx::reference
