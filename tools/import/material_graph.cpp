#include "material_graph.h"

#include <cfloat>
#include <cmath>
#include <set>

namespace fenyx::import {
namespace {

using Json = nlohmann::ordered_json;

// glTF's sampler enums (glTF 2.0 section 5.26).
constexpr int kNearest = 9728, kLinear = 9729, kNearestMipmapNearest = 9984, kLinearMipmapNearest = 9985,
              kNearestMipmapLinear = 9986, kLinearMipmapLinear = 9987;
constexpr int kClampToEdge = 33071, kMirroredRepeat = 33648;

// The material extensions the importer reads; any other is named in a warning.
const std::set<std::string> kReadMaterialExtensions = {"KHR_materials_emissive_strength"};

class GraphBuilder {
 public:
  GraphBuilder(const MaterialSource& source, std::string pointer)
      : source_(source), pointer_(std::move(pointer)) {}

  Json nodes = Json::object();

  void warn(const std::string& at, const std::string& message) const {
    source_.warnings.warning(source_.gltfName, at, message);
  }

  // A constant parameter node (so an engine or a scene may change it), returning its id.
  std::string parameter(const std::string& id, const std::string& type, const Json& value) {
    nodes[id] = {{"op", "parameter"}, {"type", type}, {"default", value}};
    return id;
  }
  std::string node(const std::string& id, Json body) {
    nodes[id] = std::move(body);
    return id;
  }

  // The sample of a texture slot (a TextureInfo's index, texCoord and extensions), or "" when the
  // slot is empty or its texture cannot be used. `srgb`: colour data (base colour, emissive).
  std::string sample(const std::string& slot, int textureIndex, int texCoord,
                     const tinygltf::ExtensionMap& extensions, const std::string& at, bool srgb) {
    if (textureIndex < 0) return "";
    const tinygltf::Model& model = source_.model;
    if (size_t(textureIndex) >= model.textures.size()) {
      warn(at + "/index",
           "texture " + std::to_string(textureIndex) + " does not exist; the texture is left out");
      return "";
    }
    const tinygltf::Texture& texture = model.textures[size_t(textureIndex)];
    for (const auto& [name, value] : texture.extensions)
      warn(jsonPointerAppend("/textures/" + std::to_string(textureIndex) + "/extensions", name),
           "texture extension " + name + " is not supported; the texture's source image is used");
    if (texture.source < 0 || size_t(texture.source) >= model.images.size()) {
      warn("/textures/" + std::to_string(textureIndex), "the texture has no image; it is left out");
      return "";
    }
    const std::string file = source_.imageFile(texture.source);
    if (file.empty()) return "";
    Json param = {{"op", "parameter"}, {"type", "texture2d"}, {"default", file}};
    param["sampler"] = sampler(texture.sampler);
    if (srgb) param["color_space"] = "srgb";
    nodes[slot + "Texture"] = std::move(param);
    const std::string uv = coordinates(slot, texCoord, extensions, at);
    return node(slot + "Sample", {{"op", "sample"}, {"inputs", {{"texture", slot + "Texture"}, {"uv", uv}}}});
  }

 private:
  Json sampler(int index) const {
    Json s = Json::object();
    if (index < 0) {  // glTF leaves filtering to the viewer and repeats
      s["filter"] = "linear";
      s["mipmaps"] = true;
      s["wrap"] = "repeat";
      return s;
    }
    const tinygltf::Model& model = source_.model;
    if (size_t(index) >= model.samplers.size()) {
      warn(pointer_, "sampler " + std::to_string(index) + " does not exist; the default sampler is used");
      return sampler(-1);
    }
    const tinygltf::Sampler& g = model.samplers[size_t(index)];
    const std::string at = "/samplers/" + std::to_string(index);
    const bool minNearest = g.minFilter == kNearest || g.minFilter == kNearestMipmapNearest ||
                            g.minFilter == kNearestMipmapLinear;
    const bool magNearest = g.magFilter == kNearest;
    if (g.minFilter >= 0 && g.magFilter >= 0 && minNearest != magNearest)
      warn(at, "fenyx filters magnification and minification alike: the magnification filter (" +
                   std::string(magNearest ? "nearest" : "linear") + ") is used for both");
    const bool nearest = g.magFilter >= 0 ? magNearest : minNearest;
    s["filter"] = nearest ? "nearest" : "linear";
    s["mipmaps"] = g.minFilter < 0 || g.minFilter == kNearestMipmapNearest ||
                   g.minFilter == kLinearMipmapNearest || g.minFilter == kNearestMipmapLinear ||
                   g.minFilter == kLinearMipmapLinear;
    if (g.minFilter == kNearestMipmapNearest || g.minFilter == kLinearMipmapNearest)
      warn(at, "mipmaps are always blended linearly between levels (the filter names a nearest level)");
    auto wrap = [](int mode) {
      return mode == kClampToEdge ? "clamp" : mode == kMirroredRepeat ? "mirror" : "repeat";
    };
    s["wrap"] = g.wrapS == g.wrapT ? Json(wrap(g.wrapS)) : Json::array({wrap(g.wrapS), wrap(g.wrapT)});
    (void)kLinear;
    return s;
  }

  // The uv a slot samples at: TEXCOORD_0 or _1, moved by KHR_texture_transform where present
  // (uv' = T * R * S * uv: scale, then rotate by -rotation, then offset, as the extension defines).
  std::string coordinates(const std::string& slot, int texCoord, const tinygltf::ExtensionMap& extensions,
                          const std::string& at) {
    double offset[2] = {0, 0}, scale[2] = {1, 1}, rotation = 0;
    bool transformed = false;
    for (const auto& [name, value] : extensions) {
      if (name != "KHR_texture_transform") {
        warn(jsonPointerAppend(at + "/extensions", name),
             "texture extension " + name + " is not supported; ignored");
        continue;
      }
      transformed = true;
      auto pair = [&](const char* key, double out[2]) {
        if (!value.Has(key)) return;
        const tinygltf::Value& v = value.Get(key);
        for (int k = 0; k < 2 && v.IsArray() && v.ArrayLen() == 2; ++k)
          if (v.Get(k).IsNumber()) out[k] = v.Get(k).GetNumberAsDouble();
      };
      pair("offset", offset);
      pair("scale", scale);
      if (value.Has("rotation") && value.Get("rotation").IsNumber())
        rotation = value.Get("rotation").GetNumberAsDouble();
      if (value.Has("texCoord") && value.Get("texCoord").IsInt())
        texCoord = value.Get("texCoord").GetNumberAsInt();
    }
    if (texCoord != 0 && texCoord != 1) {
      warn(at + "/texCoord", "TEXCOORD_" + std::to_string(texCoord) +
                                 " is not read (fenyx meshes carry TEXCOORD_0 and " +
                                 "_1): TEXCOORD_0 is used");
      texCoord = 0;
    }
    const std::string uv = texCoord == 0 ? "uv0" : "uv1";
    if (!nodes.contains(uv)) nodes[uv] = {{"op", texCoord == 0 ? "texcoord" : "uv1"}};
    if (!transformed) return uv;
    const double c = std::cos(rotation), s = std::sin(rotation);
    const std::string id = slot + "Uv";
    node(id + "Scaled", {{"op", "multiply"}, {"inputs", {{"a", uv}, {"b", {scale[0], scale[1]}}}}});
    node(id + "U", {{"op", "dot"}, {"inputs", {{"a", id + "Scaled"}, {"b", {c, s}}}}});
    node(id + "V", {{"op", "dot"}, {"inputs", {{"a", id + "Scaled"}, {"b", {-s, c}}}}});
    node(id + "Rotated", {{"op", "combine"}, {"inputs", {{"x", id + "U"}, {"y", id + "V"}}}});
    return node(id, {{"op", "add"}, {"inputs", {{"a", id + "Rotated"}, {"b", {offset[0], offset[1]}}}}});
  }

  const MaterialSource& source_;
  std::string pointer_;
};

// A factor's numbers, `fill` for a missing one and for one that is not a float (not finite, or
// beyond float's range: the graph reader refuses those).
Json numbers(const std::vector<double>& v, size_t n, double fill) {
  Json a = Json::array();
  for (size_t i = 0; i < n; ++i)
    a.push_back(i < v.size() && std::isfinite(v[i]) && std::abs(v[i]) <= double(FLT_MAX) ? v[i] : fill);
  return a;
}

}  // namespace

Json materialGraph(const MaterialSource& source, int index, const std::string& graphName, bool vertexColors) {
  static const tinygltf::Material kDefault;  // glTF's default material: white, metallic 1, roughness 1
  const tinygltf::Material& m = index >= 0 ? source.model.materials[size_t(index)] : kDefault;
  const std::string at = index >= 0 ? "/materials/" + std::to_string(index) : "/materials";
  GraphBuilder g(source, at);
  for (const auto& [name, value] : m.extensions)
    if (!kReadMaterialExtensions.count(name))
      g.warn(jsonPointerAppend(at + "/extensions", name),
             "material extension " + name + " is not supported; ignored");

  const tinygltf::PbrMetallicRoughness& pbr = m.pbrMetallicRoughness;
  const std::string pbrAt = at + "/pbrMetallicRoughness";
  // Base colour: factor * texture (sRGB) * vertex colour.
  std::string baseColor = g.parameter("baseColorFactor", "float4", numbers(pbr.baseColorFactor, 4, 1));
  const std::string baseSample =
      g.sample("baseColor", pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord,
               pbr.baseColorTexture.extensions, pbrAt + "/baseColorTexture", true);
  if (!baseSample.empty())
    baseColor = g.node("baseColor", {{"op", "multiply"}, {"inputs", {{"a", baseColor}, {"b", baseSample}}}});
  if (vertexColors) {
    g.node("vertexColor", {{"op", "color"}});
    baseColor =
        g.node("coloredBase", {{"op", "multiply"}, {"inputs", {{"a", baseColor}, {"b", "vertexColor"}}}});
  }
  if (m.alphaMode != "MASK" && m.alphaMode != "BLEND") {  // OPAQUE: alpha is ignored, the output opaque
    g.node("baseRgb", {{"op", "swizzle"}, {"components", "xyz"}, {"inputs", {{"a", baseColor}}}});
    baseColor = g.node("opaqueBase", {{"op", "combine"}, {"inputs", {{"x", "baseRgb"}, {"w", 1}}}});
  }
  // Metallic (b) and roughness (g) of one texture, times their factors.
  std::string metallic = g.parameter("metallicFactor", "float", pbr.metallicFactor);
  std::string roughness = g.parameter("roughnessFactor", "float", pbr.roughnessFactor);
  const std::string mr =
      g.sample("metallicRoughness", pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord,
               pbr.metallicRoughnessTexture.extensions, pbrAt + "/metallicRoughnessTexture", false);
  if (!mr.empty()) {
    g.node("metallicTexel", {{"op", "swizzle"}, {"components", "z"}, {"inputs", {{"a", mr}}}});
    g.node("roughnessTexel", {{"op", "swizzle"}, {"components", "y"}, {"inputs", {{"a", mr}}}});
    metallic =
        g.node("metallic", {{"op", "multiply"}, {"inputs", {{"a", metallic}, {"b", "metallicTexel"}}}});
    roughness =
        g.node("roughness", {{"op", "multiply"}, {"inputs", {{"a", roughness}, {"b", "roughnessTexel"}}}});
  }
  Json surface = {{"op", "pbr_metallic_roughness"},
                  {"inputs", {{"baseColor", baseColor}, {"metallic", metallic}, {"roughness", roughness}}}};
  // Normal map: normal_map's strength is glTF's scale (x and y scaled, z kept).
  const std::string normal = g.sample("normal", m.normalTexture.index, m.normalTexture.texCoord,
                                      m.normalTexture.extensions, at + "/normalTexture", false);
  if (!normal.empty()) {
    g.parameter("normalScale", "float", m.normalTexture.scale);
    surface["inputs"]["normal"] = g.node(
        "normal", {{"op", "normal_map"}, {"inputs", {{"texel", normal}, {"strength", "normalScale"}}}});
  }
  // Occlusion (r): 1 + strength * (occlusion - 1).
  const std::string occlusion = g.sample("occlusion", m.occlusionTexture.index, m.occlusionTexture.texCoord,
                                         m.occlusionTexture.extensions, at + "/occlusionTexture", false);
  if (!occlusion.empty()) {
    g.parameter("occlusionStrength", "float", m.occlusionTexture.strength);
    g.node("occlusionTexel", {{"op", "swizzle"}, {"components", "x"}, {"inputs", {{"a", occlusion}}}});
    surface["inputs"]["occlusion"] =
        g.node("occlusion",
               {{"op", "lerp"}, {"inputs", {{"a", 1}, {"b", "occlusionTexel"}, {"t", "occlusionStrength"}}}});
  }
  // Emission: factor * texture (sRGB) * KHR_materials_emissive_strength.
  double strength = 1;
  if (auto it = m.extensions.find("KHR_materials_emissive_strength"); it != m.extensions.end())
    if (it->second.Has("emissiveStrength") && it->second.Get("emissiveStrength").IsNumber())
      strength = it->second.Get("emissiveStrength").GetNumberAsDouble();
  Json emissiveFactor = numbers(m.emissiveFactor, 3, 0);
  for (auto& c : emissiveFactor) c = c.get<double>() * strength;
  const bool emits = emissiveFactor != Json::array({0.0, 0.0, 0.0});
  const std::string emissiveSample =
      emits ? g.sample("emissive", m.emissiveTexture.index, m.emissiveTexture.texCoord,
                       m.emissiveTexture.extensions, at + "/emissiveTexture", true)
            : "";
  if (emits) {
    std::string emissive = g.parameter("emissiveFactor", "float3", emissiveFactor);
    if (!emissiveSample.empty()) {
      g.node("emissiveTexel",
             {{"op", "swizzle"}, {"components", "xyz"}, {"inputs", {{"a", emissiveSample}}}});
      emissive =
          g.node("emissive", {{"op", "multiply"}, {"inputs", {{"a", emissive}, {"b", "emissiveTexel"}}}});
    }
    surface["inputs"]["emissive"] = emissive;
  }
  g.node("surface", std::move(surface));

  Json graph = {{"fenyx", 1}, {"name", graphName}};
  graph["description"] = "Imported from " + source.gltfName + ", material " +
                         (index >= 0 ? std::to_string(index) + (m.name.empty() ? "" : " '" + m.name + "'")
                                     : std::string("(glTF's default)")) +
                         ", by fenyx import.";
  graph["nodes"] = std::move(g.nodes);
  graph["output"] = "surface";
  Json state = Json::object();
  if (m.alphaMode == "MASK") {
    state["blend"] = "masked";
    state["alpha_cutoff"] = m.alphaCutoff;
  } else if (m.alphaMode == "BLEND") {
    state["blend"] = "blend";
  }
  // A single-sided glTF material may be culled from behind; a double-sided one is lit from the
  // side the viewer sees.
  if (m.doubleSided)
    state["double_sided"] = true;
  else
    state["cull"] = "back";
  graph["render_state"] = std::move(state);
  return graph;
}

}  // namespace fenyx::import
