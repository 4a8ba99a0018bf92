#include "ir_eval.h"

#include <algorithm>
#include <cmath>

namespace fenyx::ir {

namespace {

double saturate(double x) {
  return std::min(1.0, std::max(0.0, x));
}

// GLSL/HLSL smoothstep: the cubic Hermite between the edges.
double smoothstep(double low, double high, double x) {
  const double t = saturate((x - low) / (high - low));
  return t * t * (3.0 - 2.0 * t);
}

double dot(const Value& a, const Value& b, int n) {
  double s = 0.0;
  for (int i = 0; i < n; ++i) s += a.v[i] * b.v[i];
  return s;
}

}  // namespace

bool isPure(Op op) {
  switch (op) {
    case Op::Constant:
    case Op::Parameter:
    case Op::Texture:
    case Op::Uv:
    case Op::WorldPosition:
    case Op::InterpolatedNormal:
    case Op::FaceNormal:
    case Op::Barycentric:
    case Op::PixelCoord:
    case Op::ImageSize:
    case Op::ImageSample:
    case Op::EyePosition:
    case Op::AmbientLight:
    case Op::LightField:
    case Op::LightUniform:
    case Op::Sample:
    case Op::LightSum:
    case Op::Count_:
      return false;
    default:
      return true;
  }
}

bool evaluate(const Inst& inst, const Value* a, const Module& m, Value& out) {
  const int n = std::max(1, componentCount(inst.type));
  // The operand width, for ops whose result width differs (dot, length, comparisons).
  const int an = inst.argc ? std::max(1, componentCount(m.insts[inst.args[0]].type)) : 1;
  out = Value{};
  auto each = [&](auto f) {
    for (int i = 0; i < n; ++i) out.v[i] = f(i);
  };
  switch (inst.op) {
    case Op::Splat:
      each([&](int) { return a[0].v[0]; });
      return true;
    case Op::Negate:
      each([&](int i) { return -a[0].v[i]; });
      return true;
    case Op::Abs:
      each([&](int i) { return std::abs(a[0].v[i]); });
      return true;
    case Op::Saturate:
      each([&](int i) { return saturate(a[0].v[i]); });
      return true;
    case Op::Sqrt:
      each([&](int i) { return std::sqrt(a[0].v[i]); });
      return true;
    case Op::Sin:
      each([&](int i) { return std::sin(a[0].v[i]); });
      return true;
    case Op::Cos:
      each([&](int i) { return std::cos(a[0].v[i]); });
      return true;
    case Op::Floor:
      each([&](int i) { return std::floor(a[0].v[i]); });
      return true;
    case Op::Fract:
      each([&](int i) { return a[0].v[i] - std::floor(a[0].v[i]); });
      return true;
    case Op::Normalize: {
      const double len = std::sqrt(dot(a[0], a[0], n));
      each([&](int i) { return a[0].v[i] / len; });
      return true;
    }
    case Op::Length:
      out.v[0] = std::sqrt(dot(a[0], a[0], an));
      return true;
    case Op::Add:
      each([&](int i) { return a[0].v[i] + a[1].v[i]; });
      return true;
    case Op::Subtract:
      each([&](int i) { return a[0].v[i] - a[1].v[i]; });
      return true;
    case Op::Multiply:
      each([&](int i) { return a[0].v[i] * a[1].v[i]; });
      return true;
    case Op::Divide:
      each([&](int i) { return a[0].v[i] / a[1].v[i]; });
      return true;
    case Op::Min:
      each([&](int i) { return std::min(a[0].v[i], a[1].v[i]); });
      return true;
    case Op::Max:
      each([&](int i) { return std::max(a[0].v[i], a[1].v[i]); });
      return true;
    case Op::Pow:
      each([&](int i) { return std::pow(a[0].v[i], a[1].v[i]); });
      return true;
    case Op::Dot:
      out.v[0] = dot(a[0], a[1], an);
      return true;
    case Op::Cross:
      out.v[0] = a[0].v[1] * a[1].v[2] - a[0].v[2] * a[1].v[1];
      out.v[1] = a[0].v[2] * a[1].v[0] - a[0].v[0] * a[1].v[2];
      out.v[2] = a[0].v[0] * a[1].v[1] - a[0].v[1] * a[1].v[0];
      return true;
    case Op::Reflect: {  // i - 2 * dot(n, i) * n
      const double d = dot(a[1], a[0], n);
      each([&](int i) { return a[0].v[i] - 2.0 * d * a[1].v[i]; });
      return true;
    }
    case Op::Step:
      each([&](int i) { return a[1].v[i] < a[0].v[i] ? 0.0 : 1.0; });
      return true;
    case Op::LessEqual:
      out.b = a[0].v[0] <= a[1].v[0];
      return true;
    case Op::Equal:
      out.b = a[0].v[0] == a[1].v[0];
      return true;
    case Op::Clamp:
      each([&](int i) { return std::min(std::max(a[0].v[i], a[1].v[i]), a[2].v[i]); });
      return true;
    case Op::Lerp:
      each([&](int i) { return a[0].v[i] + (a[1].v[i] - a[0].v[i]) * a[2].v[i]; });
      return true;
    case Op::Smoothstep:
      each([&](int i) { return smoothstep(a[0].v[i], a[1].v[i], a[2].v[i]); });
      return true;
    case Op::Select:
      out = a[0].b ? a[1] : a[2];
      return true;
    case Op::Swizzle:
      each([&](int i) { return a[0].v[swizzleComponent(inst.index, i)]; });
      return true;
    case Op::Combine: {
      int k = 0;
      for (int arg = 0; arg < inst.argc; ++arg) {
        const int w = componentCount(m.insts[inst.args[arg]].type);
        for (int i = 0; i < w && k < 4; ++i) out.v[k++] = a[arg].v[i];
      }
      return true;
    }
    default:
      return false;
  }
}

}  // namespace fenyx::ir
