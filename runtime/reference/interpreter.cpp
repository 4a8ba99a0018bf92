#include "reference/interpreter.h"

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
  r.v = v;
  return r;
}

ir::Value scalar(double x) {
  ir::Value r;
  r.v[0] = x;
  return r;
}

}  // namespace

std::array<double, 4> sampleBilinearRepeat(const Image& image, double u, double v) {
  // A non-finite coordinate (uv / 0, or one too large to scale) has no texel; GPUs return an
  // unspecified one, the reference takes the texture's origin. Casting NaN to an integer is UB.
  double x = u * image.width - 0.5, y = v * image.height - 0.5;
  if (!std::isfinite(x)) x = -0.5;
  if (!std::isfinite(y)) y = -0.5;
  const double fx = std::floor(x), fy = std::floor(y);
  const double ax = x - fx, ay = y - fy;
  auto wrap = [](double i, uint32_t n) {
    const long long m = (long long)(std::fmod(i, double(n)));
    return uint32_t(m < 0 ? m + n : m) % n;
  };
  const uint32_t x0 = wrap(fx, image.width), x1 = wrap(fx + 1, image.width);
  const uint32_t y0 = wrap(fy, image.height), y1 = wrap(fy + 1, image.height);
  std::array<double, 4> out{};
  for (int c = 0; c < 4; ++c) {
    const double t00 = image.pixel(x0, y0)[c], t10 = image.pixel(x1, y0)[c];
    const double t01 = image.pixel(x0, y1)[c], t11 = image.pixel(x1, y1)[c];
    const double top = t00 + (t10 - t00) * ax, bottom = t01 + (t11 - t01) * ax;
    out[c] = (top + (bottom - top) * ay) / 255.0;
  }
  return out;
}

Interpreter::Interpreter(const ShadingInputs& inputs) : in_(inputs), values_(inputs.module->insts.size()) {}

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
      r.v = inst.value;
      r.b = inst.value[0] != 0.0;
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
      return ir::Value{{f.uv[0], f.uv[1], 0, 0}, false};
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
      return ir::Value{{f.uv1[0], f.uv1[1], 0, 0}, false};
    case ir::Op::PixelCoord:
      return ir::Value{{f.pixelX + 0.5, f.pixelY + 0.5, 0, 0}, false};
    case ir::Op::ImageSize:
      return ir::Value{{double(in_.sourceImage->width), double(in_.sourceImage->height), 0, 0}, false};
    case ir::Op::EyePosition:
      return vec3(in_.eyePosition);
    case ir::Op::AmbientLight:
      return vec4(in_.ambientLight);
    case ir::Op::FragCoord:
      return ir::Value{{f.pixelX + 0.5, f.pixelY + 0.5, 0, 0}, false};
    case ir::Op::FrontFacing:
      return scalar(f.frontFacing ? 1.0 : 0.0);
    case ir::Op::ViewportSize:
      return ir::Value{{in_.viewportSize[0], in_.viewportSize[1], 0, 0}, false};
    case ir::Op::CameraForward:
      return vec3(in_.cameraForward);
    case ir::Op::Time:
      return scalar(in_.time);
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

void Interpreter::runBlock(uint32_t block, const FragmentInputs& f, const LightValues* light) {
  const ir::Module& m = *in_.module;
  for (ir::ValueId id : m.blocks[block].insts) {
    const ir::Inst& inst = m.insts[id];
    if (inst.op == ir::Op::LightSum) {
      ir::Value sum;
      for (const LightValues& l : in_.lights) {
        runBlock(inst.index, f, &l);
        const ir::Value& v = values_[inst.args[0]];
        for (int c = 0; c < 4; ++c) sum.v[c] += v.v[c];
      }
      values_[id] = sum;
      continue;
    }
    if (inst.op == ir::Op::ImageSample) {
      // The nearest pixel to pixel + offset (floor(offset + 0.5)), clamped to the image's edge, read
      // as the GPU reads an rgba8 storage image: byte / 255.
      const Image& image = *in_.sourceImage;
      const ir::Value& offset = values_[inst.args[0]];
      auto at = [](double pixel, double shift, uint32_t size) {
        const double p = pixel + std::floor(shift + 0.5);  // NaN and far shifts clamp too
        return uint32_t(!(p > 0) ? 0.0 : p > double(size - 1) ? double(size - 1) : p);
      };
      const uint8_t* texel =
          image.pixel(at(f.pixelX, offset.v[0], image.width), at(f.pixelY, offset.v[1], image.height));
      ir::Value r;
      for (int c = 0; c < 4; ++c) r.v[size_t(c)] = texel[c] / 255.0;
      values_[id] = r;
      continue;
    }
    if (inst.op == ir::Op::Sample) {
      const ir::Inst& tex = m.insts[inst.args[0]];
      const ir::Value& uv = values_[inst.args[1]];
      ir::Value r;
      r.v = sampleBilinearRepeat(*in_.textures[tex.index], uv.v[0], uv.v[1]);
      values_[id] = r;
      continue;
    }
    if (ir::isLeaf(inst.op)) {
      values_[id] = leaf(inst, f, light);
      continue;
    }
    ir::Value args[4];
    for (int a = 0; a < inst.argc; ++a) args[a] = values_[inst.args[a]];
    ir::evaluate(inst, args, m, values_[id]);
  }
}

std::array<double, 4> Interpreter::shade(const FragmentInputs& fragment) {
  runBlock(0, fragment, nullptr);
  return values_[in_.module->output].v;
}

}  // namespace fenyx::reference
