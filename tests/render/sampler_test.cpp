// Texture sampling (docs/formats.md, "Texture sampling") on the GLSL path, the HLSL path and the CPU
// reference: each wrap mode and filter across texel borders, sRGB decoding before filtering, and
// the mip level chosen from a known uv rate. Textures are written by the test; every expected
// pixel comes from the Vulkan spec's formulas evaluated here (an implementation of this file's own,
// not the renderer's), never from an earlier render.
#include <algorithm>
#include <cmath>
#include <functional>

#include "image/png.h"
#include "term_support.h"

namespace fenyx::rtest {
namespace {

constexpr uint32_t kSize = 64;  // target; the plane covers it, so pixel (x, y) sees uv ((x+.5)/64, (y+.5)/64)

enum class Wrap { Repeat, Clamp, Mirror };
const char* wrapName(Wrap w) {
  return w == Wrap::Repeat ? "repeat" : w == Wrap::Clamp ? "clamp" : "mirror";
}

// ---- The reference: Vulkan "Texel Filtering" written out again -------------------------------------

double eotf(double c) {  // sRGB -> linear (IEC 61966-2-1)
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

long wrapIndex(long i, long n, Wrap w) {
  if (w == Wrap::Clamp) return std::clamp(i, 0L, n - 1);
  const long period = w == Wrap::Repeat ? n : 2 * n;
  long m = i % period;
  if (m < 0) m += period;
  return w == Wrap::Repeat || m < n ? m : 2 * n - 1 - m;  // mirrored: 0..n-1, then n-1..0
}

V4 texel(const Image& t, long i, long j, bool srgb) {
  const uint8_t* p = t.pixel(uint32_t(i), uint32_t(j));
  V4 r;
  for (int c = 0; c < 4; ++c) r[size_t(c)] = srgb && c < 3 ? eotf(p[c] / 255.0) : p[c] / 255.0;
  return r;
}

V4 sampleRef(const Image& t, double u, double v, bool nearest, Wrap wu, Wrap wv, bool srgb) {
  const long w = long(t.width), h = long(t.height);
  if (nearest)
    return texel(t, wrapIndex(long(std::floor(u * w)), w, wu), wrapIndex(long(std::floor(v * h)), h, wv),
                 srgb);
  const double x = u * w - 0.5, y = v * h - 0.5;
  const long i = long(std::floor(x)), j = long(std::floor(y));
  const double a = x - std::floor(x), b = y - std::floor(y);
  V4 out{};
  for (int dj = 0; dj < 2; ++dj)
    for (int di = 0; di < 2; ++di) {
      const double weight = (di ? a : 1 - a) * (dj ? b : 1 - b);
      const V4 t4 = texel(t, wrapIndex(i + di, w, wu), wrapIndex(j + dj, h, wv), srgb);
      for (size_t c = 0; c < 4; ++c) out[c] += weight * t4[c];
    }
  return out;
}

// The documented chain of a linear texture: each level the 2x2 mean of the one above, rounded half up.
std::vector<Image> chainRef(const Image& level0) {
  std::vector<Image> chain{level0};
  while (chain.back().width > 1 || chain.back().height > 1) {
    const Image& s = chain.back();
    Image d;
    d.width = std::max(1u, s.width / 2);
    d.height = std::max(1u, s.height / 2);
    d.rgba.resize(size_t(d.width) * d.height * 4);
    for (uint32_t j = 0; j < d.height; ++j)
      for (uint32_t i = 0; i < d.width; ++i)
        for (int c = 0; c < 4; ++c) {
          unsigned sum = 0;
          for (uint32_t b = 0; b < 2; ++b)
            for (uint32_t a = 0; a < 2; ++a)
              sum += s.pixel(std::min(2 * i + a, s.width - 1), std::min(2 * j + b, s.height - 1))[c];
          d.pixel(i, j)[c] = uint8_t((sum + 2) / 4);
        }
    chain.push_back(d);
  }
  return chain;
}

// ---- Documents ------------------------------------------------------------------------------------

Image makeTexture(uint32_t w, uint32_t h,
                  const std::function<std::array<uint8_t, 4>(uint32_t, uint32_t)>& f) {
  Image t;
  t.width = w;
  t.height = h;
  t.rgba.resize(size_t(w) * h * 4);
  for (uint32_t j = 0; j < h; ++j)
    for (uint32_t i = 0; i < w; ++i) {
      const std::array<uint8_t, 4> p = f(i, j);
      std::copy(p.begin(), p.end(), t.pixel(i, j));
    }
  return t;
}

// An unlit material showing sample(tex, uv * scale + offset) with the given sampler fields.
Json samplingGraph(const Json& sampler, const char* colorSpace, double scale, double offset) {
  Json tex = {{"op", "parameter"}, {"type", "texture2d"}, {"default", "tex.png"}};
  if (!sampler.is_null()) tex["sampler"] = sampler;
  if (colorSpace) tex["color_space"] = colorSpace;
  return {{"fenyx", 1},
          {"name", "sampled"},
          {"nodes",
           {{"tex", tex},
            {"uv", {{"op", "texcoord"}}},
            {"scaled", {{"op", "multiply"}, {"inputs", {{"a", "uv"}, {"b", {scale, scale}}}}}},
            {"shifted", {{"op", "add"}, {"inputs", {{"a", "scaled"}, {"b", {offset, offset}}}}}},
            {"s", {{"op", "sample"}, {"inputs", {{"texture", "tex"}, {"uv", "shifted"}}}}},
            {"out", {{"op", "unlit"}, {"inputs", {{"color", "s"}}}}}}},
          {"output", "out"}};
}

class SamplerTest : public TermTest {
 protected:
  // Writes the texture and the material, renders on every path and checks every pixel against
  // expected(u, v), where (u, v) is the uv the pixel's centre gives `sample` (before scale/offset).
  void renderAll(const Image& texture, const Json& graph, const std::function<V4(double, double)>& expected,
                 double tolerance, const std::string& what) {
    TempDir dir;
    std::string error;
    ASSERT_TRUE(writePng(dir.file("tex.png"), texture, error)) << error;
    dir.write("material.json", graph);
    PlaneScene s;
    s.width = s.height = kSize;
    const std::string scene = dir.write("scene.json", planeSceneJson(s));
    for (const PathCase& path : allPaths()) {
      RenderResult r = renderOk(scene, path, kSize, kSize);
      if (!r.image || r.image->rgba.empty()) continue;
      checkEveryPixel(
          *r.image, what + " (" + path.name + ")",
          [&](uint32_t x, uint32_t y) { return expected((x + 0.5) / kSize, (y + 0.5) / kSize); }, tolerance);
    }
  }
};

// A 4x4 texture whose neighbours differ in every channel: a wrong wrap or a wrong filter weight
// shows. uv * 3 - 1 spans [-1, 2], three periods, so both borders of every mode are crossed; no pixel
// centre falls within 1/32 texel of a texel border (u * 12 - 4 = (2x + 1) * 3/32 - 4), so nearest
// filtering has no ties.
Image wrapTexture() {
  return makeTexture(4, 4, [](uint32_t i, uint32_t j) {
    return std::array<uint8_t, 4>{uint8_t(10 + 80 * i), uint8_t(10 + 80 * j),
                                  uint8_t(255 - 60 * ((i + 2 * j) % 4)), 255};
  });
}

struct WrapCase {
  Wrap u, v;
  bool nearest;
};

class SamplerWrapTest : public SamplerTest, public ::testing::WithParamInterface<WrapCase> {};

// Each pair puts every mode on both axes across the three pairs, under both filters.
TEST_P(SamplerWrapTest, EveryPixelFollowsTheWrapAndFilterFormulas) {
  const WrapCase c = GetParam();
  const Image texture = wrapTexture();
  const Json sampler = {{"filter", c.nearest ? "nearest" : "linear"},
                        {"wrap", {wrapName(c.u), wrapName(c.v)}}};
  renderAll(
      texture, samplingGraph(sampler, nullptr, 3, -1),
      [&](double u, double v) {
        return sampleRef(texture, 3 * u - 1, 3 * v - 1, c.nearest, c.u, c.v, false);
      },
      c.nearest ? 1.0 : 2.0,
      std::string(c.nearest ? "nearest" : "linear") + " " + wrapName(c.u) + "/" + wrapName(c.v));
}

INSTANTIATE_TEST_SUITE_P(Modes, SamplerWrapTest,
                         ::testing::Values(WrapCase{Wrap::Repeat, Wrap::Clamp, true},
                                           WrapCase{Wrap::Clamp, Wrap::Mirror, true},
                                           WrapCase{Wrap::Mirror, Wrap::Repeat, true},
                                           WrapCase{Wrap::Repeat, Wrap::Clamp, false},
                                           WrapCase{Wrap::Clamp, Wrap::Mirror, false},
                                           WrapCase{Wrap::Mirror, Wrap::Repeat, false}),
                         [](const auto& info) {
                           return std::string(info.param.nearest ? "Nearest" : "Linear") + "_" +
                                  wrapName(info.param.u) + "_" + wrapName(info.param.v);
                         });

// Known bytes through an srgb texture: nearest gives EOTF(byte / 255) (alpha as it is); linear
// filtering decodes before it filters, so halfway between 0 and 255 is 0.5, not EOTF(0.5) = 0.21.
TEST_F(SamplerTest, SrgbTexelsAreDecodedBeforeFiltering) {
  const Image texture = makeTexture(4, 4, [](uint32_t i, uint32_t j) {
    const uint8_t r = uint8_t(17 * (i + 4 * j));
    return std::array<uint8_t, 4>{r, uint8_t(255 - r), uint8_t(i % 2 ? 255 : 0), uint8_t(60 + 50 * j)};
  });
  for (bool nearest : {true, false}) {
    const Json sampler = {{"filter", nearest ? "nearest" : "linear"}, {"wrap", "clamp"}};
    renderAll(
        texture, samplingGraph(sampler, "srgb", 1, 0),
        [&](double u, double v) { return sampleRef(texture, u, v, nearest, Wrap::Clamp, Wrap::Clamp, true); },
        nearest ? 1.0 : 2.0, nearest ? "srgb nearest" : "srgb linear");
  }
}

// The mip level shows in the pixel: channel c of level 0 is a checkerboard of 2^c-texel cells
// (alpha 255), so in level n the channels below n are a solid 128 and the others still checkered.
// uv * k on a 64-pixel target with a 64-texel texture is a uv rate of k/64 per pixel, rho = k and
// lambda = log2(k); at integer lambda every pixel centre is a texel centre of level lambda.
Image mipTexture() {
  return makeTexture(64, 64, [](uint32_t i, uint32_t j) {
    std::array<uint8_t, 4> p{0, 0, 0, 255};
    for (uint32_t c = 0; c < 3; ++c) p[c] = (((i >> c) + (j >> c)) & 1) ? 255 : 0;
    return p;
  });
}

// Trilinear as the spec's mipmapMode linear: levels floor(lambda) and the next, by its fraction.
V4 trilinearRef(const std::vector<Image>& chain, double u, double v, double lambda) {
  const size_t lo = size_t(std::floor(lambda));
  const double f = lambda - double(lo);
  const V4 a = sampleRef(chain[lo], u, v, false, Wrap::Repeat, Wrap::Repeat, false);
  const V4 b =
      sampleRef(chain[std::min(lo + 1, chain.size() - 1)], u, v, false, Wrap::Repeat, Wrap::Repeat, false);
  V4 out;
  for (size_t c = 0; c < 4; ++c) out[c] = a[c] + (b[c] - a[c]) * f;
  return out;
}

TEST_F(SamplerTest, MipLevelFollowsTheUvRate) {
  const Image texture = mipTexture();
  const std::vector<Image> chain = chainRef(texture);
  ASSERT_EQ(chain.size(), 7u);  // 64, 32, ..., 1
  const Json sampler = {{"mipmaps", true}};
  // lambda 0, 1, 2, 3, and 2.5 (k = 4 sqrt 2: halfway between levels 2 and 3).
  for (double lambda : {0.0, 1.0, 2.0, 3.0, 2.5}) {
    const double k = std::exp2(lambda);
    renderAll(
        texture, samplingGraph(sampler, nullptr, k, 0),
        [&](double u, double v) { return trilinearRef(chain, k * u, k * v, lambda); }, 3.0,
        "mipmaps at lambda " + std::to_string(lambda));
  }
}

// Without "mipmaps" the same minification stays on level 0 (formats-v1): the checkerboard of r
// survives at lambda 2, where a mipmapped sampler would show 128.
TEST_F(SamplerTest, WithoutMipmapsLevelZeroIsSampled) {
  const Image texture = mipTexture();
  // The offset of half a texel puts every pixel centre on a texel centre of level 0.
  const double offset = 0.5 / 64;
  renderAll(
      texture, samplingGraph(nullptr, nullptr, 4, offset),
      [&](double u, double v) {
        return sampleRef(texture, 4 * u + offset, 4 * v + offset, false, Wrap::Repeat, Wrap::Repeat, false);
      },
      2.0, "no mipmaps");
}

}  // namespace
}  // namespace fenyx::rtest
