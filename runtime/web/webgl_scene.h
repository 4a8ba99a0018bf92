// A scene as WebGL 2 draws it: everything a browser needs to render the scene with fenyx's
// essl300 output and nothing else, as one JSON document that runtime/web/fenyx_webgl.js reads
// (docs/formats.md, "WebGL 2 scenes"). Per object, in draw order: the GLSL ES sources, each uniform
// block's bytes (the layout's std140 offsets, clip space made OpenGL's), each texture's levels
// (the mip chain both other GPU paths upload) with its sampler state and texture unit, the mesh's
// attributes by location, the render state. `fenyx render --via webgl` does not exist (fenyx runs
// no browser); `fenyx export-web SCENE -o OUT.json` writes this document, and the tests hand it to
// Chromium.
#pragma once

#include <string>

#include "base/diagnostics.h"
#include "base/path_policy.h"
#include "base/status.h"

namespace fenyx {

struct WebGlScene {
  Status status = Status::Ok;
  DiagnosticList diags;
  std::string json;  // set when status is Ok
};

// The most texels a texture may have on each side here: what every WebGL 2 implementation takes
// (MAX_TEXTURE_SIZE is at least 2048).
inline constexpr uint32_t kWebGlMaxTextureSize = 2048;

WebGlScene webglScene(const std::string& scenePath, const PathPolicy& paths = {});
// The scene document `text`, as if read from scenePath (which anchors its relative paths and names
// it in diagnostics): for a scene made in memory, such as the gallery's.
WebGlScene webglSceneFromText(const std::string& text, const std::string& scenePath,
                              const PathPolicy& paths = {});

}  // namespace fenyx
