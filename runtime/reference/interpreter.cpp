#include "reference/interpreter.h"

#include <algorithm>
#include <cmath>

#include "ir/op_table.h"

namespace fenyx::reference {

namespace {

ir::Value vec3(const math::Vec3& v) {
  ir::Value r;
  r.v = {v[0], v[1], v[2], 0};
  return r;
}

ir::Value vec4(const math::Vec4& v) {
  ir::Value r;
  std::copy(v.begin(), v.end(), r.v.begin());
  return r;
}

ir::Value vec2(double x, double y) {
  ir::Value r;
  r.v[0] = x;
  r.v[1] = y;
  return r;
}

// A matrix as ir::Value holds it: its columns one after another.
ir::Value matrix(const math::Mat4& m) {
  ir::Value r;
  for (int c = 0; c < 4; ++c)
    for (int row = 0; row < 4; ++row) r.v[size_t(c * 4 + row)] = m.at(row, c);
  return r;
}

ir::Value scalar(double x) {
  ir::Value r;
  r.v[0] = x;
  return r;
}

// The output's four components (a Value has room for a matrix).
std::array<double, 4> rgba(const ir::Value& v) {
  return {v.v[0], v.v[1], v.v[2], v.v[3]};
}

}  // namespace

Interpreter::Interpreter(const ShadingInputs& inputs) : in_(inputs) {
  for (std::vector<ir::Value>& lane : values_) lane.resize(inputs.module->insts.size());
  // One texture unit per texture parameter, with its mip chain built once per render.
  const std::vector<ir::Parameter>& params = inputs.module->parameters;
  samplerOf_.assign(params.size(), 0);
  samplers_.reserve(params.size());
  for (size_t i = 0; i < params.size() && i < inputs.textures.size(); ++i)
    if (inputs.textures[i] != nullptr) {
      samplerOf_[i] = samplers_.size();
      samplers_.emplace_back(*inputs.textures[i], params[i].sampling);
    }
}

// As the generated fragment stage: a double-sided material's back faces see these negated.
template <typename Vector>
Vector Interpreter::turned(const FragmentInputs& f, Vector v) const {
  if (in_.doubleSided && !f.frontFacing)
    for (double& c : v) c = -c;
  return v;
}

ir::Value Interpreter::leaf(const ir::Inst& inst, const FragmentInputs& f, const LightValues* light) const {
  switch (inst.op) {
    case ir::Op::Constant: {
      ir::Value r;
      std::copy(inst.value.begin(), inst.value.end(), r.v.begin());
      return r;
    }
    case ir::Op::Parameter: {
      ir::Value r;
      r.v = in_.parameters[inst.index];
      return r;
    }
    case ir::Op::Texture:
      return {};
    case ir::Op::Uv:
      return vec2(f.uv[0], f.uv[1]);
    case ir::Op::WorldPosition:
      return vec3(f.worldPosition);
    case ir::Op::InterpolatedNormal:
      return vec3(turned(f, f.worldNormal));
    case ir::Op::FaceNormal:
      return vec3(turned(f, f.faceNormal));
    case ir::Op::Barycentric:
      return vec3(f.barycentric);
    case ir::Op::InterpolatedTangent:
      return vec4(turned(f, f.worldTangent));
    case ir::Op::VertexColor:
      return vec4(f.color);
    case ir::Op::Uv1:
      return vec2(f.uv1[0], f.uv1[1]);
    case ir::Op::PixelCoord:
      return vec2(f.pixelX + 0.5, f.pixelY + 0.5);
    case ir::Op::ImageSize:
      return vec2(double(in_.sourceImage->width), double(in_.sourceImage->height));
    case ir::Op::EyePosition:
      return vec3(in_.eyePosition);
    case ir::Op::AmbientLight:
      return vec4(in_.ambientLight);
    case ir::Op::FragCoord:
      return vec2(f.pixelX + 0.5, f.pixelY + 0.5);
    case ir::Op::FrontFacing:
      return scalar(f.frontFacing ? 1.0 : 0.0);
    case ir::Op::ViewportSize:
      return vec2(in_.viewportSize[0], in_.viewportSize[1]);
    case ir::Op::CameraForward:
      return vec3(in_.cameraForward);
    case ir::Op::Time:
      return scalar(in_.time);
    case ir::Op::FrameWorld:
      return matrix(in_.world);
    case ir::Op::FrameWorldInverse:
      return matrix(math::affineInverse(in_.world));
    case ir::Op::FrameNormalMatrix:
      return matrix(in_.normalMatrix);
    case ir::Op::FrameView:
      return matrix(in_.view);
    case ir::Op::FrameViewInverse:
      return matrix(math::affineInverse(in_.view));
    case ir::Op::LightField:
    case ir::Op::LightUniform: {
      const LightValues& l = inst.op == ir::Op::LightField ? *light : in_.lights[inst.index];
      switch (LightField(inst.op == ir::Op::LightField ? inst.index : inst.field)) {
        case LightField::Type:
          return scalar(l.type);
        case LightField::Position:
          return vec3(l.position);
        case LightField::Direction:
          return vec3(l.direction);
        case LightField::Diffuse:
          return vec4(l.diffuse);
        case LightField::Specular:
          return vec4(l.specular);
        case LightField::Attenuation:
          return vec3(l.attenuation);
        case LightField::CosOuter:
          return scalar(l.cosOuter);
        case LightField::CosInner:
          return scalar(l.cosInner);
      }
      return {};
    }
    default:
      return {};
  }
}

void Interpreter::sample(const ir::Inst& inst, ir::ValueId id) {
  const ir::Inst& tex = in_.module->insts[inst.args[0]];
  const std::vector<ir::Value>* uv = values_.data();
  UvDerivatives d;
  if (laneCount_ == kQuadLanes) {
    const ir::Value &a = uv[0][inst.args[1]], &right = uv[1][inst.args[1]], &below = uv[2][inst.args[1]];
    d = {right.v[0] - a.v[0], right.v[1] - a.v[1], below.v[0] - a.v[0], below.v[1] - a.v[1]};
  }
  const TextureSampler& sampler = samplers_[samplerOf_[tex.index]];
  for (size_t l = 0; l < laneCount_; ++l) {
    const ir::Value& at = uv[l][inst.args[1]];
    ir::Value r;
    const std::array<double, 4> texel = sampler.sample(at.v[0], at.v[1], d);
    std::copy(texel.begin(), texel.end(), r.v.begin());
    values_[l][id] = r;
  }
}

void Interpreter::derivative(const ir::Inst& inst, ir::ValueId id) {
  // Fine derivatives: d/dx within each row of the quad (lane 1 - lane 0 for the top row, 3 - 2 for
  // the bottom), d/dy within each column (2 - 0, 3 - 1), both lanes of a pair getting the same
  // difference. A single fragment (no quad) has none: 0.
  if (laneCount_ != kQuadLanes) {
    values_[0][id] = ir::Value{};
    return;
  }
  const ir::ValueId a = inst.args[0];
  std::array<ir::Value, kQuadLanes> dx{}, dy{};
  for (size_t c = 0; c < 4; ++c) {
    const double top = values_[1][a].v[c] - values_[0][a].v[c],
                 bottom = values_[3][a].v[c] - values_[2][a].v[c];
    const double left = values_[2][a].v[c] - values_[0][a].v[c],
                 right = values_[3][a].v[c] - values_[1][a].v[c];
    dx[0].v[c] = dx[1].v[c] = top;
    dx[2].v[c] = dx[3].v[c] = bottom;
    dy[0].v[c] = dy[2].v[c] = left;
    dy[1].v[c] = dy[3].v[c] = right;
  }
  for (size_t l = 0; l < kQuadLanes; ++l) {
    ir::Value r;
    for (size_t c = 0; c < 4; ++c)
      r.v[c] = inst.op == ir::Op::Ddx   ? dx[l].v[c]
               : inst.op == ir::Op::Ddy ? dy[l].v[c]
                                        : std::abs(dx[l].v[c]) + std::abs(dy[l].v[c]);
    values_[l][id] = r;
  }
}

void Interpreter::runBlock(uint32_t block, const LightValues* light) {
  const ir::Module& m = *in_.module;
  for (ir::ValueId id : m.blocks[block].insts) {
    const ir::Inst& inst = m.insts[id];
    if (inst.op == ir::Op::LightSum) {
      std::array<ir::Value, kQuadLanes> sum{};
      for (const LightValues& l : in_.lights) {
        runBlock(inst.index, &l);
        for (size_t lane = 0; lane < laneCount_; ++lane) {
          const ir::Value& v = values_[lane][inst.args[0]];
          for (int c = 0; c < 4; ++c) sum[lane].v[c] += v.v[c];
        }
      }
      for (size_t lane = 0; lane < laneCount_; ++lane) values_[lane][id] = sum[lane];
      continue;
    }
    if (inst.op == ir::Op::Sample) {
      sample(inst, id);
      continue;
    }
    if (inst.op == ir::Op::Ddx || inst.op == ir::Op::Ddy || inst.op == ir::Op::Fwidth) {
      derivative(inst, id);
      continue;
    }
    for (size_t lane = 0; lane < laneCount_; ++lane) {
      const FragmentInputs& f = lanes_[lane];
      std::vector<ir::Value>& values = values_[lane];
      if (inst.op == ir::Op::ImageSample) {
        // The nearest pixel to pixel + offset (floor(offset + 0.5)), clamped to the image's edge, read
        // as the GPU reads an rgba8 storage image: byte / 255.
        const Image& image = *in_.sourceImage;
        const ir::Value& offset = values[inst.args[0]];
        auto at = [](double pixel, double shift, uint32_t size) {
          const double p = pixel + std::floor(shift + 0.5);  // NaN and far shifts clamp too
          return uint32_t(!(p > 0) ? 0.0 : p > double(size - 1) ? double(size - 1) : p);
        };
        const uint8_t* texel =
            image.pixel(at(f.pixelX, offset.v[0], image.width), at(f.pixelY, offset.v[1], image.height));
        ir::Value r;
        for (int c = 0; c < 4; ++c) r.v[size_t(c)] = texel[c] / 255.0;
        values[id] = r;
        continue;
      }
      if (ir::isLeaf(inst.op)) {
        values[id] = leaf(inst, f, light);
        continue;
      }
      ir::Value args[4];
      for (int a = 0; a < inst.argc; ++a) args[a] = values[inst.args[a]];
      ir::evaluate(inst, args, m, values[id]);
    }
  }
}

std::array<double, 4> Interpreter::shade(const FragmentInputs& fragment) {
  laneCount_ = 1;
  lanes_ = &fragment;
  runBlock(0, nullptr);
  return rgba(values_[0][in_.module->output]);
}

QuadColors Interpreter::shadeQuad(const std::array<FragmentInputs, kQuadLanes>& lanes) {
  laneCount_ = kQuadLanes;
  lanes_ = lanes.data();
  runBlock(0, nullptr);
  QuadColors out;
  for (size_t l = 0; l < kQuadLanes; ++l) out[l] = rgba(values_[l][in_.module->output]);
  return out;
}

}  // namespace fenyx::reference
