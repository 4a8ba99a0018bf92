#include "base/texture_sampling.h"

namespace fenyx {

std::string_view textureFilterName(TextureFilter f) {
  return f == TextureFilter::Nearest ? "nearest" : "linear";
}

std::string_view textureWrapName(TextureWrap w) {
  switch (w) {
    case TextureWrap::Clamp:
      return "clamp";
    case TextureWrap::Mirror:
      return "mirror";
    default:
      return "repeat";
  }
}

std::string_view colorSpaceName(ColorSpace c) {
  return c == ColorSpace::Srgb ? "srgb" : "linear";
}

std::optional<TextureFilter> parseTextureFilter(std::string_view s) {
  if (s == "linear") return TextureFilter::Linear;
  if (s == "nearest") return TextureFilter::Nearest;
  return std::nullopt;
}

std::optional<TextureWrap> parseTextureWrap(std::string_view s) {
  if (s == "repeat") return TextureWrap::Repeat;
  if (s == "clamp") return TextureWrap::Clamp;
  if (s == "mirror") return TextureWrap::Mirror;
  return std::nullopt;
}

std::optional<ColorSpace> parseColorSpace(std::string_view s) {
  if (s == "linear") return ColorSpace::Linear;
  if (s == "srgb") return ColorSpace::Srgb;
  return std::nullopt;
}

}  // namespace fenyx
