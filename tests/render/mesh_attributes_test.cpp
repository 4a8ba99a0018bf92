// The mesh attributes beyond position, normal and uv (tangent, color, uv1) and the normal_map op,
// per pixel on the GLSL path, the HLSL path and the CPU reference, against values computed here:
// the tangent frame under rotating and mirroring world matrices, vertex colours interpolated over
// triangles whose colours the test wrote, and a normal map of known slope lit at a known angle.
#include <cmath>
#include <numbers>

#include "image/png.h"
#include "term_support.h"

namespace fenyx::rtest {
namespace {

using MeshAttributesTest = TermTest;

// An unlit material showing the world tangent as rgb = (t + 1) / 2 and the handedness as
// alpha = 0.5 + 0.25 w.
constexpr const char* kTangentMaterial = R"({
  "fenyx": 1,
  "name": "tangent_view",
  "nodes": {
    "t":     { "op": "tangent" },
    "txyz":  { "op": "swizzle", "components": "xyz", "inputs": { "a": "t" } },
    "tw":    { "op": "swizzle", "components": "w", "inputs": { "a": "t" } },
    "half":  { "op": "multiply", "inputs": { "a": "txyz", "b": 0.5 } },
    "rgb":   { "op": "add", "inputs": { "a": "half", "b": 0.5 } },
    "quarter": { "op": "multiply", "inputs": { "a": "tw", "b": 0.25 } },
    "alpha": { "op": "add", "inputs": { "a": "quarter", "b": 0.5 } },
    "color": { "op": "combine", "inputs": { "x": "rgb", "w": "alpha" } }
  },
  "output": "color"
})";

V4 tangentColor(const V3& t, double w) {
  return {0.5 * t[0] + 0.5, 0.5 * t[1] + 0.5, 0.5 * t[2] + 0.5, 0.5 + 0.25 * w};
}

TEST_F(MeshAttributesTest, TangentFollowsTheWorldMatrixAndAMirrorFlipsItsHandedness) {
  TempDir dir;
  dir.write("material.json", kTangentMaterial);
  struct Case {
    const char* what;
    std::array<double, 16> world;
    V3 tangent;
    double w;
  };
  // Row-major. The plane's tangent is +x with w = +1.
  const Case cases[] = {
      {"identity", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, {1, 0, 0}, 1},
      {"rotated 90 degrees about z", {0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, {0, 1, 0}, 1},
      {"scaled by 3 along x", {3, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, {1, 0, 0}, 1},
      {"mirrored in x", {-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, {-1, 0, 0}, -1},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    PlaneScene s;
    s.world = c.world;
    s.halfHeight = 0.5;  // inside the plane under every case
    const std::string scene = dir.write("scene.json", planeSceneJson(s));
    const V4 expected = tangentColor(c.tangent, c.w);
    const std::vector<Image> images =
        renderAndCheck(scene, s.width, s.height, {{32, 32, expected, c.what}}, allPaths());
    for (size_t i = 0; i < images.size(); ++i)
      checkEveryPixel(images[i], allPaths()[i].name, [&](uint32_t, uint32_t) { return expected; });
  }
}

// Two triangles over the plane's square, one colour per corner; uv1 shown in the blue and alpha of a
// second material.
constexpr const char* kColouredObj = R"(v -1 -1 0 1 0 0
v 1 -1 0 0 1 0
v 1 1 0 0 0 1
v -1 1 0 0.25 0.5 0.75
vn 0 0 1
f 1//1 2//1 3//1
f 1//1 3//1 4//1
)";

// The colour kColouredObj's triangles give point p of the square: with the orthographic camera,
// interpolation is affine, so it is the barycentric blend of its triangle's corner colours.
V4 colouredQuadAt(const V3& p) {
  const V3 corner[4] = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  const V4 colour[4] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {0.25, 0.5, 0.75, 1}};
  const int tri[3] = {0, p[1] <= p[0] ? 1 : 2, p[1] <= p[0] ? 2 : 3};
  const V3 &a = corner[tri[0]], &b = corner[tri[1]], &c = corner[tri[2]];
  const double area = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
  const double wb = ((p[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (p[1] - a[1])) / area;
  const double wc = ((b[0] - a[0]) * (p[1] - a[1]) - (p[0] - a[0]) * (b[1] - a[1])) / area;
  V4 r{};
  for (int k = 0; k < 4; ++k)
    r[k] = (1 - wb - wc) * colour[tri[0]][k] + wb * colour[tri[1]][k] + wc * colour[tri[2]][k];
  return r;
}

TEST_F(MeshAttributesTest, VertexColoursInterpolateOverEachTriangle) {
  TempDir dir;
  dir.write("quad.obj", kColouredObj);
  dir.write("material.json", R"({ "fenyx": 1, "name": "vertex_colour",
    "nodes": { "c": { "op": "color" } }, "output": "c" })");
  PlaneScene s;
  Json doc = planeSceneJson(s);
  doc["mesh"] = "quad.obj";
  const std::string scene = dir.write("scene.json", doc);
  const auto expected = [&](uint32_t px, uint32_t py) { return colouredQuadAt(planePoint(s, px, py)); };
  const std::vector<Image> images = renderAndCheck(
      scene, s.width, s.height,
      {{2, 61, expected(2, 61), "near the red corner"}, {40, 20, expected(40, 20), "upper right"}},
      allPaths());
  // Pixels whose centre lies on the shared diagonal may belong to either triangle: both agree there.
  for (size_t i = 0; i < images.size(); ++i) checkEveryPixel(images[i], allPaths()[i].name, expected);
}

// The same colours where other stages run between vertex and fragment: a geometry stage (the material
// also reads the face normal) passes them on; tessellation (a displacement of zero, 4 segments per
// edge) interpolates them over each patch. Both give the single-stage values.
TEST_F(MeshAttributesTest, VertexColoursPassThroughGeometryAndTessellationStages) {
  TempDir dir;
  dir.write("quad.obj", kColouredObj);
  dir.write("geometry.json", R"({ "fenyx": 1, "name": "vertex_colour_geometry",
    "nodes": { "c": { "op": "color" }, "n": { "op": "face_normal" },
               "nz": { "op": "swizzle", "components": "z", "inputs": { "a": "n" } },
               "out": { "op": "multiply", "inputs": { "a": "c", "b": "nz" } } }, "output": "out" })");
  dir.write("tessellated.json", R"({ "fenyx": 1, "name": "vertex_colour_tessellated",
    "nodes": { "c": { "op": "color" }, "zero": { "op": "constant", "value": 0 },
               "n": { "op": "world_normal" }, "nz": { "op": "swizzle", "components": "z", "inputs": { "a": "n" } },
               "out": { "op": "multiply", "inputs": { "a": "c", "b": "nz" } } },
    "output": "out", "displacement": "zero", "tessellation": { "factor": 4 } })");
  for (const char* material : {"geometry.json", "tessellated.json"}) {
    SCOPED_TRACE(material);
    PlaneScene s;
    s.material = material;
    Json doc = planeSceneJson(s);
    doc["mesh"] = "quad.obj";
    const std::string scene = dir.write("scene.json", doc);
    const auto expected = [&](uint32_t px, uint32_t py) { return colouredQuadAt(planePoint(s, px, py)); };
    const std::vector<Image> images =
        renderAndCheck(scene, s.width, s.height, {{40, 20, expected(40, 20), "upper right"}}, allPaths());
    for (size_t i = 0; i < images.size(); ++i) checkEveryPixel(images[i], allPaths()[i].name, expected);
  }
}

TEST_F(MeshAttributesTest, BuiltInMeshesRepeatUvInUv1) {
  TempDir dir;
  dir.write("material.json", R"({ "fenyx": 1, "name": "uv1_view",
    "nodes": { "a": { "op": "uv1" }, "b": { "op": "texcoord" },
               "c": { "op": "combine", "inputs": { "x": "a", "z": "b" } } }, "output": "c" })");
  PlaneScene s;
  const std::string scene = dir.write("scene.json", planeSceneJson(s));
  auto expected = [&](uint32_t px, uint32_t py) -> V4 {
    const V3 p = planePoint(s, px, py);
    const double u = (p[0] + 1) / 2, v = (1 - p[1]) / 2;
    return {u, v, u, v};
  };
  const std::vector<Image> images =
      renderAndCheck(scene, s.width, s.height, {{10, 50, expected(10, 50), "lower left"}}, allPaths());
  for (size_t i = 0; i < images.size(); ++i) checkEveryPixel(images[i], allPaths()[i].name, expected);
}

// The normal map: every texel the tangent-space normal (sin a, 0, cos a) tilted towards +u, encoded
// as rgb = round((n + 1) / 2 * 255). Lit by a directional light, diffuse white, no ambient: the
// pixel is the cosine between the mapped normal and the light.
constexpr const char* kNormalMapMaterial = R"({
  "fenyx": 1,
  "name": "normal_mapped",
  "nodes": {
    "map":      { "op": "parameter", "type": "texture2d", "default": "normal.png" },
    "strength": { "op": "parameter", "type": "float", "default": 1 },
    "uv":       { "op": "texcoord" },
    "texel":    { "op": "sample", "inputs": { "texture": "map", "uv": "uv" } },
    "n":        { "op": "normal_map", "inputs": { "texel": "texel", "strength": "strength" } },
    "lit":      { "op": "phong", "inputs": { "diffuseColor": [1, 1, 1, 1], "normal": "n" } }
  },
  "output": "lit"
})";

TEST_F(MeshAttributesTest, NormalMapOfKnownSlopeLitAtAKnownAngle) {
  TempDir dir;
  const double slope = 30 * std::numbers::pi / 180;
  const double encoded[3] = {std::round((std::sin(slope) + 1) / 2 * 255), std::round(0.5 * 255),
                             std::round((std::cos(slope) + 1) / 2 * 255)};
  Image texture;
  texture.width = texture.height = 4;
  texture.rgba.resize(4 * 4 * 4);
  for (size_t i = 0; i < texture.rgba.size(); i += 4)
    for (int k = 0; k < 4; ++k) texture.rgba[i + size_t(k)] = uint8_t(k < 3 ? encoded[k] : 255);
  std::string error;
  ASSERT_TRUE(writePng(dir.file("normal.png"), texture, error)) << error;
  dir.write("material.json", kNormalMapMaterial);
  // The decoded tangent-space normal, as the shader sees the texel (byte / 255).
  const V3 decoded = {encoded[0] / 255 * 2 - 1, encoded[1] / 255 * 2 - 1, encoded[2] / 255 * 2 - 1};
  struct Case {
    const char* what;
    std::array<double, 16> world;
    double strength;
    V3 tangent, bitangent;  // the world frame of the plane's texture: +u and the texture's up
  };
  const Case cases[] = {
      {"identity", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, 1, {1, 0, 0}, {0, 1, 0}},
      {"half strength", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, 0.5, {1, 0, 0}, {0, 1, 0}},
      {"rotated 90 degrees about z",
       {0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1},
       1,
       {0, 1, 0},
       {-1, 0, 0}},
      // Mirrored: +u now runs along -x; the texture's up stays +y, so the frame is left-handed.
      {"mirrored in x", {-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, 1, {-1, 0, 0}, {0, 1, 0}},
  };
  LightDesc light;
  light.direction = {-std::sin(0.6), -0.2, -std::cos(0.6)};  // from the +x side, slightly from +y
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    PlaneScene s;
    s.world = c.world;
    s.halfHeight = 0.5;
    s.lights = {light};
    Json doc = planeSceneJson(s);
    doc["parameters"] = {{"strength", c.strength}};
    const std::string scene = dir.write("scene.json", doc);
    const V3 n =
        norm3(add(add(scale(c.tangent, decoded[0] * c.strength), scale(c.bitangent, decoded[1] * c.strength)),
                  V3{0, 0, decoded[2]}));
    PhongMaterial m;
    const V4 expected = phongRef(m, s.ambientLight, s.lights, {0, 0, 0}, n, {0, 0, s.eyeZ});
    const std::vector<Image> images =
        renderAndCheck(scene, s.width, s.height, {{32, 32, expected, c.what}}, allPaths());
    for (size_t i = 0; i < images.size(); ++i)
      checkEveryPixel(images[i], allPaths()[i].name, [&](uint32_t, uint32_t) { return expected; });
  }
  // The slope matters: the flat normal would give another value (the test could fail).
  PhongMaterial m;
  const V4 flat = phongRef(m, {0, 0, 0, 1}, {light}, {0, 0, 0}, {0, 0, 1}, {0, 0, 5});
  const V3 tilted = norm3(V3{decoded[0], decoded[1], decoded[2]});
  const V4 mapped = phongRef(m, {0, 0, 0, 1}, {light}, {0, 0, 0}, tilted, {0, 0, 5});
  EXPECT_GT(std::abs(flat[0] - mapped[0]) * 255, 10.0);
}

// bump: a height that is a plane of known slopes, h = kx x + ky y, tilts the normal to the normal of
// the surface z = h, normalize(-kx, -ky, 1) (exactly: the height and the position are linear, so
// every derivative is), lit by a directional light at a known angle; no tangents involved.
TEST_F(MeshAttributesTest, BumpFromAHeightOfKnownSlope) {
  TempDir dir;
  const double kx = 0.6, ky = -0.3;
  Json graph = Json::parse(R"({ "fenyx": 1, "name": "bumped", "nodes": {
      "p": { "op": "world_position" }, "px": { "op": "swizzle", "components": "x", "inputs": { "a": "p" } },
      "py": { "op": "swizzle", "components": "y", "inputs": { "a": "p" } },
      "hx": { "op": "multiply", "inputs": { "a": "px", "b": 0.6 } },
      "hy": { "op": "multiply", "inputs": { "a": "py", "b": -0.3 } },
      "h": { "op": "add", "inputs": { "a": "hx", "b": "hy" } },
      "n": { "op": "bump", "inputs": { "height": "h" } },
      "lit": { "op": "phong", "inputs": { "diffuseColor": [1, 1, 1, 1], "normal": "n" } } }, "output": "lit" })");
  dir.write("material.json", graph);
  PlaneScene s;
  LightDesc light;
  light.direction = {-0.5, 0.2, -1};
  s.lights = {light};
  const std::string scene = dir.write("scene.json", planeSceneJson(s));
  PhongMaterial m;
  const V4 expected =
      phongRef(m, s.ambientLight, s.lights, {0, 0, 0}, norm3(V3{-kx, -ky, 1}), {0, 0, s.eyeZ});
  const std::vector<Image> images =
      renderAndCheck(scene, s.width, s.height, {{32, 32, expected, "centre"}}, allPaths());
  for (size_t i = 0; i < images.size(); ++i)
    checkEveryPixel(images[i], allPaths()[i].name, [&](uint32_t, uint32_t) { return expected; });
  // The flat plane would be another colour: the test sees the bump.
  const V4 flat = phongRef(m, s.ambientLight, s.lights, {0, 0, 0}, {0, 0, 1}, {0, 0, s.eyeZ});
  EXPECT_GT(std::abs(flat[0] - expected[0]) * 255, 10.0);
}

}  // namespace
}  // namespace fenyx::rtest
