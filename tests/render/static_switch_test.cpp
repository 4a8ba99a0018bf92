// Static switches (docs/formats.md, "Static switches and variants") on the GLSL path, the HLSL path
// and the CPU reference: a scene's "parameters" choose the variant of each static parameter, and
// every pixel of each variant is the chosen branch's formula. The branches read uv, so a wrong
// branch (or both branches blended) shows.
#include "term_support.h"

namespace fenyx::rtest {
namespace {

constexpr const char* kMaterial = R"({"fenyx": 1, "name": "switched", "nodes": {
  "quality": {"op": "parameter", "type": "enum", "values": ["low", "medium", "high"], "static": true, "default": "medium"},
  "use_tint": {"op": "parameter", "type": "bool", "static": true},
  "uv": {"op": "texcoord"},
  "u": {"op": "swizzle", "components": "x", "inputs": {"a": "uv"}},
  "v": {"op": "swizzle", "components": "y", "inputs": {"a": "uv"}},
  "ramp": {"op": "combine", "inputs": {"x": "u", "y": "v", "z": 0.5, "w": 1}},
  "flat": {"op": "constant", "value": [0.25, 0.5, 0.75, 1]},
  "base": {"op": "static_switch", "inputs": {"switch": "quality", "low": "flat", "medium": "flat", "high": "ramp"}},
  "tint": {"op": "parameter", "type": "float4", "default": [1, 0.5, 0.25, 1]},
  "tinted": {"op": "multiply", "inputs": {"a": "base", "b": "tint"}},
  "color": {"op": "static_switch", "inputs": {"switch": "use_tint", "true": "tinted", "false": "base"}},
  "out": {"op": "unlit", "inputs": {"color": "color"}}
}, "output": "out"})";

struct Variant {
  const char* quality;
  bool tint;
};

using StaticSwitchTest = TermTest;

TEST_F(StaticSwitchTest, EachVariantIsItsBranchOnEveryPath) {
  TempDir dir;
  dir.write("material.json", kMaterial);
  PlaneScene s;  // 64 x 64, the plane filling it: uv = ((x + 0.5) / 64, (y + 0.5) / 64)
  const V4 tint{1, 0.5, 0.25, 1};
  for (const Variant& variant :
       {Variant{"low", false}, Variant{"medium", true}, Variant{"high", false}, Variant{"high", true}}) {
    SCOPED_TRACE(std::string(variant.quality) + (variant.tint ? ", tinted" : ""));
    Json scene = planeSceneJson(s);
    scene["parameters"] = {{"quality", variant.quality}, {"use_tint", variant.tint}};
    const std::string path =
        dir.write(std::string("scene_") + variant.quality + (variant.tint ? "_t" : "") + ".json", scene);
    const auto expected = [&](uint32_t x, uint32_t y) {
      V4 base = std::string(variant.quality) == "high" ? V4{(x + 0.5) / s.width, (y + 0.5) / s.height, 0.5, 1}
                                                       : V4{0.25, 0.5, 0.75, 1};
      if (variant.tint)
        for (int c = 0; c < 4; ++c) base[size_t(c)] *= tint[size_t(c)];
      return base;
    };
    const std::vector<Image> images =
        renderAndCheck(path, s.width, s.height, {{10, 20, expected(10, 20), "pixel"}}, allPaths());
    for (size_t i = 0; i < images.size(); ++i) checkEveryPixel(images[i], allPaths()[i].name, expected);
  }
}

TEST_F(StaticSwitchTest, AValueTheParameterLacksIsAnError) {
  TempDir dir;
  dir.write("material.json", kMaterial);
  Json scene = planeSceneJson(PlaneScene{});
  scene["parameters"] = {{"quality", "ultra"}};
  const std::string path = dir.write("scene.json", scene);
  const testcommon::ProcessResult r =
      testcommon::run({fenyxCli(), "render", path, "-o", dir.file("x.png"), "--via", "cpu"});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_EQ(r.err,
            path +
                ": /parameters/quality: error: 'quality' is a static parameter of the material: expected one "
                "of its values (low, medium, high)\n");
}

}  // namespace
}  // namespace fenyx::rtest
