#include "frontend/static_variants.h"

#include <algorithm>
#include <cstdint>

#include "base/names.h"

namespace fenyx {

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

std::vector<StaticAxis> staticAxes(const GraphDoc& graph) {
  std::vector<StaticAxis> axes;
  for (const NodeDoc& n : graph.nodes)
    if (n.isStatic)
      axes.push_back({n.id, n.pointer, n.staticValues, n.staticDefault, n.parameterType == Type::Bool});
  return axes;
}

StaticChoice defaultChoice(const GraphDoc& graph) {
  StaticChoice choice;
  for (const StaticAxis& a : staticAxes(graph)) choice.emplace_back(a.name, a.values[size_t(a.defaultIndex)]);
  return choice;
}

std::optional<std::vector<StaticChoice>> enumerateVariants(const GraphDoc& graph,
                                                           const std::vector<StaticPin>& pins, uint64_t limit,
                                                           DiagnosticList& diags,
                                                           const std::string& optionName) {
  const std::vector<StaticAxis> axes = staticAxes(graph);
  // Each axis's values that remain: all of them, or the one pinned.
  std::vector<std::vector<std::string>> remaining;
  for (const StaticAxis& a : axes) remaining.push_back(a.values);
  bool ok = true;
  for (const StaticPin& pin : pins) {
    const std::string option = optionName + " " + pin.name + "=" + pin.value;
    auto axis =
        std::find_if(axes.begin(), axes.end(), [&](const StaticAxis& a) { return a.name == pin.name; });
    if (axis == axes.end()) {
      std::vector<std::string> names;
      for (const StaticAxis& a : axes) names.push_back(a.name);
      diags.error(graph.file, "",
                  option + ": the graph has no static parameter '" + escapeDiagnosticText(pin.name) +
                      "' (static parameters: " + (names.empty() ? "none" : joined(names)) + ")");
      ok = false;
      continue;
    }
    std::vector<std::string>& values = remaining[size_t(axis - axes.begin())];
    if (std::find(axis->values.begin(), axis->values.end(), pin.value) == axis->values.end()) {
      diags.error(graph.file, axis->pointer,
                  option + ": '" + escapeDiagnosticText(pin.value) +
                      "' is not a value of static parameter '" + axis->name +
                      "' (values: " + joined(axis->values) + ")");
      ok = false;
      continue;
    }
    if (values.size() == 1 && values[0] != pin.value) {
      diags.error(graph.file, axis->pointer, option + ": '" + axis->name + "' is pinned twice");
      ok = false;
      continue;
    }
    values = {pin.value};
  }
  if (!ok) return std::nullopt;
  uint64_t count = 1;
  bool saturated = false;  // more than 2^64: the message says so rather than a wrapped number
  for (const auto& values : remaining) {
    if (count > UINT64_MAX / values.size()) saturated = true;
    count = saturated ? UINT64_MAX : count * values.size();
  }
  if (count > limit) {
    std::string product;
    for (size_t i = 0; i < axes.size(); ++i)
      product +=
          (product.empty() ? "" : " x ") + std::to_string(remaining[i].size()) + " (" + axes[i].name + ")";
    diags.error(graph.file, "/nodes",
                "the static parameters make " + (saturated ? "more than 2^64" : std::to_string(count)) +
                    " variants (" + product + "), more than the limit of " + std::to_string(limit) +
                    " a material may have: pin some with --variant NAME=VALUE, or make a parameter dynamic");
    return std::nullopt;
  }
  const size_t longest = [&] {
    StaticChoice widest;
    for (size_t i = 0; i < axes.size(); ++i)
      widest.emplace_back(axes[i].name, *std::max_element(remaining[i].begin(), remaining[i].end(),
                                                          [](const std::string& a, const std::string& b) {
                                                            return a.size() < b.size();
                                                          }));
    return variantStem(graph.name, widest).size();
  }();
  if (longest > kMaxMaterialNameLength) {
    diags.error(graph.file, "/nodes",
                "the variants' file names would be too long: the material name and the static parameters' "
                "names and values make a stem of " +
                    std::to_string(longest) + " bytes, more than " + std::to_string(kMaxMaterialNameLength));
    return std::nullopt;
  }
  std::vector<StaticChoice> variants;
  std::vector<size_t> digit(axes.size(), 0);
  for (uint64_t v = 0; v < count; ++v) {
    StaticChoice choice;
    for (size_t i = 0; i < axes.size(); ++i) choice.emplace_back(axes[i].name, remaining[i][digit[i]]);
    variants.push_back(std::move(choice));
    for (size_t i = axes.size(); i-- > 0;) {  // the last axis varies fastest
      if (++digit[i] < remaining[i].size()) break;
      digit[i] = 0;
    }
  }
  return variants;
}

GraphDoc specializeGraph(const GraphDoc& graph, const StaticChoice& choice, std::vector<char>& kept) {
  const size_t n = graph.nodes.size();
  kept.assign(n, 1);
  bool any = false;
  for (const NodeDoc& node : graph.nodes) any |= node.isStatic;
  if (!any) return graph;
  auto valueOf = [&](const std::string& axis) {
    for (const auto& [name, value] : choice)
      if (name == axis) return value;
    return std::string();
  };
  // Each static_switch's chosen branch (type_check made sure there is one for every value).
  std::vector<const InputValue*> chosen(n, nullptr);
  for (size_t i = 0; i < n; ++i) {
    const NodeDoc& node = graph.nodes[i];
    if (node.op != "static_switch") continue;
    const InputValue* sw = node.input("switch");
    chosen[i] = node.input(valueOf(graph.nodes[size_t(sw->node)].id));
  }
  const auto isSwitch = [&](const InputValue& v) {
    return v.kind == InputValue::Kind::Node && v.node >= 0 && chosen[size_t(v.node)];
  };
  // A value read through switches: the chosen branch's value, still at the reader's pointer.
  const auto through = [&](InputValue v) {
    const std::string pointer = v.pointer;
    while (isSwitch(v)) v = *chosen[size_t(v.node)];
    v.pointer = pointer;
    return v;
  };
  // Live: what the output, the displacement and every node nothing reads (a parameter that is only
  // declared keeps its place in the layout, as without static parameters) reach, following only
  // the chosen branch of a switch.
  std::vector<int> readers(n, 0);
  for (const NodeDoc& node : graph.nodes)
    for (const auto& [port, v] : node.inputs)
      if (v.kind == InputValue::Kind::Node && v.node >= 0) ++readers[size_t(v.node)];
  std::vector<char> live(n, 0);
  std::vector<int> stack;
  const auto reach = [&](int i) {
    if (i >= 0 && !live[size_t(i)]) {
      live[size_t(i)] = 1;
      stack.push_back(i);
    }
  };
  if (graph.output.kind == InputValue::Kind::Node) reach(graph.output.node);
  if (graph.displacement && graph.displacement->kind == InputValue::Kind::Node)
    reach(graph.displacement->node);
  for (size_t i = 0; i < n; ++i)
    if (readers[i] == 0 && !graph.nodes[i].isStatic) reach(int(i));
  while (!stack.empty()) {
    const size_t i = size_t(stack.back());
    stack.pop_back();
    if (chosen[i]) {
      if (chosen[i]->kind == InputValue::Kind::Node) reach(chosen[i]->node);
      continue;
    }
    for (const auto& [port, v] : graph.nodes[i].inputs)
      if (v.kind == InputValue::Kind::Node) reach(v.node);
  }
  // Every node keeps its index (origins and comments name the graph's nodes by it); what reads a
  // switch reads its chosen branch instead, and `kept` says which nodes are still built.
  GraphDoc out = graph;
  for (NodeDoc& node : out.nodes)
    for (auto& [port, v] : node.inputs)
      if (!(node.op == "static_switch" && port == "switch")) v = through(v);
  out.output = through(graph.output);
  if (graph.displacement) out.displacement = through(*graph.displacement);
  kept.assign(n, 0);
  for (size_t i = 0; i < n; ++i) kept[i] = live[i] && !chosen[i] && !graph.nodes[i].isStatic;
  return out;
}

}  // namespace fenyx
