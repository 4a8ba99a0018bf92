// The render target: a framebuffer object of an RGBA8 (or SRGB8_ALPHA8) colour renderbuffer and a
// 32-bit float depth renderbuffer, as the Vulkan target's formats, and its readback. OpenGL's rows
// go bottom to top; the image's top to bottom, so readback flips them.
#pragma once

#include <cstdint>
#include <string>

#include "gl/handles.h"
#include "image/image.h"

namespace fenyx::gl {

struct Framebuffer {
  Name framebuffer, color, depth;
  uint32_t width = 0, height = 0;
  bool srgb = false;
};

// Leaves it bound as GL_FRAMEBUFFER.
bool createFramebuffer(uint32_t width, uint32_t height, bool srgb, Framebuffer* out, std::string* error);

void readPixels(const Framebuffer& target, Image* out);

}  // namespace fenyx::gl
