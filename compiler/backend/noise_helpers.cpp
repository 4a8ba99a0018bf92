#include "noise_helpers.h"

#include <array>
#include <string>
#include <string_view>

#include "ir/noise.h"

namespace fenyx {

namespace {

// One helper: its source (float2 and float3 spelled as in HLSL, replaced for GLSL) and the
// helpers it calls, by index into kHelpers (all earlier in the list).
struct Helper {
  const char* text;
  std::array<int, 2> calls;  // -1: none
};

enum HelperId {
  kLattice,  // the hash, its float, the lattice cell and the fade curve: what every noise uses
  kValue2,
  kValue3,
  kGradient2,
  kPerlin2,
  kGradient3,
  kPerlin3,
  kCellular2,
  kCellular3,
  kFbmValue2,
  kFbmValue3,
  kFbmPerlin2,
  kFbmPerlin3,
  kFbmCellular2,
  kFbmCellular3,
  kHelperCount
};

// The formulas of docs/formats.md ("Noise"); ir/noise.cpp computes the same for the CPU reference.
constexpr Helper kHelpers[kHelperCount] = {
    {R"(// Noise lattice: lowbias32 (C. Wellons), an integer hash in uint, chained over the coordinates.
uint fenyx_hash(uint x) {
  x ^= x >> 16u;
  x *= 0x7feb352du;
  x ^= x >> 15u;
  x *= 0x846ca68bu;
  x ^= x >> 16u;
  return x;
}
uint fenyx_hash(uint x, uint y) {
  return fenyx_hash(x + fenyx_hash(y));
}
uint fenyx_hash(uint x, uint y, uint z) {
  return fenyx_hash(x + fenyx_hash(y + fenyx_hash(z)));
}
// The top 24 bits of a hash as a float in [0, 1): exact, the same bits on every path.
float fenyx_unit(uint h) {
  return float(h >> 8u) * 5.9604644775390625e-8;
}
// The lattice cell of a coordinate: floor, clamped to the int range (the conversion stays defined).
uint fenyx_cell(float x) {
  return uint(int(clamp(floor(x), -2147483648.0, 2147483520.0)));
}
// The quintic fade 6t^5 - 15t^4 + 10t^3.
float fenyx_fade(float t) {
  return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
}
)",
     {-1, -1}},
    {R"(// Value noise: the hashed values of the cell's corners, blended by the faded fraction.
float fenyx_value_noise(float2 p) {
  uint x = fenyx_cell(p.x);
  uint y = fenyx_cell(p.y);
  float2 f = p - floor(p);
  float u = fenyx_fade(f.x);
  float v = fenyx_fade(f.y);
  float a = fenyx_unit(fenyx_hash(x, y));
  float b = fenyx_unit(fenyx_hash(x + 1u, y));
  float c = fenyx_unit(fenyx_hash(x, y + 1u));
  float d = fenyx_unit(fenyx_hash(x + 1u, y + 1u));
  float bottom = a + (b - a) * u;
  float top = c + (d - c) * u;
  return bottom + (top - bottom) * v;
}
)",
     {kLattice, -1}},
    {R"(float fenyx_value_noise(float3 p) {
  uint x = fenyx_cell(p.x);
  uint y = fenyx_cell(p.y);
  uint z = fenyx_cell(p.z);
  float3 f = p - floor(p);
  float u = fenyx_fade(f.x);
  float v = fenyx_fade(f.y);
  float w = fenyx_fade(f.z);
  float layer[2];
  for (uint k = 0u; k < 2u; ++k) {
    float a = fenyx_unit(fenyx_hash(x, y, z + k));
    float b = fenyx_unit(fenyx_hash(x + 1u, y, z + k));
    float c = fenyx_unit(fenyx_hash(x, y + 1u, z + k));
    float d = fenyx_unit(fenyx_hash(x + 1u, y + 1u, z + k));
    float bottom = a + (b - a) * u;
    float top = c + (d - c) * u;
    layer[k] = bottom + (top - bottom) * v;
  }
  return layer[0] + (layer[1] - layer[0]) * w;
}
)",
     {kLattice, -1}},
    {R"(// The gradient hash h picks, dotted with the offset d: one of 8 unit vectors (axes and diagonals).
float fenyx_gradient(uint h, float2 d) {
  float u = (h & 1u) != 0u ? -d.x : d.x;
  float v = (h & 2u) != 0u ? -d.y : d.y;
  if ((h & 4u) != 0u) return (u + v) * 0.70710678118654752;
  return (h & 8u) != 0u ? v : u;
}
)",
     {-1, -1}},
    {R"(// Perlin (gradient) noise: the corners' gradients dotted with the offsets to them, blended by the
// faded fraction; scaled by sqrt(2) into [-1, 1].
float fenyx_perlin_noise(float2 p) {
  uint x = fenyx_cell(p.x);
  uint y = fenyx_cell(p.y);
  float2 f = p - floor(p);
  float u = fenyx_fade(f.x);
  float v = fenyx_fade(f.y);
  float a = fenyx_gradient(fenyx_hash(x, y), f);
  float b = fenyx_gradient(fenyx_hash(x + 1u, y), f - float2(1.0, 0.0));
  float c = fenyx_gradient(fenyx_hash(x, y + 1u), f - float2(0.0, 1.0));
  float d = fenyx_gradient(fenyx_hash(x + 1u, y + 1u), f - float2(1.0, 1.0));
  float bottom = a + (b - a) * u;
  float top = c + (d - c) * u;
  return clamp((bottom + (top - bottom) * v) * 1.4142135623730951, -1.0, 1.0);
}
)",
     {kLattice, kGradient2}},
    {R"(// Perlin's improved-noise gradients: the 12 cube edge directions (length sqrt(2)) by h's low 4 bits.
float fenyx_gradient(uint h, float3 d) {
  uint k = h & 15u;
  float u = k < 8u ? d.x : d.y;
  float v = k < 4u ? d.y : (k == 12u || k == 14u ? d.x : d.z);
  return ((k & 1u) != 0u ? -u : u) + ((k & 2u) != 0u ? -v : v);
}
)",
     {-1, -1}},
    {R"(// Scaled by 0.96492, about 1 / 1.0363538: the largest sum these gradients reach, so into [-1, 1].
float fenyx_perlin_noise(float3 p) {
  uint x = fenyx_cell(p.x);
  uint y = fenyx_cell(p.y);
  uint z = fenyx_cell(p.z);
  float3 f = p - floor(p);
  float u = fenyx_fade(f.x);
  float v = fenyx_fade(f.y);
  float w = fenyx_fade(f.z);
  float layer[2];
  for (uint k = 0u; k < 2u; ++k) {
    float dz = f.z - float(k);
    float a = fenyx_gradient(fenyx_hash(x, y, z + k), float3(f.x, f.y, dz));
    float b = fenyx_gradient(fenyx_hash(x + 1u, y, z + k), float3(f.x - 1.0, f.y, dz));
    float c = fenyx_gradient(fenyx_hash(x, y + 1u, z + k), float3(f.x, f.y - 1.0, dz));
    float d = fenyx_gradient(fenyx_hash(x + 1u, y + 1u, z + k), float3(f.x - 1.0, f.y - 1.0, dz));
    float bottom = a + (b - a) * u;
    float top = c + (d - c) * u;
    layer[k] = bottom + (top - bottom) * v;
  }
  return clamp((layer[0] + (layer[1] - layer[0]) * w) * 0.96492, -1.0, 1.0);
}
)",
     {kLattice, kGradient3}},
    {R"(// Cellular (Worley F1) noise: the distance to the nearest feature point of the 3x3 neighbouring
// cells, one point per cell at the cell's corner plus (unit(h), unit(hash(h))).
float fenyx_cellular_noise(float2 p) {
  uint x = fenyx_cell(p.x);
  uint y = fenyx_cell(p.y);
  float2 f = p - floor(p);
  float nearest = 8.0;
  for (int j = -1; j <= 1; ++j) {
    for (int i = -1; i <= 1; ++i) {
      uint h = fenyx_hash(x + uint(i), y + uint(j));
      float2 d = float2(float(i) + fenyx_unit(h), float(j) + fenyx_unit(fenyx_hash(h))) - f;
      nearest = min(nearest, dot(d, d));
    }
  }
  return sqrt(nearest);
}
)",
     {kLattice, -1}},
    {R"(// The 3x3x3 neighbouring cells, each point at the corner plus (unit(h), unit(h2), unit(hash(h2))),
// h2 = hash(h).
float fenyx_cellular_noise(float3 p) {
  uint x = fenyx_cell(p.x);
  uint y = fenyx_cell(p.y);
  uint z = fenyx_cell(p.z);
  float3 f = p - floor(p);
  float nearest = 8.0;
  for (int k = -1; k <= 1; ++k) {
    for (int j = -1; j <= 1; ++j) {
      for (int i = -1; i <= 1; ++i) {
        uint h = fenyx_hash(x + uint(i), y + uint(j), z + uint(k));
        uint h2 = fenyx_hash(h);
        float3 d = float3(float(i) + fenyx_unit(h), float(j) + fenyx_unit(h2), float(k) + fenyx_unit(fenyx_hash(h2))) - f;
        nearest = min(nearest, dot(d, d));
      }
    }
  }
  return sqrt(nearest);
}
)",
     {kLattice, -1}},
};

// fbm over one noise and width: octaves of noise(p * lacunarity^i) weighted by gain^i, divided by
// the sum of |gain^i| (which keeps the noise's range).
std::string fbmHelper(const char* noise, const char* point) {
  return std::string("// Fractal Brownian motion over ") + noise + " noise.\n" + "float fenyx_fbm_" + noise +
         "(" + point + R"( p, float lacunarity, float gain, int octaves) {
  float sum = 0.0;
  float total = 0.0;
  float amplitude = 1.0;
  float frequency = 1.0;
  for (int i = 0; i < octaves; ++i) {
    sum += amplitude * fenyx_)" +
         noise + R"(_noise(p * frequency);
    total += abs(amplitude);
    amplitude *= gain;
    frequency *= lacunarity;
  }
  return sum / total;
}
)";
}

std::string helperText(int id) {
  switch (id) {
    case kFbmValue2:
      return fbmHelper("value", "float2");
    case kFbmValue3:
      return fbmHelper("value", "float3");
    case kFbmPerlin2:
      return fbmHelper("perlin", "float2");
    case kFbmPerlin3:
      return fbmHelper("perlin", "float3");
    case kFbmCellular2:
      return fbmHelper("cellular", "float2");
    case kFbmCellular3:
      return fbmHelper("cellular", "float3");
    default:
      return kHelpers[id].text;
  }
}

// The helper an op calls at the width of its point (2 or 3), or -1.
int helperOf(const ir::Inst& inst, const ir::Module& m) {
  if (inst.argc == 0) return -1;
  const int three = componentCount(m.insts[inst.args[0]].type) == 3 ? 1 : 0;
  switch (inst.op) {
    case ir::Op::ValueNoise:
      return kValue2 + three;
    case ir::Op::PerlinNoise:
      return kPerlin2 + 2 * three;
    case ir::Op::CellularNoise:
      return kCellular2 + three;
    case ir::Op::Fbm:
      return kFbmValue2 + 2 * int(inst.field) + three;
    default:
      return -1;
  }
}

// The noise an fbm helper calls.
int fbmNoise(int id) {
  const int three = (id - kFbmValue2) % 2;
  switch ((id - kFbmValue2) / 2) {
    case 0:
      return kValue2 + three;
    case 1:
      return kPerlin2 + 2 * three;
    default:
      return kCellular2 + three;
  }
}

void mark(int id, std::array<bool, kHelperCount>& used) {
  if (id < 0 || used[size_t(id)]) return;
  used[size_t(id)] = true;
  if (id >= kFbmValue2) {
    mark(fbmNoise(id), used);
    return;
  }
  for (int c : kHelpers[id].calls) mark(c, used);
}

// float2 and float3 in the dialect's spelling (nothing else in the helpers differs).
std::string translate(std::string text, const Dialect& d) {
  for (int n : {2, 3}) {
    const std::string from = "float" + std::to_string(n), to = d.vector(n);
    if (from == to) continue;
    for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
      text.replace(at, from.size(), to);
  }
  return text;
}

}  // namespace

void declareNoiseHelpers(Writer& w, const ir::Module& m, const Dialect& dialect) {
  std::array<bool, kHelperCount> used{};
  for (const ir::Inst& inst : m.insts) mark(helperOf(inst, m), used);
  for (int id = 0; id < kHelperCount; ++id) {
    if (!used[size_t(id)]) continue;
    const std::string text = translate(helperText(id), dialect);
    size_t start = 0;
    for (size_t end = text.find('\n'); end != std::string::npos; end = text.find('\n', start)) {
      w.line(text.substr(start, end - start));
      start = end + 1;
    }
    w.line();
  }
}

}  // namespace fenyx
