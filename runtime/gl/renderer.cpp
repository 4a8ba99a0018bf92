// Context: the EGL context, and draw(), which checks a request completely on the CPU first (with
// the Vulkan renderer's own checks and std140 packing: vulkan/binding_plan.h, uniforms.h,
// bindings.h checkTextures, frame.h checkMesh), then builds, draws and reads back one frame.
#include "gl/renderer.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "gl/context.h"
#include "gl/framebuffer.h"
#include "gl/program.h"
#include "gl/render_state.h"
#include "gl/textures.h"
#include "vulkan/binding_plan.h"
#include "vulkan/bindings.h"
#include "vulkan/frame.h"
#include "vulkan/uniforms.h"

namespace fenyx::gl {

namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

const char* dialectTitle(Version v) {
  return v == Version::Gl410 ? "GLSL 4.10" : "GLSL 3.30";
}

// An object of the frame after its checks: the request's part and what the CPU made of it.
struct PlannedObject {
  const ObjectDraw* draw = nullptr;
  vk::MaterialPlan plan;
  std::vector<std::vector<uint8_t>> blocks;  // parallel to plan.uniformBlocks (and layout->blocks)
};

// A mesh's vertex array: one interleaved fenyx::Vertex stream and its indices.
struct MeshArrays {
  Name vertexArray, vertices, indices;
  GLsizei indexCount = 0;
};

// What one object binds: its uniform buffers (by layout block) and textures (by layout texture).
struct ObjectResources {
  std::vector<Name> buffers;
  std::vector<Texture> textures;
};

// The attributes are set per draw (an object's plan says which fields of the stream it reads).
void createMeshArrays(const Mesh& mesh, MeshArrays* out) {
  out->indexCount = GLsizei(mesh.indices.size());
  if (mesh.indices.empty()) return;  // nothing to draw
  out->vertexArray = genVertexArray();
  glBindVertexArray(out->vertexArray.get());
  out->vertices = genBuffer();
  glBindBuffer(GL_ARRAY_BUFFER, out->vertices.get());
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.vertices.size() * sizeof(Vertex)), mesh.vertices.data(),
               GL_STATIC_DRAW);
  out->indices = genBuffer();
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, out->indices.get());
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * sizeof(uint32_t)),
               mesh.indices.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
}

bool createObjectResources(const PlannedObject& object, ObjectResources* out, std::string* error) {
  const Layout& layout = *object.draw->layout;
  out->buffers.resize(object.plan.uniformBlocks.size());
  for (size_t i = 0; i < object.plan.uniformBlocks.size(); ++i) {
    if (object.plan.uniformBlocks[i].stages == 0) continue;
    out->buffers[i] = genBuffer();
    glBindBuffer(GL_UNIFORM_BUFFER, out->buffers[i].get());
    glBufferData(GL_UNIFORM_BUFFER, GLsizeiptr(object.blocks[i].size()), object.blocks[i].data(),
                 GL_STATIC_DRAW);
  }
  glBindBuffer(GL_UNIFORM_BUFFER, 0);
  out->textures.resize(layout.textures.size());
  for (size_t i = 0; i < layout.textures.size(); ++i) {
    if (object.plan.textures[i].stages == 0) continue;
    if (!uploadTexture(*object.draw->textures.at(layout.textures[i].name), layout.textures[i].sampling,
                       &out->textures[i], error))
      return false;
  }
  return true;
}

void bindObjectResources(const PlannedObject& object, const ObjectResources& resources) {
  const Layout& layout = *object.draw->layout;
  for (size_t i = 0; i < resources.buffers.size(); ++i)
    if (resources.buffers[i])
      glBindBufferBase(GL_UNIFORM_BUFFER, layout.blocks[i].glBinding, resources.buffers[i].get());
  for (size_t i = 0; i < resources.textures.size(); ++i)
    if (resources.textures[i].texture) bindTexture(resources.textures[i], layout.textures[i].glUnit);
}

bool sameProgram(const ObjectDraw& a, const ObjectDraw& b) {
  return a.layout == b.layout && a.sources == b.sources;
}

}  // namespace

struct Context::Impl {
  Version version = Version::Gl410;
  EglContext egl;
  double contextMs = 0;
  uint32_t maxSize = 0;  // min(GL_MAX_TEXTURE_SIZE, GL_MAX_RENDERBUFFER_SIZE)

  bool checkObject(const ObjectDraw& object, std::string* error) const;
  bool planObject(const ObjectDraw& object, PlannedObject* out, std::string* error) const;
  bool drawChecked(const DrawRequest& request, const std::vector<PlannedObject>& objects, Image* out,
                   std::string* error, Timings* timings);
};

bool Context::Impl::checkObject(const ObjectDraw& object, std::string* error) const {
  if (!object.sources[size_t(Stage::Vertex)] || !object.sources[size_t(Stage::Fragment)] || !object.layout ||
      !object.mesh) {
    *error = "draw request lacks vertex source, fragment source, layout or mesh";
    return false;
  }
  if (object.sources[size_t(Stage::Compute)] || object.layout->postProcess) {
    *error = std::string("an OpenGL draw has no compute stage (") + dialectTitle(version) +
             " has no compute shaders)";
    return false;
  }
  for (Stage s : {Stage::Geometry, Stage::TessControl, Stage::TessEvaluation}) {
    const std::vector<Stage> stages = object.layout->stages();
    const bool listed = std::find(stages.begin(), stages.end(), s) != stages.end(),
               given = object.sources[size_t(s)] != nullptr;
    if (listed != given) {
      *error =
          std::string(listed ? "the layout lists a " : "the draw request has a ") + stageInfo(s).name +
          (listed ? " stage but the draw request has no source for it" : " source the layout does not list");
      return false;
    }
    if (listed && version == Version::Gl330) {
      *error = std::string("the material needs a ") + stageInfo(s).name +
               " stage, which fenyx writes for GLSL 4.10 only (use gl410)";
      return false;
    }
  }
  if (object.layout->sprites != object.mesh->points) {
    *error = object.layout->sprites ? "the material draws sprites and needs a points mesh"
                                    : "the mesh is a point list and the material is not a sprite material";
    return false;
  }
  return vk::checkMesh(*object.mesh, error);
}

bool Context::Impl::planObject(const ObjectDraw& object, PlannedObject* out, std::string* error) const {
  out->draw = &object;
  return checkObject(object, error) && vk::planMaterial(*object.layout, &out->plan, error) &&
         vk::fillUniformBlocks(out->plan, object.uniforms, &out->blocks, error) &&
         vk::checkTextures(out->plan, object.textures, maxSize, error);
}

bool Context::Impl::drawChecked(const DrawRequest& request, const std::vector<PlannedObject>& objects,
                                Image* out, std::string* error, Timings* timings) {
  Timings t;
  t.contextMs = contextMs;
  Clock::time_point start = Clock::now();
  // One program per distinct material of the frame; programOf[i] is object i's.
  std::vector<Name> programs;
  std::vector<size_t> programOf;
  for (size_t i = 0; i < objects.size(); ++i) {
    size_t same = 0;
    while (same < i && !sameProgram(*objects[same].draw, *objects[i].draw)) ++same;
    if (same < i) {
      programOf.push_back(programOf[same]);
      continue;
    }
    programOf.push_back(programs.size());
    if (!buildProgram(objects[i].draw->sources, *objects[i].draw->layout, &programs.emplace_back(), error))
      return false;
  }
  t.programMs = millisecondsSince(start);

  start = Clock::now();
  Framebuffer target;
  if (!createFramebuffer(request.width, request.height, request.srgbTarget, &target, error)) return false;
  // Buffers once per distinct mesh, uniform buffers and textures once per object.
  std::vector<MeshArrays> meshes;
  std::vector<size_t> meshOf;
  std::vector<ObjectResources> resources(objects.size());
  meshes.reserve(objects.size());
  for (size_t i = 0; i < objects.size(); ++i) {
    size_t same = 0;
    while (same < i && objects[same].draw->mesh != objects[i].draw->mesh) ++same;
    if (same < i) {
      meshOf.push_back(meshOf[same]);
    } else {
      meshOf.push_back(meshes.size());
      createMeshArrays(*objects[i].draw->mesh, &meshes.emplace_back());
    }
    if (!createObjectResources(objects[i], &resources[i], error)) return false;
  }

  glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer.get());
  glViewport(0, 0, GLsizei(request.width), GLsizei(request.height));
  // With an sRGB target the clear colour is encoded too, as Vulkan's clear of an _SRGB attachment.
  if (request.srgbTarget)
    glEnable(GL_FRAMEBUFFER_SRGB);
  else
    glDisable(GL_FRAMEBUFFER_SRGB);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  glClearColor(request.background[0], request.background[1], request.background[2], request.background[3]);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  for (size_t i = 0; i < objects.size(); ++i) {
    const MeshArrays& mesh = meshes[meshOf[i]];
    if (mesh.indexCount == 0) continue;
    const vk::MaterialPlan& plan = objects[i].plan;
    const bool tessellated = plan.listed(Stage::TessControl);
    glUseProgram(programs[programOf[i]].get());
    bindObjectResources(objects[i], resources[i]);
    applyRenderState(plan.renderState);
    glBindVertexArray(mesh.vertexArray.get());
    glBindBuffer(GL_ARRAY_BUFFER, mesh.vertices.get());
    for (const vk::VertexInput& input : plan.vertexInputs) {
      glEnableVertexAttribArray(input.location);
      glVertexAttribPointer(input.location, GLint(input.components), GL_FLOAT, GL_FALSE, sizeof(Vertex),
                            reinterpret_cast<const void*>(uintptr_t(input.offset)));
    }
    if (tessellated) glPatchParameteri(GL_PATCH_VERTICES, 3);  // the mesh's triangles as patches
    const GLenum mode = tessellated ? GL_PATCHES : plan.points ? GL_POINTS : GL_TRIANGLES;
    glDrawElements(mode, mesh.indexCount, GL_UNSIGNED_INT, nullptr);
  }
  glBindVertexArray(0);
  glUseProgram(0);
  glFinish();
  t.frameMs = millisecondsSince(start);
  if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
    char text[64];
    std::snprintf(text, sizeof text, "OpenGL error 0x%04x during the frame", unsigned(e));
    *error = text;
    return false;
  }

  start = Clock::now();
  readPixels(target, out);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  t.readbackMs = millisecondsSince(start);
  if (timings) *timings = t;
  return true;
}

Context::Context(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Context::~Context() = default;

std::unique_ptr<Context> Context::create(Version version, std::string* error) {
  std::string scratch;
  std::string* err = error ? error : &scratch;
  const Clock::time_point start = Clock::now();
  auto impl = std::make_unique<Impl>();
  impl->version = version;
  if (!impl->egl.create(version, err)) return nullptr;
  GLint texture = 0, renderbuffer = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &texture);
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &renderbuffer);
  impl->maxSize = uint32_t(std::max(0, std::min(texture, renderbuffer)));
  impl->contextMs = millisecondsSince(start);
  return std::unique_ptr<Context>(new Context(std::move(impl)));
}

Version Context::version() const {
  return impl_->version;
}
std::string Context::rendererName() const {
  return impl_->egl.name();
}
uint32_t Context::maxTextureSize() const {
  return impl_->maxSize;
}

bool Context::draw(const DrawRequest& request, Image* out, std::string* error, Timings* timings) {
  std::string scratch;
  std::string* err = error ? error : &scratch;
  if (!out) {
    *err = "draw needs an output image";
    return false;
  }
  if (!impl_->egl.makeCurrent(err)) return false;
  if (request.width == 0 || request.height == 0 || request.width > impl_->maxSize ||
      request.height > impl_->maxSize) {
    *err = "image size " + std::to_string(request.width) + "x" + std::to_string(request.height) +
           " is out of range: each side must be 1 to " + std::to_string(impl_->maxSize);
    return false;
  }
  std::vector<PlannedObject> objects(1 + request.moreObjects.size());
  for (size_t i = 0; i < objects.size(); ++i) {
    const ObjectDraw& object = i == 0 ? request : request.moreObjects[i - 1];
    if (!impl_->planObject(object, &objects[i], err)) {
      if (objects.size() > 1) *err = "object " + std::to_string(i) + ": " + *err;
      return false;
    }
  }
  Image result;  // *out is left untouched on failure
  if (!impl_->drawChecked(request, objects, &result, err, timings)) return false;
  *out = std::move(result);
  return true;
}

}  // namespace fenyx::gl
