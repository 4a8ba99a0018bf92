// How a texture parameter is sampled (docs/formats.md, "Texture sampling"): the sampler state and
// the colour space of its texels. One value carried from the graph document through the IR and the
// binding layout to both renderers, so the Vulkan sampler, the CPU reference and an engine's own
// sampler (the generated C++) all read the same fields. The defaults are formats-v1's behaviour:
// linear filtering, repeat, mip level 0 only, texels read as linear values. Installed with the
// layout model (the runtime's headers), so it stays C++17.
#pragma once

#include <optional>
#include <string_view>

namespace fenyx {

enum class TextureFilter { Linear, Nearest };
enum class TextureWrap { Repeat, Clamp, Mirror };  // clamp = clamp to edge; mirror = mirrored repeat
enum class ColorSpace { Linear, Srgb };

struct TextureSampling {
  TextureFilter filter = TextureFilter::Linear;
  bool mipmaps = false;  // a full chain generated at upload, trilinear filtering
  TextureWrap wrapU = TextureWrap::Repeat, wrapV = TextureWrap::Repeat;
  ColorSpace colorSpace = ColorSpace::Linear;
};

std::string_view textureFilterName(TextureFilter f);  // "linear", "nearest"
std::string_view textureWrapName(TextureWrap w);      // "repeat", "clamp", "mirror"
std::string_view colorSpaceName(ColorSpace c);        // "linear", "srgb"
std::optional<TextureFilter> parseTextureFilter(std::string_view s);
std::optional<TextureWrap> parseTextureWrap(std::string_view s);
std::optional<ColorSpace> parseColorSpace(std::string_view s);

}  // namespace fenyx
