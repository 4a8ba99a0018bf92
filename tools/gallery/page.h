// The HTML of the gallery's pages: the material page (all its parts, the page's script and
// fenyx_webgl.js inline) and the index.
#pragma once

#include <string>
#include <vector>

#include "code_view.h"
#include "live_view.h"

namespace fenyx::gallery {

struct MaterialPageParts {
  std::string name, file;
  std::string graphSvg;
  std::vector<Diagnostic> diagnostics;
  std::vector<CodeView> code;
  LiveView live;
  std::string thumbnailsFrom;  // how the thumbnails were made, for the caption
};

std::string materialPageHtml(const MaterialPageParts& page);

struct IndexEntry {
  std::string name, page, file;
  size_t errors = 0;
  std::string thumbnail;  // the output node's, a PNG; "" for none
};

std::string indexHtml(const std::vector<IndexEntry>& entries);

}  // namespace fenyx::gallery
