// Triangle meshes: the built-in plane, sphere and cube of formats-v1 section 2, and OBJ files.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace fenyx {

struct Vertex {
  float position[3];
  float normal[3];
  float uv[2];
};

struct Mesh {
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;  // triangle list, counter-clockwise seen from outside
  // A point list instead (particles, `"mesh": {"points": [...]}`): one index per point, drawn by
  // a sprite material's geometry stage as camera-facing squares.
  bool points = false;
};

}  // namespace fenyx
