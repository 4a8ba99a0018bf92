// The graph as an SVG picture, laid out by dot: one box per node (its id, its op, its thumbnail or
// why it has none, its errors), an arrow per reference labelled with the port it feeds. Every node
// is a <g class="node" data-node="ID"> that the page's script finds; an error is a
// <text class="node-error"> inside its node.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "graph_sketch.h"
#include "node_preview.h"

namespace fenyx::gallery {

struct NodeMarks {
  std::map<std::string, NodePreview> previews;             // by node id (absent: no thumbnail, no note)
  std::map<std::string, std::vector<std::string>> errors;  // by node id, the messages in document order
};

// nullopt with `error` when dot fails.
std::optional<std::string> graphSvg(const GraphSketch& sketch, const NodeMarks& marks, std::string& error);

}  // namespace fenyx::gallery
