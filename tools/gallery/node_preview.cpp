#include "node_preview.h"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "image/png.h"
#include "inputs/material_inputs.h"
#include "reference/cpu_renderer.h"
#include "scene/scene.h"

namespace fenyx::gallery {

namespace {

using nlohmann::ordered_json;

// A prefix no node id of the graph starts with, for the nodes a preview adds.
std::string freshPrefix(const GraphDoc& graph) {
  std::string prefix = "fenyxPreview";
  for (bool clash = true; clash;) {
    clash = false;
    for (const NodeDoc& n : graph.nodes)
      if (n.id.starts_with(prefix)) clash = true;
    if (clash) prefix += "_";
  }
  return prefix;
}

// Adds to `nodes` what makes node `id` (of `type`) a float4 or surface output; returns the id of
// the result, or "" with `why` set.
std::string colourOf(ordered_json& nodes, const std::string& prefix, const std::string& id, Type type,
                     bool perLight, std::string& why) {
  std::string v = id;
  auto add = [&](const std::string& suffix, ordered_json node) {
    const std::string name = prefix + suffix;
    nodes[name] = std::move(node);
    v = name;
  };
  if (isMatrix(type)) {
    why = "a matrix: no preview";
    return "";
  }
  if (perLight) add("Lights", {{"op", "light_sum"}, {"inputs", {{"value", v}}}});
  if (type == Type::Surface || type == Type::Float4) return v;
  if (type == Type::Texture2D) {
    nodes[prefix + "Uv"] = {{"op", "texcoord"}};
    add("Sample", {{"op", "sample"}, {"inputs", {{"texture", v}, {"uv", prefix + "Uv"}}}});
    return v;
  }
  if (scalarOf(type) != Scalar::Float) add("Float", {{"op", "to_float"}, {"inputs", {{"a", v}}}});
  switch (widthOf(type)) {
    case 1:
      add("Grey", {{"op", "swizzle"}, {"components", "xxx"}, {"inputs", {{"a", v}}}});
      add("Colour", {{"op", "combine"}, {"inputs", {{"x", v}, {"w", 1}}}});
      return v;
    case 2:
      add("Colour", {{"op", "combine"}, {"inputs", {{"x", v}, {"z", 0}, {"w", 1}}}});
      return v;
    case 3:
      add("Colour", {{"op", "combine"}, {"inputs", {{"x", v}, {"w", 1}}}});
      return v;
    case 4:
      return v;
    default:
      why = "no preview for a value of type " + std::string(typeName(type));
      return "";
  }
}

std::string encode(Image image) {
  for (size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;  // rgb shown, alpha not
  std::string png, error;
  return encodePng(image, png, error) ? png : std::string();
}

}  // namespace

std::string previewSceneJson(const std::string& material, uint32_t size) {
  const ordered_json scene = {
      {"fenyx", 1},
      {"material", material},
      {"mesh", "sphere"},
      {"camera", {{"eye", {0, 0, 3.6}}, {"perspective", {{"fov_y_deg", 36}}}}},
      {"ambient", {0.2, 0.2, 0.2, 1}},
      {"lights", ordered_json::array({ordered_json::object({{"type", "directional"},
                                                            {"direction", {-1, -1, -1}},
                                                            {"diffuse", {1, 1, 1, 1}},
                                                            {"specular", {1, 1, 1, 1}}})})},
      {"width", size},
      {"height", size},
      {"background", {0.12, 0.12, 0.14, 1}}};
  return scene.dump(2);
}

std::map<std::string, NodePreview> previewNodes(const Material& material, const std::string& graphText,
                                                uint32_t size, const PathPolicy& paths) {
  // Each thumbnail parses and types the whole graph again and renders its node's subgraph on every
  // pixel, so the thumbnails of a long chain cost the square of its length. Their work (the graph's
  // nodes and the subgraph's IR instructions, times the pixels) is held to kMaxPreviewWork: the nodes
  // past it, in document order, get a note instead.
  const uint64_t pixels = uint64_t(size) * size;
  uint64_t work = 0;
  const std::string overBudget =
      "no preview: the graph's thumbnails are over the gallery's budget of work (" +
      std::to_string(kMaxPreviewWork) + " node-pixels); the nodes before this one have theirs";
  std::map<std::string, NodePreview> previews;
  const GraphDoc& graph = material.graph;
  const std::filesystem::path file(graph.file);
  // The scene lies beside the graph (in name only: it is never written), so that it names the graph
  // from its own folder, as the path policy wants.
  DiagnosticList sceneDiags;
  SceneLimits sceneLimits;
  sceneLimits.paths = paths;
  const std::optional<Scene> scene =
      parseScene(previewSceneJson(file.filename().string(), size),
                 (file.parent_path() / "fenyx-gallery-preview.scene.json").string(), sceneDiags, sceneLimits);
  const ordered_json doc = ordered_json::parse(graphText, nullptr, false);
  const std::string prefix = freshPrefix(graph);
  for (size_t i = 0; i < graph.nodes.size(); ++i) {
    const NodeDoc& node = graph.nodes[i];
    NodePreview& preview = previews[node.id];
    const NodeTyping& typing = material.typing.nodes[i];
    if (!scene || doc.is_discarded() || !typing.ok) {
      preview.note = "no preview: " + (scene ? std::string("the graph cannot be read") : sceneDiags.format());
      continue;
    }
    if (work + uint64_t(graph.nodes.size()) * pixels > kMaxPreviewWork) {
      preview.note = overBudget;
      continue;
    }
    work += uint64_t(graph.nodes.size()) * pixels;
    ordered_json g = doc;
    for (const char* field : {"displacement", "tessellation", "sprites", "render_state"}) g.erase(field);
    const std::string output =
        colourOf(g["nodes"], prefix, node.id, typing.result, typing.perLight, preview.note);
    if (output.empty()) continue;
    g["output"] = output;
    DiagnosticList diags;
    GraphLimits limits;
    limits.paths = paths;
    std::optional<GraphDoc> previewGraph =
        parseGraph(g.dump(), graph.file, diags, NodeLibrary::builtin(), limits);
    std::optional<GraphTyping> previewTyping;
    if (previewGraph) previewTyping = typeCheck(*previewGraph, diags);
    if (!previewTyping) {
      preview.note = "no preview: " + (diags.all().empty() ? std::string("?") : diags.all().front().message);
      continue;
    }
    const Material m = makeMaterial(std::move(*previewGraph), std::move(*previewTyping));
    if (work + uint64_t(m.module.insts.size()) * pixels > kMaxPreviewWork) {
      preview.note = overBudget;
      work = kMaxPreviewWork;  // and none after it
      continue;
    }
    work += uint64_t(m.module.insts.size()) * pixels;
    const std::optional<MaterialInputs> inputs =
        resolveMaterialInputs(m, *scene, scene->objects.front(), 16384, diags);
    if (!inputs) {
      preview.note = "no preview: " + (diags.all().empty() ? std::string("?") : diags.all().front().message);
      continue;
    }
    preview.png = encode(reference::renderCpu(*scene, m, *inputs));
    if (preview.png.empty()) preview.note = "no preview: the thumbnail could not be encoded";
  }
  return previews;
}

}  // namespace fenyx::gallery
