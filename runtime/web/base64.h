// Base64 (RFC 4648, with padding): how the web documents fenyx writes carry bytes (a WebGL scene's
// blocks, textures and attributes; the gallery's thumbnails).
#pragma once

#include <cstddef>
#include <string>

namespace fenyx {

std::string base64(const void* data, size_t size);

}  // namespace fenyx
