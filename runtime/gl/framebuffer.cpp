#include "gl/framebuffer.h"

#include <cstring>
#include <vector>

namespace fenyx::gl {

bool createFramebuffer(uint32_t width, uint32_t height, bool srgb, Framebuffer* out, std::string* error) {
  Framebuffer target;
  target.width = width;
  target.height = height;
  target.srgb = srgb;
  target.color = genRenderbuffer();
  glBindRenderbuffer(GL_RENDERBUFFER, target.color.get());
  glRenderbufferStorage(GL_RENDERBUFFER, srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8, GLsizei(width), GLsizei(height));
  target.depth = genRenderbuffer();
  glBindRenderbuffer(GL_RENDERBUFFER, target.depth.get());
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, GLsizei(width), GLsizei(height));
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  target.framebuffer = genFramebuffer();
  glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer.get());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, target.color.get());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, target.depth.get());
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    *error = "the OpenGL framebuffer of " + std::to_string(width) + "x" + std::to_string(height) +
             " is incomplete (status " + std::to_string(status) + ")";
    return false;
  }
  *out = std::move(target);
  return true;
}

void readPixels(const Framebuffer& target, Image* out) {
  const size_t row = size_t(target.width) * 4;
  std::vector<uint8_t> bottomUp(row * target.height);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, target.framebuffer.get());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  // The stored bytes as they are (an SRGB8_ALPHA8 target's are already encoded).
  glReadPixels(0, 0, GLsizei(target.width), GLsizei(target.height), GL_RGBA, GL_UNSIGNED_BYTE,
               bottomUp.data());
  out->width = target.width;
  out->height = target.height;
  out->rgba.resize(bottomUp.size());
  for (uint32_t y = 0; y < target.height; ++y)
    std::memcpy(&out->rgba[size_t(y) * row], &bottomUp[size_t(target.height - 1 - y) * row], row);
}

}  // namespace fenyx::gl
