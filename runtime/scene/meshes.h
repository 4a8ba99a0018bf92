// The built-in meshes of formats-v1 section 2 and Wavefront OBJ loading. Every triangle is
// counter-clockwise seen from outside; uv (0,0) is the top-left of a texture (v grows downwards).
// README.md in this folder describes the conventions in full.
#pragma once

#include <cstdint>
#include <string>

#include "scene/mesh.h"

namespace fenyx {

// Two triangles over [-1,1]^2 at z = 0, normal +z, uv = ((x+1)/2, (1-y)/2). Vertices in the order
// (-1,-1), (1,-1), (1,1), (-1,1); indices 0 1 2, 0 2 3.
Mesh makePlane();

// Unit sphere at the origin, normal = position. With u = j/segments, v = i/rings, phi = 2*pi*u and
// theta = pi*v: position = (-cos(phi) sin(theta), cos(theta), sin(phi) sin(theta)), uv = (u, v), so
// a texture seen from outside is upright and not mirrored. A (segments+1) x (rings+1) grid: the seam
// column and the pole rows are duplicated so that each vertex has one uv; the degenerate triangles
// at the poles are left out. Counts below 3 segments or 2 rings are raised to those.
Mesh makeSphere(uint32_t segments = 64, uint32_t rings = 32);

// [-1,1]^3, 24 vertices (4 per face, faces in the order +x, -x, +y, -y, +z, -z), flat normals, each
// face's uv covering [0,1]^2 upright seen from outside: side faces with +y up, the top face with -z
// up, the bottom face with +z up.
Mesh makeCube();

// Loads a Wavefront OBJ: polygons triangulated, one vertex per face corner. A corner without a
// normal gets its face's flat normal, one without a uv gets (0,0); uvs are flipped to v = 1 - v_obj
// because OBJ's v points up. Missing, unreadable or corrupt files, out-of-range indices, non-finite
// values, meshes with no triangles and meshes over kMaxObjVertices corners are errors; `mesh` is
// only written on success. Materials (mtllib) are ignored.
inline constexpr size_t kMaxObjVertices = 10'000'000;
bool loadObj(const std::string& path, Mesh& mesh, std::string& error);

}  // namespace fenyx
