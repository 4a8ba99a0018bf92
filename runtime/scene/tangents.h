// Tangent frames for meshes whose file gives none (OBJ; glTF without TANGENT).
#pragma once

#include "scene/mesh.h"

namespace fenyx {

// Sets every vertex's tangent (Vertex::tangent's convention) from the positions, normals and uvs.
// Per triangle, the surface's derivative along u, dP/du, and along v, dP/dv, follow from its edges
// and uv differences; each corner adds them weighted by its angle (as MikkTSpace does) to every
// vertex with the same position, normal and uv, so that a smooth mesh stored one vertex per face
// corner gets a smooth frame. The tangent is the sum of dP/du made perpendicular to the normal
// (Gram-Schmidt) and normalized; w is +1 when cross(normal, tangent) points along the sum of -dP/dv
// (the texture's up, v growing downwards) and -1 when it points against it (a mirrored uv layout).
// A vertex whose triangles have no uv area (all uvs equal, say) gets a unit vector perpendicular
// to its normal and w = +1. Points meshes are left as they are.
void generateTangents(Mesh& mesh);

}  // namespace fenyx
