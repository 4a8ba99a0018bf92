// Post-process graphs ("kind": "post_process"), run in a compute stage on the rendered image, on the
// GLSL path, the HLSL path and the CPU reference, against values computed here: the rendered
// image is a known function of the pixel (an unlit plane coloured by its uv), and the post-process
// a known function of that image.
#include <cmath>

#include "term_support.h"

namespace fenyx::rtest {
namespace {

// An unlit plane whose colour is (u, v, 0.5, 1): under PlaneScene's camera pixel (x, y) of a W x H
// image shows ((x + 0.5) / W, (y + 0.5) / H, 0.5, 1).
const char* kUvMaterial = R"({"fenyx": 1, "name": "uv_colour", "nodes": {
  "uv": { "op": "texcoord" },
  "c":  { "op": "combine", "inputs": { "x": "uv", "z": 0.5, "w": 1 } }
}, "output": "c"})";

// What the rendered rgba8 image holds at (x, y), clamped to the image as image_sample clamps.
double rendered(int x, int y, int c, uint32_t w, uint32_t h) {
  x = std::clamp(x, 0, int(w) - 1);
  y = std::clamp(y, 0, int(h) - 1);
  const double v = c == 0 ? (x + 0.5) / w : c == 1 ? (y + 0.5) / h : c == 2 ? 0.5 : 1.0;
  return std::floor(v * 255.0 + 0.5) / 255.0;
}

using PostProcessTest = TermTest;

TEST_F(PostProcessTest, NeighbourSampleTimesExposure) {
  TempDir dir;
  dir.write("material.json", kUvMaterial);
  dir.write("post.json", R"({"fenyx": 1, "name": "shift", "kind": "post_process", "nodes": {
    "exposure": { "op": "parameter", "type": "float", "default": 1.5 },
    "n": { "op": "image_sample", "inputs": { "offset": [2.2, -0.7] } },
    "e": { "op": "multiply", "inputs": { "a": "n", "b": "exposure" } },
    "rgb": { "op": "swizzle", "components": "rgb", "inputs": { "a": "e" } },
    "c": { "op": "combine", "inputs": { "x": "rgb", "w": 1 } }
  }, "output": "c"})");
  PlaneScene s;
  Json scene = planeSceneJson(s);
  scene["post"] = "post.json";
  const std::string path = dir.write("scene.json", scene);
  for (const PathCase& p : allPaths()) {
    const RenderResult r = renderOk(path, p, s.width, s.height);
    if (!r.image) continue;
    // offset (2.2, -0.7) rounds to (2, -1); the edge column and row clamp.
    checkEveryPixel(*r.image, p.name, [&](uint32_t x, uint32_t y) {
      V4 e;
      for (int c = 0; c < 3; ++c)
        e[size_t(c)] = std::min(1.0, 1.5 * rendered(int(x) + 2, int(y) - 1, c, s.width, s.height));
      e[3] = 1;
      return e;
    });
  }
}

TEST_F(PostProcessTest, PixelCoordAndImageSizeOnAnImageNotAMultipleOfTheWorkGroup) {
  TempDir dir;
  dir.write("material.json", kUvMaterial);
  dir.write("post.json", R"({"fenyx": 1, "name": "coords", "kind": "post_process", "nodes": {
    "p": { "op": "pixel_coord" }, "s": { "op": "image_size" },
    "q": { "op": "divide", "inputs": { "a": "p", "b": "s" } },
    "c": { "op": "combine", "inputs": { "x": "q", "z": 0.25, "w": 1 } }
  }, "output": "c"})");
  PlaneScene s;
  s.width = 37;
  s.height = 21;
  Json scene = planeSceneJson(s);
  scene["post"] = "post.json";
  const std::string path = dir.write("scene.json", scene);
  for (const PathCase& p : allPaths()) {
    const RenderResult r = renderOk(path, p, s.width, s.height);
    if (!r.image) continue;
    checkEveryPixel(*r.image, p.name, [&](uint32_t x, uint32_t y) {
      return V4{(x + 0.5) / s.width, (y + 0.5) / s.height, 0.25, 1};
    });
  }
}

// What a scene names must be of the right kind, each reported where the scene names it.
TEST_F(PostProcessTest, KindsMustMatchWhereTheSceneNamesThem) {
  TempDir dir;
  dir.write("material.json", kUvMaterial);
  dir.write("post.json", R"({"fenyx": 1, "kind": "post_process", "nodes": {
    "c": { "op": "image" } }, "output": "c"})");
  PlaneScene s;
  Json scene = planeSceneJson(s);
  scene["post"] = "material.json";
  const std::string wrongPost = dir.write("scene.json", scene);
  scene["post"] = "post.json";
  scene["material"] = "post.json";
  const std::string wrongMaterial = dir.write("scene2.json", scene);
  for (const PathCase& p : allPaths()) {
    RenderResult r = renderer().render(wrongPost, p.options);
    EXPECT_EQ(r.status, Status::InputError) << p.name;
    EXPECT_NE(r.diags.format().find("scene.json: /post: error: '"), std::string::npos) << r.diags.format();
    EXPECT_NE(r.diags.format().find("is a material, not a post-process graph"), std::string::npos);
    r = renderer().render(wrongMaterial, p.options);
    EXPECT_EQ(r.status, Status::InputError) << p.name;
    EXPECT_NE(r.diags.format().find("scene2.json: /material: error: '"), std::string::npos)
        << r.diags.format();
    EXPECT_NE(r.diags.format().find("is a post-process graph"), std::string::npos);
  }
}

}  // namespace
}  // namespace fenyx::rtest
