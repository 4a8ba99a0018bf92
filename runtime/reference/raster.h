// Software triangle rasterizer of the CPU reference renderer. It follows the Vulkan rasterization rules
// (spec chapter "Rasterization") for a viewport (0, 0, W, H) with depth range [0, 1], no culling, no
// multisampling and depthClamp off, in double precision, so that its pixels can be compared with lavapipe's.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "image/image.h"
#include "layout/render_state.h"
#include "math/linalg.h"

namespace fenyx::reference {

// A vertex as the vertex shader would output it: clip-space position (Vulkan conventions: NDC y points
// down, 0 <= z <= w is visible) plus any number of varyings (the same count for all vertices).
struct RasterVertex {
  math::Vec4 clip;
  std::vector<double> varyings;
};

// The visible fragment of one pixel. `varyings` (perspective-correct) is valid only during the shade call.
struct Fragment {
  uint32_t x, y;  // pixel; sampled at its centre (x + 0.5, y + 0.5)
  double depth;   // framebuffer depth in [0, 1]
  const double* varyings;
  size_t varyingCount;
  // Whether its triangle is counter-clockwise in framebuffer coordinates (y down), the front face of
  // a pipeline with VK_FRONT_FACE_COUNTER_CLOCKWISE.
  bool frontFacing;
};

struct RasterTarget {
  uint32_t width, height;  // each at most kMaxTargetSize
  // The depth attachment, width * height values row by row: null for one of the draw's own, cleared
  // to 1.0; else the depth the draw starts from (earlier draws of the frame) and receives at its end.
  std::vector<double>* depth = nullptr;
};

struct RasterStats {
  size_t trianglesIn = 0;       // index triples read
  size_t trianglesClipped = 0;  // input triangles cut or dropped by clipping (0 <= z <= w, w > 0, guard band)
  size_t fragmentsShaded = 0;   // calls of `shade`: one per covered pixel
};

// A shader's rgba channel as the rasterizer stores it: clamped to [0,1] (NaN as 0), round to nearest.
uint8_t toUnorm8(double c);

// Largest width or height accepted; keeps the fixed-point edge functions far from int64 overflow.
inline constexpr uint32_t kMaxTargetSize = 1u << 16;

// Rasterizes an indexed triangle list. For every pixel, the visible fragment (depth test LESS against a
// depth buffer cleared to 1.0, so among equal depths the earlier triangle wins) is shaded exactly once by
// `shade`, which returns rgba in any range; the result is clamped to [0,1] (NaN becomes 0) and stored as
// 8-bit unorm with round-to-nearest into `color` (which the caller pre-fills with the background). If
// `coverage` is non-null it receives width*height bytes, 1 where a fragment was written.
// Triangles with a non-finite clip coordinate are dropped. Pixels are shaded in row-major order.
// Throws std::invalid_argument if `color` does not match `target`, the target is too large, the index count
// is not a multiple of 3 or the varying counts differ, and std::out_of_range for an index past the vertices.
RasterStats rasterize(const std::vector<RasterVertex>& vertices, const std::vector<uint32_t>& indices,
                      const RasterTarget& target,
                      const std::function<std::array<double, 4>(const Fragment&)>& shade, Image& color,
                      std::vector<uint8_t>* coverage = nullptr);

// The stored pixel after a fragment of colour `rgba` (any range) is written with `state`. An
// `srgbTarget` stores r, g and b sRGB-encoded: the stored value is decoded before blending and the
// result encoded, as an _SRGB attachment does (rgba itself is linear).
void writePixel(const RenderState& state, const std::array<double, 4>& rgba, uint8_t* pixel,
                bool srgbTarget = false);

// A triangle's 2x2 quad, as GPUs shade fragments (for derivatives): pixels (x, y), (x+1, y), (x, y+1),
// (x+1, y+1) with x and y even. `mask` bit i is set where lane i's pixel is visible and belongs to this
// triangle (it is written); the other lanes are helpers: their varyings are the same triangle's plane
// equations evaluated at their pixel centres (extrapolated, perspective-correct), also for a pixel
// past the target's edge. Valid only during the shade call.
struct FragmentQuad {
  uint32_t x, y;
  unsigned mask;
  std::array<double, 4> depth;            // framebuffer depth of each lane (helpers: extrapolated)
  std::array<const double*, 4> varyings;  // each lane's varyingCount values
  size_t varyingCount;
  bool frontFacing;  // the triangle's (see Fragment)
};
using QuadShader = std::function<std::array<std::array<double, 4>, 4>(const FragmentQuad&)>;

// rasterize() with the visible fragments shaded by quads: the same depth test, so every visible pixel
// is written once, by the same triangle and with the same varyings as rasterize() gives it. For each
// quad in row-major order, each triangle owning one of its pixels (in lane order of first ownership)
// shades the quad once; only the lanes in its mask are stored. fragmentsShaded counts written pixels.
//
// `state` (a material's render state, layout/render_state.h) culls back or front faces (front:
// counter-clockwise in framebuffer coordinates). Where it is not plain opaque with depth test and
// write, each triangle's quads are shaded as the triangle is drawn, in primitive order as the GPU
// does: a lane is written where the triangle covers it and it passes the depth test (LESS, if
// depthTest), unless a masked material's alpha is below the cutoff; it is blended with the stored
// pixel by the state's equations (writePixel) and its depth stored if depthWrite. fragmentsShaded
// then counts the lanes that passed the depth test. `srgbTarget`: see writePixel (blending only; for
// the others the shader encodes).
RasterStats rasterizeQuads(const std::vector<RasterVertex>& vertices, const std::vector<uint32_t>& indices,
                           const RasterTarget& target, const QuadShader& shade, Image& color,
                           std::vector<uint8_t>* coverage = nullptr, const RenderState& state = {},
                           bool srgbTarget = false);

}  // namespace fenyx::reference
