#include "render/draw_order.h"

#include <algorithm>
#include <limits>

namespace fenyx {
namespace {

// How far in front of the camera the centre of the object's bounding box lies (along its forward
// axis, the view matrix's third row negated), in world units.
double viewDepth(const Scene& scene, const SceneObject& object) {
  math::Vec3 lo{0, 0, 0}, hi{0, 0, 0};
  if (!object.mesh->vertices.empty()) {
    for (size_t i = 0; i < 3; ++i) {
      lo[i] = std::numeric_limits<double>::infinity();
      hi[i] = -lo[i];
    }
    for (const Vertex& v : object.mesh->vertices)
      for (size_t i = 0; i < 3; ++i) {
        lo[i] = std::min(lo[i], double(v.position[i]));
        hi[i] = std::max(hi[i], double(v.position[i]));
      }
  }
  const math::Vec3 centre = math::transformPoint(
      object.world, math::Vec3{(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2});
  return -math::transformPoint(scene.view, centre)[2];
}

}  // namespace

std::vector<size_t> drawOrder(const Scene& scene, const std::vector<bool>& blends) {
  std::vector<size_t> order, blended;
  for (size_t i = 0; i < scene.objects.size(); ++i) (blends.at(i) ? blended : order).push_back(i);
  std::vector<double> depth(scene.objects.size(), 0.0);
  for (size_t i : blended) depth[i] = viewDepth(scene, scene.objects[i]);
  std::stable_sort(blended.begin(), blended.end(), [&](size_t a, size_t b) { return depth[a] > depth[b]; });
  order.insert(order.end(), blended.begin(), blended.end());
  return order;
}

}  // namespace fenyx
