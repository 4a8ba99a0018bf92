#include "op_cells.h"

namespace fenyx::rtest {

namespace {

constexpr uint32_t kCellPixels = 8;

Json numbers(const std::vector<double>& v) {
  if (v.size() == 1) return v[0];
  Json a = Json::array();
  for (double x : v) a.push_back(x);
  return a;
}

Json numbers(const V4& v) {
  return numbers(std::vector<double>(v.begin(), v.end()));
}

// A parameter node holding a cell's input (a bool type's values written as true and false).
Json parameter(const CellInput& in) {
  Json value = numbers(in.value);
  if (in.type.rfind("bool", 0) == 0) {
    value = Json::array();
    for (double x : in.value) value.push_back(x != 0.0);
    if (in.value.size() == 1) value = in.value[0] != 0.0;
  }
  return {{"op", "parameter"}, {"type", in.type}, {"default", value}};
}

// Cell i shows its value where the world x lies in [-1 + 2i/N, -1 + 2(i+1)/N): a chain of lerps
// whose weights are steps of x, each exactly 0 or 1 (no internal op such as select is needed).
Json cellsGraph(const std::vector<OpCell>& cells, const std::vector<std::string>& imports) {
  Json nodes = Json::object();
  nodes["p"] = {{"op", "world_position"}};
  nodes["x"] = {{"op", "swizzle"}, {"components", "x"}, {"inputs", {{"a", "p"}}}};
  const size_t n = cells.size();
  for (size_t i = 0; i < n; ++i) {
    const OpCell& c = cells[i];
    const std::string id = "c" + std::to_string(i);
    Json inputs = Json::object();
    for (const CellInput& in : c.inputs) {
      if (in.type.empty()) {  // a literal written in the graph
        inputs[in.port] = numbers(in.value);
        continue;
      }
      nodes[id + in.port] = parameter(in);
      inputs[in.port] = id + in.port;
    }
    nodes[id] = Json::parse(c.fields);
    nodes[id]["op"] = c.op;
    nodes[id]["inputs"] = inputs;
    std::string value = c.output.empty() ? id : id + "." + c.output;
    if (c.column >= 0) {
      nodes[id + "c"] = {{"op", "matrix_column"}, {"column", c.column}, {"inputs", {{"a", id}}}};
      value = id + "c";
    }
    if (c.equals) {
      nodes[id + "expected"] = parameter(*c.equals);
      nodes[id + "eq"] = {{"op", "equal"}, {"inputs", {{"a", id}, {"b", id + "expected"}}}};
      nodes[id + "all"] = {{"op", "all"}, {"inputs", {{"a", id + "eq"}}}};
      value = id + "all";
    }
    if (c.toFloat || c.equals) {
      nodes[id + "f"] = {{"op", "to_float"}, {"inputs", {{"a", value}}}};
      value = id + "f";
    }
    if (c.width == 2 || c.width == 3) {  // widened with zeros to a float4
      nodes[id + "w"] = {{"op", "combine"},
                         {"inputs", {{"x", value}, {"y", c.width == 2 ? Json({0, 0}) : Json(0)}}}};
      value = id + "w";
    }
    nodes[id + "o"] = {{"op", "add"}, {"inputs", {{"a", value}, {"b", numbers(c.offset)}}}};
    nodes[id + "s"] = {{"op", "multiply"}, {"inputs", {{"a", id + "o"}, {"b", numbers(c.scale)}}}};
  }
  std::string shown = "c0s";
  for (size_t i = 1; i < n; ++i) {
    const std::string k = std::to_string(i);
    nodes["t" + k] = {{"op", "step"}, {"inputs", {{"edge", -1.0 + 2.0 * double(i) / double(n)}, {"x", "x"}}}};
    nodes["m" + k] = {{"op", "lerp"}, {"inputs", {{"a", shown}, {"b", "c" + k + "s"}, {"t", "t" + k}}}};
    shown = "m" + k;
  }
  Json graph = {{"fenyx", 1}, {"name", "op_cells"}, {"nodes", nodes}, {"output", shown}};
  if (!imports.empty()) graph["imports"] = imports;
  return graph;
}

V4 shownValue(const OpCell& c) {
  V4 v;
  for (int k = 0; k < 4; ++k) v[k] = (c.expected[k] + c.offset[k]) * c.scale[k];
  return v;
}

}  // namespace

void OpCellTest::checkCells(const std::vector<OpCell>& cells) {
  ASSERT_FALSE(cells.empty());
  TempDir dir;
  std::vector<std::string> imports;
  for (const auto& [name, text] : imports_) {
    dir.write(name, text);
    imports.push_back(name);
  }
  dir.write("material.json", cellsGraph(cells, imports));
  PlaneScene s;
  s.width = kCellPixels * uint32_t(cells.size());
  s.height = kCellPixels;
  s.halfHeight = 1.0 / double(cells.size());  // the plane's x from -1 to 1 across the row
  s.world = world_;
  const std::string scene = dir.write("scene.json", planeSceneJson(s));
  std::vector<PixelCheck> checks;
  for (size_t i = 0; i < cells.size(); ++i) {
    const V4 v = shownValue(cells[i]);
    for (int k = 0; k < 4; ++k)
      EXPECT_TRUE(v[k] >= 0 && v[k] <= 1) << "cell " << i << " (" << cells[i].what << ") channel " << k
                                          << " shows " << v[k] << ": outside what an 8-bit image holds";
    checks.push_back({uint32_t(i) * kCellPixels + kCellPixels / 2, kCellPixels / 2, v,
                      cells[i].op + ": " + cells[i].what});
  }
  const std::vector<Image> images = renderAndCheck(scene, s.width, s.height, checks, allPaths());
  for (size_t i = 0; i < images.size(); ++i)
    checkEveryPixel(images[i], allPaths()[i].name,
                    [&](uint32_t x, uint32_t) { return shownValue(cells[x / kCellPixels]); });
}

}  // namespace fenyx::rtest
