#include "scene/meshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "math/linalg.h"

namespace fenyx {
namespace {

using math::Vec3;
using math::operator-;

Vec3 pos(const Vertex& v) {
  return {v.position[0], v.position[1], v.position[2]};
}
Vec3 nrm(const Vertex& v) {
  return {v.normal[0], v.normal[1], v.normal[2]};
}

// The geometric normal of triangle t (counter-clockwise order gives the right-hand normal).
Vec3 triangleNormal(const Mesh& m, size_t t) {
  const Vec3 a = pos(m.vertices[m.indices[3 * t]]), b = pos(m.vertices[m.indices[3 * t + 1]]),
             c = pos(m.vertices[m.indices[3 * t + 2]]);
  return math::cross(b - a, c - a);
}

// For a closed mesh around the origin: every triangle is non-degenerate and faces away from the
// origin, i.e. is counter-clockwise seen from outside.
void expectOutwardWinding(const Mesh& m) {
  ASSERT_EQ(m.indices.size() % 3, 0u);
  for (uint32_t i : m.indices) ASSERT_LT(i, m.vertices.size());
  for (size_t t = 0; t < m.indices.size() / 3; ++t) {
    const Vec3 n = triangleNormal(m, t);
    ASSERT_GT(math::length(n), 1e-9) << "degenerate triangle " << t;
    const Vec3 centroid = math::operator+(
        math::operator+(pos(m.vertices[m.indices[3 * t]]), pos(m.vertices[m.indices[3 * t + 1]])),
        pos(m.vertices[m.indices[3 * t + 2]]));
    EXPECT_GT(math::dot(n, centroid), 0) << "triangle " << t << " is clockwise seen from outside";
    // And it agrees with the vertex normals it will be lit with.
    EXPECT_GT(math::dot(n, nrm(m.vertices[m.indices[3 * t]])), 0) << "triangle " << t;
  }
}

TEST(Plane, ExactVerticesAndIndices) {
  const Mesh m = makePlane();
  ASSERT_EQ(m.vertices.size(), 4u);
  const float expected[4][5] = {{-1, -1, 0, 1}, {1, -1, 1, 1}, {1, 1, 1, 0}, {-1, 1, 0, 0}};  // x y u v
  for (size_t i = 0; i < 4; ++i) {
    const Vertex& v = m.vertices[i];
    EXPECT_EQ(v.position[0], expected[i][0]);
    EXPECT_EQ(v.position[1], expected[i][1]);
    EXPECT_EQ(v.position[2], 0.0f);
    EXPECT_EQ(v.normal[0], 0.0f);
    EXPECT_EQ(v.normal[1], 0.0f);
    EXPECT_EQ(v.normal[2], 1.0f);
    EXPECT_EQ(v.uv[0], expected[i][2]);
    EXPECT_EQ(v.uv[1], expected[i][3]);
    // uv = ((x+1)/2, (1-y)/2)
    EXPECT_EQ(v.uv[0], (v.position[0] + 1) / 2);
    EXPECT_EQ(v.uv[1], (1 - v.position[1]) / 2);
  }
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
  for (size_t t = 0; t < 2; ++t) EXPECT_GT(triangleNormal(m, t)[2], 0) << "counter-clockwise seen from +z";
}

TEST(Sphere, UnitRadiusAndNormalEqualsPosition) {
  const Mesh m = makeSphere();
  EXPECT_EQ(m.vertices.size(), size_t(65 * 33));
  for (const Vertex& v : m.vertices) {
    EXPECT_NEAR(math::length(pos(v)), 1.0, 1e-6);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(v.normal[k], v.position[k]);
  }
}

TEST(Sphere, UvFollowsTheLongitudeColatitudeFormula) {
  const Mesh m = makeSphere();
  for (const Vertex& v : m.vertices) {
    const double phi = v.uv[0] * 2 * std::numbers::pi, theta = v.uv[1] * std::numbers::pi;
    EXPECT_NEAR(v.position[0], -std::cos(phi) * std::sin(theta), 1e-6);
    EXPECT_NEAR(v.position[1], std::cos(theta), 1e-6);
    EXPECT_NEAR(v.position[2], std::sin(phi) * std::sin(theta), 1e-6);
  }
  // Sample points: (u, v) -> position.
  struct Sample {
    float u, v;
    Vec3 p;
  };
  const Sample samples[] = {{0.0f, 0.5f, {-1, 0, 0}},  {0.25f, 0.5f, {0, 0, 1}}, {0.5f, 0.5f, {1, 0, 0}},
                            {0.75f, 0.5f, {0, 0, -1}}, {0.5f, 0.0f, {0, 1, 0}},  {0.5f, 1.0f, {0, -1, 0}}};
  for (const Sample& s : samples) {
    bool found = false;
    for (const Vertex& v : m.vertices)
      if (v.uv[0] == s.u && v.uv[1] == s.v) {
        found = true;
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(v.position[k], s.p[k], 1e-6) << s.u << "," << s.v;
      }
    EXPECT_TRUE(found) << s.u << "," << s.v;
  }
}

TEST(Sphere, TextureIsUprightAndNotMirroredFromOutside) {
  const Mesh m = makeSphere(64, 32);
  const size_t stride = 65;
  // Around (u, v) = (0.25, 0.5), the point facing +z: a viewer at +z sees x to the right, y up.
  const Vertex& c = m.vertices[16 * stride + 16];
  const Vertex& right = m.vertices[16 * stride + 17];  // u larger
  const Vertex& below = m.vertices[17 * stride + 16];  // v larger
  EXPECT_GT(right.position[0], c.position[0]) << "u grows to the right";
  EXPECT_LT(below.position[1], c.position[1]) << "v grows downwards";
}

TEST(Sphere, SeamIsDuplicatedWithMatchingPositions) {
  const Mesh m = makeSphere(64, 32);
  for (size_t i = 0; i <= 32; ++i) {
    const Vertex& first = m.vertices[i * 65];
    const Vertex& last = m.vertices[i * 65 + 64];
    EXPECT_EQ(first.uv[0], 0.0f);
    EXPECT_EQ(last.uv[0], 1.0f);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(first.position[k], last.position[k]);
  }
}

TEST(Sphere, WindingIsOutwardWithoutDegenerateTriangles) {
  const Mesh m = makeSphere();
  // Every quad but the pole rows' collapsed halves: 2 * 64 * 32 - 2 * 64.
  EXPECT_EQ(m.indices.size() / 3, size_t(2 * 64 * 32 - 2 * 64));
  expectOutwardWinding(m);
  expectOutwardWinding(makeSphere(3, 2));  // the smallest sphere still closes
  expectOutwardWinding(makeSphere(0, 0));  // raised to 3 x 2
}

TEST(Cube, FacesNormalsAndUvCoverage) {
  const Mesh m = makeCube();
  ASSERT_EQ(m.vertices.size(), 24u);
  ASSERT_EQ(m.indices.size(), 36u);
  const Vec3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (size_t f = 0; f < 6; ++f) {
    int corners[2][2] = {};  // which uv corners the face covers
    for (size_t k = 0; k < 4; ++k) {
      const Vertex& v = m.vertices[4 * f + k];
      EXPECT_EQ(nrm(v), normals[f]) << "face " << f;
      EXPECT_EQ(math::dot(pos(v), normals[f]), 1.0) << "on the face plane";
      for (int a = 0; a < 3; ++a) EXPECT_EQ(std::abs(v.position[a]), 1.0f);
      ASSERT_TRUE(v.uv[0] == 0 || v.uv[0] == 1);
      ASSERT_TRUE(v.uv[1] == 0 || v.uv[1] == 1);
      corners[int(v.uv[0])][int(v.uv[1])]++;
    }
    for (auto& row : corners)
      for (int n : row) EXPECT_EQ(n, 1) << "face " << f << " covers [0,1]^2 once";
    // Both triangles of the face use only its own vertices.
    for (size_t i = 6 * f; i < 6 * f + 6; ++i) EXPECT_EQ(m.indices[i] / 4, f);
  }
  expectOutwardWinding(m);
}

TEST(Cube, UvIsUprightAndNotMirroredFromOutside) {
  const Mesh m = makeCube();
  const Vec3 expectedUp[6] = {{0, 1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}, {0, 1, 0}, {0, 1, 0}};
  for (size_t f = 0; f < 6; ++f) {
    auto corner = [&](float u, float v) {
      for (size_t k = 0; k < 4; ++k) {
        const Vertex& x = m.vertices[4 * f + k];
        if (x.uv[0] == u && x.uv[1] == v) return pos(x);
      }
      ADD_FAILURE() << "face " << f << " lacks uv " << u << "," << v;
      return Vec3{};
    };
    const Vec3 up = corner(0, 0) - corner(0, 1);     // v decreases upwards
    const Vec3 right = corner(1, 1) - corner(0, 1);  // u increases rightwards
    EXPECT_EQ(math::normalize(up), expectedUp[f]) << "face " << f;
    // Seen from outside, right x up points at the viewer: the image is not mirrored.
    EXPECT_GT(math::dot(math::cross(right, up), nrm(m.vertices[4 * f])), 0) << "face " << f;
  }
}

}  // namespace
}  // namespace fenyx
