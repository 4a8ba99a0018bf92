#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "scene/meshes.h"
#include "test_support.h"

namespace fenyx {
namespace {

using test::TempDir;

void expectVertex(const Vertex& v, std::array<float, 3> p, std::array<float, 3> n, std::array<float, 2> uv) {
  for (int k = 0; k < 3; ++k) EXPECT_FLOAT_EQ(v.position[k], p[k]) << "position " << k;
  for (int k = 0; k < 3; ++k) EXPECT_FLOAT_EQ(v.normal[k], n[k]) << "normal " << k;
  for (int k = 0; k < 2; ++k) EXPECT_FLOAT_EQ(v.uv[k], uv[k]) << "uv " << k;
}

TEST(Obj, PositionsNormalsAndFlippedUvs) {
  TempDir dir;
  const std::string path = dir.write("quad.obj", R"(# a unit quad facing +z
mtllib does-not-exist.mtl
o quad
v -1 -1 0
v 1 -1 0
v 1 1 0
v -1 1 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vn 0 0.6 0.8
f 1/1/1 2/2/1 3/3/1 4/4/1
)");
  Mesh m;
  std::string error;
  ASSERT_TRUE(loadObj(path, m, error)) << error;
  ASSERT_EQ(m.vertices.size(), 6u);  // one vertex per corner of the two triangles
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 3, 4, 5}));
  // OBJ's v points up: the corner at y = -1 with vt v = 0 is at the bottom of the texture, v = 1.
  expectVertex(m.vertices[0], {-1, -1, 0}, {0, 0.6f, 0.8f}, {0, 1});
  expectVertex(m.vertices[1], {1, -1, 0}, {0, 0.6f, 0.8f}, {1, 1});
  for (const Vertex& v : m.vertices) {
    EXPECT_FLOAT_EQ(v.uv[0], (v.position[0] + 1) / 2);
    EXPECT_FLOAT_EQ(v.uv[1], (1 - v.position[1]) / 2);
  }
}

TEST(Obj, MissingNormalsAreFlatAndMissingUvsZero) {
  TempDir dir;
  // Two triangles of a tent, counter-clockwise seen from outside (+y side), no vn, no vt.
  const std::string path = dir.write("tent.obj", R"(v 0 0 0
v 1 0 0
v 0 1 -1
v 0 1 1
f 1 2 3
f 1 4 2
)");
  Mesh m;
  std::string error;
  ASSERT_TRUE(loadObj(path, m, error)) << error;
  ASSERT_EQ(m.vertices.size(), 6u);
  const float s = float(1 / std::sqrt(2.0));
  for (size_t i = 0; i < 6; ++i) {
    const Vertex& v = m.vertices[i];
    EXPECT_FLOAT_EQ(v.normal[0], 0);
    EXPECT_FLOAT_EQ(v.normal[1], s);
    EXPECT_FLOAT_EQ(v.normal[2], i < 3 ? s : -s);
    EXPECT_EQ(v.uv[0], 0.0f);
    EXPECT_EQ(v.uv[1], 0.0f);
  }
}

TEST(Obj, RelativeIndicesAndPolygons) {
  TempDir dir;
  const std::string path = dir.write("pent.obj", R"(v 1 0 0
v 0.309 0.951 0
v -0.809 0.588 0
v -0.809 -0.588 0
v 0.309 -0.951 0
vt 0.5 0.5
f -5/-1 -4/-1 -3/-1 -2/-1 -1/-1
)");
  Mesh m;
  std::string error;
  ASSERT_TRUE(loadObj(path, m, error)) << error;
  EXPECT_EQ(m.vertices.size(), 9u);  // a pentagon is three triangles
  for (const Vertex& v : m.vertices) {
    EXPECT_FLOAT_EQ(v.normal[2], 1.0f);
    EXPECT_FLOAT_EQ(v.uv[1], 0.5f);
  }
}

struct BadObj {
  const char* name;
  const char* text;
  const char* error;
};

class ObjErrors : public ::testing::TestWithParam<BadObj> {};

TEST_P(ObjErrors, AreReportedAndLeaveTheMeshAlone) {
  TempDir dir;
  const BadObj& c = GetParam();
  Mesh m = makePlane();
  std::string error;
  const std::string path = dir.write("bad.obj", c.text);
  EXPECT_FALSE(loadObj(path, m, error));
  // An error that starts with ':' names a line of the file: "PATH:LINE: message".
  EXPECT_EQ(error, c.error[0] == ':' ? path + c.error : std::string(c.error));
  EXPECT_EQ(m.vertices.size(), 4u);
}

INSTANTIATE_TEST_SUITE_P(
    Obj, ObjErrors,
    ::testing::Values(BadObj{"TriangleIndexPastTheEnd", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n",
                             "a face references a vertex, normal or uv that does not exist"},
                      BadObj{"QuadIndexPastTheEnd", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 7\n",
                             "a face references a vertex that does not exist"},
                      BadObj{"RelativeIndexBeforeTheStart", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -7\n",
                             "a face references a vertex, normal or uv that does not exist"},
                      BadObj{"UvIndexPastTheEnd", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/2 3/1\n",
                             "a face references a vertex, normal or uv that does not exist"},
                      BadObj{"NormalIndexPastTheEnd", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//1 2//1 3//1\n",
                             "a face references a vertex, normal or uv that does not exist"},
                      BadObj{
                          "ZeroIndex", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n",
                          "invalid obj file: failed parse `f' line(e.g. zero value for face index. line 4.)"},
                      BadObj{"Infinity", "v 1e39 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
                             ":1: value 1 of the line is out of range (the largest is about 3.4e38)"},
                      BadObj{"NoFaces", "v 0 0 0\nv 1 0 0\n", "the file has no faces"},
                      BadObj{"Empty", "", "the file has no faces"},
                      BadObj{"Binary", "\x01\x02\x03\xff\xfe garbage\n", "the file has no faces"}),
    [](const ::testing::TestParamInfo<BadObj>& info) { return std::string(info.param.name); });

TEST(Obj, OversizedFileIsRefusedBeforeReading) {
  TempDir dir;
  const std::string path = dir.write("big.obj", "");
  std::filesystem::resize_file(path, (uintmax_t(512) << 20) + 1);  // sparse: nothing to read
  Mesh m;
  std::string error;
  EXPECT_FALSE(loadObj(path, m, error));
  EXPECT_EQ(error, "file is larger than 512 MiB");
}

TEST(Obj, MissingFileAndDirectory) {
  TempDir dir;
  Mesh m;
  std::string error;
  EXPECT_FALSE(loadObj(dir.file("none.obj"), m, error));
  EXPECT_EQ(error, "file not found");
  EXPECT_FALSE(loadObj(dir.path().string(), m, error));
  EXPECT_EQ(error, "is a directory, not a file");
}

}  // namespace
}  // namespace fenyx
