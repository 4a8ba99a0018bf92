// Tangent frames: exact on the built-in meshes, generated for OBJ files; OBJ vertex colours.
#include "scene/tangents.h"

#include <gtest/gtest.h>

#include <cmath>

#include "math/linalg.h"
#include "scene/meshes.h"
#include "test_support.h"

namespace fenyx {
namespace {

using math::operator-;
using math::operator*;

math::Vec3 vec3(const float* f) {
  return {f[0], f[1], f[2]};
}

// Each triangle's dP/du and dP/dv from its edges, as a test of the convention: the tangent must
// point along dP/du and w * cross(n, t) along -dP/dv (the texture's up).
void expectFrameFollowsUvs(const Mesh& mesh, const char* name) {
  size_t checked = 0;
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const Vertex& a = mesh.vertices[mesh.indices[t]];
    const Vertex& b = mesh.vertices[mesh.indices[t + 1]];
    const Vertex& c = mesh.vertices[mesh.indices[t + 2]];
    const math::Vec3 e1 = vec3(b.position) - vec3(a.position), e2 = vec3(c.position) - vec3(a.position);
    const double du1 = b.uv[0] - a.uv[0], dv1 = b.uv[1] - a.uv[1], du2 = c.uv[0] - a.uv[0],
                 dv2 = c.uv[1] - a.uv[1];
    const double det = du1 * dv2 - du2 * dv1;
    if (std::abs(det) < 1e-9) continue;
    math::Vec3 dPdu, dPdv;
    for (int k = 0; k < 3; ++k) {
      dPdu[k] = (e1[k] * dv2 - e2[k] * dv1) / det;
      dPdv[k] = (e2[k] * du1 - e1[k] * du2) / det;
    }
    for (const Vertex* v : {&a, &b, &c}) {
      const math::Vec3 n = vec3(v->normal), tan = vec3(v->tangent);
      EXPECT_NEAR(math::length(tan), 1.0, 1e-5) << name;
      EXPECT_NEAR(math::dot(tan, n), 0.0, 1e-5) << name;
      EXPECT_TRUE(v->tangent[3] == 1.0f || v->tangent[3] == -1.0f) << name;
      // Along the triangle's own directions, within the smoothing of a curved mesh.
      EXPECT_GT(math::dot(tan, math::normalize(dPdu)), 0.9) << name << " triangle " << t / 3;
      const math::Vec3 bitangent = math::cross(n, tan) * double(v->tangent[3]);
      EXPECT_GT(math::dot(bitangent, math::normalize(dPdv) * -1.0), 0.9) << name << " triangle " << t / 3;
    }
    ++checked;
  }
  EXPECT_GT(checked, 0u) << name;
}

TEST(Tangents, BuiltInMeshesAreExactAndFollowTheUvs) {
  const Mesh plane = makePlane(), sphere = makeSphere(16, 8), cube = makeCube();
  for (const Vertex& v : plane.vertices) {
    EXPECT_EQ(vec3(v.tangent), (math::Vec3{1, 0, 0}));
    EXPECT_EQ(v.tangent[3], 1.0f);
    EXPECT_EQ(v.uv1[0], v.uv[0]);
    EXPECT_EQ(v.uv1[1], v.uv[1]);
    EXPECT_EQ(v.color[0], 1.0f);
  }
  expectFrameFollowsUvs(plane, "plane");
  expectFrameFollowsUvs(sphere, "sphere");
  expectFrameFollowsUvs(cube, "cube");
}

TEST(Tangents, GeneratedFramesMatchTheBuiltInOnesAndMirroredUvsFlipW) {
  // Regenerating the built-in meshes' tangents gives the exact ones back.
  for (Mesh mesh : {makePlane(), makeCube()}) {
    const Mesh exact = mesh;
    generateTangents(mesh);
    for (size_t i = 0; i < mesh.vertices.size(); ++i)
      for (int k = 0; k < 4; ++k)
        EXPECT_NEAR(mesh.vertices[i].tangent[k], exact.vertices[i].tangent[k], 1e-6);
  }
  // A sphere's smooth frame (shared vertices stored once) agrees with the exact one away from the poles.
  Mesh sphere = makeSphere(32, 16);
  const Mesh exact = sphere;
  generateTangents(sphere);
  for (size_t i = 0; i < sphere.vertices.size(); ++i) {
    if (std::abs(sphere.vertices[i].normal[1]) > 0.95f) continue;
    EXPECT_GT(math::dot(vec3(sphere.vertices[i].tangent), vec3(exact.vertices[i].tangent)), 0.99) << i;
    EXPECT_EQ(sphere.vertices[i].tangent[3], 1.0f) << i;
  }
  // u mirrored (u' = 1 - u): the tangent turns to -x and the frame becomes left-handed.
  Mesh mirrored = makePlane();
  for (Vertex& v : mirrored.vertices) v.uv[0] = 1 - v.uv[0];
  generateTangents(mirrored);
  for (const Vertex& v : mirrored.vertices) {
    EXPECT_NEAR(v.tangent[0], -1.0, 1e-6);
    EXPECT_EQ(v.tangent[3], -1.0f);
  }
  expectFrameFollowsUvs(mirrored, "mirrored plane");
}

TEST(Tangents, ObjGetsGeneratedTangentsAndVertexColours) {
  test::TempDir dir;
  // A quad facing +z with OBJ's uv origin at the bottom-left, coloured per vertex.
  const std::string path = dir.write("quad.obj", R"(v -1 -1 0 1 0 0
v 1 -1 0 0 1 0
v 1 1 0 0 0 1
v -1 1 0 0.25 0.5 0.75
vt 0 0
vt 1 0
vt 1 1
vt 0 1
f 1/1 2/2 3/3 4/4
)");
  Mesh m;
  std::string error;
  ASSERT_TRUE(loadObj(path, m, error)) << error;
  const float colours[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.25f, 0.5f, 0.75f}};
  for (const Vertex& v : m.vertices) {
    EXPECT_NEAR(v.tangent[0], 1.0, 1e-6);
    EXPECT_NEAR(v.tangent[1], 0.0, 1e-6);
    EXPECT_EQ(v.tangent[3], 1.0f);
    // The corner's colour is its position's.
    const int corner = (v.position[0] > 0 ? 1 : 0) + (v.position[1] > 0 ? (v.position[0] > 0 ? 1 : 3) : 0);
    for (int k = 0; k < 3; ++k) EXPECT_FLOAT_EQ(v.color[k], colours[corner][k]) << corner;
    EXPECT_EQ(v.color[3], 1.0f);
  }
  // Without colours, white.
  const std::string plain = dir.write("plain.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  ASSERT_TRUE(loadObj(plain, m, error)) << error;
  for (const Vertex& v : m.vertices)
    for (int k = 0; k < 4; ++k) EXPECT_EQ(v.color[k], 1.0f);
}

}  // namespace
}  // namespace fenyx
