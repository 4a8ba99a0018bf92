// glTF meshes (runtime/scene/gltf.h) from small files written here: the values read back are the
// values written, under the node transforms as glTF defines them, computed here from the formulas
// (p' = T + R (S p), n' = normalize(R (n / S)), t' = normalize(R (S t)) with w times sign(det)).
#include "scene/gltf.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "gltf_writer.h"
#include "test_support.h"

namespace fenyx {
namespace {

using test::GltfWriter;
using test::TempDir;
using Json = GltfWriter::Json;
using V3 = std::array<double, 3>;

constexpr int kUByte = 5121, kUShort = 5123, kUInt = 5125;

Mesh load(const std::string& path) {
  Mesh mesh;
  std::string error;
  EXPECT_TRUE(loadGltf(path, {}, mesh, error)) << error;
  return mesh;
}

V3 normalized(const V3& v) {
  const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return {v[0] / l, v[1] / l, v[2] / l};
}

void expectNear3(const float* actual, const V3& expected, const char* what) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(actual[k], expected[size_t(k)], 1e-6) << what << " component " << k;
}

V3 pos(const Vertex& v) {
  return {v.position[0], v.position[1], v.position[2]};
}

// (p1 - p0) x (p2 - p0) of triangle t: along the outside normal when it is counter-clockwise.
V3 windingNormal(const Mesh& m, size_t t) {
  const V3 a = pos(m.vertices[m.indices[3 * t]]), b = pos(m.vertices[m.indices[3 * t + 1]]),
           c = pos(m.vertices[m.indices[3 * t + 2]]);
  const V3 e1{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, e2{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  return {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
}

// One triangle in the z = 0 plane with every attribute fenyx reads.
struct Triangle {
  std::vector<float> positions{0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::vector<float> normals{0.6f, 0, 0.8f, 0, 0, 1, 0, 0.6f, 0.8f};
  std::vector<float> tangents{1, 0, 0, -1, 1, 0, 0, -1, 1, 0, 0, -1};
  std::vector<float> uv0{0, 0, 1, 0, 0, 1};  // u along +x, v along +y: the texture's up is -y
  std::vector<uint16_t> uv1{0, 65535, 32768, 1000, 65535, 0};
  std::vector<uint8_t> colors{255, 0, 128, 64, 0, 255, 0, 255, 10, 20, 30, 40};
  std::vector<uint16_t> indices{0, 1, 2};

  Json primitive(GltfWriter& w) const {
    return {{"attributes",
             {{"POSITION", w.floats(positions, "VEC3")},
              {"NORMAL", w.floats(normals, "VEC3")},
              {"TANGENT", w.floats(tangents, "VEC4")},
              {"TEXCOORD_0", w.floats(uv0, "VEC2")},
              {"TEXCOORD_1", w.accessor(uv1, "VEC2", kUShort, true)},
              {"COLOR_0", w.accessor(colors, "VEC4", kUByte, true)}}},
            {"indices", w.accessor(indices, "SCALAR", kUShort)}};
  }
};

TEST(Gltf, AttributesUnderANodeTrs) {
  TempDir dir;
  GltfWriter w;
  const Triangle tri;
  // Scale, then rotate 90 degrees about +z (quaternion (0, 0, sin 45, cos 45)), then translate.
  const V3 t{1, 2, 3}, s{2, 3, 4};
  const double h = std::sqrt(0.5);
  w.scene({w.node(tri.primitive(w), {{"translation", t}, {"rotation", {0, 0, h, h}}, {"scale", s}})});
  const Mesh m = load(dir.write("tri.gltf", w.dataUriGltf()));
  ASSERT_EQ(m.vertices.size(), 3u);
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2}));  // det > 0: winding kept
  auto rotZ90 = [](const V3& v) { return V3{-v[1], v[0], v[2]}; };
  for (size_t i = 0; i < 3; ++i) {
    const Vertex& v = m.vertices[i];
    const V3 p = rotZ90(
        {tri.positions[3 * i] * s[0], tri.positions[3 * i + 1] * s[1], tri.positions[3 * i + 2] * s[2]});
    expectNear3(v.position, {p[0] + t[0], p[1] + t[1], p[2] + t[2]}, "position");
    expectNear3(v.normal,
                normalized(rotZ90({tri.normals[3 * i] / s[0], tri.normals[3 * i + 1] / s[1],
                                   tri.normals[3 * i + 2] / s[2]})),
                "normal");
    expectNear3(v.tangent,
                normalized(rotZ90({tri.tangents[4 * i] * s[0], tri.tangents[4 * i + 1] * s[1],
                                   tri.tangents[4 * i + 2] * s[2]})),
                "tangent");
    EXPECT_EQ(v.tangent[3], tri.tangents[4 * i + 3]);
    EXPECT_FLOAT_EQ(v.uv[0], tri.uv0[2 * i]);  // glTF's uv origin is the top-left, like fenyx's
    EXPECT_FLOAT_EQ(v.uv[1], tri.uv0[2 * i + 1]);
    for (int k = 0; k < 2; ++k) EXPECT_FLOAT_EQ(v.uv1[k], float(tri.uv1[2 * i + size_t(k)] / 65535.0));
    for (int k = 0; k < 4; ++k) EXPECT_FLOAT_EQ(v.color[k], float(tri.colors[4 * i + size_t(k)] / 255.0));
  }
}

TEST(Gltf, ParentTransformsCompose) {
  TempDir dir;
  GltfWriter w;
  const Triangle tri;
  const int child = w.node(tri.primitive(w), {{"translation", {0, 5, 0}}});
  // Column-major: the translation (10, 0, 0) in elements 12..14, a scale of 2 on the diagonal.
  w.doc["nodes"].push_back(
      {{"matrix", {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 10, 0, 0, 1}}, {"children", {child}}});
  w.scene({1});
  const Mesh m = load(dir.write("tri.gltf", w.dataUriGltf()));
  ASSERT_EQ(m.vertices.size(), 3u);
  for (size_t i = 0; i < 3; ++i)  // parent * child: 2 * (p + (0, 5, 0)) + (10, 0, 0)
    expectNear3(
        m.vertices[i].position,
        {2 * tri.positions[3 * i] + 10, 2 * (tri.positions[3 * i + 1] + 5), 2 * tri.positions[3 * i + 2]},
        "position");
}

TEST(Gltf, MirroringNodeReversesWindingAndHandedness) {
  TempDir dir;
  GltfWriter w;
  Triangle tri;
  tri.normals = {0, 0, 1, 0, 0, 1, 0, 0, 1};
  const Json given = tri.primitive(w);
  Json generated = given;  // the same triangle without TANGENT: generated from positions and uvs
  generated["attributes"].erase("TANGENT");
  w.scene({w.node(given, {{"scale", {-1, 1, 1}}}), w.node(generated, {{"scale", {-1, 1, 1}}})});
  const Mesh m = load(dir.write("mirror.gltf", w.dataUriGltf()));
  ASSERT_EQ(m.vertices.size(), 6u);
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 2, 1, 3, 5, 4}));
  for (size_t t = 0; t < 2; ++t) {
    // Still counter-clockwise seen from the side the normal points to.
    const V3 wn = windingNormal(m, t);
    EXPECT_GT(wn[2], 0) << "triangle " << t;
  }
  for (size_t i = 0; i < 6; ++i) {
    const Vertex& v = m.vertices[i];
    EXPECT_FLOAT_EQ(v.position[0], -tri.positions[3 * (i % 3)]);
    expectNear3(v.normal, {0, 0, 1}, "normal");     // (-1, 1, 1)^-T keeps +z
    expectNear3(v.tangent, {-1, 0, 0}, "tangent");  // u now grows along -x
    // The file's w (-1) times sign(det) (-1); the generated frame finds the same handedness.
    EXPECT_EQ(v.tangent[3], 1.0f) << "vertex " << i;
  }
}

TEST(Gltf, AbsentAttributesGetTheirDefaults) {
  TempDir dir;
  GltfWriter w;
  // Not indexed, no NORMAL: flat normals, so one vertex per corner; a clockwise-seen-from-+z
  // triangle has its flat normal along -z.
  const std::vector<float> p{0, 0, 0, 0, 2, 0, 3, 0, 0};
  w.scene({w.node({{"attributes", {{"POSITION", w.floats(p, "VEC3")}}}})});
  const Mesh m = load(dir.write("bare.gltf", w.dataUriGltf()));
  ASSERT_EQ(m.vertices.size(), 3u);
  for (const Vertex& v : m.vertices) {
    expectNear3(v.normal, {0, 0, -1}, "flat normal");
    EXPECT_EQ(v.uv[0], 0.0f);
    EXPECT_EQ(v.uv[1], 0.0f);
    EXPECT_EQ(v.uv1[0], 0.0f);
    EXPECT_EQ(v.uv1[1], 0.0f);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(v.color[k], 1.0f);
    // generateTangents: no uv area, so any unit vector perpendicular to the normal, w = +1.
    const V3 t{v.tangent[0], v.tangent[1], v.tangent[2]};
    EXPECT_NEAR(t[0] * t[0] + t[1] * t[1] + t[2] * t[2], 1.0, 1e-6);
    EXPECT_NEAR(t[2], 0.0, 1e-6);
    EXPECT_EQ(v.tangent[3], 1.0f);
  }
}

// The other allowed encodings: COLOR_0 as float VEC3 (alpha 1), TEXCOORD_0 as normalized unsigned
// bytes, COLOR_0 as normalized unsigned shorts.
TEST(Gltf, OtherColourAndUvEncodings) {
  TempDir dir;
  GltfWriter w;
  const std::vector<float> p{0, 0, 0, 1, 0, 0, 0, 1, 0};
  const std::vector<float> rgb{0.25f, 0.5f, 0.75f, 1, 0, 0, 0, 1, 0};
  const std::vector<uint8_t> uv8{0, 255, 51, 102, 255, 0};
  const std::vector<uint16_t> rgba16{65535, 0, 13107, 32768, 0, 65535, 0, 65535, 1, 2, 3, 4};
  const int pos = w.floats(p, "VEC3");
  w.scene({w.node({{"attributes",
                    {{"POSITION", pos},
                     {"COLOR_0", w.floats(rgb, "VEC3")},
                     {"TEXCOORD_0", w.accessor(uv8, "VEC2", kUByte, true)}}}}),
           w.node({{"attributes",
                    {{"POSITION", pos}, {"COLOR_0", w.accessor(rgba16, "VEC4", kUShort, true)}}}})});
  const Mesh m = load(dir.write("enc.gltf", w.dataUriGltf()));
  ASSERT_EQ(m.vertices.size(), 6u);
  for (size_t i = 0; i < 3; ++i) {
    const Vertex& v = m.vertices[i];
    for (int k = 0; k < 3; ++k) EXPECT_FLOAT_EQ(v.color[k], rgb[3 * i + size_t(k)]);
    EXPECT_EQ(v.color[3], 1.0f);
    for (int k = 0; k < 2; ++k) EXPECT_FLOAT_EQ(v.uv[k], float(uv8[2 * i + size_t(k)] / 255.0));
    const Vertex& u = m.vertices[3 + i];
    for (int k = 0; k < 4; ++k) EXPECT_FLOAT_EQ(u.color[k], float(rgba16[4 * i + size_t(k)] / 65535.0));
  }
}

// Five vertices zig-zagging along +x in the z = 0 plane; every triangle of the strip faces +z.
TEST(Gltf, StripsAndFansBecomeTriangleLists) {
  TempDir dir;
  GltfWriter w;
  const std::vector<float> zigzag{0, 1, 0, 0, 0, 0, 1, 1, 0, 1, 0, 0, 2, 1, 0};
  // A fan around the origin: the first vertex is the hub, the rim counter-clockwise.
  const std::vector<float> fan{0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, -1, 1, 0};
  std::vector<float> up;
  for (int i = 0; i < 5; ++i) up.insert(up.end(), {0, 0, 1});
  auto prim = [&](const std::vector<float>& p, int mode) {
    return Json{{"attributes", {{"POSITION", w.floats(p, "VEC3")}, {"NORMAL", w.floats(up, "VEC3")}}},
                {"mode", mode}};
  };
  w.scene({w.node(prim(zigzag, 5)), w.node(prim(fan, 6))});
  const Mesh m = load(dir.write("strips.gltf", w.dataUriGltf()));
  ASSERT_EQ(m.vertices.size(), 10u);
  // glTF 2.0 section 3.7.2.1: strip triangle i = {i, i + 1 + i % 2, i + 2 - i % 2}; fan {i + 1, i + 2, 0}.
  std::vector<uint32_t> expected;
  for (uint32_t i = 0; i < 3; ++i) expected.insert(expected.end(), {i, i + 1 + i % 2, i + 2 - i % 2});
  for (uint32_t i = 0; i < 3; ++i) expected.insert(expected.end(), {5 + i + 1, 5 + i + 2, 5});
  EXPECT_EQ(m.indices, expected);
  for (size_t t = 0; t < 6; ++t) EXPECT_GT(windingNormal(m, t)[2], 0) << "triangle " << t;
}

// The same triangle through a data URI, an external .bin and a .glb, with each index width.
TEST(Gltf, DataUriExternalBinAndGlbAgree) {
  TempDir dir;
  for (int indexType : {kUByte, kUShort, kUInt}) {
    GltfWriter w;
    const Triangle tri;
    Json prim = tri.primitive(w);
    if (indexType == kUByte) prim["indices"] = w.accessor(std::vector<uint8_t>{0, 1, 2}, "SCALAR", kUByte);
    if (indexType == kUInt) prim["indices"] = w.accessor(std::vector<uint32_t>{0, 1, 2}, "SCALAR", kUInt);
    w.scene({w.node(prim)});
    const Mesh a = load(dir.write("a.gltf", w.dataUriGltf()));
    dir.write("b.bin", w.bin);
    const Mesh b = load(dir.write("b.gltf", w.externalGltf("b.bin")));
    const Mesh c = load(dir.write("c.glb", w.glb()));
    ASSERT_EQ(a.vertices.size(), 3u) << indexType;
    EXPECT_EQ(a.indices, (std::vector<uint32_t>{0, 1, 2}));
    for (const Mesh* other : {&b, &c}) {
      ASSERT_EQ(other->vertices.size(), a.vertices.size());
      EXPECT_EQ(other->indices, a.indices);
      for (size_t i = 0; i < a.vertices.size(); ++i)
        EXPECT_EQ(0, std::memcmp(&a.vertices[i], &other->vertices[i], sizeof(Vertex))) << "vertex " << i;
    }
  }
}

// `scene` picks the scene; without it scene 0; without scenes every root node (with its children).
TEST(Gltf, TheDefaultSceneIsDrawn) {
  TempDir dir;
  GltfWriter w;
  const Triangle tri;
  const int a = w.node(tri.primitive(w), {{"translation", {10, 0, 0}}});
  const int b = w.node(tri.primitive(w), {{"translation", {20, 0, 0}}});
  const int child = w.node(tri.primitive(w), {{"translation", {0, 30, 0}}});
  w.doc["nodes"][size_t(b)]["children"] = {child};
  w.doc["scenes"] = Json::array({{{"nodes", {a}}}, {{"nodes", {b}}}});
  w.doc["scene"] = 1;
  Mesh m = load(dir.write("s1.gltf", w.dataUriGltf()));
  ASSERT_EQ(m.vertices.size(), 6u);  // b and its child
  EXPECT_FLOAT_EQ(m.vertices[0].position[0], 20);
  EXPECT_FLOAT_EQ(m.vertices[3].position[1], 30);
  w.doc.erase("scene");
  m = load(dir.write("s0.gltf", w.dataUriGltf()));
  ASSERT_EQ(m.vertices.size(), 3u);  // a alone
  EXPECT_FLOAT_EQ(m.vertices[0].position[0], 10);
  w.doc.erase("scenes");
  m = load(dir.write("roots.gltf", w.dataUriGltf()));
  EXPECT_EQ(m.vertices.size(), 9u);  // roots a and b, and b's child
}

// A node scaled to nothing (how files hide a part) covers no pixel and is left out.
TEST(Gltf, NodesScaledToNothingAreLeftOut) {
  TempDir dir;
  GltfWriter w;
  const Triangle tri;
  w.scene({w.node(tri.primitive(w)), w.node(tri.primitive(w), {{"scale", {0, 0, 0}}})});
  EXPECT_EQ(load(dir.write("hidden.gltf", w.dataUriGltf())).vertices.size(), 3u);
}

}  // namespace
}  // namespace fenyx
