// Triangle meshes: the built-in plane, sphere and cube of formats-v1 section 2, and OBJ files.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace fenyx {

// One vertex of the stream the Vulkan runtime uploads as it is (interleaved, 72 bytes) and the CPU
// reference reads. The attributes after uv exist for every mesh, so that a material reading them
// never meets a mesh without them: the loaders fill in what a file does not give (README.md here).
struct Vertex {
  float position[3];
  float normal[3];
  float uv[2];
  // The direction of increasing u on the surface, unit length and perpendicular to the normal, and
  // in w the handedness (+1 or -1): the bitangent, the direction of decreasing v (the texture's up),
  // is w * cross(normal, tangent.xyz). glTF's and MikkTSpace's convention.
  float tangent[4] = {1, 0, 0, 1};
  float color[4] = {1, 1, 1, 1};  // vertex colour, linear; white where a file gives none
  float uv1[2] = {0, 0};          // a second uv set (lightmaps, detail maps); built-in meshes: = uv
};

struct Mesh {
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;  // triangle list, counter-clockwise seen from outside
  // A point list instead (particles, `"mesh": {"points": [...]}`): one index per point, drawn by
  // a sprite material's geometry stage as camera-facing squares.
  bool points = false;
};

}  // namespace fenyx
