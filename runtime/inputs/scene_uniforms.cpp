#include "inputs/scene_uniforms.h"

#include "layout/uniform_bytes.h"

namespace fenyx {

namespace {

std::vector<double> matrix(const math::Mat4& m) {
  return std::vector<double>(m.m.begin(), m.m.end());
}

// Vulkan clip space to OpenGL's (scene_uniforms.h): x and w kept, y negated, z -> 2z - w.
math::Mat4 clipSpaceMatrix(ClipSpace clip) {
  math::Mat4 m = math::Mat4::identity();
  if (clip == ClipSpace::OpenGl) {
    m.at(1, 1) = -1;
    m.at(2, 2) = 2;
    m.at(2, 3) = -1;
  }
  return m;
}

}  // namespace

std::map<std::string, std::vector<double>> sceneUniforms(const Layout& layout, const Scene& scene,
                                                         const SceneObject& object, const Material& material,
                                                         const MaterialInputs& inputs, ClipSpace clip) {
  std::map<std::string, std::vector<double>> u;
  const std::string frame = std::string(kFrameBlock) + ".";
  u[frame + "world"] = matrix(object.world);
  const math::Mat4 viewProjection = clipSpaceMatrix(clip) * scene.viewProjection;
  u[frame + "worldViewProjection"] = matrix(viewProjection * object.world);
  u[frame + "normalMatrix"] = matrix(object.normalMatrix);
  u[frame + "eyePosition"] = {scene.camera.eye[0], scene.camera.eye[1], scene.camera.eye[2]};
  u[frame + "ambientLight"] = {scene.ambient[0], scene.ambient[1], scene.ambient[2], scene.ambient[3]};
  if (layout.tessellation.enabled || layout.sprites) u[frame + "viewProjection"] = matrix(viewProjection);
  if (layout.sprites) {  // rows 0 and 1 of the view matrix: the camera's right and up in world space
    u[frame + "cameraRight"] = {scene.view.at(0, 0), scene.view.at(0, 1), scene.view.at(0, 2)};
    u[frame + "cameraUp"] = {scene.view.at(1, 0), scene.view.at(1, 1), scene.view.at(1, 2)};
  }
  // The frame values only some materials read (layout/model.h decides which).
  if (const UniformBlock* f = layout.block(kFrameBlock)) {
    for (const BlockMember& m : f->members) {
      if (m.name == "viewportSize") u[frame + m.name] = {double(scene.width), double(scene.height)};
      if (m.name == "cameraForward") {  // the view matrix's third row is the camera's backward axis
        u[frame + m.name] = {-scene.view.at(2, 0), -scene.view.at(2, 1), -scene.view.at(2, 2)};
      }
      if (m.name == "time") u[frame + m.name] = {scene.time};
      if (m.name == "worldInverse") u[frame + m.name] = matrix(math::affineInverse(object.world));
      if (m.name == "view") u[frame + m.name] = matrix(scene.view);
      if (m.name == "viewInverse") u[frame + m.name] = matrix(math::affineInverse(scene.view));
    }
  }
  if (layout.block(kLightsBlock)) {
    const std::string lights = std::string(kLightsBlock) + ".";
    u[lights + "lightCount"] = {double(scene.lights.size())};
    auto& position = u[lights + "lightPosition"];
    auto& direction = u[lights + "lightDirection"];
    auto& diffuse = u[lights + "lightDiffuse"];
    auto& specular = u[lights + "lightSpecular"];
    auto& attenuation = u[lights + "lightAttenuation"];
    auto& params = u[lights + "lightParams"];
    for (const Light& l : scene.lights) {
      position.insert(position.end(), {l.position[0], l.position[1], l.position[2], 1});
      direction.insert(direction.end(), {l.direction[0], l.direction[1], l.direction[2], 0});
      diffuse.insert(diffuse.end(), l.diffuse.begin(), l.diffuse.end());
      specular.insert(specular.end(), l.specular.begin(), l.specular.end());
      attenuation.insert(attenuation.end(), {l.attenuation[0], l.attenuation[1], l.attenuation[2], 0});
      params.insert(params.end(), {double(lightTypeCode(l.type)), l.cosOuter, l.cosInner, 0});
    }
  }
  u.merge(materialUniforms(layout, material, inputs));
  return u;
}

std::map<std::string, std::vector<double>> materialUniforms(const Layout& layout, const Material& material,
                                                            const MaterialInputs& inputs) {
  std::map<std::string, std::vector<double>> u;
  if (const UniformBlock* block = layout.block(kMaterialBlock)) {
    const auto& parameters = material.module.parameters;
    for (const BlockMember& m : block->members)
      for (size_t i = 0; i < parameters.size(); ++i)
        if (parameters[i].name == m.name) {
          u[std::string(kMaterialBlock) + "." + m.name] =
              parameterUniformValues(parameters[i].type, inputs.numbers[i]);
        }
  }
  return u;
}

}  // namespace fenyx
