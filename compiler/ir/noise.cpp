#include "ir/noise.h"

#include <algorithm>
#include <cmath>

namespace fenyx::ir {

namespace {
constexpr const char* kNoiseKindNames[] = {"value", "perlin", "cellular"};
}  // namespace

const char* noiseKindName(NoiseKind kind) {
  return kNoiseKindNames[std::min<uint32_t>(uint32_t(kind), 2)];
}

std::optional<NoiseKind> findNoiseKind(std::string_view name) {
  for (uint32_t k = 0; k < 3; ++k)
    if (name == kNoiseKindNames[k]) return NoiseKind(k);
  return std::nullopt;
}

uint32_t noiseHash(uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

uint32_t noiseHash(uint32_t x, uint32_t y) {
  return noiseHash(x + noiseHash(y));
}

uint32_t noiseHash(uint32_t x, uint32_t y, uint32_t z) {
  return noiseHash(x + noiseHash(y + noiseHash(z)));
}

double noiseUnit(uint32_t h) {
  return double(h >> 8) * (1.0 / 16777216.0);
}

uint32_t noiseCell(double x) {
  // The shaders clamp floor(x) to [-2^31, the largest float below 2^31] before converting it to
  // int; a NaN (unspecified there) takes the lower end here, which keeps the conversion defined.
  const double f = std::floor(x);
  const double c = f >= -2147483648.0 ? std::min(f, 2147483520.0) : -2147483648.0;
  return uint32_t(int32_t(c));
}

namespace {

// The quintic fade 6t^5 - 15t^4 + 10t^3: C2 across cell boundaries.
double fade(double t) {
  return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
}

double mix(double a, double b, double t) {
  return a + (b - a) * t;
}

// The gradient hash h picks, dotted with the offset (dx, dy): one of 8 unit vectors (the 4 axis
// directions and the 4 diagonals).
double gradient2(uint32_t h, double dx, double dy) {
  const double u = (h & 1u) ? -dx : dx;
  const double v = (h & 2u) ? -dy : dy;
  if (h & 4u) return (u + v) * 0.70710678118654752;
  return (h & 8u) ? v : u;
}

// Perlin's improved-noise gradients: the 12 edge directions of a cube, (+-1, +-1, 0) and so on
// (length sqrt(2)), picked by the low 4 bits of h (4 of them twice).
double gradient3(uint32_t h, double dx, double dy, double dz) {
  const uint32_t k = h & 15u;
  const double u = k < 8u ? dx : dy;
  const double v = k < 4u ? dy : (k == 12u || k == 14u ? dx : dz);
  return ((k & 1u) ? -u : u) + ((k & 2u) ? -v : v);
}

}  // namespace

double valueNoise(const double* p, int dimensions) {
  const uint32_t x = noiseCell(p[0]), y = noiseCell(p[1]);
  const double u = fade(p[0] - std::floor(p[0])), v = fade(p[1] - std::floor(p[1]));
  if (dimensions == 2) {
    const double bottom = mix(noiseUnit(noiseHash(x, y)), noiseUnit(noiseHash(x + 1u, y)), u);
    const double top = mix(noiseUnit(noiseHash(x, y + 1u)), noiseUnit(noiseHash(x + 1u, y + 1u)), u);
    return mix(bottom, top, v);
  }
  const uint32_t z = noiseCell(p[2]);
  const double w = fade(p[2] - std::floor(p[2]));
  double layer[2];
  for (uint32_t k = 0; k < 2; ++k) {
    const double bottom = mix(noiseUnit(noiseHash(x, y, z + k)), noiseUnit(noiseHash(x + 1u, y, z + k)), u);
    const double top =
        mix(noiseUnit(noiseHash(x, y + 1u, z + k)), noiseUnit(noiseHash(x + 1u, y + 1u, z + k)), u);
    layer[k] = mix(bottom, top, v);
  }
  return mix(layer[0], layer[1], w);
}

double perlinNoise(const double* p, int dimensions) {
  const uint32_t x = noiseCell(p[0]), y = noiseCell(p[1]);
  const double fx = p[0] - std::floor(p[0]), fy = p[1] - std::floor(p[1]);
  const double u = fade(fx), v = fade(fy);
  if (dimensions == 2) {
    const double bottom =
        mix(gradient2(noiseHash(x, y), fx, fy), gradient2(noiseHash(x + 1u, y), fx - 1.0, fy), u);
    const double top = mix(gradient2(noiseHash(x, y + 1u), fx, fy - 1.0),
                           gradient2(noiseHash(x + 1u, y + 1u), fx - 1.0, fy - 1.0), u);
    return std::clamp(mix(bottom, top, v) * 1.4142135623730951, -1.0, 1.0);
  }
  const uint32_t z = noiseCell(p[2]);
  const double fz = p[2] - std::floor(p[2]);
  const double w = fade(fz);
  double layer[2];
  for (uint32_t k = 0; k < 2; ++k) {
    const double dz = fz - double(k);
    const double bottom = mix(gradient3(noiseHash(x, y, z + k), fx, fy, dz),
                              gradient3(noiseHash(x + 1u, y, z + k), fx - 1.0, fy, dz), u);
    const double top = mix(gradient3(noiseHash(x, y + 1u, z + k), fx, fy - 1.0, dz),
                           gradient3(noiseHash(x + 1u, y + 1u, z + k), fx - 1.0, fy - 1.0, dz), u);
    layer[k] = mix(bottom, top, v);
  }
  // 0.96492: about 1 / 1.0363538, the largest sum these gradients reach (docs/formats.md, Noise).
  return std::clamp(mix(layer[0], layer[1], w) * 0.96492, -1.0, 1.0);
}

double cellularNoise(const double* p, int dimensions) {
  const uint32_t x = noiseCell(p[0]), y = noiseCell(p[1]);
  const uint32_t z = dimensions == 3 ? noiseCell(p[2]) : 0u;
  const double f[3] = {p[0] - std::floor(p[0]), p[1] - std::floor(p[1]),
                       dimensions == 3 ? p[2] - std::floor(p[2]) : 0.0};
  double nearest = 8.0;  // a squared distance beyond any in the 3x3(x3) neighbourhood
  const int kLow = dimensions == 3 ? -1 : 0, kHigh = dimensions == 3 ? 1 : 0;
  for (int k = kLow; k <= kHigh; ++k)
    for (int j = -1; j <= 1; ++j)
      for (int i = -1; i <= 1; ++i) {
        const uint32_t h = dimensions == 3 ? noiseHash(x + uint32_t(i), y + uint32_t(j), z + uint32_t(k))
                                           : noiseHash(x + uint32_t(i), y + uint32_t(j));
        const uint32_t h2 = noiseHash(h);
        const double dx = double(i) + noiseUnit(h) - f[0];
        const double dy = double(j) + noiseUnit(h2) - f[1];
        const double dz = dimensions == 3 ? double(k) + noiseUnit(noiseHash(h2)) - f[2] : 0.0;
        nearest = std::min(nearest, dx * dx + dy * dy + dz * dz);
      }
  return std::sqrt(nearest);
}

double fbm(NoiseKind kind, const double* p, int dimensions, double lacunarity, double gain, int octaves) {
  double sum = 0.0, total = 0.0, amplitude = 1.0, frequency = 1.0;
  for (int i = 0; i < octaves; ++i) {
    const double q[3] = {p[0] * frequency, p[1] * frequency, dimensions == 3 ? p[2] * frequency : 0.0};
    const double n = kind == NoiseKind::Value    ? valueNoise(q, dimensions)
                     : kind == NoiseKind::Perlin ? perlinNoise(q, dimensions)
                                                 : cellularNoise(q, dimensions);
    sum += amplitude * n;
    total += std::abs(amplitude);
    amplitude *= gain;
    frequency *= lacunarity;
  }
  return sum / total;
}

namespace {

int dimensionsOf(const Inst& inst, const Module& m) {
  return componentCount(m.insts[inst.args[0]].type) == 3 ? 3 : 2;
}

}  // namespace

uint64_t interpretationCost(const Inst& inst, const Module& m) {
  auto noiseCost = [&](Op op) -> uint64_t {
    const bool three = dimensionsOf(inst, m) == 3;
    switch (op) {
      case Op::ValueNoise:
        return three ? 16 : 8;
      case Op::PerlinNoise:
        return three ? 20 : 8;
      default:  // CellularNoise: 9 or 27 cells
        return three ? 80 : 16;
    }
  };
  switch (inst.op) {
    case Op::ValueNoise:
    case Op::PerlinNoise:
    case Op::CellularNoise:
      return noiseCost(inst.op);
    case Op::Fbm: {
      static constexpr Op kNoise[] = {Op::ValueNoise, Op::PerlinNoise, Op::CellularNoise};
      return uint64_t(inst.index) * (noiseCost(kNoise[std::min<uint32_t>(inst.field, 2)]) + 1);
    }
    default:
      return 1;
  }
}

void evaluateValueNoise(const Inst& inst, const Value* args, const Module& m, Value& out) {
  out.v[0] = valueNoise(args[0].v.data(), dimensionsOf(inst, m));
}

void evaluatePerlinNoise(const Inst& inst, const Value* args, const Module& m, Value& out) {
  out.v[0] = perlinNoise(args[0].v.data(), dimensionsOf(inst, m));
}

void evaluateCellularNoise(const Inst& inst, const Value* args, const Module& m, Value& out) {
  out.v[0] = cellularNoise(args[0].v.data(), dimensionsOf(inst, m));
}

void evaluateFbm(const Inst& inst, const Value* args, const Module& m, Value& out) {
  out.v[0] = fbm(NoiseKind(inst.field), args[0].v.data(), dimensionsOf(inst, m), args[1].v[0], args[2].v[0],
                 int(inst.index));
}

}  // namespace fenyx::ir
