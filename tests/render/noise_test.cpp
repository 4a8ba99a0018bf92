// The noise ops (value_noise, perlin_noise, cellular_noise, fbm) per pixel on the GLSL path, the
// HLSL path and the CPU reference: unlit materials of the plane's world position whose four channels
// are one noise each, compared at every pixel with the formulas of docs/formats.md ("Noise")
// implemented again here, in double precision, from the docs (not by calling the compiler's CPU
// evaluator): the lowbias32 hash chained over the lattice coordinates, its top 24 bits as the
// lattice value, the quintic fade, the gradient tables, the 3x3(x3) feature points, and fbm's
// normalized octave sum. Covers 2D and 3D, negative coordinates (floor, not truncation), lattice
// points (value noise is the corner's hash there, Perlin noise 0) and coordinates near +-4096.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "term_support.h"

namespace fenyx::rtest {
namespace {

// ---- The documented formulas -------------------------------------------------------------------

uint32_t lowbias32(uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

// hash(x, y) = lowbias32(x + lowbias32(y)); hash(x, y, z) = lowbias32(x + lowbias32(y + lowbias32(z))).
uint32_t latticeHash(const std::array<int64_t, 3>& c, int dims) {
  const uint32_t x = uint32_t(c[0]), y = uint32_t(c[1]), z = uint32_t(c[2]);
  return dims == 2 ? lowbias32(x + lowbias32(y)) : lowbias32(x + lowbias32(y + lowbias32(z)));
}

double unit(uint32_t h) {
  return double(h >> 8) / 16777216.0;
}

double fade(double t) {
  return ((6 * t - 15) * t + 10) * t * t * t;
}

// The 2D gradients by h & 15: bit 2 set, the diagonal (+-1, +-1) / sqrt(2) with the signs of bits 0
// and 1; otherwise bit 3 set, (0, +-1) by bit 1; else (+-1, 0) by bit 0.
std::array<double, 3> gradient2(uint32_t h) {
  const double sx = (h & 1u) ? -1 : 1, sy = (h & 2u) ? -1 : 1;
  if (h & 4u) return {sx / std::sqrt(2.0), sy / std::sqrt(2.0), 0};
  if (h & 8u) return {0, sy, 0};
  return {sx, 0, 0};
}

// Perlin's improved-noise table, by h & 15.
std::array<double, 3> gradient3(uint32_t h) {
  static const double kTable[16][3] = {
      {1, 1, 0}, {-1, 1, 0}, {1, -1, 0}, {-1, -1, 0}, {1, 0, 1}, {-1, 0, 1}, {1, 0, -1}, {-1, 0, -1},
      {0, 1, 1}, {0, -1, 1}, {0, 1, -1}, {0, -1, -1}, {1, 1, 0}, {0, -1, 1}, {-1, 1, 0}, {0, -1, -1}};
  const double* g = kTable[h & 15u];
  return {g[0], g[1], g[2]};
}

// The smooth noises: the corners of p's cell, each corner's value (value noise: unit(hash); Perlin:
// gradient . (p - corner)) weighted by the product of fade(f) or 1 - fade(f) per axis.
double latticeNoise(const std::array<double, 3>& p, int dims, bool perlin) {
  std::array<int64_t, 3> cell{};
  std::array<double, 3> f{}, w{};
  for (int i = 0; i < dims; ++i) {
    cell[i] = int64_t(std::floor(p[i]));
    f[i] = p[i] - std::floor(p[i]);
    w[i] = fade(f[i]);
  }
  double sum = 0;
  for (int corner = 0; corner < (1 << dims); ++corner) {
    std::array<int64_t, 3> c = cell;
    double weight = 1, dotted = 0;
    for (int i = 0; i < dims; ++i) {
      const int bit = (corner >> i) & 1;
      c[i] += bit;
      weight *= bit ? w[i] : 1 - w[i];
    }
    const uint32_t h = latticeHash(c, dims);
    if (perlin) {
      const std::array<double, 3> g = dims == 2 ? gradient2(h) : gradient3(h);
      for (int i = 0; i < dims; ++i) dotted += g[i] * (p[i] - double(c[i]));
    }
    sum += weight * (perlin ? dotted : unit(h));
  }
  // Perlin: scaled by sqrt(2) in 2D, by 0.96492 in 3D.
  if (perlin) sum *= dims == 2 ? std::sqrt(2.0) : 0.96492;
  return sum;
}

double valueRef(const std::array<double, 3>& p, int dims) {
  return latticeNoise(p, dims, false);
}
double perlinRef(const std::array<double, 3>& p, int dims) {
  return latticeNoise(p, dims, true);
}

// The feature point of cell c: c + (unit(h), unit(h2), unit(lowbias32(h2))), h = hash(c), h2 = lowbias32(h).
double cellularRef(const std::array<double, 3>& p, int dims) {
  std::array<int64_t, 3> cell{};
  for (int i = 0; i < dims; ++i) cell[i] = int64_t(std::floor(p[i]));
  double nearest = 1e9;
  const int zRange = dims == 3 ? 1 : 0;
  for (int k = -zRange; k <= zRange; ++k)
    for (int j = -1; j <= 1; ++j)
      for (int i = -1; i <= 1; ++i) {
        const std::array<int64_t, 3> c{cell[0] + i, cell[1] + j, cell[2] + k};
        const uint32_t h = latticeHash(c, dims), h2 = lowbias32(h);
        const double point[3] = {double(c[0]) + unit(h), double(c[1]) + unit(h2),
                                 double(c[2]) + unit(lowbias32(h2))};
        double d2 = 0;
        for (int a = 0; a < dims; ++a) d2 += (point[a] - p[a]) * (point[a] - p[a]);
        nearest = std::min(nearest, d2);
      }
  return std::sqrt(nearest);
}

// sum over i < octaves of gain^i noise(p lacunarity^i), divided by the sum of |gain|^i.
template <typename Noise>
double fbmRef(Noise noise, const std::array<double, 3>& p, int dims, int octaves, double lacunarity,
              double gain) {
  double sum = 0, total = 0;
  for (int i = 0; i < octaves; ++i) {
    const double frequency = std::pow(lacunarity, i), amplitude = std::pow(gain, i);
    sum += amplitude * noise({p[0] * frequency, p[1] * frequency, p[2] * frequency}, dims);
    total += std::abs(amplitude);
  }
  return sum / total;
}

// ---- The renders ---------------------------------------------------------------------------------

// An unlit material whose channels r, g, b, a are the nodes named so in `nodes`, over q, the plane's
// world position times `scale` plus `offset` (float3), and its 2D part q2.
std::string material(double scale, const std::array<double, 3>& offset, const std::string& nodes) {
  char head[512];
  std::snprintf(head, sizeof head, R"({
  "fenyx": 1,
  "name": "noise",
  "nodes": {
    "p":  { "op": "world_position" },
    "ps": { "op": "multiply", "inputs": { "a": "p", "b": %.17g } },
    "q":  { "op": "add", "inputs": { "a": "ps", "b": [%.17g, %.17g, %.17g] } },
    "q2": { "op": "swizzle", "components": "xy", "inputs": { "a": "q" } },
)",
                scale, offset[0], offset[1], offset[2]);
  return std::string(head) + nodes + R"(,
    "color": { "op": "combine", "inputs": { "x": "r", "y": "g", "z": "b", "w": "a" } }
  },
  "output": "color"
})";
}

class NoiseTest : public TermTest {
 protected:
  // Renders the material on all three paths and checks every pixel against expected(q).
  void renderEveryPixel(const std::string& materialJson, double scale, const std::array<double, 3>& offset,
                        const std::function<V4(const std::array<double, 3>&)>& expected) {
    TempDir dir;
    dir.write("material.json", materialJson);
    PlaneScene s;
    const std::string scene = dir.write("scene.json", planeSceneJson(s));
    auto at = [&](uint32_t px, uint32_t py) {
      const V3 p = planePoint(s, px, py);
      return expected({p[0] * scale + offset[0], p[1] * scale + offset[1], p[2] * scale + offset[2]});
    };
    const std::vector<Image> images = renderAndCheck(
        scene, s.width, s.height, {{0, 63, at(0, 63), "the most negative corner"}}, allPaths());
    for (size_t i = 0; i < images.size(); ++i) checkEveryPixel(images[i], allPaths()[i].name, at);
  }
};

// q spans [-3, 3]^2 (negative cells included): r value, g Perlin (as 0.5 + 0.5 n), b cellular / 1.5,
// a fbm of Perlin noise (4 octaves, default lacunarity 2 and gain 0.5, as 0.5 + 0.5 n).
TEST_F(NoiseTest, TwoDimensionalNoisesOfThePlane) {
  const std::array<double, 3> offset{0.0, 0.0, 0.0};
  const std::string nodes = R"(
    "r":  { "op": "value_noise", "inputs": { "p": "q2" } },
    "pn": { "op": "perlin_noise", "inputs": { "p": "q2" } },
    "pg": { "op": "multiply", "inputs": { "a": "pn", "b": 0.5 } },
    "g":  { "op": "add", "inputs": { "a": "pg", "b": 0.5 } },
    "cn": { "op": "cellular_noise", "inputs": { "p": "q2" } },
    "b":  { "op": "divide", "inputs": { "a": "cn", "b": 1.5 } },
    "fn": { "op": "fbm", "octaves": 4, "noise": "perlin", "inputs": { "p": "q2" } },
    "fa": { "op": "multiply", "inputs": { "a": "fn", "b": 0.5 } },
    "a":  { "op": "add", "inputs": { "a": "fa", "b": 0.5 } })";
  renderEveryPixel(material(3, offset, nodes), 3, offset, [](const std::array<double, 3>& q) -> V4 {
    return {valueRef(q, 2), 0.5 + 0.5 * perlinRef(q, 2), cellularRef(q, 2) / 1.5,
            0.5 + 0.5 * fbmRef(perlinRef, q, 2, 4, 2.0, 0.5)};
  });
}

// q = 2.5 p + (0.13, -0.29, 0.37) in 3D: r value, g Perlin, b cellular / 1.8, a fbm of cellular noise
// (3 octaves, lacunarity 2.5, gain 0.4, / 1.8).
TEST_F(NoiseTest, ThreeDimensionalNoisesOfThePlane) {
  const std::array<double, 3> offset{0.13, -0.29, 0.37};
  const std::string nodes = R"(
    "r":  { "op": "value_noise", "inputs": { "p": "q" } },
    "pn": { "op": "perlin_noise", "inputs": { "p": "q" } },
    "pg": { "op": "multiply", "inputs": { "a": "pn", "b": 0.5 } },
    "g":  { "op": "add", "inputs": { "a": "pg", "b": 0.5 } },
    "cn": { "op": "cellular_noise", "inputs": { "p": "q" } },
    "b":  { "op": "divide", "inputs": { "a": "cn", "b": 1.8 } },
    "fn": { "op": "fbm", "octaves": 3, "noise": "cellular", "inputs": { "p": "q", "lacunarity": 2.5, "gain": 0.4 } },
    "a":  { "op": "divide", "inputs": { "a": "fn", "b": 1.8 } })";
  renderEveryPixel(material(2.5, offset, nodes), 2.5, offset, [](const std::array<double, 3>& q) -> V4 {
    return {valueRef(q, 3), 0.5 + 0.5 * perlinRef(q, 3), cellularRef(q, 3) / 1.8,
            fbmRef(cellularRef, q, 3, 3, 2.5, 0.4) / 1.8};
  });
}

// q = 64 p: every pixel centre of the 64 x 64 plane is a lattice point, (2 px + 1 - 64, 63 - 2 py)
// (p = ((2 px + 1) / 64 - 1, 1 - (2 py + 1) / 64)), odd integers from -63 to 63. Value noise is
// unit(hash) of that point (r 2D, b 3D at z = -7) and Perlin noise is 0 (g 2D, a 3D at z = -7, as
// 0.5 + 0.5 n), on every path.
TEST_F(NoiseTest, AtLatticePointsValueIsTheHashAndPerlinIsZero) {
  const std::array<double, 3> offset{0.0, 0.0, -7.0};
  const std::string nodes = R"(
    "r":  { "op": "value_noise", "inputs": { "p": "q2" } },
    "pn": { "op": "perlin_noise", "inputs": { "p": "q2" } },
    "pg": { "op": "multiply", "inputs": { "a": "pn", "b": 0.5 } },
    "g":  { "op": "add", "inputs": { "a": "pg", "b": 0.5 } },
    "b":  { "op": "value_noise", "inputs": { "p": "q" } },
    "p3": { "op": "perlin_noise", "inputs": { "p": "q" } },
    "pa": { "op": "multiply", "inputs": { "a": "p3", "b": 0.5 } },
    "a":  { "op": "add", "inputs": { "a": "pa", "b": 0.5 } })";
  renderEveryPixel(material(64, offset, nodes), 64, offset, [](const std::array<double, 3>& q) -> V4 {
    const std::array<int64_t, 3> c{std::llround(q[0]), std::llround(q[1]), std::llround(q[2])};
    EXPECT_EQ(std::abs(q[0] - double(c[0])) + std::abs(q[1] - double(c[1])), 0.0) << "not a lattice point";
    return {unit(latticeHash(c, 2)), 0.5, unit(latticeHash(c, 3)), 0.5};
  });
}

// Near x = 4096, y = -4096 (float keeps 1/2048 of a unit there): value and Perlin noise in 2D, cellular
// noise in 3D and fbm of value noise (2 octaves) still agree with the formulas within 2/255.
TEST_F(NoiseTest, CoordinatesNear4096) {
  const std::array<double, 3> offset{4096.0, -4096.0, 0.5};
  const std::string nodes = R"(
    "r":  { "op": "value_noise", "inputs": { "p": "q2" } },
    "pn": { "op": "perlin_noise", "inputs": { "p": "q2" } },
    "pg": { "op": "multiply", "inputs": { "a": "pn", "b": 0.5 } },
    "g":  { "op": "add", "inputs": { "a": "pg", "b": 0.5 } },
    "cn": { "op": "cellular_noise", "inputs": { "p": "q" } },
    "b":  { "op": "divide", "inputs": { "a": "cn", "b": 1.8 } },
    "a":  { "op": "fbm", "octaves": 2, "noise": "value", "inputs": { "p": "q2" } })";
  renderEveryPixel(material(2, offset, nodes), 2, offset, [](const std::array<double, 3>& q) -> V4 {
    return {valueRef(q, 2), 0.5 + 0.5 * perlinRef(q, 2), cellularRef(q, 3) / 1.8,
            fbmRef(valueRef, q, 2, 2, 2.0, 0.5)};
  });
}

}  // namespace
}  // namespace fenyx::rtest
