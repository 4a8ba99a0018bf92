// Small glTF 2.0 files written by the tests themselves: one binary buffer to which typed arrays are
// appended as buffer views and accessors, saved as a .gltf with the buffer as a data URI or as an
// external .bin, or as a .glb. The test edits `doc` (nodes, meshes, broken fields) as it likes.
#pragma once

#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace fenyx::test {

class GltfWriter {
 public:
  using Json = nlohmann::ordered_json;
  Json doc;
  std::string bin;  // the buffer's bytes

  GltfWriter() {
    doc["asset"] = {{"version", "2.0"}};
    doc["bufferViews"] = Json::array();
    doc["accessors"] = Json::array();
  }

  // Appends `bytes` as a new buffer view (4-byte aligned); returns its index.
  int view(const std::string& bytes) {
    while (bin.size() % 4) bin.push_back('\0');
    doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes.size()}});
    bin += bytes;
    return int(doc["bufferViews"].size()) - 1;
  }

  // Appends the values as a buffer view and an accessor over all of it; returns the accessor.
  template <class T>
  int accessor(const std::vector<T>& values, const char* type, int componentType, bool normalized = false) {
    std::string bytes(values.size() * sizeof(T), '\0');
    if (!values.empty()) std::memcpy(bytes.data(), values.data(), bytes.size());
    const int components = std::string(type) == "SCALAR" ? 1 : std::string(type).back() - '0';
    Json a = {{"bufferView", view(bytes)},
              {"componentType", componentType},
              {"count", values.size() / size_t(components)},
              {"type", type}};
    if (normalized) a["normalized"] = true;
    doc["accessors"].push_back(a);
    return int(doc["accessors"].size()) - 1;
  }
  int floats(const std::vector<float>& v, const char* type) { return accessor(v, type, 5126); }

  // One node with one mesh of one primitive; returns the node's index.
  int node(Json primitive, Json nodeFields = Json::object()) {
    doc["meshes"].push_back({{"primitives", Json::array({std::move(primitive)})}});
    nodeFields["mesh"] = doc["meshes"].size() - 1;
    doc["nodes"].push_back(std::move(nodeFields));
    return int(doc["nodes"].size()) - 1;
  }
  // A scene of the given root nodes, the default.
  void scene(const std::vector<int>& roots) {
    doc["scenes"] = Json::array({{{"nodes", roots}}});
    doc["scene"] = 0;
  }

  // The .gltf text with the buffer embedded as a base64 data URI.
  std::string dataUriGltf() const {
    Json d = doc;
    d["buffers"] = Json::array(
        {{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}}});
    return d.dump(1);
  }
  // The .gltf text naming an external buffer file (to be written beside it with `bin`).
  std::string externalGltf(const std::string& binName) const {
    Json d = doc;
    d["buffers"] = Json::array({{{"byteLength", bin.size()}, {"uri", binName}}});
    return d.dump(1);
  }
  // The .glb: header, JSON chunk (space padded), BIN chunk (zero padded).
  std::string glb() const {
    Json d = doc;
    d["buffers"] = Json::array({{{"byteLength", bin.size()}}});
    std::string json = d.dump();
    while (json.size() % 4) json.push_back(' ');
    std::string data = bin;
    while (data.size() % 4) data.push_back('\0');
    std::string out = "glTF";
    auto u32 = [&](uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
    u32(2);
    u32(uint32_t(12 + 8 + json.size() + 8 + data.size()));
    u32(uint32_t(json.size()));
    u32(0x4E4F534A);  // JSON
    out += json;
    u32(uint32_t(data.size()));
    u32(0x004E4942);  // BIN
    out += data;
    return out;
  }

  static std::string base64(const std::string& in) {
    static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    size_t i = 0;
    for (; i + 2 < in.size(); i += 3) {
      const uint32_t v =
          uint32_t(uint8_t(in[i])) << 16 | uint32_t(uint8_t(in[i + 1])) << 8 | uint8_t(in[i + 2]);
      for (int s = 18; s >= 0; s -= 6) out.push_back(k[(v >> s) & 63]);
    }
    if (i < in.size()) {
      uint32_t v = uint32_t(uint8_t(in[i])) << 16;
      if (i + 1 < in.size()) v |= uint32_t(uint8_t(in[i + 1])) << 8;
      out.push_back(k[(v >> 18) & 63]);
      out.push_back(k[(v >> 12) & 63]);
      out.push_back(i + 1 < in.size() ? k[(v >> 6) & 63] : '=');
      out.push_back('=');
    }
    return out;
  }
};

}  // namespace fenyx::test
