// Graphviz's dot lays the gallery's graphs out: the nodes and edges go to `dot -Tplain` as a child
// process (Debian package graphviz) and its positions come back in points, y down, ready for SVG.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace fenyx::gallery {

struct Point {
  double x = 0, y = 0;
};

struct LaidOutGraph {
  double width = 0, height = 0;  // points
  std::vector<Point> centres;    // per node, in the order given
  struct Edge {
    int from = -1, to = -1;
    std::vector<Point> spline;  // dot's cubic B-spline control points: p0, then three per segment
  };
  std::vector<Edge> edges;  // in the order given
};

struct DotEdge {
  int from = -1, to = -1;
};

// Whether `dot` is on PATH.
bool haveDot();

// Lays out boxes of `width` x heights[i] points, left to right along the edges. nullopt with
// `error` set when dot cannot be run or its output cannot be read.
std::optional<LaidOutGraph> layOutGraph(double width, const std::vector<double>& heights,
                                        const std::vector<DotEdge>& edges, std::string& error);

}  // namespace fenyx::gallery
