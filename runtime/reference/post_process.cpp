#include "reference/post_process.h"

#include <cmath>

#include "reference/interpreter.h"
#include "reference/raster.h"

namespace fenyx::reference {

Image postProcessCpu(const Image& rendered, const Material& post,
                     const std::vector<std::array<double, kMaxValueComponents>>& parameters) {
  ShadingInputs shading;
  shading.module = &post.module;
  shading.parameters = parameters;
  shading.sourceImage = &rendered;
  Interpreter interpreter(shading);
  Image out;
  out.width = rendered.width;
  out.height = rendered.height;
  out.rgba.resize(rendered.rgba.size());
  FragmentInputs pixel;
  for (uint32_t y = 0; y < rendered.height; ++y)
    for (uint32_t x = 0; x < rendered.width; ++x) {
      pixel.pixelX = x;
      pixel.pixelY = y;
      const std::array<double, 4> rgba = interpreter.shade(pixel);
      uint8_t* p = out.pixel(x, y);
      for (int c = 0; c < 4; ++c) p[c] = toUnorm8(rgba[size_t(c)]);
    }
  return out;
}

}  // namespace fenyx::reference
