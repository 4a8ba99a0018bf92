// `fenyx gallery GRAPHS... -o DIR`: a static web site of materials that needs no server
// (docs/formats.md, "Gallery"). Per graph a self-contained NAME.html: the graph laid out by
// Graphviz's dot with a thumbnail of every node's value (the CPU reference), the material live in
// WebGL 2 from its essl300 output with its parameters as controls, the GLSL and HLSL it compiles to
// with each node's lines highlighted when the node is hovered, and the graph's errors on their
// nodes. index.html links to every page. Built in memory; the CLI writes the files.
#pragma once

#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "base/path_policy.h"

namespace fenyx::gallery {

struct GalleryOptions {
  PathPolicy paths;  // --allow-path
  uint32_t thumbnailSize = 64;
  uint32_t liveSize = 256;
};

struct GalleryFile {
  std::string name;  // relative to the gallery's folder
  std::string contents;
};

struct Gallery {
  std::string error;               // why there is no gallery (dot missing, two graphs of one name); else ""
  DiagnosticList diags;            // every graph's diagnostics, shown on its page too
  std::vector<GalleryFile> files;  // index.html, then NAME.html per graph in the order given
};

Gallery buildGallery(const std::vector<std::string>& graphs, const GalleryOptions& options);

}  // namespace fenyx::gallery
