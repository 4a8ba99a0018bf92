// Owners of OpenGL object names: each deletes its object when it goes, so an early return on an
// error leaves nothing behind in the context.
#pragma once

#include <utility>

#include "gl/loader.h"

namespace fenyx::gl {

class Name {
 public:
  using Deleter = void (*)(GLuint);
  Name() = default;
  Name(GLuint id, Deleter deleter) : id_(id), deleter_(deleter) {}
  ~Name() { reset(); }
  Name(Name&& other) noexcept : id_(std::exchange(other.id_, 0)), deleter_(other.deleter_) {}
  Name& operator=(Name&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, 0);
      deleter_ = other.deleter_;
    }
    return *this;
  }
  Name(const Name&) = delete;
  Name& operator=(const Name&) = delete;
  GLuint get() const { return id_; }
  explicit operator bool() const { return id_ != 0; }

 private:
  void reset() {
    if (id_ && deleter_) deleter_(id_);
    id_ = 0;
  }
  GLuint id_ = 0;
  Deleter deleter_ = nullptr;
};

inline Name genBuffer() {
  GLuint n = 0;
  glGenBuffers(1, &n);
  return Name(n, [](GLuint id) { glDeleteBuffers(1, &id); });
}
inline Name genTexture() {
  GLuint n = 0;
  glGenTextures(1, &n);
  return Name(n, [](GLuint id) { glDeleteTextures(1, &id); });
}
inline Name genSampler() {
  GLuint n = 0;
  glGenSamplers(1, &n);
  return Name(n, [](GLuint id) { glDeleteSamplers(1, &id); });
}
inline Name genVertexArray() {
  GLuint n = 0;
  glGenVertexArrays(1, &n);
  return Name(n, [](GLuint id) { glDeleteVertexArrays(1, &id); });
}
inline Name genFramebuffer() {
  GLuint n = 0;
  glGenFramebuffers(1, &n);
  return Name(n, [](GLuint id) { glDeleteFramebuffers(1, &id); });
}
inline Name genRenderbuffer() {
  GLuint n = 0;
  glGenRenderbuffers(1, &n);
  return Name(n, [](GLuint id) { glDeleteRenderbuffers(1, &id); });
}
inline Name createShaderName(GLenum type) {
  return Name(glCreateShader(type), [](GLuint id) { glDeleteShader(id); });
}
inline Name createProgramName() {
  return Name(glCreateProgram(), [](GLuint id) { glDeleteProgram(id); });
}

}  // namespace fenyx::gl
