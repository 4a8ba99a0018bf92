#include "page.h"

#include <nlohmann/json.hpp>
#include <sstream>

#include "assets.h"
#include "graph_sketch.h"
#include "html.h"
#include "web/base64.h"

namespace fenyx::gallery {

namespace {

using nlohmann::ordered_json;

std::string head(const std::string& title) {
  return "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
         escapeHtml(title) + "</title>\n<style>\n" + kGalleryCss + "</style>\n</head>\n";
}

std::string controlsJson(const std::vector<ParameterControl>& controls) {
  ordered_json list = ordered_json::array();
  for (const ParameterControl& c : controls)
    list.push_back({{"name", c.name},
                    {"type", c.type},
                    {"scalar", c.scalar},
                    {"offset", c.offset},
                    {"value", c.value},
                    {"widget", c.widget},
                    {"min", c.min},
                    {"max", c.max},
                    {"step", c.step}});
  return list.dump();
}

std::string diagnosticsHtml(const std::vector<Diagnostic>& diags) {
  if (diags.empty()) return "";
  std::ostringstream out;
  out << "<section class=\"diagnostics\"><h2>Diagnostics</h2><ul>\n";
  for (const Diagnostic& d : diags) {
    const std::string node = nodeOfPointer(d.pointer);
    out << "<li class=\"" << (d.severity == Severity::Error ? "error" : "warning") << "\""
        << (node.empty() ? "" : " data-node=\"" + escapeHtml(node) + "\"") << "><code>"
        << escapeHtml(d.pointer.empty() ? "/" : d.pointer) << "</code> " << escapeHtml(d.message)
        << "</li>\n";
  }
  out << "</ul></section>\n";
  return out.str();
}

std::string codeHtml(const std::vector<CodeView>& views) {
  std::ostringstream out;
  out << "<section class=\"code\">\n";
  for (const CodeView& v : views) {
    out << "<div class=\"source\"><h3>" << escapeHtml(v.title) << "</h3><pre>";
    for (const CodeLine& l : v.lines) {
      out << "<span class=\"line\"" << (l.node.empty() ? "" : " data-node=\"" + escapeHtml(l.node) + "\"")
          << ">" << escapeHtml(l.text) << "</span>";
    }
    out << "</pre></div>\n";
  }
  out << "</section>\n";
  return out.str();
}

}  // namespace

std::string materialPageHtml(const MaterialPageParts& page) {
  std::ostringstream out;
  out << head(page.name + " \xe2\x80\x94 fenyx gallery")
      << "<body class=\"material\">\n<header><a href=\"index.html\">fenyx gallery</a> / <h1>"
      << escapeHtml(page.name) << "</h1> <span class=\"file\">" << escapeHtml(page.file)
      << "</span></header>\n"
      << diagnosticsHtml(page.diagnostics)
      << "<main>\n<section class=\"graph-view\"><h2>Graph</h2><p class=\"caption\">"
      << escapeHtml(page.thumbnailsFrom) << " Hover a node to highlight its lines in the code.</p>\n"
      << page.graphSvg << "</section>\n<section class=\"live\"><h2>Live (WebGL 2, essl300)</h2>\n";
  if (!page.live.sceneJson.empty())
    out << "<canvas id=\"live\"></canvas>\n<div id=\"controls\"></div>\n";
  else
    out << "<p class=\"live-note\">" << escapeHtml(page.live.note.empty() ? "no live view" : page.live.note)
        << "</p>\n";
  out << "</section>\n" << codeHtml(page.code) << "</main>\n";
  out << "<script type=\"application/json\" id=\"fenyx-scene\">"
      << scriptSafeJson(page.live.sceneJson.empty() ? "null" : page.live.sceneJson) << "</script>\n"
      << "<script type=\"application/json\" id=\"fenyx-controls\">"
      << scriptSafeJson(controlsJson(page.live.controls)) << "</script>\n<script>\n"
      << kFenyxWebGlJs << "</script>\n<script>\n"
      << kGalleryJs << "</script>\n</body>\n</html>\n";
  return out.str();
}

std::string indexHtml(const std::vector<IndexEntry>& entries) {
  std::ostringstream out;
  out << head("fenyx gallery")
      << "<body class=\"index\">\n<header><h1>fenyx gallery</h1></header>\n<ul class=\"materials\">\n";
  for (const IndexEntry& e : entries)
    out << "<li><a href=\"" << escapeHtml(e.page) << "\">"
        << (e.thumbnail.empty() ? std::string()
                                : "<img class=\"thumbnail\" width=\"64\" height=\"64\" alt=\"\" "
                                  "src=\"data:image/png;base64," +
                                      base64(e.thumbnail.data(), e.thumbnail.size()) + "\">")
        << escapeHtml(e.name) << "</a> <span class=\"file\">" << escapeHtml(e.file) << "</span>"
        << (e.errors ? " <span class=\"errors\">" + std::to_string(e.errors) +
                           (e.errors == 1 ? " error" : " errors") + "</span>"
                     : "")
        << "</li>\n";
  out << "</ul>\n</body>\n</html>\n";
  return out.str();
}

}  // namespace fenyx::gallery
