// The colour ops of issue 14 (luminance, rgb_to_hsv, hsv_to_rgb, srgb_to_linear, linear_to_srgb,
// saturation, contrast) on the GLSL path, the HLSL path and the CPU reference, against the textbook
// definitions evaluated here in double precision: grey, black and the pure hues, the sRGB curves on
// both sides of their knees, alpha passing through, float3 colours (op_cells.h), and a sweep of hues
// at every pixel.
#include <algorithm>
#include <cmath>

#include "op_cells.h"

namespace fenyx::rtest {
namespace {

// HSV as Foley and van Dam define it, hue in turns.
V4 rgbToHsv(const V4& c) {
  const double v = std::max({c[0], c[1], c[2]});
  const double d = v - std::min({c[0], c[1], c[2]});
  double sixths = 0;
  if (d > 0) {
    if (v == c[0])
      sixths = std::fmod((c[1] - c[2]) / d + 6, 6);
    else if (v == c[1])
      sixths = (c[2] - c[0]) / d + 2;
    else
      sixths = (c[0] - c[1]) / d + 4;
  }
  return {sixths / 6, v > 0 ? d / v : 0, v, c[3]};
}

// The sector construction: chroma C = v s, X = C (1 - |H' mod 2 - 1|), plus m = v - C.
V4 hsvToRgb(const V4& hsv) {
  const double h = 6 * (hsv[0] - std::floor(hsv[0]));
  const double c = hsv[2] * hsv[1];
  const double x = c * (1 - std::abs(std::fmod(h, 2) - 1));
  const double m = hsv[2] - c;
  const int sector = std::min(5, int(h));
  const V3 rgb = sector == 0   ? V3{c, x, 0}
                 : sector == 1 ? V3{x, c, 0}
                 : sector == 2 ? V3{0, c, x}
                 : sector == 3 ? V3{0, x, c}
                 : sector == 4 ? V3{x, 0, c}
                               : V3{c, 0, x};
  return {rgb[0] + m, rgb[1] + m, rgb[2] + m, hsv[3]};
}

// IEC 61966-2-1.
double decode(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
double encode(double l) {
  return l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1 / 2.4) - 0.055;
}
double luminance(const V4& c) {
  return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
}
V4 perChannel(const V4& c, double (*f)(double)) {
  return {f(c[0]), f(c[1]), f(c[2]), c[3]};
}

CellInput color(const V4& c, const std::string& port = "color") {
  return {port, "float4", {c[0], c[1], c[2], c[3]}};
}
OpCell cell(const std::string& op, std::vector<CellInput> in, const V4& expected, const std::string& what,
            const V4& scale = {1, 1, 1, 1}) {
  return OpCell{op, std::move(in), expected, 4, {0, 0, 0, 0}, scale, what};
}

using ColorOpsTest = OpCellTest;

TEST_F(ColorOpsTest, RgbToHsvOfGreyBlackAndThePureHues) {
  const std::vector<std::pair<V4, std::string>> colors = {
      {{0.5, 0.5, 0.5, 0.25}, "grey: hue and saturation 0"},
      {{0, 0, 0, 1}, "black: saturation 0, not 0/0"},
      {{1, 0, 0, 1}, "red: hue 0"},
      {{1, 1, 0, 0.5}, "yellow: 1/6 (r and g tie: r wins)"},
      {{0, 1, 0, 1}, "green: 1/3"},
      {{0, 1, 1, 0.75}, "cyan: 1/2"},
      {{0, 0, 1, 1}, "blue: 2/3"},
      {{1, 0, 1, 1}, "magenta: 5/6"},
      {{0.2, 0.4, 0.8, 0.5}, "a blue"},
      {{0.9, 0.1, 0.3, 1}, "a red with more blue than green: hue wraps below 1"},
  };
  std::vector<OpCell> cells;
  for (const auto& [c, what] : colors) cells.push_back(cell("rgb_to_hsv", {color(c)}, rgbToHsv(c), what));
  checkCells(cells);
}

TEST_F(ColorOpsTest, HsvToRgbOfHuesAndTheirWrap) {
  const std::vector<std::pair<V4, std::string>> hsvs = {
      {{0, 1, 1, 1}, "red"},
      {{1.0 / 3, 1, 1, 0.5}, "green"},
      {{2.0 / 3, 1, 0.5, 1}, "half-bright blue"},
      {{1.25, 0.5, 0.8, 0.3}, "hue 1.25 is hue 0.25"},
      {{0.9, 0, 0.6, 1}, "saturation 0: grey whatever the hue"},
      {{5.0 / 6, 1, 1, 1}, "magenta"},
      {{0.55, 0.7, 0.9, 0.6}, "a cyan-blue"},
  };
  std::vector<OpCell> cells;
  for (const auto& [hsv, what] : hsvs)
    cells.push_back(cell("hsv_to_rgb", {color(hsv, "hsv")}, hsvToRgb(hsv), what));
  checkCells(cells);
}

// The curves' small values are scaled up so that the two branches differ by more than the
// tolerance (at 0.01: 0.000774 on the linear part, 0.00124 on the power part).
TEST_F(ColorOpsTest, SrgbCurvesAtTheirKneesAndTheAdjustments) {
  const V4 lowDecode{0.01, 0.04045, 0.5, 0.3}, highDecode{0.05, 1, 0.2, 0.7};
  const V4 lowEncode{0.001, 0.0031308, 0.2, 0.6}, highEncode{0.004, 1, 0.5, 0.9};
  const V4 c{0.2, 0.4, 0.8, 0.5};
  const double grey = luminance(c);
  auto saturated = [&](double amount) {
    V4 r = c;
    for (int k = 0; k < 3; ++k) r[k] = grey + (c[k] - grey) * amount;
    return r;
  };
  auto contrasted = [&](double amount, double pivot) {
    V4 r = c;
    for (int k = 0; k < 3; ++k) r[k] = (c[k] - pivot) * amount + pivot;
    return r;
  };
  const V4 white{1, 1, 1, 0};
  std::vector<OpCell> cells = {
      cell("srgb_to_linear", {color(lowDecode)}, perChannel(lowDecode, decode), "below and at 0.04045",
           {400, 100, 1, 1}),
      cell("srgb_to_linear", {color(highDecode)}, perChannel(highDecode, decode), "above the knee",
           {100, 1, 1, 1}),
      cell("linear_to_srgb", {color(lowEncode)}, perChannel(lowEncode, encode), "below and at 0.0031308",
           {10, 10, 1, 1}),
      cell("linear_to_srgb", {color(highEncode)}, perChannel(highEncode, encode), "above the knee",
           {10, 1, 1, 1}),
      OpCell{"luminance",
             {color(c)},
             V4{grey, grey, grey, grey},
             1,
             {0, 0, 0, 0},
             {1, 1, 1, 1},
             "Rec. 709 weights"},
      OpCell{"luminance",
             {color(white)},
             V4{1, 1, 1, 1},
             1,
             {0, 0, 0, 0},
             {1, 1, 1, 1},
             "white: weights sum to 1"},
      cell("saturation", {color(c), {"amount", "float", {0}}}, saturated(0), "amount 0: its grey"),
      cell("saturation", {color(c), {"amount", "float", {0.5}}}, saturated(0.5), "amount 0.5"),
      cell("saturation", {color(c), {"amount", "float", {1.2}}}, saturated(1.2),
           "amount 1.2: more saturated"),
      cell("saturation", {color(c)}, c, "the default amount 1 keeps the colour"),
      cell("contrast", {color(c), {"amount", "float", {1.5}}}, contrasted(1.5, 0.5),
           "around the default pivot 0.5"),
      cell("contrast", {color(c), {"amount", "float", {0.5}}, {"pivot", "float", {0.2}}},
           contrasted(0.5, 0.2), "around pivot 0.2"),
  };
  checkCells(cells);
}

// A float3 colour: the same values in r, g and b, and a float3 result (shown with alpha 0); luminance
// of a float3 is a float.
TEST_F(ColorOpsTest, AFloat3ColourGivesTheSameRgbAsAFloat4) {
  const V4 c{0.2, 0.4, 0.8, 0}, hsv{0.55, 0.7, 0.9, 0};
  auto rgb = [](const V4& v) { return std::vector<double>{v[0], v[1], v[2]}; };
  auto noAlpha = [](V4 v) {
    v[3] = 0;
    return v;
  };
  const double grey = luminance(c);
  V4 saturated = c, contrasted = c;
  for (int k = 0; k < 3; ++k) {
    saturated[k] = grey + (c[k] - grey) * 0.5;
    contrasted[k] = (c[k] - 0.5) * 1.5 + 0.5;
  }
  auto cell3 = [](const std::string& op, std::vector<CellInput> in, const V4& expected,
                  const std::string& what) {
    return OpCell{op, std::move(in), expected, 3, {0, 0, 0, 0}, {1, 1, 1, 1}, what};
  };
  checkCells({
      cell3("srgb_to_linear", {{"color", "float3", rgb(c)}}, noAlpha(perChannel(c, decode)), "float3"),
      cell3("linear_to_srgb", {{"color", "float3", rgb(c)}}, noAlpha(perChannel(c, encode)), "float3"),
      cell3("rgb_to_hsv", {{"color", "float3", rgb(c)}}, noAlpha(rgbToHsv(c)), "float3"),
      cell3("hsv_to_rgb", {{"hsv", "float3", rgb(hsv)}}, noAlpha(hsvToRgb(hsv)), "float3"),
      cell3("saturation", {{"color", "float3", rgb(c)}, {"amount", "float", {0.5}}}, saturated, "float3"),
      cell3("contrast", {{"color", "float3", rgb(c)}, {"amount", "float", {1.5}}}, contrasted, "float3"),
      OpCell{"luminance",
             {{"color", "float3", rgb(c)}},
             V4{grey, grey, grey, grey},
             1,
             {0, 0, 0, 0},
             {1, 1, 1, 1},
             "of a float3: a float"},
  });
}

constexpr const char* kHueSweep = R"({
  "fenyx": 1,
  "name": "hue_sweep",
  "nodes": {
    "p":     { "op": "world_position" },
    "xy":    { "op": "swizzle", "components": "xy", "inputs": { "a": "p" } },
    "uv":    { "op": "remap", "inputs": { "x": "xy", "inLow": -1, "inHigh": 1 } },
    "hsv":   { "op": "combine", "inputs": { "x": "uv", "z": 0.9, "w": 1 } },
    "rgb":   { "op": "hsv_to_rgb", "inputs": { "hsv": "hsv" } },
    "back":  { "op": "rgb_to_hsv", "inputs": { "color": "rgb" } },
    "s":     { "op": "swizzle", "components": "y", "inputs": { "a": "back" } },
    "grey":  { "op": "combine", "inputs": { "x": "s", "y": 0, "z": 0, "w": 1 } },
    "lin":   { "op": "srgb_to_linear", "inputs": { "color": "grey" } },
    "a":     { "op": "swizzle", "components": "x", "inputs": { "a": "lin" } },
    "rgb3":  { "op": "swizzle", "components": "xyz", "inputs": { "a": "rgb" } },
    "color": { "op": "combine", "inputs": { "x": "rgb3", "w": "a" } }
  },
  "output": "color"
})";

// rgb: hsv_to_rgb of hue u and saturation v (u, v the plane's position moved to [0, 1]), value 0.9;
// alpha: srgb_to_linear of the saturation rgb_to_hsv reads back from that colour.
TEST_F(ColorOpsTest, HueSweepAndRoundTripAtEveryPixel) {
  TempDir dir;
  dir.write("material.json", kHueSweep);
  PlaneScene s;
  s.width = s.height = 32;
  const std::string scene = dir.write("scene.json", planeSceneJson(s));
  auto expected = [&](uint32_t px, uint32_t py) -> V4 {
    const V3 p = planePoint(s, px, py);
    const V4 rgb = hsvToRgb({(p[0] + 1) / 2, (p[1] + 1) / 2, 0.9, 1});
    return {rgb[0], rgb[1], rgb[2], decode(rgbToHsv(rgb)[1])};
  };
  const std::vector<Image> images = renderAndCheck(
      scene, s.width, s.height,
      {{4, 4, expected(4, 4), "an orange"}, {28, 28, expected(28, 28), "a pale magenta"}}, allPaths());
  for (size_t i = 0; i < images.size(); ++i) checkEveryPixel(images[i], allPaths()[i].name, expected);
}

}  // namespace
}  // namespace fenyx::rtest
