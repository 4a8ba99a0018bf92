// The order in which a frame draws a scene's objects, the same on every path.
#pragma once

#include <cstddef>
#include <vector>

#include "scene/scene.h"

namespace fenyx {

// Indices into scene.objects in drawing order: the objects whose material does not blend (opaque
// and masked; blends[i] false) first, in document order; then those that blend (blend and
// additive), farthest first by the view-space depth of the centre of their mesh's bounding box
// under their world transform, ties in document order. Engines draw their opaque queue before their
// transparent one, and the transparent one back to front (docs/formats.md, "Scenes of several
// objects").
std::vector<size_t> drawOrder(const Scene& scene, const std::vector<bool>& blends);

}  // namespace fenyx
