#include "gallery.h"

#include <filesystem>
#include <set>

#include "base/input_file.h"
#include "base/names.h"
#include "code_view.h"
#include "dot_layout.h"
#include "driver/compile.h"
#include "driver/instance.h"
#include "graph_sketch.h"
#include "graph_svg.h"
#include "live_view.h"
#include "node_preview.h"
#include "page.h"

namespace fenyx::gallery {

namespace {

constexpr uint64_t kMaxGraphBytes = uint64_t(64) << 20;  // the graph loader's limit

struct PageResult {
  std::string name;
  std::string html;
  size_t errors = 0;
  std::string thumbnail;  // the output node's
};

bool buildPage(const std::string& path, const GalleryOptions& options, DiagnosticList& allDiags,
               PageResult& out, std::string& error) {
  std::string text;
  readInputFile(path, kMaxGraphBytes, text);  // unreadable: no sketch; compileFile says why
  CompileOptions compile;
  compile.spirv = false;  // the page shows sources; `fenyx compile` checks the SPIR-V
  compile.paths = options.paths;
  CompileResult compiled;
  if (isMaterialInstanceFile(path)) {
    // The pages draw a graph's nodes, thumbnails and code; an instance has none of its own (its base's
    // with other values), and its loader's errors about "nodes" and "output" would all be beside the point.
    compiled.diags.error(path, "/kind",
                         "a material instance has no graph of its own to draw: give the gallery its base "
                         "(the instance's values are not shown)");
  } else {
    compiled = compileFile(path, compile);
  }
  allDiags.append(compiled.diags);
  MaterialPageParts parts;
  parts.file = path;
  parts.diagnostics = compiled.diags.all();
  out.errors = compiled.diags.errorCount();
  parts.name = compiled.output ? compiled.output->name
                               : identifierFromStem(std::filesystem::path(path).stem().string());
  out.name = parts.name;
  const GraphSketch sketch = sketchGraph(text);
  NodeMarks marks;
  for (const Diagnostic& d : compiled.diags.all())
    if (const std::string node = nodeOfPointer(d.pointer); !node.empty() && sketch.find(node) >= 0)
      marks.errors[node].push_back(d.message);
  parts.thumbnailsFrom = "Thumbnails: each node's value rendered by the CPU reference on a sphere.";
  if (compiled.output) {
    DiagnosticList ignored;  // the same diagnostics compileFile gave
    const std::optional<Material> material = loadMaterial(path, ignored, options.paths);
    if (material && material->module.postProcess) {
      parts.thumbnailsFrom =
          "A post-process graph: no thumbnails (it shades a rendered image, not a surface).";
      parts.live.note = "WebGL 2 has no compute stage, so a post-process cannot be drawn here";
    } else if (material) {
      marks.previews = previewNodes(*material, text, options.thumbnailSize, options.paths);
      parts.live = liveView(*material, *compiled.output, options.liveSize, options.paths);
    }
    parts.code = codeViews(*compiled.output);
  } else {
    parts.thumbnailsFrom = "The graph has errors: no thumbnails, no code.";
    parts.live.note = "the graph has errors";
    for (const SketchNode& n : sketch.nodes) marks.previews[n.id].note = "no preview: the graph has errors";
  }
  if (const auto output = marks.previews.find(sketch.output); output != marks.previews.end())
    out.thumbnail = output->second.png;
  const std::optional<std::string> svg = graphSvg(sketch, marks, error);
  if (!svg) return false;
  parts.graphSvg = *svg;
  out.html = materialPageHtml(parts);
  return true;
}

}  // namespace

Gallery buildGallery(const std::vector<std::string>& graphs, const GalleryOptions& options) {
  Gallery gallery;
  if (!haveDot()) {
    gallery.error =
        "Graphviz's dot is not on PATH (Debian package graphviz): the gallery lays out its graphs with it";
    return gallery;
  }
  std::vector<IndexEntry> entries;
  std::vector<GalleryFile> pages;
  std::set<std::string> names;
  for (const std::string& path : graphs) {
    PageResult page;
    if (!buildPage(path, options, gallery.diags, page, gallery.error)) {
      gallery.error = path + ": " + gallery.error;
      return gallery;
    }
    if (!names.insert(page.name).second) {
      gallery.error = path + ": the material name '" + page.name + "' is another graph's of this gallery";
      return gallery;
    }
    entries.push_back({page.name, page.name + ".html", path, page.errors, page.thumbnail});
    pages.push_back({page.name + ".html", std::move(page.html)});
  }
  gallery.files.push_back({"index.html", indexHtml(entries)});
  for (GalleryFile& p : pages) gallery.files.push_back(std::move(p));
  return gallery;
}

}  // namespace fenyx::gallery
