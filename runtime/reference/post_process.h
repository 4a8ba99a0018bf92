// The CPU reference of a post-process graph: its IR interpreted once per pixel of the rendered
// image, as the generated compute stage runs one invocation per pixel. It reads the image as the
// GPU reads the rgba8 target (byte / 255) and stores each result as the GPU stores to it (clamped to
// [0, 1], NaN as 0, rounded to the nearest byte).
#pragma once

#include <array>
#include <vector>

#include "driver/compile.h"
#include "image/image.h"

namespace fenyx::reference {

// `parameters` by parameter index (numeric parameters), as MaterialInputs::numbers.
Image postProcessCpu(const Image& rendered, const Material& post,
                     const std::vector<std::array<double, kMaxValueComponents>>& parameters);

}  // namespace fenyx::reference
