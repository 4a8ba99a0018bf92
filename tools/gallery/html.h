// Text made safe for the gallery's HTML and SVG, and base64 for the images it embeds.
#pragma once

#include <string>
#include <string_view>

namespace fenyx::gallery {

// &, <, >, " and ' as entities: for text and attribute values alike.
std::string escapeHtml(std::string_view text);

// JSON text made safe inside <script>: "</" becomes "<\/" (the same string to a JSON reader).
std::string scriptSafeJson(std::string_view json);

}  // namespace fenyx::gallery
