// A graph as the gallery draws it: the nodes and the references between them, read from whatever
// JSON the file holds. A graph with errors still gets its picture (the errors are shown on their
// nodes), so this reader accepts what the compiler's loader refuses: unknown ops, dangling or
// malformed references, a missing output. It never reports anything; the compiler does.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace fenyx::gallery {

struct SketchNode {
  std::string id;  // the key in "nodes", as written
  std::string op;  // "" when not a string
  // Port -> the node id it references ("id" or "id.out"), in document order; constants left out.
  std::vector<std::pair<std::string, std::string>> inputs;
};

struct GraphSketch {
  bool readable = false;  // the file is a JSON document (else no nodes)
  std::vector<SketchNode> nodes;
  std::string output;        // the node "output" references, or ""
  std::string displacement;  // the node "displacement" references, or ""

  // The node's index, or -1.
  int find(const std::string& id) const;
};

GraphSketch sketchGraph(const std::string& text);

// The node id of a JSON pointer into a graph ("/nodes/a~1b/inputs/x" -> "a/b"), or "" when the
// pointer is not inside a node.
std::string nodeOfPointer(const std::string& pointer);

}  // namespace fenyx::gallery
