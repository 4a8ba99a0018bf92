#include "scene_doc.h"

#include <algorithm>
#include <cmath>

#include "base/lights.h"
#include "scene/camera.h"
#include "scene/gltf_files.h"
#include "scene/json_read.h"

namespace fenyx::import {
namespace {

using Json = nlohmann::ordered_json;
// Vec3 is a std::array: argument-dependent lookup does not find math's operators.
using math::operator+;
using math::operator-;
using math::operator*;

constexpr double kPi = 3.14159265358979323846;
// A camera's far plane is at most this many times its near one (the scene reader's rule), kept a
// little inside it.
constexpr double kMaxDepthRatio = 0.999e6;

Json vec(const math::Vec3& v) {
  return Json::array({v[0], v[1], v[2]});
}

// The light a node carries through KHR_lights_punctual, or -1.
int nodeLight(const tinygltf::Node& node) {
  const auto it = node.extensions.find("KHR_lights_punctual");
  if (it == node.extensions.end() || !it->second.Has("light") || !it->second.Get("light").IsInt()) return -1;
  return it->second.Get("light").GetNumberAsInt();
}

}  // namespace

std::string gatherScene(const tinygltf::Model& model, int scene, SceneContents& out) {
  return gltfio::visitNodes(model, scene, [&](int index, const math::Mat4& world) {
    const tinygltf::Node& node = model.nodes[size_t(index)];
    if (node.camera >= 0 && !out.hasCamera && size_t(node.camera) < model.cameras.size()) {
      out.hasCamera = true;
      out.camera = node.camera;
      out.cameraWorld = world;
    }
    if (const int light = nodeLight(node); light >= 0 && size_t(light) < model.lights.size())
      out.lights.push_back({light, world, index});
    if (node.mesh < 0 || size_t(node.mesh) >= model.meshes.size()) return std::string();
    for (const tinygltf::Primitive& p : model.meshes[size_t(node.mesh)].primitives)
      if (std::find(out.materials.begin(), out.materials.end(), p.material) == out.materials.end())
        out.materials.push_back(p.material);
    return std::string();
  });
}

Json sceneDocument(const SceneSource& source, int scene, const SceneContents& contents,
                   const std::vector<std::string>& materialFiles) {
  const tinygltf::Model& model = source.model;
  auto warn = [&](const std::string& at, const std::string& message) {
    source.warnings.warning(source.gltfName, at, message);
  };
  Json doc = {{"fenyx", 1}};
  doc["description"] = "Imported from " + source.gltfName +
                       (scene >= 0 ? ", scene " + std::to_string(scene) : std::string()) +
                       ", by fenyx import.";
  Json objects = Json::array();
  for (size_t i = 0; i < contents.materials.size(); ++i) {
    Json mesh = {{"gltf", source.modelFile}};
    if (scene >= 0) mesh["scene"] = scene;
    mesh["material"] = contents.materials[i];
    objects.push_back({{"material", materialFiles[i]}, {"mesh", mesh}});
  }
  doc["objects"] = std::move(objects);

  // The camera: the first in the scene (depth first), looking down its node's -z with +y up.
  uint32_t width = 256, height = 256;
  const math::Vec3 centre = (contents.boundsMin + contents.boundsMax) * 0.5;
  const double radius = std::max(1e-3, math::length(contents.boundsMax - contents.boundsMin) * 0.5);
  bool useCamera = contents.hasCamera;
  if (useCamera && (math::length(math::transformDirection(contents.cameraWorld, {0, 0, -1})) == 0 ||
                    math::length(math::transformDirection(contents.cameraWorld, {0, 1, 0})) == 0)) {
    warn("/cameras/" + std::to_string(contents.camera),
         "the camera's node scales it to nothing; the default camera is used");
    useCamera = false;
  }
  if (useCamera) {
    const tinygltf::Camera& c = model.cameras[size_t(contents.camera)];
    const math::Vec3 eye = math::transformPoint(contents.cameraWorld, {0, 0, 0});
    const math::Vec3 forward = math::normalize(math::transformDirection(contents.cameraWorld, {0, 0, -1}));
    const math::Vec3 up = math::normalize(math::transformDirection(contents.cameraWorld, {0, 1, 0}));
    Json camera = {{"eye", vec(eye)}, {"target", vec(eye + forward)}, {"up", vec(up)}};
    if (c.type == "orthographic") {
      camera["orthographic"] = {{"half_height", std::max(1e-6, c.orthographic.ymag)}};
      if (c.orthographic.xmag > 0 && c.orthographic.ymag > 0)
        width =
            uint32_t(std::clamp(std::lround(height * c.orthographic.xmag / c.orthographic.ymag), 1L, 4096L));
      const double near = std::max(1e-4, c.orthographic.znear);
      camera["near"] = near;
      if (c.orthographic.zfar > c.orthographic.znear)
        camera["far"] = std::min(c.orthographic.zfar, near * kMaxDepthRatio);
    } else {
      camera["perspective"] = {{"fov_y_deg", std::clamp(c.perspective.yfov * 180 / kPi, 0.01, 179.0)}};
      if (c.perspective.aspectRatio > 0)
        width = uint32_t(std::clamp(std::lround(height * c.perspective.aspectRatio), 1L, 4096L));
      // The scene's near plane is at least kMinCameraNear away (its reader's rule).
      double near = c.perspective.znear;
      if (near > 0 && near < kMinCameraNear) {
        warn("/cameras/" + std::to_string(contents.camera) + "/perspective/znear",
             "znear is below " + json::formatNumber(kMinCameraNear) +
                 ", the nearest a scene's camera sees; it is " + "moved out to that");
        near = kMinCameraNear;
      }
      if (near > 0) camera["near"] = near;
      if (c.perspective.zfar > near) camera["far"] = c.perspective.zfar;
      if (near > 0 && c.perspective.zfar > near * kMaxDepthRatio) {
        // fenyx keeps the depth buffer's precision: far at most 1e6 times near (the scene's rule).
        camera["far"] = near * kMaxDepthRatio;
        warn("/cameras/" + std::to_string(contents.camera) + "/perspective/zfar",
             "zfar is more than 1e6 times znear; it is brought in to " +
                 std::to_string(near * kMaxDepthRatio));
      }
    }
    doc["camera"] = std::move(camera);
  } else {
    // The default rig's camera: 40 degrees, from the front right and above, framing the bounds.
    const math::Vec3 direction = math::normalize({0.45, 0.35, 1});
    const double distance = radius / std::sin(20 * kPi / 180) * 1.1;
    doc["camera"] = {{"eye", vec(centre + direction * distance)},
                     {"target", vec(centre)},
                     {"perspective", {{"fov_y_deg", 40}}},
                     {"near", std::max(1e-4, distance - radius * 1.5)},
                     {"far", distance + radius * 2}};
  }

  // Lights: KHR_lights_punctual's, colour * intensity for both of a fenyx light's colours, point
  // and spot lights falling off with the inverse square (glTF's), else the default rig.
  Json lights = Json::array();
  for (const SceneContents::PlacedLight& placed : contents.lights) {
    const tinygltf::Light& l = model.lights[size_t(placed.light)];
    const std::string at = "/extensions/KHR_lights_punctual/lights/" + std::to_string(placed.light);
    if (lights.size() == kMaxLights) {
      warn(at, "a scene has at most " + std::to_string(kMaxLights) +
                   " lights; this one and later ones are left out");
      break;
    }
    Json color = Json::array();
    for (size_t k = 0; k < 3; ++k) color.push_back((k < l.color.size() ? l.color[k] : 1.0) * l.intensity);
    color.push_back(1);
    Json light = {{"type", l.type}};
    const math::Vec3 position = math::transformPoint(placed.world, {0, 0, 0});
    const math::Vec3 axis = math::transformDirection(placed.world, {0, 0, -1});
    bool finite = math::length(axis) > 0 && std::isfinite(l.intensity);
    for (double c : position) finite &= std::isfinite(c) && std::abs(c) <= json::kMaxMagnitude;
    if (!finite) {
      warn("/nodes/" + std::to_string(placed.node),
           "the light's node scales it to nothing or puts it out of range; the light is left out");
      continue;
    }
    bool inRange = true;  // a scene's numbers are at most 1e9 in magnitude
    for (const Json& c : color)
      inRange &= std::isfinite(c.get<double>()) && std::abs(c.get<double>()) <= json::kMaxMagnitude;
    if (!inRange) {
      warn(at + "/intensity",
           "the light's colour times its intensity is out of the range a scene takes (1e9 in "
           "magnitude); the light is left out");
      continue;
    }
    const math::Vec3 direction = math::normalize(axis);
    if (l.type != "directional") light["position"] = vec(position);
    if (l.type != "point") light["direction"] = vec(direction);
    light["diffuse"] = color;
    light["specular"] = color;
    if (l.type != "directional") {
      light["attenuation"] = {0, 0, 1};
      if (l.range > 0)
        warn(at + "/range",
             "range is not supported: the light falls off with the inverse square to any distance");
    }
    if (l.type == "spot") {
      double inner = std::cos(l.spot.innerConeAngle), outer = std::cos(l.spot.outerConeAngle);
      if (!(outer < inner)) {
        warn(at + "/spot",
             "the cone's inner angle is not below its outer angle: the inner one is moved inside it");
        outer = std::min(outer, 1.0 - 2e-3);  // a cone of angle 0 has no inside to move it into
        inner = outer + 1e-3;
      }
      light["cos_inner"] = inner;
      light["cos_outer"] = outer;
    }
    if (l.type != "directional" && l.type != "point" && l.type != "spot") {
      warn(at + "/type", "unknown light type '" + l.type + "'; the light is left out");
      continue;
    }
    lights.push_back(std::move(light));
  }
  if (lights.empty()) {
    // The default rig: a key light from above the camera's right shoulder and a dim fill from the
    // left, colours about pi (the BRDF's 1/pi), and a little ambient.
    doc["ambient"] = {0.15, 0.15, 0.15, 1};
    lights.push_back({{"type", "directional"},
                      {"direction", {-0.5, -0.7, -0.5}},
                      {"diffuse", {3, 3, 3, 1}},
                      {"specular", {3, 3, 3, 1}}});
    lights.push_back({{"type", "directional"},
                      {"direction", {0.7, -0.2, -0.4}},
                      {"diffuse", {0.8, 0.85, 1, 1}},
                      {"specular", {0.8, 0.85, 1, 1}}});
  } else {
    doc["ambient"] = {0, 0, 0, 1};  // glTF has no ambient light
  }
  doc["lights"] = std::move(lights);
  doc["width"] = width;
  doc["height"] = height;
  doc["background"] = {0.1, 0.1, 0.12, 1};
  return doc;
}

}  // namespace fenyx::import
