// Static switches and variants (docs/formats.md, "Static switches and variants"): a graph's static
// parameters are its variant axes; a choice of one value for each is a variant, named by a stable
// key; specializing the graph to a variant resolves every static_switch to its chosen branch and
// drops what only the other branches read, before the graph is typed for the IR, so a dead
// branch's nodes (and its textures) appear nowhere in that variant's output.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "base/diagnostics.h"
#include "base/variant_names.h"
#include "frontend/graph_document.h"

namespace fenyx {

// One static parameter: its node id, its values ("false", "true" for a bool) and its default.
struct StaticAxis {
  std::string name;
  std::string pointer;
  std::vector<std::string> values;
  int defaultIndex = 0;
  bool isBool = false;
};

// A variant: a value for each static parameter, in the graph's (document) order. Its key and its
// files' stem are base/variant_names.h's variantKey and variantStem.
using StaticChoice = StaticValues;

// A pinned axis from `--variant NAME=VALUE` (or the API).
struct StaticPin {
  std::string name, value;
};

std::vector<StaticAxis> staticAxes(const GraphDoc& graph);

// The graph's defaults: the variant a compile without variants (render, check, the API) takes.
StaticChoice defaultChoice(const GraphDoc& graph);

// Every variant the pins leave, in order (`option`: what the pins' diagnostics call them): the axes in
// document order, the last varying fastest, each axis's values in their declared order (false before true). A
// pin naming no static parameter of the graph or a value it does not have is an error (at the parameter, or
// the graph's root); more than `limit` variants is one error at /nodes, found from the counts before any is
// listed. nullopt when an error was reported.
std::optional<std::vector<StaticChoice>> enumerateVariants(const GraphDoc& graph,
                                                           const std::vector<StaticPin>& pins, uint64_t limit,
                                                           DiagnosticList& diags,
                                                           const std::string& option = "--variant");

// The graph specialized to `choice` (a value for each static parameter): whatever reads a
// static_switch reads its chosen branch instead (through switches of switches), and `kept` (by node
// index) is 0 for the static_switch nodes, the static parameters and the nodes only dead branches
// read, which the IR builder then skips (GraphTyping::order without them). Every node keeps its
// index, id and pointer, so diagnostics and generated comments still name the graph's places. A
// graph without static parameters is returned as it is, every node kept.
GraphDoc specializeGraph(const GraphDoc& graph, const StaticChoice& choice, std::vector<char>& kept);

}  // namespace fenyx
