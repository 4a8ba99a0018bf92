#include "reference/cpu_renderer.h"

#include <cmath>

#include "reference/interpreter.h"
#include "reference/raster.h"
#include "render/scene_uniforms.h"

namespace fenyx::reference {

Image renderCpu(const Scene& scene, const Material& material, const MaterialInputs& inputs,
                std::vector<uint8_t>* coverage) {
  // Vertex stage: what the generated vertex shader computes, in double precision.
  const math::Mat4 worldViewProjection = scene.viewProjection * scene.world;
  std::vector<RasterVertex> vertices;
  vertices.reserve(scene.mesh.vertices.size());
  for (const Vertex& v : scene.mesh.vertices) {
    const math::Vec3 p{v.position[0], v.position[1], v.position[2]};
    const math::Vec3 n{v.normal[0], v.normal[1], v.normal[2]};
    RasterVertex r;
    r.clip = worldViewProjection * math::Vec4{p[0], p[1], p[2], 1.0};
    const math::Vec3 wp = math::transformPoint(scene.world, p);
    const math::Vec3 wn = math::transformDirection(scene.normalMatrix, n);
    r.varyings = {wp[0], wp[1], wp[2], wn[0], wn[1], wn[2], v.uv[0], v.uv[1]};
    vertices.push_back(std::move(r));
  }
  ShadingInputs shading;
  shading.module = &material.module;
  shading.parameters = inputs.numbers;
  shading.textures.resize(inputs.textures.size(), nullptr);
  for (size_t i = 0; i < inputs.textures.size(); ++i) shading.textures[i] = &inputs.textures[i];
  for (const Light& l : scene.lights) {
    LightValues lv;
    lv.type = lightTypeCode(l.type);
    lv.position = l.position;
    lv.direction = l.direction;
    lv.attenuation = l.attenuation;
    lv.diffuse = l.diffuse;
    lv.specular = l.specular;
    lv.cosOuter = l.cosOuter;
    lv.cosInner = l.cosInner;
    shading.lights.push_back(lv);
  }
  shading.eyePosition = scene.camera.eye;
  shading.ambientLight = scene.ambient;
  Interpreter interpreter(shading);

  Image image;
  image.width = scene.width;
  image.height = scene.height;
  image.rgba.resize(size_t(scene.width) * scene.height * 4);
  uint8_t background[4];
  for (int c = 0; c < 4; ++c)
    background[c] = uint8_t(std::lround(std::min(1.0, std::max(0.0, scene.background[c])) * 255.0));
  for (size_t i = 0; i < image.rgba.size(); i += 4)
    for (int c = 0; c < 4; ++c) image.rgba[i + c] = background[c];
  auto shade = [&](const Fragment& f) {
    FragmentInputs in;
    in.worldPosition = {f.varyings[0], f.varyings[1], f.varyings[2]};
    in.worldNormal = {f.varyings[3], f.varyings[4], f.varyings[5]};
    in.uv = {f.varyings[6], f.varyings[7]};
    return interpreter.shade(in);
  };
  rasterize(vertices, scene.mesh.indices, RasterTarget{scene.width, scene.height}, shade, image, coverage);
  return image;
}

}  // namespace fenyx::reference
