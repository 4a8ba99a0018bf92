// The thumbnails of a graph's nodes: for each node, the same graph with its output replaced by that
// node, made a colour (a scalar grey, a float2 (x, y, 0), a float3 rgb, a float4 or a surface as it
// is, an int, uint or bool through to_float, a texture sampled at the mesh's uv, a per-light value
// summed over the lights by a light_sum), rendered by the CPU reference on a sphere under one
// directional light (docs/formats.md, "Gallery").
#pragma once

#include <map>
#include <string>

#include "base/path_policy.h"
#include "driver/compile.h"

namespace fenyx::gallery {

struct NodePreview {
  std::string png;   // the thumbnail, a PNG; empty when the node has none
  std::string note;  // why it has none ("a matrix"), or "" when it has one
};

// The thumbnails' work in a graph: the nodes parsed and the IR instructions rendered for each, times
// its pixels, summed. The 64x64 thumbnails of every node of a 200-node chain fit (20 s of CPU on
// the development machine); a longer one's later nodes get a note instead of a thumbnail (a
// 1,000-node chain: the first 123, 52 s, where drawing all of them took 487 s).
inline constexpr uint64_t kMaxPreviewWork = uint64_t(1600) * 1000 * 1000;

// `graphText` is the file `material` was loaded from (a material graph, not a post-process).
std::map<std::string, NodePreview> previewNodes(const Material& material, const std::string& graphText,
                                                uint32_t size, const PathPolicy& paths);

// The scene the gallery shows a material in (the thumbnails and the live view): a sphere, one
// directional light from the upper left, an ambient term; `material` is the graph's file name,
// which the scene names from the graph's own folder.
std::string previewSceneJson(const std::string& material, uint32_t size);

}  // namespace fenyx::gallery
