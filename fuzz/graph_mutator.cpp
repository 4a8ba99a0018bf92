// A structure-aware mutator for fuzz_graph. Byte-level mutations of a JSON graph almost always
// break its syntax or its references, so few inputs get as far as code generation and glslang.
// Most of the time this mutator parses the input and makes one change that keeps it a graph: an
// op, an input (a node reference or a constant), a node added or removed, the output, a number, a
// parameter type, a swizzle. The rest of the time, and whenever the input is no JSON object, it
// leaves the mutation to libFuzzer.
#include <cstdint>
#include <cstring>
#include <iterator>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "frontend/node_library.h"

extern "C" size_t LLVMFuzzerMutate(uint8_t* data, size_t size, size_t maxSize);

namespace {

using Json = nlohmann::ordered_json;

const std::vector<std::string>& ops() {
  static const std::vector<std::string> names = fenyx::NodeLibrary::builtin().publicOpNames();
  return names;
}

const double kNumbers[] = {0.0,
                           -0.0,
                           1.0,
                           -1.0,
                           0.5,
                           2.0,
                           3.0,
                           1e-45,
                           1e-38,
                           3.4028234663852886e38,
                           -3.4028234663852886e38,
                           1e20,
                           1e30,
                           65504.0,
                           0.1,
                           1e-7,
                           16777217.0,
                           255.0};
const char* kTypes[] = {"float", "float2", "float3", "float4", "texture2d"};
const char* kSwizzles[] = {"x",    "y",    "w",    "xy",  "yx", "xyz", "zyx",
                           "xyzw", "wzyx", "rgba", "bgr", "a",  "xxxx"};

class Mutation {
 public:
  Mutation(Json& doc, unsigned seed) : doc_(doc), random_(seed) {}

  bool apply() {
    if (!doc_.is_object()) return false;
    Json& nodes = doc_["nodes"];
    if (!nodes.is_object()) nodes = Json::object();
    std::vector<std::string> ids;
    for (auto it = nodes.begin(); it != nodes.end(); ++it) ids.push_back(it.key());
    const int kind = pick(10);
    if (ids.empty() || kind == 0) return addNode(nodes, ids);
    Json& node = nodes[ids[pick(ids.size())]];
    if (!node.is_object()) node = Json::object();
    switch (kind) {
      case 1:
        node["op"] = ops()[pick(ops().size())];
        return true;
      case 2:
      case 3:
      case 4:
        return setInput(node, ids);
      case 5:
        if (node.contains("inputs") && node["inputs"].is_object() && !node["inputs"].empty())
          node["inputs"].erase(
              std::next(node["inputs"].begin(), std::ptrdiff_t(pick(node["inputs"].size()))));
        return true;
      case 6:
        doc_["output"] = ids[pick(ids.size())];
        return true;
      case 7:
        return changeNumber(doc_);
      case 8:
        if (pick(2)) {
          node["op"] = "parameter";
          node["type"] = kTypes[pick(std::size(kTypes))];
          node.erase("inputs");
        } else {
          node["op"] = "swizzle";
          node["components"] = kSwizzles[pick(std::size(kSwizzles))];
        }
        return true;
      default:
        nodes.erase(ids[pick(ids.size())]);
        return true;
    }
  }

 private:
  size_t pick(size_t n) { return n == 0 ? 0 : std::uniform_int_distribution<size_t>(0, n - 1)(random_); }

  Json value(const std::vector<std::string>& ids) {
    const int k = int(pick(8));
    if (k < 5 && !ids.empty()) return ids[pick(ids.size())];
    if (k == 5) return kNumbers[pick(std::size(kNumbers))];
    Json a = Json::array();
    const size_t n = 2 + pick(3);
    for (size_t i = 0; i < n; ++i) a.push_back(kNumbers[pick(std::size(kNumbers))]);
    return a;
  }

  bool setInput(Json& node, const std::vector<std::string>& ids) {
    std::string op = node.contains("op") && node["op"].is_string() ? node["op"].get<std::string>() : "add";
    const fenyx::OpDef* def = fenyx::NodeLibrary::builtin().find(op);
    if (!def || def->inputs.empty()) {
      node["op"] = op = ops()[pick(ops().size())];
      def = fenyx::NodeLibrary::builtin().find(op);
      if (!def || def->inputs.empty()) return true;
    }
    if (!node.contains("inputs") || !node["inputs"].is_object()) node["inputs"] = Json::object();
    node["inputs"][def->inputs[pick(def->inputs.size())].name] = value(ids);
    return true;
  }

  bool addNode(Json& nodes, const std::vector<std::string>& ids) {
    Json node = Json::object();
    node["op"] = ops()[pick(ops().size())];
    std::string id = "m" + std::to_string(pick(1000));
    nodes[id] = node;
    std::vector<std::string> all = ids;
    all.push_back(id);
    setInput(nodes[id], ids.empty() ? all : ids);
    if (pick(3) == 0) doc_["output"] = id;
    return true;
  }

  // Some number anywhere in the document.
  bool changeNumber(Json& root) {
    std::vector<Json*> numbers;
    std::vector<Json*> stack{&root};
    while (!stack.empty()) {
      Json* j = stack.back();
      stack.pop_back();
      if (j->is_number()) numbers.push_back(j);
      if (j->is_structured())
        for (auto& child : *j) stack.push_back(&child);
    }
    if (numbers.empty()) return false;
    Json& n = *numbers[pick(numbers.size())];
    n = pick(4) == 0 ? Json(std::uniform_real_distribution<double>(-10, 10)(random_))
                     : Json(kNumbers[pick(std::size(kNumbers))]);
    return true;
  }

  Json& doc_;
  std::mt19937 random_;
};

}  // namespace

extern "C" size_t LLVMFuzzerCustomMutator(uint8_t* data, size_t size, size_t maxSize, unsigned int seed) {
  if (seed % 10 < 3) return LLVMFuzzerMutate(data, size, maxSize);
  Json doc = Json::parse(data, data + size, nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded() || !doc.is_object()) return LLVMFuzzerMutate(data, size, maxSize);
  std::string text;
  try {  // a mutation that nlohmann refuses (a type error) falls back to libFuzzer's
    Mutation m(doc, seed);
    if (!m.apply()) return LLVMFuzzerMutate(data, size, maxSize);
    text = doc.dump();
  } catch (const std::exception&) {
    return LLVMFuzzerMutate(data, size, maxSize);
  }
  if (text.size() > maxSize) return LLVMFuzzerMutate(data, size, maxSize);
  std::memcpy(data, text.data(), text.size());
  return text.size();
}
