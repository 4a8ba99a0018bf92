// The CPU reference's tessellation stages: every triangle of the mesh cut into a uniform grid of
// N x N sub-triangles, each grid vertex moved along its normal by the displacement graph (the IR,
// interpreted) and given the displaced surface's normal, as the generated evaluation stage
// computes them (the same formulas: surfaceAt, central differences of half a segment in barycentric
// coordinates).
//
// The Vulkan tessellator cuts a triangle into concentric rings (its exact triangulation is left to
// the implementation), so the two tessellations place vertices differently: both sample the same
// displaced surface at the same resolution, and differ by the flatness of their sub-triangles. N is
// the factor rounded up (integer partitioning); with view-dependent LOD the CPU reference takes the
// largest factor any edge of the mesh gets, everywhere (finer than or as fine as the GPU).
#pragma once

#include <cstdint>
#include <vector>

#include "driver/compile.h"
#include "reference/interpreter.h"
#include "reference/raster.h"
#include "scene/scene.h"

namespace fenyx::reference {

// The grid size N for this scene.
uint32_t tessellationFactor(const TessellationConfig& t, const std::vector<RasterVertex>& vertices,
                            const std::vector<uint32_t>& indices, const math::Vec3& eye);

// vertices carry the vertex stage's varyings (world position, world normal, uv: 8 values);
// `displacement` is the displacement module's inputs (null: tessellation only). Replaces vertices
// and indices by the tessellated triangles, clip positions from viewProjection.
void tessellate(const TessellationConfig& t, const ShadingInputs* displacement,
                const math::Mat4& viewProjection, const math::Vec3& eye, std::vector<RasterVertex>& vertices,
                std::vector<uint32_t>& indices);

}  // namespace fenyx::reference
