// A texture as the Vulkan path uploads it (vulkan/bindings.cpp): the same texels, the whole mip
// chain of image/mip_chain.h when the sampler has mipmaps, SRGB8_ALPHA8 when its colour space is
// srgb (decoded to linear before filtering), and the layout's sampler state on a sampler object.
#pragma once

#include <string>

#include "base/texture_sampling.h"
#include "gl/handles.h"
#include "image/image.h"

namespace fenyx::gl {

struct Texture {
  Name texture, sampler;
};

bool uploadTexture(const Image& image, const TextureSampling& sampling, Texture* out, std::string* error);

// Binds it and its sampler to texture unit `unit`.
void bindTexture(const Texture& texture, uint32_t unit);

}  // namespace fenyx::gl
