// A scene's "output_encoding" (docs/formats.md, "Texture sampling"): "srgb" stores the shaded
// colour encoded with the sRGB OETF before quantizing (an _SRGB attachment on Vulkan, the exact OETF
// on the CPU), the background too; alpha is never encoded. With a post-process the post-process's
// 8-bit output is encoded. Expected values come from the OETF written out here.
#include <cmath>

#include "term_support.h"

namespace fenyx::rtest {
namespace {

double oetf(double l) {  // linear -> sRGB (IEC 61966-2-1)
  return l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1 / 2.4) - 0.055;
}

double byteOf(double c) {
  return std::floor(c * 255 + 0.5);
}

// Left half of the target: the plane (x < 0 of it) in a constant colour; the right half shows the
// background, the plane being scaled into the left half.
constexpr const char* kMaterial = R"({"fenyx": 1, "name": "flat", "nodes": {
  "out": { "op": "unlit", "inputs": { "color": [0.002, 0.2, 0.5, 0.7] } } }, "output": "out"})";
const V4 kColor{0.002, 0.2, 0.5, 0.7};
const V4 kBackground{0.05, 0.6, 1.0, 1.0};

Json sceneJson(const char* encoding, bool withPost) {
  PlaneScene s;
  s.width = s.height = 16;
  s.background = kBackground;
  // x in [-1, 0]: translate -0.5 and scale 0.5 in x.
  s.world = std::array<double, 16>{0.5, 0, 0, -0.5, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  Json j = planeSceneJson(s);
  if (encoding) j["output_encoding"] = encoding;
  if (withPost) j["post"] = "post.json";
  return j;
}

class OutputEncodingTest : public TermTest {};

TEST_F(OutputEncodingTest, SrgbEncodesTheShadedColourAndTheBackground) {
  TempDir dir;
  dir.write("material.json", kMaterial);
  const std::string linear = dir.write("linear.json", sceneJson(nullptr, false));
  const std::string srgb = dir.write("srgb.json", sceneJson("srgb", false));
  V4 encoded = kColor, background = kBackground;
  for (size_t c = 0; c < 3; ++c) {
    encoded[c] = oetf(kColor[c]);
    background[c] = oetf(kBackground[c]);
  }
  // The default keeps today's bytes; srgb moves every colour channel (0.2 -> 124, not 51).
  renderAndCheck(linear, 16, 16,
                 {{3, 8, kColor, "plane, linear"}, {12, 8, kBackground, "background, linear"}}, allPaths(),
                 1.0);
  renderAndCheck(srgb, 16, 16, {{3, 8, encoded, "plane, srgb"}, {12, 8, background, "background, srgb"}},
                 allPaths(), 1.0);
}

// With a post-process (the identity here) the draw stays linear and the 8-bit result is encoded:
// byte b becomes round(OETF(b / 255) * 255).
TEST_F(OutputEncodingTest, WithAPostProcessItsOutputIsEncoded) {
  TempDir dir;
  dir.write("material.json", kMaterial);
  dir.write("post.json", R"({"fenyx": 1, "name": "identity", "kind": "post_process", "nodes": {
    "n": { "op": "image_sample", "inputs": { "offset": [0, 0] } } }, "output": "n"})");
  const std::string scene = dir.write("scene.json", sceneJson("srgb", true));
  V4 expected = kColor;
  for (size_t c = 0; c < 3; ++c) expected[c] = oetf(byteOf(kColor[c]) / 255);
  expected[3] = byteOf(kColor[3]) / 255;
  renderAndCheck(scene, 16, 16, {{3, 8, expected, "plane through the post-process"}}, allPaths(), 1.0);
}

TEST_F(OutputEncodingTest, AnUnknownEncodingIsRefusedAtItsPointer) {
  TempDir dir;
  dir.write("material.json", kMaterial);
  const std::string scene = dir.write("scene.json", sceneJson("gamma", false));
  for (const PathCase& path : allPaths()) {
    RenderResult r = renderer().render(scene, path.options);
    EXPECT_EQ(r.status, Status::InputError) << path.name;
    ASSERT_EQ(r.diags.all().size(), 1u) << path.name;
    EXPECT_EQ(r.diags.all()[0].pointer, "/output_encoding");
    EXPECT_NE(r.diags.all()[0].message.find("unknown output encoding 'gamma'"), std::string::npos);
  }
}

}  // namespace
}  // namespace fenyx::rtest
