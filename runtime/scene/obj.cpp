// loadObj (declared in meshes.h): tinyobjloader does the parsing; this file checks what it
// accepts too readily (indices past the end, infinities) and de-indexes into fenyx::Mesh.
#include <tiny_obj_loader.h>

#include <cmath>
#include <string_view>

#include "math/linalg.h"
#include "scene/file_io.h"
#include "scene/meshes.h"
#include "scene/obj_text_check.h"
#include "scene/tangents.h"

namespace fenyx {

// linalg.h's operators are in fenyx::math, which argument-dependent lookup on std::array misses.
using math::operator+;
using math::operator-;
using math::operator*;
namespace {

// A generous bound that still keeps the text, tinyobjloader's arrays and the mesh in memory at once.
constexpr uint64_t kMaxObjFileBytes = uint64_t(512) << 20;

bool allFinite(const std::vector<tinyobj::real_t>& values) {
  for (tinyobj::real_t v : values)
    if (!std::isfinite(v)) return false;
  return true;
}

bool inRange(int index, size_t count, bool optional) {
  if (index < 0) return optional && index == -1;  // tinyobjloader's "absent"
  return size_t(index) < count;
}

std::string firstLine(std::string s) {
  s = s.substr(0, s.find('\n'));
  while (!s.empty() && (s.back() == '.' || s.back() == ' ' || s.back() == '\r')) s.pop_back();
  if (!s.empty() && s[0] >= 'A' && s[0] <= 'Z') s[0] = char(s[0] - 'A' + 'a');
  return s;
}

math::Vec3 position(const tinyobj::attrib_t& a, int i) {
  return {a.vertices[3 * size_t(i)], a.vertices[3 * size_t(i) + 1], a.vertices[3 * size_t(i) + 2]};
}

// The flat normal of a triangle; a degenerate triangle covers no pixel, any unit vector will do.
math::Vec3 faceNormal(const math::Vec3& p0, const math::Vec3& p1, const math::Vec3& p2) {
  const math::Vec3 n = math::cross(p1 - p0, p2 - p0);
  const double len = math::length(n);
  return len > 0 && std::isfinite(len) ? n * (1.0 / len) : math::Vec3{0, 0, 1};
}

// Triangles of the faces, in face order: a triangle as it is; a quad split along its shorter
// diagonal (what tinyobjloader did, so meshes of triangles and quads give the same triangles as
// before); a larger polygon as a fan from its first corner, which is right for convex polygons
// (tinyobjloader's ear clipping gave the same fan for the convex ones). False when a quad names a
// vertex that does not exist (the other corners are checked by the caller).
bool triangulate(const tinyobj::mesh_t& mesh, const tinyobj::attrib_t& attrib,
                 std::vector<tinyobj::index_t>& out) {
  const size_t numPositions = attrib.vertices.size() / 3;
  size_t first = 0;
  for (const unsigned int n : mesh.num_face_vertices) {
    const tinyobj::index_t* c = mesh.indices.data() + first;
    first += n;
    if (n < 3) continue;
    if (n == 4) {
      for (int k = 0; k < 4; ++k)
        if (c[k].vertex_index < 0 || size_t(c[k].vertex_index) >= numPositions) return false;
      // In tinyobjloader's arithmetic (real_t), for the same choice.
      auto sqr = [&](int a, int b) {
        tinyobj::real_t s = 0;
        for (int axis = 0; axis < 3; ++axis) {
          const tinyobj::real_t d = attrib.vertices[3 * size_t(c[b].vertex_index) + size_t(axis)] -
                                    attrib.vertices[3 * size_t(c[a].vertex_index) + size_t(axis)];
          s += d * d;
        }
        return s;
      };
      if (sqr(0, 2) < sqr(1, 3))
        out.insert(out.end(), {c[0], c[1], c[2], c[0], c[2], c[3]});
      else
        out.insert(out.end(), {c[0], c[1], c[3], c[1], c[2], c[3]});
      continue;
    }
    for (unsigned int k = 1; k + 1 < n; ++k) out.insert(out.end(), {c[0], c[k], c[k + 1]});
  }
  return true;
}

}  // namespace

bool loadObj(const std::string& path, Mesh& mesh, std::string& error) {
  std::string text;
  if (!readFileCapped(path, kMaxObjFileBytes, text, error)) return false;
  if (std::string bad = checkObjText(text, path); !bad.empty()) {
    error = std::move(bad);
    return false;
  }

  tinyobj::ObjReaderConfig config;
  // Polygons are triangulated below, in linear time: tinyobjloader's ear clipping takes time
  // quadratic (and worse) in a polygon's corners (a 100,000-corner polygon took 26 s). Its count of
  // a face's corners is a byte, hence checkObjText's limit of 255 corners.
  config.triangulate = false;
  // The widespread `v x y z r g b` extension; a vertex without colour reads white.
  config.vertex_color = true;
  tinyobj::ObjReader reader;
  // From a string with no material text: mtllib lines are ignored rather than opening other files.
  if (!reader.ParseFromString(text, "", config)) {
    error = "invalid obj file: " + firstLine(reader.Error());
    return false;
  }
  // tinyobjloader skips a quad with a bad index with only a warning; that is a corrupt file here.
  if (reader.Warning().find("invalid vertex index") != std::string::npos) {
    error = "a face references a vertex that does not exist";
    return false;
  }
  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  if (!allFinite(attrib.vertices) || !allFinite(attrib.normals) || !allFinite(attrib.texcoords) ||
      !allFinite(attrib.colors)) {
    error = "the file contains a non-finite or out-of-range number";
    return false;
  }
  const size_t numPositions = attrib.vertices.size() / 3, numNormals = attrib.normals.size() / 3,
               numUvs = attrib.texcoords.size() / 2;

  std::vector<std::vector<tinyobj::index_t>> triangles;  // per shape, three corners each
  size_t corners = 0;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    for (const unsigned int n : shape.mesh.num_face_vertices)
      if (n >= 3) corners += 3 * (size_t(n) - 2);
  }
  if (corners == 0) {
    error = "the file has no faces";
    return false;
  }
  if (corners > kMaxObjVertices) {
    error = "the mesh has " + std::to_string(corners) + " face corners, more than the limit of " +
            std::to_string(kMaxObjVertices);
    return false;
  }

  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    if (!triangulate(shape.mesh, attrib, triangles.emplace_back())) {
      error = "a face references a vertex that does not exist";
      return false;
    }
  }

  Mesh result;
  result.vertices.reserve(corners);
  result.indices.reserve(corners);
  for (const std::vector<tinyobj::index_t>& idx : triangles) {
    for (size_t t = 0; t + 2 < idx.size(); t += 3) {
      for (size_t k = 0; k < 3; ++k) {
        const tinyobj::index_t& c = idx[t + k];
        if (!inRange(c.vertex_index, numPositions, false) || !inRange(c.normal_index, numNormals, true) ||
            !inRange(c.texcoord_index, numUvs, true)) {
          error = "a face references a vertex, normal or uv that does not exist";
          return false;
        }
      }
      const math::Vec3 p[3] = {position(attrib, idx[t].vertex_index),
                               position(attrib, idx[t + 1].vertex_index),
                               position(attrib, idx[t + 2].vertex_index)};
      const math::Vec3 flat = faceNormal(p[0], p[1], p[2]);
      for (size_t k = 0; k < 3; ++k) {
        const tinyobj::index_t& c = idx[t + k];
        Vertex v{};
        for (int a = 0; a < 3; ++a) {
          v.position[a] = float(p[k][a]);
          v.normal[a] =
              c.normal_index >= 0 ? float(attrib.normals[3 * size_t(c.normal_index) + a]) : float(flat[a]);
        }
        if (c.texcoord_index >= 0) {
          v.uv[0] = float(attrib.texcoords[2 * size_t(c.texcoord_index)]);
          v.uv[1] = float(1.0 - attrib.texcoords[2 * size_t(c.texcoord_index) + 1]);
        }
        if (attrib.colors.size() == attrib.vertices.size())
          for (int a = 0; a < 3; ++a) v.color[a] = float(attrib.colors[3 * size_t(c.vertex_index) + a]);
        result.indices.push_back(uint32_t(result.vertices.size()));
        result.vertices.push_back(v);
      }
    }
  }
  generateTangents(result);
  mesh = std::move(result);
  return true;
}

}  // namespace fenyx
