// The CPU reference's shader: interprets a material's IR for one fragment in double precision.
// It shares the loader and the IR with the compiler but none of the GLSL/HLSL printing, so a
// printer bug shows up as a pixel difference. It runs the IR before optimization, light blocks
// looped over the scene's lights, so the passes are checked by pixels too.
#pragma once

#include <array>
#include <vector>

#include "image/image.h"
#include "ir/ir.h"
#include "ir/ir_eval.h"
#include "math/linalg.h"
#include "reference/texture_sampler.h"

namespace fenyx::reference {

// One light as the light_field op reads it (formats-v1 section 2 values; type 0/1/2 as in the IR).
struct LightValues {
  double type = 0;
  math::Vec3 position{}, direction{0, 0, -1}, attenuation{1, 0, 0};
  math::Vec4 diffuse{1, 1, 1, 1}, specular{1, 1, 1, 1};
  double cosOuter = 0, cosInner = 1;
};

struct ShadingInputs {
  const ir::Module* module = nullptr;
  std::vector<std::array<double, kMaxValueComponents>> parameters;  // by parameter index (numeric ones)
  std::vector<const Image*> textures;                               // by parameter index (texture ones)
  std::vector<LightValues> lights;
  math::Vec3 eyePosition{};
  math::Vec4 ambientLight{0, 0, 0, 1};
  std::array<double, 2> viewportSize{};
  math::Vec3 cameraForward{0, 0, -1};
  double time = 0;
  // The frame's matrices (transform's steps read them): the object's world and normal matrices
  // and the camera's view matrix.
  math::Mat4 world = math::Mat4::identity(), normalMatrix = math::Mat4::identity(),
             view = math::Mat4::identity();
  // A double-sided material: on back faces the normal and the tangent frame turn around.
  bool doubleSided = false;
  const Image* sourceImage = nullptr;  // post-process: the rendered image
};

struct FragmentInputs {
  math::Vec3 worldPosition{}, worldNormal{};
  math::Vec3 faceNormal{}, barycentric{};  // per triangle (what a geometry stage computes)
  std::array<double, 2> uv{};
  math::Vec4 worldTangent{1, 0, 0, 1};  // xyz as interpolated, w the handedness (mirroring included)
  math::Vec4 color{1, 1, 1, 1};
  std::array<double, 2> uv1{};
  uint32_t pixelX = 0, pixelY = 0;  // the pixel shaded (a material's fragment or a post-process's)
  bool frontFacing = true;
};

// A 2x2 quad of fragments as a GPU shades them, lanes in the order (x, y), (x+1, y), (x, y+1),
// (x+1, y+1); helper lanes (outside the triangle or the target) are shaded but not written.
inline constexpr size_t kQuadLanes = 4;
using QuadColors = std::array<std::array<double, 4>, kQuadLanes>;

class Interpreter {
 public:
  explicit Interpreter(const ShadingInputs& inputs);
  // One fragment with no neighbours: a `sample` sees zero uv derivatives (mip level 0), as in a
  // displacement or a post-process.
  std::array<double, 4> shade(const FragmentInputs& fragment);
  // The four lanes of a quad evaluated in lockstep, each instruction on every lane before the next,
  // so that `sample` can take its uv derivatives across the quad: coarse, one pair per quad, from
  // lane 0 (d/dx = lane 1 - lane 0, d/dy = lane 2 - lane 0), as lavapipe (llvmpipe) computes the
  // level of detail once per quad from its top-left pixel.
  QuadColors shadeQuad(const std::array<FragmentInputs, kQuadLanes>& lanes);

 private:
  void runBlock(uint32_t block, const LightValues* light);
  ir::Value leaf(const ir::Inst& inst, const FragmentInputs& f, const LightValues* light) const;
  template <typename Vector>
  Vector turned(const FragmentInputs& f, Vector v) const;
  void sample(const ir::Inst& inst, ir::ValueId id);
  void derivative(const ir::Inst& inst, ir::ValueId id);  // ddx, ddy, fwidth

  const ShadingInputs& in_;
  std::vector<TextureSampler> samplers_;  // by parameter index (textures only; others unused)
  std::vector<size_t> samplerOf_;         // parameter index -> samplers_ index
  size_t laneCount_ = 1;
  const FragmentInputs* lanes_ = nullptr;
  std::array<std::vector<ir::Value>, kQuadLanes> values_;
};

}  // namespace fenyx::reference
