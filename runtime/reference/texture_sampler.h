// The CPU reference's texture unit: samples a texture parameter as Vulkan's "Texel Filtering" and
// "Texel Coordinate Systems" chapters do for its sampler (docs/formats.md, "Texture sampling"):
// wrap per axis on integer texel coordinates, nearest or linear filtering, sRGB texels decoded to
// linear before filtering, and with mipmaps trilinear filtering over the chain of
// image/mip_chain.h (the one the Vulkan path uploads), the level chosen from the uv derivatives.
#pragma once

#include <array>
#include <vector>

#include "base/texture_sampling.h"
#include "image/image.h"

namespace fenyx::reference {

// d(uv)/dx and d(uv)/dy across a 2x2 quad (interpreter.h says which differences); zero where no
// quad exists (a single fragment, a displacement), which selects level 0.
struct UvDerivatives {
  double dudx = 0, dvdx = 0, dudy = 0, dvdy = 0;
};

// The level of detail Vulkan's "Scale Factor Operation" gives: lambda = log2(rho), rho = max(rho_x,
// rho_y), rho_x = |(w du/dx, h dv/dx)| (the Euclidean length; the spec's reference form), for a
// level-0 size w x h. -infinity for zero derivatives.
double levelOfDetail(const UvDerivatives& d, uint32_t width, uint32_t height);

class TextureSampler {
 public:
  TextureSampler(const Image& level0, const TextureSampling& sampling);
  // rgba in [0, 1] (linear values for an srgb texture).
  std::array<double, 4> sample(double u, double v, const UvDerivatives& d) const;

 private:
  std::array<double, 4> sampleLevel(const Image& level, double u, double v) const;

  const Image& level0_;
  TextureSampling s_;
  std::vector<Image> chain_;  // levels 1.. (empty without mipmaps)
};

}  // namespace fenyx::reference
