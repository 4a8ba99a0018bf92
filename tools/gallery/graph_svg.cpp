#include "graph_svg.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "dot_layout.h"
#include "html.h"
#include "web/base64.h"

namespace fenyx::gallery {

namespace {

constexpr double kWidth = 132, kThumbnail = 64, kHeader = 34, kErrorLine = 13;
constexpr size_t kErrorLinesShown = 4;

std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f", v);
  return buffer;
}

std::string shortened(const std::string& s, size_t n) {
  return s.size() <= n ? s : s.substr(0, n - 3) + "...";
}

double heightOf(const NodeMarks& marks, const std::string& id) {
  const auto e = marks.errors.find(id);
  const size_t lines = e == marks.errors.end() ? 0 : std::min(e->second.size(), kErrorLinesShown);
  return kHeader + kThumbnail + 8 + kErrorLine * double(lines);
}

}  // namespace

std::optional<std::string> graphSvg(const GraphSketch& sketch, const NodeMarks& marks, std::string& error) {
  std::vector<double> heights;
  for (const SketchNode& n : sketch.nodes) heights.push_back(heightOf(marks, n.id));
  struct Wire {
    int from, to;
    std::string port;
  };
  std::vector<Wire> wires;
  std::vector<DotEdge> edges;
  for (size_t i = 0; i < sketch.nodes.size(); ++i)
    for (const auto& [port, from] : sketch.nodes[i].inputs)
      if (const int f = sketch.find(from); f >= 0) {
        wires.push_back({f, int(i), port});
        edges.push_back({f, int(i)});
      }
  const std::optional<LaidOutGraph> g = layOutGraph(kWidth, heights, edges, error);
  if (!g) return std::nullopt;
  std::ostringstream svg;
  const double pad = 8;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"graph\" width=\"" << num(g->width + 2 * pad)
      << "\" height=\"" << num(g->height + 2 * pad) << "\" viewBox=\"" << num(-pad) << " " << num(-pad) << " "
      << num(g->width + 2 * pad) << " " << num(g->height + 2 * pad) << "\">\n"
      << "<defs><marker id=\"arrow\" viewBox=\"0 0 10 10\" refX=\"10\" refY=\"5\" markerWidth=\"7\" "
         "markerHeight=\"7\" orient=\"auto\"><path d=\"M0,0 L10,5 L0,10 z\"/></marker></defs>\n";
  // dot gives the edges back in the order they were given.
  for (size_t k = 0; k < g->edges.size() && k < wires.size(); ++k) {
    const std::vector<Point>& p = g->edges[k].spline;
    if (p.size() < 4) continue;
    const std::string& to = sketch.nodes[size_t(wires[k].to)].id;
    const std::string& from = sketch.nodes[size_t(wires[k].from)].id;
    svg << "<g class=\"edge\" data-from=\"" << escapeHtml(from) << "\" data-to=\"" << escapeHtml(to)
        << "\"><path d=\"M" << num(p[0].x) << "," << num(p[0].y);
    for (size_t i = 1; i + 2 < p.size(); i += 3)
      svg << " C" << num(p[i].x) << "," << num(p[i].y) << " " << num(p[i + 1].x) << "," << num(p[i + 1].y)
          << " " << num(p[i + 2].x) << "," << num(p[i + 2].y);
    // The spline ends where the node's box begins: the port's name just before it.
    const Point& end = p.back();
    svg << "\" marker-end=\"url(#arrow)\"/><text class=\"port\" x=\"" << num(end.x - 4) << "\" y=\""
        << num(end.y - 3) << "\" text-anchor=\"end\">" << escapeHtml(wires[k].port) << "</text></g>\n";
  }
  for (size_t i = 0; i < sketch.nodes.size(); ++i) {
    const SketchNode& n = sketch.nodes[i];
    const double x = g->centres[i].x - kWidth / 2, y = g->centres[i].y - heights[i] / 2;
    const auto errors = marks.errors.find(n.id);
    const bool hasErrors = errors != marks.errors.end();
    std::string classes = "node";
    if (n.id == sketch.output) classes += " output";
    if (n.id == sketch.displacement) classes += " displacement";
    if (hasErrors) classes += " has-error";
    svg << "<g class=\"" << classes << "\" data-node=\"" << escapeHtml(n.id) << "\" data-op=\""
        << escapeHtml(n.op) << "\">\n  <rect x=\"" << num(x) << "\" y=\"" << num(y) << "\" width=\""
        << num(kWidth) << "\" height=\"" << num(heights[i]) << "\" rx=\"5\"/>\n"
        << "  <text class=\"id\" x=\"" << num(x + 6) << "\" y=\"" << num(y + 14) << "\">"
        << escapeHtml(shortened(n.id, 20)) << "</text>\n"
        << "  <text class=\"op\" x=\"" << num(x + 6) << "\" y=\"" << num(y + 27) << "\">"
        << escapeHtml(shortened(n.op.empty() ? "(no op)" : n.op, 22))
        << (n.id == sketch.output ? " \xe2\x86\x92 output" : "") << "</text>\n";
    const double ty = y + kHeader;
    const auto preview = marks.previews.find(n.id);
    if (preview != marks.previews.end() && !preview->second.png.empty()) {
      svg << "  <image class=\"thumbnail\" x=\"" << num(x + (kWidth - kThumbnail) / 2) << "\" y=\"" << num(ty)
          << "\" width=\"" << num(kThumbnail) << "\" height=\"" << num(kThumbnail)
          << "\" href=\"data:image/png;base64,"
          << base64(preview->second.png.data(), preview->second.png.size()) << "\"/>\n";
    } else {
      const std::string note = preview != marks.previews.end() ? preview->second.note : "no preview";
      svg << "  <text class=\"no-preview\" x=\"" << num(x + kWidth / 2) << "\" y=\""
          << num(ty + kThumbnail / 2) << "\" text-anchor=\"middle\"><title>" << escapeHtml(note) << "</title>"
          << escapeHtml(shortened(note, 24)) << "</text>\n";
    }
    if (hasErrors)
      for (size_t e = 0; e < errors->second.size(); ++e) {
        const std::string& message = errors->second[e];
        // Every error is in the picture (the page lists them in full); those past the fourth are
        // drawn hidden, so the box stays its size.
        svg << "  <text class=\"node-error\"" << (e < kErrorLinesShown ? "" : " visibility=\"hidden\"")
            << " x=\"" << num(x + 6) << "\" y=\""
            << num(ty + kThumbnail + 16 + kErrorLine * double(std::min(e, kErrorLinesShown - 1)))
            << "\" data-message=\"" << escapeHtml(message) << "\"><title>" << escapeHtml(message)
            << "</title>" << escapeHtml(shortened(message, 26)) << "</text>\n";
      }
    svg << "</g>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace fenyx::gallery
