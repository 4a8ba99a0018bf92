#include "reference/cpu_renderer.h"

#include <cmath>

#include "image/mip_chain.h"
#include "inputs/scene_uniforms.h"
#include "ir/op_table.h"
#include "reference/interpreter.h"
#include "reference/raster.h"
#include "reference/tessellate.h"

namespace fenyx::reference {

namespace {

// A RasterVertex's varyings: world position (3), world normal (3), uv (2), world tangent (4), colour
// (4), uv1 (2); then, where a geometry stage would run, the face normal (3) and barycentric (3).
constexpr size_t kVertexVaryings = 18;

bool usesPerTriangleValues(const ir::Module& m) {
  for (const ir::Inst& inst : m.insts)
    if (ir::opInfo(inst.op).reads == ir::Reads::Varying && ir::fromGeometryStage(ir::opInfo(inst.op).varying))
      return true;
  return false;
}

// As the generated geometry stage computes it: the unit normal of the triangle's world-space plane,
// flipped to the side of the sum of its vertex normals.
math::Vec3 orientedFaceNormal(const RasterVertex& a, const RasterVertex& b, const RasterVertex& c) {
  using namespace math;
  auto at = [](const RasterVertex& v, size_t i) {
    return math::Vec3{v.varyings[i], v.varyings[i + 1], v.varyings[i + 2]};
  };
  const math::Vec3 p0 = at(a, 0), p1 = at(b, 0), p2 = at(c, 0);
  math::Vec3 n = math::normalize(math::cross(p1 - p0, p2 - p0));
  const math::Vec3 vertexNormals = at(a, 3) + at(b, 3) + at(c, 3);
  if (math::dot(n, vertexNormals) < 0) n = n * -1.0;
  return n;
}

// As the sprite geometry stage: each point becomes a square of `size` world units facing the camera,
// corners top-left, bottom-left, top-right, bottom-right (uv (0,0), (0,1), (1,0), (1,1)) as the
// triangle strip (0 1 2), (2 1 3), normal towards the camera.
void expandSprites(const Scene& scene, double size, std::vector<RasterVertex>& vertices,
                   std::vector<uint32_t>& indices) {
  using namespace math;
  const Vec3 right{scene.view.at(0, 0), scene.view.at(0, 1), scene.view.at(0, 2)};
  const Vec3 up{scene.view.at(1, 0), scene.view.at(1, 1), scene.view.at(1, 2)};
  const Vec3 towardsCamera = cross(right, up);
  const double corners[4][2] = {{0, 0}, {0, 1}, {1, 0}, {1, 1}};
  std::vector<RasterVertex> out;
  std::vector<uint32_t> outIndices;
  for (uint32_t index : indices) {
    const Vec3 centre{vertices.at(index).varyings[0], vertices.at(index).varyings[1],
                      vertices.at(index).varyings[2]};
    const uint32_t base = uint32_t(out.size());
    for (const auto& c : corners) {
      const Vec3 p = centre + right * ((c[0] - 0.5) * size) + up * ((0.5 - c[1]) * size);
      RasterVertex r;
      r.clip = scene.viewProjection * Vec4{p[0], p[1], p[2], 1.0};
      r.varyings = {p[0], p[1], p[2], towardsCamera[0], towardsCamera[1], towardsCamera[2], c[0], c[1]};
      r.varyings.resize(kVertexVaryings,
                        0.0);  // sprites have no other attributes (the compiler refuses them)
      out.push_back(std::move(r));
    }
    outIndices.insert(outIndices.end(), {base, base + 1, base + 2, base + 2, base + 1, base + 3});
  }
  vertices = std::move(out);
  indices = std::move(outIndices);
}

// The colour the frame is cleared to, as stored.
std::array<uint8_t, 4> clearColor(const Scene& scene, bool srgb) {
  std::array<uint8_t, 4> background;
  // With an sRGB output the clear colour is encoded too, as a clear of an _SRGB attachment is.
  for (size_t c = 0; c < 4; ++c) {
    const double b = std::min(1.0, std::max(0.0, scene.background[c]));
    background[c] = srgb && c < 3 ? toUnorm8(linearToSrgb(b)) : uint8_t(std::lround(b * 255.0));
  }
  return background;
}

// Draws one object into `image` over `depth`; `coverage` as renderCpu's, for this object alone.
void drawObject(const Scene& scene, const CpuObject& draw, bool srgb, Image& image,
                std::vector<double>& depth, std::vector<uint8_t>* coverage) {
  const SceneObject& object = *draw.object;
  const Material& material = *draw.material;
  const MaterialInputs& inputs = *draw.inputs;
  // Vertex stage: what the generated vertex shader computes, in double precision.
  const math::Mat4 worldViewProjection = scene.viewProjection * object.world;
  // As the vertex stage: a mirroring world matrix flips the tangent frame's handedness.
  const double handedness = math::determinant3(object.world) < 0 ? -1.0 : 1.0;
  std::vector<RasterVertex> vertices;
  vertices.reserve(object.mesh->vertices.size());
  for (const Vertex& v : object.mesh->vertices) {
    const math::Vec3 p{v.position[0], v.position[1], v.position[2]};
    const math::Vec3 n{v.normal[0], v.normal[1], v.normal[2]};
    RasterVertex r;
    r.clip = worldViewProjection * math::Vec4{p[0], p[1], p[2], 1.0};
    const math::Vec3 wp = math::transformPoint(object.world, p);
    const math::Vec3 wn = math::transformDirection(object.normalMatrix, n);
    const math::Vec3 wt =
        math::transformDirection(object.world, math::Vec3{v.tangent[0], v.tangent[1], v.tangent[2]});
    r.varyings = {wp[0],      wp[1],      wp[2],      wn[0],      wn[1],    wn[2],
                  v.uv[0],    v.uv[1],    wt[0],      wt[1],      wt[2],    v.tangent[3] * handedness,
                  v.color[0], v.color[1], v.color[2], v.color[3], v.uv1[0], v.uv1[1]};
    vertices.push_back(std::move(r));
  }
  // A geometry stage's values: every triangle gets its own three vertices, carrying its face normal
  // (the same at each) and the barycentric corners (1,0,0), (0,1,0), (0,0,1), which the
  // rasterizer interpolates perspective-correct as the GPU does a geometry stage's outputs.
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
  shading.viewportSize = {double(scene.width), double(scene.height)};
  shading.cameraForward = {-scene.view.at(2, 0), -scene.view.at(2, 1), -scene.view.at(2, 2)};
  shading.world = object.world;
  shading.normalMatrix = object.normalMatrix;
  shading.view = scene.view;
  shading.time = scene.time;
  const RenderState state = material.graph.renderState.value_or(RenderState{});
  shading.doubleSided = state.doubleSided;
  std::vector<uint32_t> indices = object.mesh->indices;
  if (material.graph.spriteSize) expandSprites(scene, *material.graph.spriteSize, vertices, indices);
  const TessellationConfig tessellation = tessellationOf(material.graph);
  if (tessellation.enabled) {
    // The displacement reads what the fragment does, through its own module.
    ShadingInputs displacement = shading;
    if (material.displacement) displacement.module = &*material.displacement;
    tessellate(tessellation, material.displacement ? &displacement : nullptr, scene.viewProjection,
               scene.camera.eye, vertices, indices);
  }
  if (usesPerTriangleValues(material.module)) {
    std::vector<RasterVertex> corners;
    corners.reserve(indices.size());
    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
      const RasterVertex* v[3];
      for (int i = 0; i < 3; ++i) v[i] = &vertices.at(indices[t + size_t(i)]);
      const math::Vec3 faceNormal = orientedFaceNormal(*v[0], *v[1], *v[2]);
      for (int i = 0; i < 3; ++i) {
        RasterVertex c = *v[i];
        c.varyings.insert(c.varyings.end(), {faceNormal[0], faceNormal[1], faceNormal[2], double(i == 0),
                                             double(i == 1), double(i == 2)});
        corners.push_back(std::move(c));
      }
    }
    vertices = std::move(corners);
    indices.resize(vertices.size());
    for (size_t i = 0; i < indices.size(); ++i) indices[i] = uint32_t(i);
  }
  Interpreter interpreter(shading);

  // Shaded by 2x2 quads, as a GPU does, so that `sample` has uv derivatives (interpreter.h).
  auto shade = [&](const FragmentQuad& quad) {
    std::array<FragmentInputs, kQuadLanes> lanes;
    for (size_t l = 0; l < kQuadLanes; ++l) {
      const double* v = quad.varyings[l];
      FragmentInputs& in = lanes[l];
      in.worldPosition = {v[0], v[1], v[2]};
      in.worldNormal = {v[3], v[4], v[5]};
      in.uv = {v[6], v[7]};
      in.pixelX = quad.x + uint32_t(l & 1);
      in.pixelY = quad.y + uint32_t(l >> 1);
      in.frontFacing = quad.frontFacing;
      in.worldTangent = {v[8], v[9], v[10], v[11]};
      in.color = {v[12], v[13], v[14], v[15]};
      in.uv1 = {v[16], v[17]};
      if (quad.varyingCount >= kVertexVaryings + 6) {
        in.faceNormal = {v[18], v[19], v[20]};
        in.barycentric = {v[21], v[22], v[23]};
      }
    }
    QuadColors colors = interpreter.shadeQuad(lanes);
    // An sRGB output: the exact OETF before the rasterizer quantizes, as an _SRGB attachment does
    // (where the material blends, the rasterizer blends in linear and encodes).
    if (srgb && !state.blends())
      for (std::array<double, 4>& c : colors)
        for (size_t i = 0; i < 3; ++i) c[i] = linearToSrgb(c[i]);
    return colors;
  };
  rasterizeQuads(vertices, indices, RasterTarget{scene.width, scene.height, &depth}, shade, image, coverage,
                 state, srgb && state.blends());
}

}  // namespace

Image renderCpu(const Scene& scene, const std::vector<CpuObject>& objects, std::vector<uint8_t>* coverage) {
  // With a post-process the draw stays linear and render.cpp encodes the final image.
  const bool srgb = scene.srgbOutput && scene.postPath.empty();
  Image image;
  image.width = scene.width;
  image.height = scene.height;
  image.rgba.resize(size_t(scene.width) * scene.height * 4);
  const std::array<uint8_t, 4> background = clearColor(scene, srgb);
  for (size_t i = 0; i < image.rgba.size(); i += 4)
    for (size_t c = 0; c < 4; ++c) image.rgba[i + c] = background[c];
  std::vector<double> depth(size_t(scene.width) * scene.height, 1.0);  // cleared as the GPU paths clear it
  if (coverage) coverage->assign(depth.size(), 0);
  std::vector<uint8_t> covered;
  for (const CpuObject& object : objects) {
    drawObject(scene, object, srgb, image, depth, coverage ? &covered : nullptr);
    if (coverage)
      for (size_t i = 0; i < covered.size(); ++i) (*coverage)[i] |= covered[i];
  }
  return image;
}

Image renderCpu(const Scene& scene, const Material& material, const MaterialInputs& inputs,
                std::vector<uint8_t>* coverage) {
  return renderCpu(scene, {CpuObject{&scene.objects.at(0), &material, &inputs}}, coverage);
}

}  // namespace fenyx::reference
