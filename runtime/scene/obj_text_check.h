// What tinyobjloader reads too readily, checked on the OBJ text before it parses it: tinyobjloader
// reads a number it cannot parse ("nan", "inf", "abc") as 0 and converts face indices with int
// overflow (4294967297 becomes 1), so such a file would render as something it does not say.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace fenyx {

// The most corners of one face: tinyobjloader counts a face's corners in a byte.
inline constexpr size_t kMaxObjFaceCorners = 255;

// Checks every number of the `v`, `vn` and `vt` lines (a decimal number, finite, within float
// range) and every index of the `f`, `l` and `p` lines (an integer of at most 2^31 - 1 in
// magnitude), and that no face has more than kMaxObjFaceCorners corners. Returns "" or the first error as
// "FILE:LINE: message" (FILE is `path`).
std::string checkObjText(std::string_view text, const std::string& path);

}  // namespace fenyx
