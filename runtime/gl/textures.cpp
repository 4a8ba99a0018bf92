#include "gl/textures.h"

#include <vector>

#include "image/mip_chain.h"

namespace fenyx::gl {

namespace {

GLint wrapMode(TextureWrap w) {
  return w == TextureWrap::Clamp    ? GL_CLAMP_TO_EDGE
         : w == TextureWrap::Mirror ? GL_MIRRORED_REPEAT
                                    : GL_REPEAT;
}

}  // namespace

bool uploadTexture(const Image& image, const TextureSampling& s, Texture* out, std::string* error) {
  const bool srgb = s.colorSpace == ColorSpace::Srgb;
  const std::vector<Image> chain = s.mipmaps ? buildMipChain(image, srgb) : std::vector<Image>{image};
  Name texture = genTexture();
  glBindTexture(GL_TEXTURE_2D, texture.get());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // Row 0 of the image (its top) is t = 0, as it is v = 0 in Vulkan: the same bytes give the same
  // picture under the same uv.
  for (size_t level = 0; level < chain.size(); ++level)
    glTexImage2D(GL_TEXTURE_2D, GLint(level), srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8, GLsizei(chain[level].width),
                 GLsizei(chain[level].height), 0, GL_RGBA, GL_UNSIGNED_BYTE, chain[level].rgba.data());
  // Complete with exactly the levels uploaded.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, GLint(chain.size() - 1));
  glBindTexture(GL_TEXTURE_2D, 0);
  if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
    *error = "the OpenGL driver could not take a " + std::to_string(image.width) + "x" +
             std::to_string(image.height) + " texture (GL error " + std::to_string(e) + ")";
    return false;
  }

  // The Vulkan sampler's state (vulkan/bindings.cpp createSampler): one filter for both, and with
  // mipmaps a linear blend between levels (trilinear).
  Name sampler = genSampler();
  const GLint filter = s.filter == TextureFilter::Nearest ? GL_NEAREST : GL_LINEAR;
  const GLint minFilter = !s.mipmaps                           ? filter
                          : s.filter == TextureFilter::Nearest ? GL_NEAREST_MIPMAP_LINEAR
                                                               : GL_LINEAR_MIPMAP_LINEAR;
  glSamplerParameteri(sampler.get(), GL_TEXTURE_MAG_FILTER, filter);
  glSamplerParameteri(sampler.get(), GL_TEXTURE_MIN_FILTER, minFilter);
  glSamplerParameteri(sampler.get(), GL_TEXTURE_WRAP_S, wrapMode(s.wrapU));
  glSamplerParameteri(sampler.get(), GL_TEXTURE_WRAP_T, wrapMode(s.wrapV));
  glSamplerParameterf(sampler.get(), GL_TEXTURE_MIN_LOD, 0.0f);
  glSamplerParameterf(sampler.get(), GL_TEXTURE_MAX_LOD, s.mipmaps ? float(chain.size()) : 0.0f);
  out->texture = std::move(texture);
  out->sampler = std::move(sampler);
  return true;
}

void bindTexture(const Texture& texture, uint32_t unit) {
  glActiveTexture(GL_TEXTURE0 + unit);
  glBindTexture(GL_TEXTURE_2D, texture.texture.get());
  glBindSampler(unit, texture.sampler.get());
}

}  // namespace fenyx::gl
